// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 the fxrt authors
// test_arith.cpp - add, multiply, divide, conversions: exact oracles in 128-bit
// integers, and the M0 multiply and 32-bit divide paths against the wide ones.
#include "test_support.h"

#if FXRT_NUMBER == FXRT_NUMBER_FIXED

namespace {

typedef __int128 i128;

const int32_t kEdges[] = {0,          1,          -1,         2,           -2,
                          0x7FFF,     0x8000,     0xFFFF,     0x10000,     0x10001,
                          -0x10000,   -0x8000,    -0x7FFF,    0x18000,     -0x18000,
                          0x7FFFFFFF, -0x7FFFFFFF, INT32_MIN, 0x7FFFFFFE,  0x40000000,
                          -0x40000000, 0x00FFFFFF, 0x01000000, 0x0000B505, 0x00B504F3,
                          123456789,  -987654321, 3,          65535 * 3,   0x7FFF8000};

int64_t floor_div(i128 n, i128 d) // floor(n / d) for d > 0
{
    i128 q = n / d;
    if ((n % d != 0) && (n < 0)) q--;
    return (int64_t)q;
}
fx_real saturate(i128 v)
{
    return v > INT32_MAX ? FX_MAX : v < -(i128)INT32_MAX ? FX_MIN : (fx_real)v;
}
// round(a*b / 2^16), ties toward +infinity, saturating
fx_real exact_mul(int32_t a, int32_t b)
{
    i128 p = (i128)a * b;
    return saturate((p + 0x8000) >> 16);
}
// round(a * 2^16 / b), ties toward +infinity, saturating; b != 0
fx_real exact_div(int32_t a, int32_t b)
{
    i128 n = (i128)a * 65536, d = b;
    if (d < 0) { n = -n; d = -d; }
    i128 q = floor_div(2 * n + d, 2 * d);
    return saturate(q);
}

std::vector<std::pair<int32_t, int32_t>> operand_pairs(int random_count)
{
    std::vector<std::pair<int32_t, int32_t>> v;
    for (int32_t a : kEdges)
        for (int32_t b : kEdges) v.push_back({a, b});
    for (int i = 0; i < random_count; i++) {
        int32_t a = random_q16(); // in sequence: the same inputs on every compiler
        v.push_back({a, random_q16()});
    }
    return v;
}

} // namespace

TEST(Arith, AddSubNegSaturate)
{
    EXPECT_EQ(fx_add(FX_ONE, FX_ONE), 2 * FX_ONE);
    EXPECT_EQ(fx_add(FX_MAX, 1), FX_MAX);
    EXPECT_EQ(fx_add(FX_MIN, -1), FX_MIN);
    EXPECT_EQ(fx_sub(FX_MIN, FX_ONE), FX_MIN);
    EXPECT_EQ(fx_sub(0, INT32_MIN), FX_MAX);
    EXPECT_EQ(fx_neg(INT32_MIN), FX_MAX);
    EXPECT_EQ(fx_abs(INT32_MIN), FX_MAX);
    EXPECT_EQ(fx_abs(-5), 5);
    for (auto pair : operand_pairs(100000)) {
        int32_t a = pair.first, b = pair.second;
        EXPECT_EQ(fx_add(a, b), saturate((i128)a + b));
        EXPECT_EQ(fx_sub(a, b), saturate((i128)a - b));
    }
}

TEST(Arith, Conversions)
{
    EXPECT_EQ(fx_from_int(3), 3 * 65536);
    EXPECT_EQ(fx_from_int(-32767), -32767 * 65536);
    EXPECT_EQ(fx_from_int(32768), FX_MAX);
    EXPECT_EQ(fx_from_int(-40000), FX_MIN);
    EXPECT_EQ(fx_round_int(FX_CONST(2.5)), 3);
    EXPECT_EQ(fx_round_int(FX_CONST(-2.5)), -2);
    EXPECT_EQ(fx_round_int(FX_CONST(-2.6)), -3);
    EXPECT_EQ(fx_floor_int(FX_CONST(-0.25)), -1);
    EXPECT_EQ(fx_round_int(FX_MAX), 32768);
    EXPECT_EQ(FX_CONST(0.5), 32768);
    EXPECT_EQ(FX_CONST(-1.5), -98304);
    EXPECT_EQ(FX_CONST(1.0 / 3), 21845);
    EXPECT_EQ(FX_CONST(-1.0 / 3), -21845);
    EXPECT_EQ(fx_ratio(1, 3), 21845);
    EXPECT_EQ(fx_ratio(-2, 3), -43691);
    EXPECT_EQ(fx_mul_int(FX_ONE, 7), 7 * FX_ONE);
    EXPECT_EQ(fx_mul_int(FX_MAX, -2), FX_MIN);
}

