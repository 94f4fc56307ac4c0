/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* fx_exp.c - exponential, base-2 logarithm and power in fixed point.
 *
 * All three meet in 2^-w: e^x = 2^-w with w = -x log2(e), and x^p = 2^-w with
 * w = -p log2(x).  w is carried in Q32 (32 fraction bits), split into a whole
 * part k and a fraction f; 2^-f comes from a table of 2^(-j/8) times a degree-6
 * polynomial on the remaining [0, 1/8), in Q31; the whole part is a shift with
 * rounding.  Internal error is ~2^-29 of the result, so exp(-x) rounds correctly
 * to Q16.16 but for ties too close to call.  Constants: scripts/gen_constants.py.
 */
#include "fx_internal.h"

#if FXRT_NUMBER == FXRT_NUMBER_FIXED

static const uint32_t FXRT_FLASH exp2_table[8] = { /* 2^(-j/8), Q31 */
    0x80000000u, 0x75606374u, 0x6BA27E65u, 0x62B39509u,
    0x5A82799Au, 0x52FF6B55u, 0x4C1BF829u, 0x45CAE0F2u
};
/* (-ln 2)^n / n!, n = 1..6, Q31: 2^-g = e^(-g ln 2) by its Taylor series; the
 * first dropped term is below 2^-37 for g < 1/8. */
static const int32_t FXRT_FLASH exp2_poly[6] = {
    -1488522236, 515882496, -119194166, 20654775, -2863360, 330788
};
#define LOG2E_Q30 INT32_C(1549082005)
#define LOG2E_Q40 INT64_C(1586259972792)
#define LOG2E_Q40_HI 369u         /* LOG2E_Q40 >> 32 */
#define LOG2E_Q40_LO 0x547652B8u  /* its low 32 bits */
FXRT__STATIC_ASSERT((((uint64_t)LOG2E_Q40_HI << 32) | LOG2E_Q40_LO) == (uint64_t)LOG2E_Q40, log2e_q40_halves);

/* 2^(-f / 2^32) for f in [0, 2^32), in Q31: a value in (1/2, 1]. */
static uint32_t exp2_neg_fraction(uint32_t f)
{
    int32_t g = (int32_t)(f & 0x1FFFFFFFu); /* what remains after j/8, Q32, < 2^29 */
    int32_t h = fx__horner(exp2_poly, 6, g);
    uint32_t scale = FXRT_FLASH_U32(&exp2_table[f >> 29]); /* 2^(-j/8) */
    /* p = 1 + g h in Q31, in (0.91, 1]; then times 2^(-j/8) */
    return (uint32_t)((fx__mul_u64(scale, (uint32_t)((INT64_C(1) << 31) + fx__mul_hi(h, g))) + 0x40000000u) >> 31);
}

/* 2^(-w / 2^32) in Q16.16, rounded to nearest, saturating. */
static fx_real exp2_neg(int64_t w)
{
    int32_t k;
    uint32_t mantissa;
    int shift;

    if (w >= INT64_C(18) << 32) /* below 2^-18: less than half an ulp */
        return 0;
    if (w < -(INT64_C(16) << 32))
        return FX_MAX;
    k = (int32_t)(w >> 32); /* floor */
    mantissa = exp2_neg_fraction((uint32_t)((uint64_t)w & 0xFFFFFFFFu));
    /* result = mantissa * 2^(16 - 31 - k), mantissa in (2^30, 2^31] */
    shift = 15 + (int)k; /* in [-1, 32] */
    if (shift == 32)
        return (fx_real)(mantissa >> 31); /* 1/2 ulp or less: a tie rounds up */
    if (shift > 0)
        return (fx_real)((mantissa + ((uint32_t)1 << (shift - 1))) >> shift);
    if (shift == 0)
        return mantissa > (uint32_t)INT32_MAX ? FX_MAX : (fx_real)mantissa;
    return mantissa > (uint32_t)INT32_MAX / 2 ? FX_MAX : (fx_real)(mantissa << 1);
}

fx_real fx_exp(fx_real x)
{
    /* e^x is 0 in Q16.16 below x = -11.78 and beyond range above x = 10.40; the
     * clamps leave the edges to exp2_neg. */
    if (x < -(INT32_C(12) << 16))
        return 0;
    if (x > (INT32_C(11) << 16))
        return FX_MAX;
    /* w = -x log2(e) in Q32.  For x <= 0 (results up to 1, what Lambert-Beer needs)
     * log2(e) in Q30 suffices: one 32x32 multiply.  Results above 1 carry up to 31
     * significant bits and take log2(e) in Q40. */
    if (x <= 0)
        return exp2_neg((fx__mul_s64(-x, LOG2E_Q30) + (1 << 13)) >> 14);
    /* x < 2^20 here, so x LOG2E_Q40 = x lo + (x hi) 2^32 with hi = 369 (both
     * 32x32 products). */
    return exp2_neg(-(((int64_t)(fx__mul_u64((uint32_t)x, LOG2E_Q40_LO) + ((uint64_t)((uint32_t)x * LOG2E_Q40_HI) << 32)) +
                       (INT64_C(1) << 23)) >>
                      24));
}

