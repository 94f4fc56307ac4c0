/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* fxrt_vec.h - 3-vectors of the number type.
 *
 * In the fixed build, dot and cross products accumulate exact 64-bit products and
 * round once; length and normalisation work on the exact 64-bit sum of squares,
 * so neither overflows nor loses small vectors.  A zero vector normalises to
 * itself (callers that care test the length first).
 */
#ifndef FXRT_VEC_H
#define FXRT_VEC_H

#include "fxrt_real.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct fx_vec3 {
    fx_real x, y, z;
} fx_vec3;

FX_INLINE fx_vec3 fx_vec3_make(fx_real x, fx_real y, fx_real z)
{
    fx_vec3 v;
    v.x = x;
    v.y = y;
    v.z = z;
    return v;
}
FX_INLINE fx_vec3 fx_vec3_add(fx_vec3 a, fx_vec3 b)
{
    return fx_vec3_make(fx_add(a.x, b.x), fx_add(a.y, b.y), fx_add(a.z, b.z));
}
FX_INLINE fx_vec3 fx_vec3_sub(fx_vec3 a, fx_vec3 b)
{
    return fx_vec3_make(fx_sub(a.x, b.x), fx_sub(a.y, b.y), fx_sub(a.z, b.z));
}
FX_INLINE fx_vec3 fx_vec3_neg(fx_vec3 a)
{
    return fx_vec3_make(fx_neg(a.x), fx_neg(a.y), fx_neg(a.z));
}
FX_INLINE fx_vec3 fx_vec3_scale(fx_vec3 a, fx_real s)
{
    return fx_vec3_make(fx_mul(a.x, s), fx_mul(a.y, s), fx_mul(a.z, s));
}
/* Component by component, e.g. a colour times a filter. */
FX_INLINE fx_vec3 fx_vec3_mul(fx_vec3 a, fx_vec3 b)
{
    return fx_vec3_make(fx_mul(a.x, b.x), fx_mul(a.y, b.y), fx_mul(a.z, b.z));
}

#if FXRT_NUMBER == FXRT_NUMBER_FIXED

/* ---- implementation of the inline functions below: not part of the API, may change ---- */

/* fx_vec3_dot, rounded once. */
FX_INLINE fx_real fx__vec3_dot(fx_vec3 a, fx_vec3 b)
{
    /* Each product fits 63 bits, their sum may not: neither path below lets it overflow. */
    int64_t p0 = fx__mul_s64(a.x, b.x), p1 = fx__mul_s64(a.y, b.y), p2 = fx__mul_s64(a.z, b.z);
#if UINTPTR_MAX > 0xFFFFFFFFu && (defined(__GNUC__) || defined(__clang__))
    /* A 64-bit host: the exact sum from the overflow flags, three adds and
     * branches; else the halves (floor), keeping the dropped low bits, so the
     * single rounding stays exact. */
    int64_t sum, halves, lows;
    if (!__builtin_add_overflow(p0, p1, &sum) && !__builtin_add_overflow(sum, p2, &sum) &&
        !__builtin_add_overflow(sum, (int64_t)0x8000, &sum))
        return fx__saturate(sum >> 16);
    halves = (p0 >> 1) + (p1 >> 1) + (p2 >> 1);
    lows = (p0 & 1) + (p1 & 1) + (p2 & 1);
    /* round((2 halves + lows) / 2^16) = floor((halves + 2^14 + lows/2) / 2^15) */
    return fx__saturate((halves + 0x4000 + (lows >> 1)) >> 15);
#else
    /* A 32-bit CPU, by words: with p = h 2^32 + l (h signed, |h| <= 2^30; l
     * unsigned), floor((p0 + p1 + p2 + 2^15) / 2^16) = H 2^16 + floor(L / 2^16)
     * exactly, H = h0 + h1 + h2 and L = l0 + l1 + l2 + 2^15 < 2^34: no sum that
     * could overflow.  The usual case, H in [-2^15 + 1, 2^15 - 4] (which its
     * 32-bit sum tells: |H| <= 3 2^30), is in range whatever L: 32-bit words. */
    uint32_t sum = (uint32_t)((uint64_t)p0 >> 32) + (uint32_t)((uint64_t)p1 >> 32) +
                   (uint32_t)((uint64_t)p2 >> 32);
    uint64_t low = (uint64_t)(uint32_t)p0 + (uint32_t)p1 + (uint32_t)p2 + 0x8000u;
    int64_t high;
    if (sum + 0x7FFFu < 0xFFFCu) /* (to fx_real modulo 2^32, as gcc and clang convert) */
        return (fx_real)((sum << 16) + (uint32_t)(low >> 16));
    high = (int64_t)(int32_t)(p0 >> 32) + (int32_t)(p1 >> 32) + (int32_t)(p2 >> 32);
    return fx__saturate(high * 65536 + (int64_t)(low >> 16));
#endif
}