TEST(Arith, MultiplyIsCorrectlyRoundedOnBothPaths)
{
    MaxError err;
    for (auto pair : operand_pairs(2000000)) {
        int32_t a = pair.first, b = pair.second;
        fx_real want = exact_mul(a, b);
        ASSERT_EQ(fx__mul_wide(a, b), want) << a << " * " << b;
        ASSERT_EQ(fx__mul_split(a, b), want) << a << " * " << b;
        ASSERT_EQ(fx_mul(a, b), want);
        if (want != FX_MAX && want != FX_MIN)
            err.add_lazy(to_ld(want), (long double)a * b / 65536 / 65536,
                         [&] { return q16_str(a) + " * " + q16_str(b); });
    }
    EXPECT_LE(err.worst, 0.5L);
    record_accuracy("mul (both paths)", "edges and 2M random pairs", err.samples, ulps(err.worst),
                    err.where, "<= 0.5 ulp", err.worst <= 0.5L);
}

TEST(Arith, DivideIsCorrectlyRoundedOnBothPaths)
{
    MaxError err;
    EXPECT_EQ(fx_div(5, 0), FX_MAX);
    EXPECT_EQ(fx_div(-5, 0), FX_MIN);
    EXPECT_EQ(fx_div(0, 0), 0);
    EXPECT_EQ(fx__div_narrow(INT32_MIN, 0), FX_MIN);
    EXPECT_EQ(fx_div(FX_ONE, 3 * FX_ONE), 21845);
    for (auto pair : operand_pairs(2000000)) {
        int32_t a = pair.first, b = pair.second;
        if (b == 0) continue;
        fx_real want = exact_div(a, b);
        ASSERT_EQ(fx__div_wide(a, b), want) << a << " / " << b;
        ASSERT_EQ(fx__div_narrow(a, b), want) << a << " / " << b;
        ASSERT_EQ(fx_div(a, b), want);
        if (want != FX_MAX && want != FX_MIN)
            err.add_lazy(to_ld(want), (long double)a / b,
                         [&] { return q16_str(a) + " / " + q16_str(b); });
    }
    EXPECT_LE(err.worst, 0.5L);
    record_accuracy("div (both paths)", "edges and 2M random pairs", err.samples, ulps(err.worst),
                    err.where, "<= 0.51 ulp", err.worst <= 0.51L);
}

TEST(Arith, ReciprocalIsCorrectlyRounded)
{
    MaxError err;
    for (int32_t a = 1; a < (1 << 22); a++) {
        ASSERT_EQ(fx_recip(a), exact_div(FX_ONE, a)) << a;
        ASSERT_EQ(fx_recip(-a), exact_div(FX_ONE, -a)) << a;
        if (a > 2) err.add_lazy(to_ld(fx_recip(a)), 1.0L / to_ld(a), [&] { return q16_str(a); });
    }
    for (int32_t a = 1 << 22; a > 0 && a < INT32_MAX - 97; a += 97)
        ASSERT_EQ(fx_recip(a), exact_div(FX_ONE, a)) << a;
    EXPECT_LE(err.worst, 0.5L);
    record_accuracy("recip", "1/65536 .. 64 every value, then every 97th", err.samples,
                    ulps(err.worst), err.where, "<= 0.51 ulp", err.worst <= 0.51L);
}

TEST(Arith, PolynomialStepSplitMatchesWide)
{
    // the high-word product of the kernels' polynomials, both paths
    const int32_t edges[] = {0, 1, -1, 0xFFFF, 0x10000, -0x10000, 0x7FFFFFFF, INT32_MIN, -0x7FFFFFFF,
                             0x40000000, -0x40000000, 0x1FFFFFFF, 0x0000B504, 0x8000, -0x8000};
    for (int32_t h : edges)
        for (int32_t u : edges) ASSERT_EQ(fx__mul_hi_split(h, u), fx__mul_hi_wide(h, u)) << h << " " << u;
    for (int i = 0; i < 4000000; i++) {
        int32_t h = (int32_t)(uint32_t)rng()(), u = (int32_t)(uint32_t)rng()();
        ASSERT_EQ(fx__mul_hi_split(h, u), fx__mul_hi_wide(h, u)) << h << " " << u;
        ASSERT_EQ(fx__mul_hi_split(h >> (i % 31), u), fx__mul_hi_wide(h >> (i % 31), u));
    }
}

