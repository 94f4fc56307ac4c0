// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 the fxrt authors
// test_trig.cpp - sin, cos, tan, atan2, acos against long double.
#include "test_support.h"

#if FXRT_NUMBER == FXRT_NUMBER_FIXED

namespace {
const int32_t kPi = 205887; // pi in Q16.16, rounded
}

TEST(Trig, SinCosOnMinusPiToPi)
{
    MaxError es, ec;
    for (int32_t x = -kPi; x <= kPi; x++) {
        long double a = to_ld(x);
        es.add_lazy(to_ld(fx_sin(x)), std::sin(a), [&] { return "x = " + q16_str(x); });
        ec.add_lazy(to_ld(fx_cos(x)), std::cos(a), [&] { return "x = " + q16_str(x); });
    }
    EXPECT_LE(es.worst, 1.0L);
    EXPECT_LE(ec.worst, 1.0L);
    record_accuracy("sin", "every x in [-pi, pi]", es.samples, ulps(es.worst), es.where, "<= 1 ulp",
                    es.worst <= 1.0L);
    record_accuracy("cos", "every x in [-pi, pi]", ec.samples, ulps(ec.worst), ec.where, "<= 1 ulp",
                    ec.worst <= 1.0L);
}

TEST(Trig, SinCosOverTheWholeRange)
{
    MaxError err;
    for (int i = 0; i < 1000000; i++) {
        int32_t x = (int32_t)(uint32_t)rng()();
        long double a = to_ld(x);
        err.add_lazy(to_ld(fx_sin(x)), std::sin(a), [&] { return "sin " + q16_str(x); });
        err.add_lazy(to_ld(fx_cos(x)), std::cos(a), [&] { return "cos " + q16_str(x); });
    }
    for (int32_t x : {INT32_MIN, INT32_MAX, -INT32_MAX}) {
        err.add(to_ld(fx_sin(x)), std::sin(to_ld(x)), "sin " + q16_str(x));
        err.add(to_ld(fx_cos(x)), std::cos(to_ld(x)), "cos " + q16_str(x));
    }
    EXPECT_LE(err.worst, 1.0L);
    record_accuracy("sin, cos", "1M random x in [-32768, 32768)", err.samples, ulps(err.worst),
                    err.where, "<= 1 ulp", err.worst <= 1.0L);
}

TEST(Trig, TanUpTo85Degrees)
{
    const int32_t limit = 97223; // 85 degrees = 1.483530 rad
    MaxError err;
    long double worst_relative = 0;
    std::string where;
    for (int32_t x = -limit; x <= limit; x++) {
        long double exact = std::tan(to_ld(x)), got = to_ld(fx_tan(x));
        err.add_lazy(got, exact, [&] { return "x = " + q16_str(x); });
        if (x != 0) {
            long double rel = std::fabs(got - exact) / std::fabs(exact);
            if (rel > worst_relative) {
                worst_relative = rel;
                where = "x = " + q16_str(x);
            }
        }
    }
    EXPECT_LE(worst_relative, 0.001L);
    EXPECT_LE(err.worst, 1.0L);
    char rel[64];
    std::snprintf(rel, sizeof rel, "%.5Lf%% (%.3Lf ulp)", 100 * worst_relative, err.worst);
    record_accuracy("tan", "every x in [-85, 85] degrees", err.samples, rel, where,
                    "<= 0.1% relative", worst_relative <= 0.001L);
    EXPECT_EQ(fx_tan(0), 0);
    EXPECT_EQ(fx_tan(102943), FX_MAX); // 1.07e-5 below pi/2: tan is about 93000
    EXPECT_EQ(fx_tan(102944), FX_MIN); // 4.5e-6 above pi/2
}

TEST(Trig, Atan2)
{
    MaxError err;
    std::vector<int32_t> v = {0, 1, -1, 2, 3, 0x8000, 0x10000, -0x10000, 0x7FFFFFFF, -0x7FFFFFFF,
                              INT32_MIN, 12345, 0x01000000, 0x00FFFFFF, 77777777, -1000000};
    for (int i = 0; i < 40; i++) v.push_back(random_q16());
    auto check = [&](int32_t y, int32_t x) {
        if (x == 0 && y == 0) return;
        err.add_lazy(to_ld(fx_atan2(y, x)), std::atan2(to_ld(y), to_ld(x)),
                     [&] { return "y = " + q16_str(y) + ", x = " + q16_str(x); });
    };
    for (int32_t y : v)
        for (int32_t x : v) check(y, x);
    for (int i = 0; i < 1000000; i++) {
        int32_t y = random_q16(); // in sequence: the same inputs on every compiler
        check(y, random_q16());
    }
    EXPECT_EQ(fx_atan2(0, 0), 0);
    EXPECT_EQ(fx_atan2(0, -FX_ONE), kPi);
    EXPECT_EQ(fx_atan2(0, FX_ONE), 0);
    EXPECT_EQ(fx_atan2(FX_ONE, 0), 102944);
    EXPECT_EQ(fx_atan2(-FX_ONE, 0), -102944);
    EXPECT_EQ(fx_atan2(FX_ONE, FX_ONE), 51472);
    EXPECT_LE(err.worst, 0.51L);
    record_accuracy("atan2", "edge grid and 1M random pairs", err.samples, ulps(err.worst),
                    err.where, "(none)", true);
}

TEST(Trig, Acos)
{
    MaxError err;
    for (int32_t x = -FX_ONE; x <= FX_ONE; x++)
        err.add_lazy(to_ld(fx_acos(x)), std::acos(to_ld(x)), [&] { return "x = " + q16_str(x); });
    EXPECT_EQ(fx_acos(2 * FX_ONE), 0);
    EXPECT_EQ(fx_acos(INT32_MIN), kPi);
    EXPECT_EQ(fx_acos(FX_ONE), 0);
    EXPECT_EQ(fx_acos(0), 102944);
    EXPECT_LE(err.worst, 0.51L);
    record_accuracy("acos", "every x in [-1, 1]", err.samples, ulps(err.worst), err.where,
                    "(none)", true);
}

#endif

TEST(TrigAllTypes, Contracts)
{
    EXPECT_EQ(fx_sin(0), 0);
    EXPECT_EQ(fx_cos(0), FX_ONE);
    EXPECT_NEAR((double)to_ld(fx_sin(FX_CONST(0.5235987755982988))), 0.5, 2e-5);
    EXPECT_NEAR((double)to_ld(fx_tan(FX_CONST(0.7853981633974483))), 1.0, 2e-5);
    EXPECT_NEAR((double)to_ld(fx_atan2(FX_ONE, -FX_ONE)), 2.35619449, 2e-5);
    EXPECT_NEAR((double)to_ld(fx_acos(FX_CONST(0.5))), 1.04719755, 2e-5);
    EXPECT_NEAR((double)to_ld(fx_acos(FX_CONST(3.0))), 0.0, 2e-5);
}