/* a*d - b*c rounded once; never overflows 64 bits since |INT32_MIN| = 2^31 is
 * the only factor of that size and it cannot occur on both sides. */
FX_INLINE fx_real fx__cross_term(fx_real a, fx_real d, fx_real b, fx_real c)
{
    return fx__saturate((fx__mul_s64(a, d) - fx__mul_s64(b, c) + 0x8000) >> 16);
}

FX_INLINE fx_vec3 fx__vec3_cross(fx_vec3 a, fx_vec3 b)
{
    return fx_vec3_make(fx__cross_term(a.y, b.z, a.z, b.y), fx__cross_term(a.z, b.x, a.x, b.z),
                        fx__cross_term(a.x, b.y, a.y, b.x));
}

/* ---- end of the implementation ---- */

#if FXRT_FORCE_INLINE
FX_INLINE fx_real fx_vec3_dot(fx_vec3 a, fx_vec3 b) { return fx__vec3_dot(a, b); }
#else
/* Out of line anyway without forced inlining: one copy (vec.c). */
fx_real fx_vec3_dot(fx_vec3 a, fx_vec3 b);
#endif

#if FXRT_FORCE_INLINE
FX_INLINE fx_vec3 fx_vec3_cross(fx_vec3 a, fx_vec3 b) { return fx__vec3_cross(a, b); }
#else
/* Out of line without forced inlining: one copy (vec.c) of it and of
 * fx__cross_term, not one in each object that calls it. */
fx_vec3 fx_vec3_cross(fx_vec3 a, fx_vec3 b);
#endif

fx_real fx_vec3_length(fx_vec3 v);
/* fx_vec3_length(v) > l, exactly, without the square root */
int fx_vec3_longer_than(fx_vec3 v, fx_real l);
fx_vec3 fx_vec3_normalize(fx_vec3 v);
/* The unit vector and, in *length, the length to about 30 bits (not correctly
 * rounded, unlike fx_vec3_length): one reciprocal square root for both. */
fx_vec3 fx_vec3_normalize_length(fx_vec3 v, fx_real *length);

#else

FX_INLINE fx_real fx_vec3_dot(fx_vec3 a, fx_vec3 b)
{
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
FX_INLINE fx_vec3 fx_vec3_cross(fx_vec3 a, fx_vec3 b)
{
    return fx_vec3_make(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}
FX_INLINE fx_real fx_vec3_length(fx_vec3 v) { return fx_sqrt(fx_vec3_dot(v, v)); }
FX_INLINE int fx_vec3_longer_than(fx_vec3 v, fx_real l) { return fx_vec3_length(v) > l; }
FX_INLINE fx_vec3 fx_vec3_normalize_length(fx_vec3 v, fx_real *length)
{
    *length = fx_vec3_length(v);
    return *length > 0 ? fx_vec3_scale(v, FX_ONE / *length) : v;
}
FX_INLINE fx_vec3 fx_vec3_normalize(fx_vec3 v)
{
    fx_real length;
    return fx_vec3_normalize_length(v, &length);
}

#endif

#ifdef __cplusplus
}
#endif

#endif /* FXRT_VEC_H */
