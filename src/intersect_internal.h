/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* intersect_internal.h - what the intersection routines (intersect_sphere_plane.c,
 * intersect_polygon.c, intersect_cone.c) share (private).
 *
 * Fixed point has absolute, not relative, precision: a product of two Q16.16
 * values is exact to half an ulp however large they are, but squares of
 * distances overflow beyond 181 units.  So squared lengths are summed exactly in
 * 64 bits, 2D edge tests use exact 64-bit cross products, and the cone, whose
 * quadratic has no such form, is solved from a start close to it, in units
 * scaled by a power of two when it is larger than 64; a flared cone (slope
 * above 1) by Newton steps on its distance from the wall, in 64 bits.
 */
#ifndef FXRT_INTERSECT_INTERNAL_H
#define FXRT_INTERSECT_INTERNAL_H

#include "fxrt_intersect.h"

#include "fx_internal.h"

#if FXRT_NUMBER == FXRT_NUMBER_FIXED
typedef int64_t fxrt__wide; /* exact products of two coordinates */
#define FXRT__WIDE_MUL(a, b) fx__mul_s64((a), (b))
#else
typedef fx_real fxrt__wide;
#define FXRT__WIDE_MUL(a, b) ((a) * (b))
#endif

#if FXRT_NUMBER == FXRT_NUMBER_FIXED
/* a - b into *out; 0 when it does not fit, which needs a coordinate beyond
 * FXRT_COORD_LIMIT (the caller then reports no hit rather than use a clamped
 * difference). */
FX_INLINE int fxrt__difference(fx_real a, fx_real b, fx_real *out)
{
#if defined(__GNUC__) || defined(__clang__)
    return !__builtin_sub_overflow(a, b, out);
#else
    int64_t s = (int64_t)a - b;
    if (s > INT32_MAX || s < INT32_MIN)
        return 0;
    *out = (fx_real)s;
    return 1;
#endif
}

/* Zero when every component of v lies in (-2, 2), as those of a unit vector with
 * rounding do: then products with coordinates fit 49 bits, and sums of three of
 * them cannot overflow.  (Each v_i + 2^17 is below 2^18 exactly when all their
 * bits together are.) */
FX_INLINE uint32_t fxrt__bits_beyond_two(fx_vec3 v)
{
    return (((uint32_t)v.x + ((uint32_t)1 << 17)) | ((uint32_t)v.y + ((uint32_t)1 << 17)) | ((uint32_t)v.z + ((uint32_t)1 << 17))) >> 18;
}

/* e = |d|^2 - 1 in Q32 (exact while |e| < 1/2): the low 32 bits of the
 * sum of squares, which 32-bit products give, read as signed. */
FX_INLINE int32_t fxrt__low_word(fx_vec3 d)
{
    uint32_t e = (uint32_t)d.x * (uint32_t)d.x + (uint32_t)d.y * (uint32_t)d.y +
                 (uint32_t)d.z * (uint32_t)d.z;
    return e <= (uint32_t)INT32_MAX ? (int32_t)e : -(int32_t)~e - 1;
}
#endif

#endif /* FXRT_INTERSECT_INTERNAL_H */