TEST(Arith, WideProductsSplitAreExact)
{
    // the 32x32->64 products of the M0 path, against the compiler's
    for (int32_t a : kEdges)
        for (int32_t b : kEdges) {
            ASSERT_EQ(fx__mul_s64_split(a, b), (int64_t)a * b) << a << " * " << b;
            ASSERT_EQ(fx__mul_u64_split((uint32_t)a, (uint32_t)b), (uint64_t)(uint32_t)a * (uint32_t)b);
        }
    for (int32_t a : kEdges) ASSERT_EQ(fx__sqr_u64_split(a), (uint64_t)((int64_t)a * a)) << a;
    const uint32_t unsigned_edges[] = {0u, 1u, 0xFFFFu, 0x10000u, 0xFFFFFFFFu, 0x80000000u, 0x7FFFFFFFu, 0xFFFF0000u};
    for (uint32_t a : unsigned_edges) {
        for (uint32_t b : unsigned_edges) ASSERT_EQ(fx__mul_u64_split(a, b), (uint64_t)a * b) << a << " " << b;
    }
    for (int i = 0; i < 4000000; i++) {
        uint64_t r = rng()();
        uint32_t a = (uint32_t)r >> (i % 32), b = (uint32_t)(r >> 32);
        ASSERT_EQ(fx__mul_u64_split(a, b), (uint64_t)a * b) << a << " " << b;
        ASSERT_EQ(fx__sqr_u64_split((int32_t)a), (uint64_t)((int64_t)(int32_t)a * (int32_t)a)) << a;
        ASSERT_EQ(fx__mul_s64_split((int32_t)a, (int32_t)b), (int64_t)(int32_t)a * (int32_t)b) << a << " " << b;
    }
}

TEST(Arith, WideShiftsOnHalves)
{
    // the 64-bit shifts by a variable of the M0 path (plain shifts elsewhere)
    for (int i = 0; i < 20000; i++) {
        uint64_t v = rng()() >> (i % 64);
        for (unsigned s = 0; s < 64; s++) {
            ASSERT_EQ(fx__shr_u64(v, s), v >> s) << v << " " << s;
            ASSERT_EQ(fx__top_shl_u64(v, s), (uint32_t)((v << s) >> 32)) << v << " " << s;
        }
    }
}

TEST(Arith, LongDivisionCoreMatchesHardware)
{
    // floor(n / d) with remainder, for n < d * 2^32: every normalisation shift
    for (int i = 0; i < 2000000; i++) {
        uint32_t d = (uint32_t)(rng()() >> (32 + rng()() % 32));
        if (d == 0) d = 1;
        uint64_t n = rng()() % ((uint64_t)d << 32); // the quotient fits 32 bits
        uint32_t rem = 0, q = fx__udiv64_narrow(n, d, &rem);
        ASSERT_EQ(q, (uint32_t)(n / d)) << n << " / " << d;
        ASSERT_EQ(rem, (uint32_t)(n % d)) << n << " % " << d;
    }
    // the quotient digit corrections: divisors just above a power of two
    for (uint32_t d : {0x80000000u, 0x80000001u, 0xFFFFFFFFu, 0x00010000u, 0x00010001u,
                       0x0000FFFFu, 0x7FFFFFFFu, 0x80008000u, 0xFFFF0001u}) {
        for (uint64_t n : {(uint64_t)d * 0xFFFFFFFFu, ((uint64_t)d << 32) - 1, (uint64_t)d,
                           (uint64_t)0xFFFFFFFFu, (uint64_t)d * 0x10000u + d - 1}) {
            uint32_t rem = 0, q = fx__udiv64_narrow(n, d, &rem);
            ASSERT_EQ(q, (uint32_t)(n / d)) << n << " / " << d;
            ASSERT_EQ(rem, (uint32_t)(n % d));
        }
    }
}

#endif // FXRT_NUMBER_FIXED

// The contracts that hold in every number type.
TEST(ArithAllTypes, Contracts)
{
    EXPECT_EQ(fx_div(FX_ONE, 0), FX_MAX);
    EXPECT_EQ(fx_div(-FX_ONE, 0), FX_MIN);
    EXPECT_EQ(fx_div(0, 0), 0);
    EXPECT_EQ(fx_mul(FX_CONST(1.5), FX_CONST(-2.0)), FX_CONST(-3.0));
    EXPECT_EQ(fx_div(FX_CONST(3.0), FX_CONST(4.0)), FX_CONST(0.75));
    EXPECT_EQ(fx_min(FX_ONE, 0), 0);
    EXPECT_EQ(fx_max(FX_ONE, 0), FX_ONE);
    EXPECT_EQ(fx_clamp(FX_CONST(2.0), 0, FX_ONE), FX_ONE);
    EXPECT_EQ(fx_round_int(FX_CONST(2.5)), 3);
    EXPECT_EQ(fx_floor_int(FX_CONST(-0.5)), -1);
    EXPECT_NEAR((double)to_ld(fx_ratio(1, 8)), 0.125, 1e-12);
}
