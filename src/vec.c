/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* vec.c - length and normalisation of fixed-point 3-vectors. */
#include "fx_internal.h"
#include "fxrt_vec.h"

#if FXRT_NUMBER == FXRT_NUMBER_FIXED

#if !FXRT_FORCE_INLINE
fx_real fx_vec3_dot(fx_vec3 a, fx_vec3 b) { return fx__vec3_dot(a, b); }
fx_vec3 fx_vec3_cross(fx_vec3 a, fx_vec3 b) { return fx__vec3_cross(a, b); }
#endif

/* x^2 + y^2 + z^2 in Q32: each square is at most 2^62, so the sum fits 64 bits. */
static uint64_t squared_length(fx_vec3 v)
{
    return fx__sqr_u64(v.x) + fx__sqr_u64(v.y) + fx__sqr_u64(v.z);
}

fx_real fx_vec3_length(fx_vec3 v)
{
    uint32_t length = fx__sqrt_u64(squared_length(v)); /* sqrt of Q32 is Q16 */
    return length > (uint32_t)INT32_MAX ? FX_MAX : (fx_real)length;
}

/* The length is the rounded root r of s = |v|^2 (Q32), and r > l exactly when
 * s > l^2 + l (s is an integer, (l + 1/2)^2 = l^2 + l + 1/4).  A length beyond
 * the range saturates to FX_MAX, which is never more than l. */
int fx_vec3_longer_than(fx_vec3 v, fx_real l)
{
    uint64_t u;
    if (l < 0)
        return 1;
    if (l == FX_MAX)
        return 0;
    u = (uint64_t)l;
    return squared_length(v) > u * u + u;
}

/* c * y / 2^shift, rounded to nearest (ties away from zero), for a result
 * below 2^31: floor((p + 2^(k-1)) / 2^k) = floor((floor(p / 2^(k-1)) + 1) / 2)
 * keeps the rounding out of the 64-bit sum. */
FX_INLINE fx_real scale_component(fx_real c, uint32_t y, unsigned shift)
{
    uint32_t m = ((uint32_t)fx__shr_u64(fx__mul_u64_hot(fx__magnitude(c), y), shift - 1) + 1) >> 1;
    return c < 0 ? -(fx_real)m : (fx_real)m;
}

/* The unit vector of v, and its length when `length` is not NULL. */
static fx_vec3 unit_and_length(fx_vec3 v, fx_real *length)
{
    uint64_t s = squared_length(v), root;
    unsigned z, shift;
    uint32_t y, m;

    if (length)
        *length = 0;
    if (s == 0)
        return v;
    /* |v| = sqrt(s) in Q16, and n = v 2^16 / sqrt(s).  With an even z that puts
     * the top of s << z in [2^62, 2^64), m = its top 32 bits: sqrt(s) is
     * sqrt(m) 2^(16 - z/2) to 30 bits, and 1/sqrt(m) = y 2^-46, so
     * n = v y 2^(z/2 - 46). */
    z = fx__clz64(s) & ~1u;
    m = fx__top_shl_u64(s, z);
    y = fx__rsqrt_q30(m);
    shift = 46 - z / 2;
    if (length) { /* sqrt(s) = m y 2^-(30 + z/2), to about 30 bits */
        root = (fx__shr_u64(fx__mul_u64(m, y), 29 + z / 2) + 1) >> 1;
        *length = root > (uint64_t)INT32_MAX ? FX_MAX : (fx_real)root;
    }
    return fx_vec3_make(scale_component(v.x, y, shift), scale_component(v.y, y, shift),
                        scale_component(v.z, y, shift));
}

fx_vec3 fx_vec3_normalize(fx_vec3 v) { return unit_and_length(v, NULL); }

fx_vec3 fx_vec3_normalize_length(fx_vec3 v, fx_real *length) { return unit_and_length(v, length); }

#endif
