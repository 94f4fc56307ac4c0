/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* fx_trig.c - sine, cosine, tangent, atan2 and acos in fixed point.
 *
 * sin/cos: the angle is turned into quarter turns with a 64-bit 2/pi (exact
 * enough for every Q16.16 input), folded to [0, 1/2] quarter turn, and evaluated
 * by Taylor polynomials in Q30 whose first dropped term is below 2^-36.  tan is
 * the quotient of those Q30 values, so it keeps its relative accuracy up to the
 * pole.  atan2 rotates the ratio by the nearest atan(j/8) so a degree-9 series
 * suffices.  Constants: scripts/gen_constants.py.
 */
#include "fx_internal.h"

#if FXRT_NUMBER == FXRT_NUMBER_FIXED

#define TWO_OVER_PI_HI 0xA2F9836Eu /* 2/pi in Q64, high and low words */
#define TWO_OVER_PI_LO 0x4E441529u
#define PI_Q32 INT64_C(13493037705)
#define HALF_PI_Q32 INT64_C(6746518852)

/* (-1)^k (pi/2)^(2k+1) / (2k+1)! and (-1)^k (pi/2)^(2k) / (2k)!, Q30 */
static const int32_t FXRT_FLASH sin_poly[6] = {
    1686629713, -693598668, 85569306, -5026995, 172272, -3864
};
static const int32_t FXRT_FLASH cos_poly[7] = {
    1073741824, -1324675879, 272375560, -22401992, 987048, -27060, 506
};

/* sin and cos of t quarter turns, t in Q32 and at most 1/2; Q30 results. */
static int32_t sin_quarter(uint32_t t)
{
    int32_t t2 = (int32_t)(fx__mul_u64(t, t) >> 32); /* at most 2^30 */
    int32_t h = fx__horner(sin_poly, 6, t2);
    return (int32_t)(((int64_t)h * t) >> 32); /* t may be 2^31: a wider step */
}

static int32_t cos_quarter(uint32_t t)
{
    return fx__horner(cos_poly, 7, (int32_t)(fx__mul_u64(t, t) >> 32));
}

/* sin(x) and cos(x) of a Q16.16 angle in radians, as Q30 values. */
static void sincos_q30(fx_real x, int32_t *sine, int32_t *cosine)
{
    uint32_t ux = fx__magnitude(x);
    /* |x| (2/pi) in quarter turns, Q48: whole quarter turns above bit 48 */
    uint64_t turns = fx__mul_u64(ux, TWO_OVER_PI_HI) + (fx__mul_u64(ux, TWO_OVER_PI_LO) >> 32);
    unsigned quadrant = (unsigned)(turns >> 48) & 3u;
    uint32_t f = (uint32_t)(turns >> 16);
    int32_t s, c;

    if (f <= 0x80000000u) {
        s = sin_quarter(f);
        c = cos_quarter(f);
    } else { /* sin(t) = cos(1 - t) on the far half of the quarter */
        s = cos_quarter(0u - f);
        c = sin_quarter(0u - f);
    }
    switch (quadrant) {
    case 0: *sine = s; *cosine = c; break;
    case 1: *sine = c; *cosine = -s; break;
    case 2: *sine = -s; *cosine = -c; break;
    default: *sine = -c; *cosine = s; break;
    }
    if (x < 0)
        *sine = -*sine;
}

static fx_real q30_to_fixed(int32_t v) { return (v + 0x2000) >> 14; }

fx_real fx_sin(fx_real x)
{
    int32_t s, c;
    sincos_q30(x, &s, &c);
    return q30_to_fixed(s);
}

fx_real fx_cos(fx_real x)
{
    int32_t s, c;
    sincos_q30(x, &s, &c);
    return q30_to_fixed(c);
}

fx_real fx_tan(fx_real x)
{
    int32_t s, c;
    sincos_q30(x, &s, &c);
    return fx_div(s, c); /* a ratio: the Q30 scale cancels */
}

