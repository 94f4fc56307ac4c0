/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* fx_mul.c - the fixed multiply for cores without a 32x32->64-bit multiply.
 *
 * Cortex-M0 has only MULS (32x32->32).  A product through int64_t calls libgcc's
 * __aeabi_lmul (~51 instructions); 16x16->32 products cost less: two where one
 * factor is below 1 (most products of a render), the four of fx__mul_s64_split
 * otherwise.  The result is the same as fx__mul_wide bit for bit, which the
 * host tests check.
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

/* Both factors 1 or more, rare in a render: the shared signed product, kept
 * out of fx__mul_split, so that its usual case saves and restores fewer
 * registers. */
static FX__NOINLINE fx_real mul_large(fx_real a, fx_real b) { return fx__mul_round(fx__mul_s64_split(a, b)); }

/* a b for |a| < 1, which cannot overflow: with b = bh 2^16 + bl (bh signed, bl
 * unsigned), |a| b = |a| bh 2^16 + |a| bl, |a| bh within (-2^31 + 2^15, 2^31 - 2^17)
 * and |a| bl + 0x8000 below 2^32.  Rounded on the signed product |a| b: ties
 * up (+0x8000, as a shift by 15, an add of 1 and a shift by 1, which needs no
 * constant) when a >= 0; when a < 0, the result -r rounds ties up when r takes
 * +0x7FFF, i.e. 0x8000 less one. */
#if defined(__GNUC__) || defined(__clang__)
__attribute__((always_inline)) /* -Os would call it, for two callers */
#endif
static inline fx_real mul_small(fx_real a, fx_real b)
{
    uint32_t ua = fx__magnitude(a), low = ua * ((uint32_t)b & 0xFFFFu);
    int32_t r = (int32_t)ua * (b >> 16);
    if (a < 0)
        return -(r + (int32_t)((low + 0x7FFFu) >> 16));
    return r + (int32_t)(((low >> 15) + 1u) >> 1); /* (low + 0x8000) >> 16 */
}

fx_real fx__mul_split(fx_real a, fx_real b)
{
    /* one factor below 1, as unit vectors, colours and weights are */
    if (fx__magnitude(a) >> 16 == 0)
        return mul_small(a, b);
    if (fx__magnitude(b) >> 16 == 0)
        return mul_small(b, a);
    return mul_large(a, b);
}

#endif