/* log2(1 + j/16) as -log2 of the reciprocals below, so that m * R_j * 2^L_j = m
 * holds exactly for the stored R_j; Q31 and Q32. */
static const uint32_t FXRT_FLASH log2_recip[16] = {
    0x80000000u, 0x78787878u, 0x71C71C72u, 0x6BCA1AF3u, 0x66666666u, 0x61861862u,
    0x5D1745D1u, 0x590B2164u, 0x55555555u, 0x51EB851Fu, 0x4EC4EC4Fu, 0x4BDA12F7u,
    0x49249249u, 0x469EE584u, 0x44444444u, 0x42108421u
};
static const uint32_t FXRT_FLASH log2_table[16] = {
    0x00000000u, 0x1663F6FCu, 0x2B803473u, 0x3F782D70u, 0x5269E131u, 0x646EEA23u,
    0x759D4F83u, 0x86082807u, 0x95C01A3Bu, 0xA4D3C25Du, 0xB3500471u, 0xC1404EACu,
    0xCEAECFEBu, 0xDBA4A47Du, 0xE829FB6Bu, 0xF446359Bu
};
/* log2(1 + u) = u (a1 + u (a2 + ... u a7)), a_n = (-1)^(n+1) / (n ln 2), Q30; the
 * first dropped term is below 2^-34 for |u| < 1/16. */
static const int32_t FXRT_FLASH log2_poly[7] = {
    1549082005, -774541002, 516360668, -387270501, 309816401, -258180334, 221297429
};

/* log2 of a positive Q16.16 value, in Q32 (error about 2^-32). */
static int64_t log2_q32(uint32_t x)
{
    unsigned lz = fx__clz32(x);
    uint32_t m = x << lz; /* x = m 2^(lz - 31) in Q16 units: m / 2^31 in [1, 2) */
    uint32_t j = (m >> 27) & 15u;
    /* m R_j lies in [1, 1 + 1/16): u = m R_j - 1, Q32 */
    uint64_t scaled = (fx__mul_u64(m, FXRT_FLASH_U32(&log2_recip[j])) + 0x20000000u) >> 30;
    int32_t u = (int32_t)((int64_t)scaled - (INT64_C(1) << 32));
    int64_t tail;
    int32_t h = fx__horner(log2_poly, 7, u);
    tail = fx__mul_s64(h, u) >> 30; /* u h in Q32 */
    return (int64_t)(15 - (int32_t)lz) * (INT64_C(1) << 32) + FXRT_FLASH_U32(&log2_table[j]) + tail;
}

fx_real fx_log2(fx_real x)
{
    if (x <= 0)
        return FX_MIN;
    return (fx_real)((log2_q32((uint32_t)x) + 0x8000) >> 16);
}

fx_real fx_pow(fx_real x, fx_real p)
{
    int64_t log_x;
    uint64_t lm, w;
    uint32_t pm;
    int w_negative;

    if (p == 0)
        return FX_ONE;
    if (x <= 0)
        return p > 0 ? 0 : FX_MAX;
    if (x == FX_ONE)
        return FX_ONE;
    /* w = -p log2(x); beyond |w| >= 40 the result is 0 or saturated, and the
     * product would not fit 64 bits. */
    log_x = log2_q32((uint32_t)x);
    lm = log_x < 0 ? 0u - (uint64_t)log_x : (uint64_t)log_x;
    pm = fx__magnitude(p);
    w_negative = (log_x < 0) != (p > 0);
    if ((64 - fx__clz64(lm)) + (32 - fx__clz32(pm)) > 62)
        return w_negative ? FX_MAX : 0;
    /* lm pm < 2^62 by the test above: two 32x32 products, the high one shifted */
    w = (fx__mul_u64((uint32_t)lm, pm) + (fx__mul_u64((uint32_t)(lm >> 32), pm) << 32) + 0x8000u) >> 16; /* Q32 */
    if (w >= (uint64_t)40 << 32)
        return w_negative ? FX_MAX : 0;
    return exp2_neg(w_negative ? -(int64_t)w : (int64_t)w);
}

#endif
