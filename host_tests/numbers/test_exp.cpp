// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 the fxrt authors
// test_exp.cpp - exp, log2 and pow against long double over dense sweeps.
#include "test_support.h"

#include <vector>

#if FXRT_NUMBER == FXRT_NUMBER_FIXED

TEST(Exp, NegativeArgumentsAreCorrectlyRounded)
{
    // exp(-x) for every Q16.16 x in [0, 22]: Lambert-Beer attenuation
    MaxError err;
    for (int32_t x = 0; x <= 22 * 65536; x++) {
        fx_real got = fx_exp(-x);
        err.add_lazy(to_ld(got), std::exp(-to_ld(x)), [&] { return "x = " + q16_str(x); });
    }
    EXPECT_LE(err.worst, 0.51L);
    record_accuracy("exp(-x)", "every x in [0, 22]", err.samples, ulps(err.worst), err.where,
                    "<= 0.51 ulp", err.worst <= 0.51L);
}

TEST(Exp, PositiveArguments)
{
    // e^x up to the top of the range: results of up to 31 significant bits, more
    // than the Q31 mantissa carries, so the top of the range is not always
    // correctly rounded
    MaxError err;
    for (int32_t x = 0; x <= 681391; x++) // e^10.3972 < 32768
        err.add_lazy(to_ld(fx_exp(x)), std::exp(to_ld(x)), [&] { return "x = " + q16_str(x); });
    EXPECT_LE(err.worst, 2.0L);
    record_accuracy("exp(x)", "every x in [0, 10.397]", err.samples, ulps(err.worst), err.where,
                    "(none)", true);
}

TEST(Exp, Saturation)
{
    EXPECT_EQ(fx_exp(0), FX_ONE);
    EXPECT_EQ(fx_exp(INT32_MIN), 0);
    EXPECT_EQ(fx_exp(FX_MIN), 0);
    EXPECT_EQ(fx_exp(-12 * FX_ONE), 0);
    EXPECT_EQ(fx_exp(FX_CONST(10.4)), FX_MAX);
    EXPECT_EQ(fx_exp(FX_MAX), FX_MAX);
    EXPECT_EQ(fx_exp(FX_CONST(-11.7)), 1); // 0.54 ulp rounds up
}

TEST(Log2, AllPositiveInputs)
{
    MaxError err;
    for (int32_t x = 1; x > 0; x = x < (1 << 20) ? x + 1 : x + 31) {
        fx_real got = fx_log2(x);
        err.add_lazy(to_ld(got), std::log2(to_ld(x)), [&] { return "x = " + q16_str(x); });
        if (x > INT32_MAX - 31) break;
    }
    EXPECT_EQ(fx_log2(0), FX_MIN);
    EXPECT_EQ(fx_log2(-5), FX_MIN);
    EXPECT_EQ(fx_log2(FX_ONE), 0);
    EXPECT_EQ(fx_log2(8 * FX_ONE), 3 * FX_ONE);
    EXPECT_EQ(fx_log2(1), -16 * FX_ONE);
    EXPECT_LE(err.worst, 0.51L);
    record_accuracy("log2", "every x to 16, then every 31st", err.samples, ulps(err.worst),
                    err.where, "(none)", true);
}

TEST(Pow, PhongExponentsOnTheUnitInterval)
{
    // x in [0, 1] (a cosine) to real powers p in [1, 1000]: Phong highlights
    std::vector<fx_real> powers = {FX_ONE, FX_CONST(1.5), 2 * FX_ONE, FX_CONST(3.0827),
                                   FX_CONST(4.81884), 5 * FX_ONE, FX_CONST(7.25), 10 * FX_ONE,
                                   FX_CONST(20.5), 32 * FX_ONE, FX_CONST(50.3), FX_CONST(101.148),
                                   200 * FX_ONE, FX_CONST(333.3), 500 * FX_ONE, 999 * FX_ONE,
                                   1000 * FX_ONE, FX_ONE + 1, 1000 * FX_ONE - 1};
    for (int i = 0; i < 12; i++) powers.push_back(FX_ONE + (fx_real)(rng()() % (999u * 65536)));
    MaxError err;
    for (fx_real p : powers)
        for (int32_t x = 0; x <= FX_ONE; x++) {
            fx_real got = fx_pow(x, p);
            err.add_lazy(to_ld(got), std::pow(to_ld(x), to_ld(p)),
                         [&] { return "x = " + q16_str(x) + ", p = " + q16_str(p); });
        }
    EXPECT_LE(err.worst, 2.0L);
    record_accuracy("pow(x, p)", "every x in [0, 1], 31 p in [1, 1000]", err.samples,
                    ulps(err.worst), err.where, "<= 2 ulp", err.worst <= 2.0L);
}

TEST(Pow, EdgesAndLargeBases)
{
    EXPECT_EQ(fx_pow(0, FX_CONST(4.5)), 0);
    EXPECT_EQ(fx_pow(-FX_ONE, FX_CONST(2.0)), 0);
    EXPECT_EQ(fx_pow(0, -FX_ONE), FX_MAX);
    EXPECT_EQ(fx_pow(FX_CONST(0.3), 0), FX_ONE);
    EXPECT_EQ(fx_pow(FX_ONE, FX_MAX), FX_ONE);
    EXPECT_EQ(fx_pow(2 * FX_ONE, 10 * FX_ONE), 1024 * FX_ONE);
    EXPECT_EQ(fx_pow(4 * FX_ONE, FX_CONST(0.5)), 2 * FX_ONE);
    EXPECT_EQ(fx_pow(10 * FX_ONE, 10 * FX_ONE), FX_MAX);
    EXPECT_EQ(fx_pow(FX_CONST(0.5), FX_MAX), 0);
    EXPECT_EQ(fx_pow(FX_CONST(0.5), INT32_MIN), FX_MAX);
    EXPECT_EQ(fx_pow(1, FX_CONST(2.0)), 0); // (2^-16)^2 is far below one ulp
    MaxError err;
    for (int i = 0; i < 200000; i++) {
        fx_real x = (fx_real)(rng()() % (uint64_t)INT32_MAX) + 1;
        fx_real p = random_q16() / 1024;
        long double exact = std::pow(to_ld(x), to_ld(p));
        if (exact > 30000) continue; // out of range: saturates, checked above
        fx_real got = fx_pow(x, p);
        // relative to the result: the exponent's error scales with |p log2 x|
        err.add_lazy(to_ld(got), exact, [&] { return "x = " + q16_str(x) + ", p = " + q16_str(p); });
        ASSERT_LE(std::fabs(to_ld(got) - exact), 0.51L * kUlp + exact * 4e-9L)
            << "x = " << x << " p = " << p;
    }
}

#endif

TEST(ExpAllTypes, Contracts)
{
    EXPECT_EQ(fx_exp(0), FX_ONE);
    EXPECT_NEAR((double)to_ld(fx_exp(-FX_ONE)), 0.36787944, 2e-5);
    EXPECT_EQ(fx_pow(0, FX_CONST(2.0)), 0);
    EXPECT_EQ(fx_pow(FX_CONST(0.25), 0), FX_ONE);
    EXPECT_EQ(fx_pow(0, -FX_ONE), FX_MAX);
    EXPECT_NEAR((double)to_ld(fx_pow(FX_CONST(0.5), FX_CONST(3.0))), 0.125, 2e-5);
    EXPECT_EQ(fx_log2(0), FX_MIN);
}
