// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 the fxrt authors
// test_sqrt.cpp - square root and reciprocal square root: every result checked
// against the exact rounding condition in 128-bit integers, errors in ulps
// against long double.
#include "test_support.h"

#if FXRT_NUMBER == FXRT_NUMBER_FIXED

namespace {
typedef unsigned __int128 u128;

// r is round(sqrt(n)) (ties up) exactly when (2r - 1)^2 <= 4n < (2r + 1)^2.
bool is_rounded_root(uint64_t n, uint64_t r)
{
    u128 n4 = (u128)n * 4;
    u128 lo = r == 0 ? 0 : (u128)(2 * r - 1) * (2 * r - 1);
    u128 hi = (u128)(2 * r + 1) * (2 * r + 1);
    return (r == 0 ? n == 0 : lo <= n4) && n4 < hi;
}
} // namespace

TEST(Sqrt, U64IsTheRoundedRoot)
{
    std::vector<uint64_t> inputs = {0, 1, 2, 3, 4, 5, 0xFFFFFFFFFFFFFFFFull, 0xFFFFFFFE00000001ull,
                                    0xFFFFFFFF00000000ull, 0x4000000000000000ull,
                                    0x3FFFFFFFFFFFFFFFull, 0xFFFFFFFFull, 0x100000000ull};
    for (uint64_t k = 1; k < 3000; k++) { // squares and the midpoints between them
        uint64_t big = 0xFFFFFFFFull - k * 1234567;
        for (uint64_t s : {k, big}) {
            inputs.push_back(s * s);
            inputs.push_back(s * s - 1);
            inputs.push_back(s * s + 1);
            inputs.push_back(s * s + s);     // just below (s + 1/2)^2
            inputs.push_back(s * s + s + 1); // just above
        }
    }
    for (int i = 0; i < 2000000; i++) inputs.push_back(rng()() >> (rng()() % 64));
    for (uint64_t n : inputs) {
        uint32_t r = fx__sqrt_u64(n);
        if (n > 0xFFFFFFFF00000000ull) // the rounded root would be 2^32: saturates
            ASSERT_EQ(r, 0xFFFFFFFFu) << n;
        else
            ASSERT_TRUE(is_rounded_root(n, r)) << "sqrt(" << n << ") gave " << r;
    }
}

TEST(Sqrt, Q16IsCorrectlyRounded)
{
    MaxError err;
    auto check = [&](int32_t a) {
        fx_real s = fx_sqrt(a);
        ASSERT_TRUE(is_rounded_root((uint64_t)a << 16, (uint64_t)s)) << a;
        err.add_lazy(to_ld(s), std::sqrt(to_ld(a)), [&] { return q16_str(a); });
    };
    for (int32_t a = 0; a < (1 << 22); a++) check(a);
    for (int32_t a = 1 << 22; a > 0 && a <= INT32_MAX - 61; a += 61) check(a);
    check(INT32_MAX);
    EXPECT_EQ(fx_sqrt(-1), 0);
    EXPECT_EQ(fx_sqrt(INT32_MIN), 0);
    EXPECT_EQ(fx_sqrt(4 * FX_ONE), 2 * FX_ONE);
    EXPECT_LE(err.worst, 0.5L);
    record_accuracy("sqrt", "0 .. 64 every value, then every 61st to 32768", err.samples,
                    ulps(err.worst), err.where, "<= 0.51 ulp", err.worst <= 0.51L);
}

TEST(Sqrt, RsqrtIsCorrectlyRounded)
{
    MaxError err;
    auto check = [&](int32_t a) {
        fx_real y = fx_rsqrt(a);
        // y = round(2^24 / sqrt(a)) exactly when (2y - 1)^2 a <= 2^50 < (2y + 1)^2 a
        u128 lo = (u128)(2 * (uint64_t)y - 1) * (2 * (uint64_t)y - 1) * (uint64_t)a;
        u128 hi = (u128)(2 * (uint64_t)y + 1) * (2 * (uint64_t)y + 1) * (uint64_t)a;
        ASSERT_TRUE(lo <= ((u128)1 << 50) && ((u128)1 << 50) < hi) << a << " gave " << y;
        err.add_lazy(to_ld(y), 1 / std::sqrt(to_ld(a)), [&] { return q16_str(a); });
    };
    for (int32_t a = 1; a < (1 << 22); a++) check(a);
    for (int32_t a = 1 << 22; a > 0 && a <= INT32_MAX - 61; a += 61) check(a);
    check(INT32_MAX);
    EXPECT_EQ(fx_rsqrt(0), FX_MAX);
    EXPECT_EQ(fx_rsqrt(-FX_ONE), FX_MAX);
    EXPECT_EQ(fx_rsqrt(4 * FX_ONE), FX_ONE / 2);
    EXPECT_LE(err.worst, 0.5L);
    record_accuracy("rsqrt", "1/65536 .. 64 every value, then every 61st", err.samples,
                    ulps(err.worst), err.where, "<= 0.51 ulp", err.worst <= 0.51L);
}

#endif

TEST(SqrtAllTypes, Contracts)
{
    EXPECT_EQ(fx_sqrt(FX_CONST(6.25)), FX_CONST(2.5));
    EXPECT_EQ(fx_sqrt(-FX_ONE), 0);
    EXPECT_EQ(fx_rsqrt(0), FX_MAX);
    EXPECT_EQ(fx_rsqrt(FX_CONST(0.25)), FX_CONST(2.0));
}