static const uint32_t FXRT_FLASH atan_table[9] = { /* atan(j/8), Q32 */
    0x00000000u, 0x1FD5BA9Bu, 0x3EB6EBF2u, 0x5BD86508u, 0x76B19C16u,
    0x8F005D5Fu, 0xA4BC7D19u, 0xB8053E2Cu, 0xC90FDAA2u
};
/* (-1)^k / (2k+1), Q30; the first dropped term is below 2^-47 for |u| <= 1/16 */
static const int32_t FXRT_FLASH atan_poly[5] = {
    1073741824, -357913941, 214748365, -153391689, 119304647
};

/* atan(num / den) in Q32 radians, for 0 <= num <= den and den > 0. */
static uint32_t atan_ratio(uint32_t num, uint32_t den)
{
    /* atan(num/den) = atan(j/8) + atan(u), u = (8 num - j den) / (8 den + j num),
     * with j = round(8 num / den) so that |u| <= 1/16. */
    unsigned cut = fx__clz32(den) < 5 ? 5 - fx__clz32(den) : 0;
    uint32_t dn = den >> cut, nm = num >> cut; /* below 2^27: 16 nm + dn fits */
    uint32_t j = (16 * nm + dn) / (2 * dn);
    int64_t top = 8 * (int64_t)num - (int64_t)fx__mul_u64(j, den);
    uint64_t bottom = 8 * (uint64_t)den + fx__mul_u64(j, num); /* < 2^36 */
    uint64_t top_m = top < 0 ? (uint64_t)-top : (uint64_t)top;
    unsigned lz = fx__clz64(bottom);
    uint32_t u, rem;
    int32_t h;
    int64_t tail;

    /* scale both to put bottom in [2^31, 2^32), then u = top / bottom in Q32 */
    if (lz > 32) {
        bottom <<= lz - 32;
        top_m <<= lz - 32;
    } else {
        bottom >>= 32 - lz;
        top_m >>= 32 - lz;
    }
    u = fx__udiv64(top_m << 32, (uint32_t)bottom, &rem);
    h = fx__horner(atan_poly, 5, (int32_t)(fx__mul_u64(u, u) >> 32));
    tail = fx__mul_s64(h, (int32_t)u) >> 30; /* u h in Q32; u <= 2^28 */
    return (uint32_t)(top < 0 ? FXRT_FLASH_U32(&atan_table[j]) - tail
                              : FXRT_FLASH_U32(&atan_table[j]) + tail);
}

/* The angle of (x, y) from magnitudes and signs, in Q16.16 radians. */
static fx_real angle_of(uint32_t ax, int x_negative, uint32_t ay, int y_negative)
{
    int64_t a; /* Q32, in [0, pi] */
    fx_real r;

    if (ax == 0 && ay == 0)
        return 0;
    if (ay <= ax)
        a = atan_ratio(ay, ax);
    else
        a = HALF_PI_Q32 - atan_ratio(ax, ay);
    if (x_negative)
        a = PI_Q32 - a;
    r = (fx_real)((a + 0x8000) >> 16);
    return y_negative ? -r : r;
}

fx_real fx_atan2(fx_real y, fx_real x)
{
    return angle_of(fx__magnitude(x), x < 0, fx__magnitude(y), y < 0);
}

fx_real fx_acos(fx_real x)
{
    /* acos(x) = atan2(sqrt(1 - x^2), x), both sides in Q24: (1 - x)(1 + x) is
     * exact in Q32, and its root in Q24 keeps the steep ends accurate. */
    uint32_t ax = fx__magnitude(fx_clamp(x, -FX_ONE, FX_ONE));
    uint64_t one_minus_x2 = fx__mul_u64(0x10000u - ax, 0x10000u + ax); /* Q32 */
    return angle_of(ax << 8, x < 0, fx__sqrt_u64(one_minus_x2 << 16), 0);
}

#endif
