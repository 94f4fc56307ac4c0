// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 the fxrt authors
// test_vec.cpp - 3-vectors: dot and cross against exact 128-bit sums, length and
// normalisation against long double, over the whole fixed range.
#include "test_support.h"

namespace {
fx_vec3 v3(long double x, long double y, long double z)
{
    return fx_vec3_make(from_ld(x), from_ld(y), from_ld(z));
}
} // namespace

TEST(VecAllTypes, Basics)
{
    fx_vec3 a = v3(1, 2, 3), b = v3(4, -5, 6);
    EXPECT_EQ(fx_vec3_dot(a, b), from_ld(12));
    fx_vec3 c = fx_vec3_cross(v3(1, 0, 0), v3(0, 1, 0));
    EXPECT_EQ(c.x, 0);
    EXPECT_EQ(c.y, 0);
    EXPECT_EQ(c.z, FX_ONE);
    fx_vec3 n = fx_vec3_normalize(v3(3, 0, -4));
    EXPECT_NEAR((double)to_ld(n.x), 0.6, 2e-5);
    EXPECT_NEAR((double)to_ld(n.z), -0.8, 2e-5);
    EXPECT_EQ(fx_vec3_length(v3(2, 3, 6)), from_ld(7));
    fx_vec3 z = fx_vec3_normalize(v3(0, 0, 0));
    EXPECT_EQ(z.x, 0);
    EXPECT_EQ(z.y, 0);
    EXPECT_EQ(z.z, 0);
    fx_vec3 s = fx_vec3_sub(fx_vec3_add(a, b), b);
    EXPECT_EQ(s.x, a.x);
    EXPECT_EQ(s.z, a.z);
    fx_vec3 m = fx_vec3_mul(fx_vec3_scale(a, from_ld(0.5)), v3(2, 2, -2));
    EXPECT_EQ(m.y, from_ld(2));
    EXPECT_EQ(m.z, from_ld(-3));
    EXPECT_EQ(fx_vec3_neg(a).y, from_ld(-2));
}

#if FXRT_NUMBER == FXRT_NUMBER_FIXED

namespace {
typedef __int128 i128;
fx_real saturate(i128 v)
{
    return v > INT32_MAX ? FX_MAX : v < -(i128)INT32_MAX ? FX_MIN : (fx_real)v;
}
fx_vec3 random_vec()
{
    fx_real x = random_q16(), y = random_q16(); // in sequence: the same on every compiler
    return fx_vec3_make(x, y, random_q16());
}
std::string vec_str(fx_vec3 v)
{
    return "(" + q16_str(v.x) + ", " + q16_str(v.y) + ", " + q16_str(v.z) + ")";
}
} // namespace

TEST(Vec, DotAndCrossRoundOnceAndNeverOverflow)
{
    std::vector<fx_vec3> vs = {fx_vec3_make(INT32_MIN, INT32_MIN, INT32_MIN),
                               fx_vec3_make(INT32_MAX, INT32_MAX, INT32_MAX),
                               fx_vec3_make(INT32_MIN, INT32_MAX, INT32_MIN),
                               fx_vec3_make(1, -1, 1), fx_vec3_make(0, 0, 0)};
    for (int i = 0; i < 1000000; i++) vs.push_back(random_vec());
    for (size_t i = 0; i + 1 < vs.size(); i++) {
        fx_vec3 a = vs[i], b = vs[(i * 7919) % vs.size()];
        i128 dot = (i128)a.x * b.x + (i128)a.y * b.y + (i128)a.z * b.z;
        ASSERT_EQ(fx_vec3_dot(a, b), saturate((dot + 0x8000) >> 16)) << vec_str(a) << vec_str(b);
        fx_vec3 c = fx_vec3_cross(a, b);
        ASSERT_EQ(c.x, saturate(((i128)a.y * b.z - (i128)a.z * b.y + 0x8000) >> 16));
        ASSERT_EQ(c.y, saturate(((i128)a.z * b.x - (i128)a.x * b.z + 0x8000) >> 16));
        ASSERT_EQ(c.z, saturate(((i128)a.x * b.y - (i128)a.y * b.x + 0x8000) >> 16));
    }
}

TEST(Vec, LengthIsTheRoundedRoot)
{
    MaxError err;
    for (int i = 0; i < 1000000; i++) {
        fx_vec3 v = i == 0 ? fx_vec3_make(INT32_MIN, INT32_MIN, INT32_MIN) : random_vec();
        long double exact = std::sqrt(to_ld(v.x) * to_ld(v.x) + to_ld(v.y) * to_ld(v.y) +
                                      to_ld(v.z) * to_ld(v.z));
        fx_real got = fx_vec3_length(v);
        if (exact >= to_ld(FX_MAX)) {
            ASSERT_EQ(got, FX_MAX);
            continue;
        }
        err.add_lazy(to_ld(got), exact, [&] { return vec_str(v); });
    }
    EXPECT_LE(err.worst, 0.5L);
    record_accuracy("vec3 length", "1M random vectors, all magnitudes", err.samples,
                    ulps(err.worst), err.where, "(none)", true);
}

TEST(Vec, NormalizeOverAllMagnitudes)
{
    MaxError err;
    std::vector<fx_vec3> vs = {fx_vec3_make(1, 0, 0), fx_vec3_make(0, -1, 0), fx_vec3_make(1, 1, 1),
                               fx_vec3_make(INT32_MIN, 0, 0),
                               fx_vec3_make(INT32_MAX, INT32_MAX, INT32_MAX),
                               fx_vec3_make(INT32_MIN, INT32_MIN, INT32_MIN),
                               fx_vec3_make(3, -4, 0)};
    for (int i = 0; i < 1000000; i++) vs.push_back(random_vec());
    for (fx_vec3 v : vs) {
        if (v.x == 0 && v.y == 0 && v.z == 0) continue;
        long double x = to_ld(v.x), y = to_ld(v.y), z = to_ld(v.z);
        long double len = std::sqrt(x * x + y * y + z * z);
        fx_vec3 n = fx_vec3_normalize(v);
        err.add_lazy(to_ld(n.x), x / len, [&] { return vec_str(v); });
        err.add_lazy(to_ld(n.y), y / len, [&] { return vec_str(v); });
        err.add_lazy(to_ld(n.z), z / len, [&] { return vec_str(v); });
    }
    EXPECT_LE(err.worst, 0.51L);
    // the length that comes with the unit vector: one rsqrt for both
    MaxError lerr;
    for (fx_vec3 v : vs) {
        long double x = to_ld(v.x), y = to_ld(v.y), z = to_ld(v.z);
        long double len = std::sqrt(x * x + y * y + z * z);
        if (len >= to_ld(FX_MAX)) continue;
        fx_real length;
        fx_vec3 n = fx_vec3_normalize_length(v, &length), m = fx_vec3_normalize(v);
        ASSERT_TRUE(n.x == m.x && n.y == m.y && n.z == m.z) << vec_str(v);
        lerr.add_lazy(to_ld(length), len, [&] { return vec_str(v); });
    }
    EXPECT_LE(lerr.worst, 2.5L); // 30 bits of a length near 32768 are 2 ulps
    record_accuracy("vec3 normalize_length: length", "1M random vectors, all magnitudes", lerr.samples,
                    ulps(lerr.worst), lerr.where, "(none)", true);
    record_accuracy("vec3 normalize", "components of 1M random vectors", err.samples,
                    ulps(err.worst), err.where, "(none)", true);
}

#endif
