/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* fx_mul.c - the fixed multiply for cores without a 32x32->64-bit multiply.
 *
 * Cortex-M0 has only MULS (32x32->32).  A product through int64_t calls libgcc's
 * __aeabi_lmul (~51 instructions); four 16x16->32 products and a few carries
 * cost less.  The result is the same as fx__mul_wide bit for bit, which the host
 * tests check.
 */
#include "fx_internal.h"

#if FXRT_NUMBER == FXRT_NUMBER_FIXED

#if !FXRT_FORCE_INLINE
fx_real fx_add(fx_real a, fx_real b) { return fx__add(a, b); }
fx_real fx_sub(fx_real a, fx_real b) { return fx__sub(a, b); }
#endif
#if FX__SHARED_COPY
/* the external definitions of the inline ones of fxrt_real.h and fx_internal.h */
extern int64_t fx__mul_s64_split(int32_t a, int32_t b);
extern int32_t fx__mul_hi_split(int32_t h, int32_t u);
#endif
#if FXRT_MUL_SPLIT && !FXRT_FORCE_INLINE
uint64_t fx__mul_u64(uint32_t a, uint32_t b) { return fx__mul_u64_split(a, b); }
#endif

fx_real fx__mul_split(fx_real a, fx_real b)
{
    uint32_t ua = fx__magnitude(a), ub = fx__magnitude(b);
    int negative = (a < 0) != (b < 0);
    uint32_t al = ua & 0xFFFFu, ah = ua >> 16; /* ah <= 0x8000 */
    uint32_t bl = ub & 0xFFFFu, bh = ub >> 16;
    /* fx__mul_wide rounds the signed product ties toward +infinity: on the
     * magnitude that is +0x8000 for a positive result and +0x7FFF for a negative
     * one, before dropping 16 bits. */
    uint32_t bias = negative ? 0x7FFFu : 0x8000u;
    uint32_t high, mid1, mid2, sum, result;
    int carry;
    if (ah == 0 || bh == 0) { /* one factor below 1, as unit vectors, colours and weights are */
        uint32_t small = ah == 0 ? al : bl, large = ah == 0 ? ub : ua; /* small < 2^16 */
        /* small * large = small (large >> 16) 2^16 + small (large & 0xFFFF), both
         * below 2^31 + 2^16: their sum after the shift cannot carry */
        result = small * (large >> 16) + ((small * (large & 0xFFFFu) + bias) >> 16);
        if (result > (uint32_t)INT32_MAX)
            return negative ? FX_MIN : FX_MAX;
        return negative ? -(fx_real)result : (fx_real)result;
    }
    /* |a*b| = high*2^32 + (mid1 + mid2)*2^16 + low */
    high = ah * bh;
    mid1 = al * bh;
    mid2 = ah * bl;
    sum = mid1 + ((al * bl + bias) >> 16); /* low + bias < 2^32 */
    carry = sum < mid1;
    sum += mid2;
    carry |= sum < mid2;
    if (carry || high > 0x7FFFu)
        return negative ? FX_MIN : FX_MAX;
    result = (high << 16) + sum;
    if (result < sum || result > (uint32_t)INT32_MAX)
        return negative ? FX_MIN : FX_MAX;
    return negative ? -(fx_real)result : (fx_real)result;
}

#endif
