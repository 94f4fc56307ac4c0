/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* fx_internal.h - integer helpers shared by the fixed-point kernels, and the
 * static assertion of the library's sources (private). */
#ifndef FX_INTERNAL_H
#define FX_INTERNAL_H

#include <limits.h>
#include <stdint.h>

#include "fxrt_real.h"

/* C99 static assertion (negative array size on failure); _Static_assert would warn
 * under -std=c99 -pedantic. */
#define FXRT__STATIC_ASSERT(cond, name) typedef char fxrt__static_assert_##name[(cond) ? 1 : -1]

#if FXRT_NUMBER == FXRT_NUMBER_FIXED

/* Exact unsigned 32x32->64-bit products and squares (the signed product
 * fx__mul_s64 is fxrt_real.h's): on Cortex-M0 (FXRT_MUL_SPLIT) from 16x16->32
 * products and their carries, as fx__mul_s64_split, about half of libgcc's
 * __aeabi_lmul; elsewhere the plain C product. */
FX_INLINE uint64_t fx__mul_u64_split(uint32_t a, uint32_t b)
{
    uint32_t al = a & 0xFFFFu, ah = a >> 16, bl = b & 0xFFFFu, bh = b >> 16;
    uint32_t lo = al * bl, hi = ah * bh, m1 = al * bh, m2 = ah * bl;
    uint32_t mid = m1 + m2; /* a carry out of it is worth 2^48 */
    hi += ((uint32_t)(mid < m1) << 16) + (mid >> 16);
    mid <<= 16;
    lo += mid;
    hi += (uint32_t)(lo < mid);
    return ((uint64_t)hi << 32) | lo;
}
/* a^2 from three 16x16 products: the two cross terms are one. */
FX_INLINE uint64_t fx__sqr_u64_split(int32_t a)
{
    uint32_t m = a < 0 ? 0u - (uint32_t)a : (uint32_t)a;
    uint32_t al = m & 0xFFFFu, ah = m >> 16;
    uint32_t lo = al * al, hi = ah * ah, mid = al * ah; /* 2 mid 2^16 = mid 2^17 */
    hi += mid >> 15;
    mid <<= 17;
    lo += mid;
    hi += (uint32_t)(lo < mid);
    return ((uint64_t)hi << 32) | lo;
}

#if FXRT_MUL_SPLIT && !FXRT_FORCE_INLINE
/* Out of line anyway without forced inlining: one copy of the unsigned product
 * (fx_mul.c) instead of one per source file saves 150 bytes; the signed one is
 * shared too, as an inline definition that gcc still inlines where it pays
 * (FX__SHARED_INLINE, fxrt_real.h). */
uint64_t fx__mul_u64(uint32_t a, uint32_t b);
FX_INLINE uint64_t fx__sqr_u64(int32_t a) { return fx__sqr_u64_split(a); }
#elif FXRT_MUL_SPLIT
FX_INLINE uint64_t fx__mul_u64(uint32_t a, uint32_t b) { return fx__mul_u64_split(a, b); }
FX_INLINE uint64_t fx__sqr_u64(int32_t a) { return fx__sqr_u64_split(a); }
#else
FX_INLINE uint64_t fx__mul_u64(uint32_t a, uint32_t b) { return (uint64_t)a * b; }
FX_INLINE uint64_t fx__sqr_u64(int32_t a) { return (uint64_t)((int64_t)a * a); }
#endif

/* fx_div's two paths (FXRT_DIV_WIDE picks one; both are tested against each other). */
fx_real fx__div_wide(fx_real a, fx_real b);   /* the 64-bit '/' path */
fx_real fx__div_narrow(fx_real a, fx_real b); /* the 32-bit long-division path */

/* Rounded unsigned square root of a 64-bit integer, saturating at UINT32_MAX;
 * shared by fx_sqrt and the vector length. */
uint32_t fx__sqrt_u64(uint64_t n);

#endif /* FXRT_NUMBER_FIXED */

/* A function kept out of line (gcc and clang; elsewhere the compiler decides):
 * for one of two alternatives a caller takes, so that the caller's frame holds
 * neither and the deepest stack is that of the deeper one, not of both. */
#if defined(__GNUC__) || defined(__clang__)
#define FX__NOINLINE __attribute__((noinline))
#else
#define FX__NOINLINE
#endif

/* |a| as an unsigned number; exact for INT32_MIN too. */
FX_INLINE uint32_t fx__magnitude(int32_t a)
{
    return a < 0 ? 0u - (uint32_t)a : (uint32_t)a;
}

/* Leading zero bits of x != 0. */
FX_INLINE unsigned fx__clz32(uint32_t x)
{
#if (defined(__GNUC__) || defined(__clang__)) && UINT_MAX == 0xFFFFFFFFu
    return (unsigned)__builtin_clz(x);
#else
    unsigned n = 0;
    if (x <= 0x0000FFFFu) { n += 16; x <<= 16; }
    if (x <= 0x00FFFFFFu) { n += 8; x <<= 8; }
    if (x <= 0x0FFFFFFFu) { n += 4; x <<= 4; }
    if (x <= 0x3FFFFFFFu) { n += 2; x <<= 2; }
    if (x <= 0x7FFFFFFFu) { n += 1; }
    return n;
#endif
}

FX_INLINE unsigned fx__clz64(uint64_t x)
{
    uint32_t hi = (uint32_t)(x >> 32);
    return hi ? fx__clz32(hi) : 32u + fx__clz32((uint32_t)x);
}

/* (h * u) / 2^32 rounded down, for fractions h and u: the step of every
 * polynomial below.  The high word of one SMULL on Cortex-M3; its truncation
 * error (at most 2^-32 of the scale) is far below what the kernels round to. */
FX_INLINE int32_t fx__mul_hi_wide(int32_t h, int32_t u)
{
    return (int32_t)(((int64_t)h * u) >> 32);
}

/* The same bits from 16-bit halves, for cores without SMULL (Cortex-M0), where the
 * 64-bit product would call __aeabi_lmul.  With h = hh 2^16 + hl and
 * u = uh 2^16 + ul (hl, ul unsigned): h u = hh uh 2^32 + (c1 + c2) 2^16 + hl ul,
 * and the floor of that over 2^32 adds up without overflow as below. */
/* Shared as fx__mul_s64_split is (FX__SHARED_INLINE, fxrt_real.h; the one
 * external definition in fx_mul.c). */
FX__SHARED_INLINE int32_t fx__mul_hi_split(int32_t h, int32_t u)
{
    int32_t hh = h >> 16, uh = u >> 16;
    uint32_t hl = (uint32_t)h & 0xFFFFu, ul = (uint32_t)u & 0xFFFFu;
    int32_t c1 = hh * (int32_t)ul, c2 = (int32_t)hl * uh; /* |c| < 2^31 */
    uint32_t low = hl * ul;
    uint32_t carry = (((uint32_t)c1 & 0xFFFFu) + ((uint32_t)c2 & 0xFFFFu) + (low >> 16)) >> 16;
    return hh * uh + (c1 >> 16) + (c2 >> 16) + (int32_t)carry;
}

FX_INLINE int32_t fx__mul_hi(int32_t h, int32_t u)
{
    return FXRT_MUL_SPLIT ? fx__mul_hi_split(h, u) : fx__mul_hi_wide(h, u);
}

/* p[0] + u (p[1] + u (p[2] + ... + u p[n-1])) by Horner's rule, for 1 <= n <= 7
 * coefficients (a table in program memory) and u a fraction, each step an fx__mul_hi: the polynomial of
 * every kernel, on its own reduced argument.  The steps are written out rather
 * than looped: inlined with a constant n, the tests fold away and leave the
 * straight chain, where a loop's count and branch would cost every call. */
FX_INLINE int32_t fx__horner(const int32_t *p, unsigned n, int32_t u)
{
    int32_t h = (int32_t)FXRT_FLASH_U32(&p[n - 1]);
    if (n > 6) h = (int32_t)FXRT_FLASH_U32(&p[5]) + fx__mul_hi(h, u);
    if (n > 5) h = (int32_t)FXRT_FLASH_U32(&p[4]) + fx__mul_hi(h, u);
    if (n > 4) h = (int32_t)FXRT_FLASH_U32(&p[3]) + fx__mul_hi(h, u);
    if (n > 3) h = (int32_t)FXRT_FLASH_U32(&p[2]) + fx__mul_hi(h, u);
    if (n > 2) h = (int32_t)FXRT_FLASH_U32(&p[1]) + fx__mul_hi(h, u);
    if (n > 1) h = (int32_t)FXRT_FLASH_U32(&p[0]) + fx__mul_hi(h, u);
    return h;
}

/* fx__mul_u64 inlined, for the hot steps of the roots and the normalisation
 * (on Cortex-M0 fx__mul_u64 is one shared out-of-line copy). */
FX_INLINE uint64_t fx__mul_u64_hot(uint32_t a, uint32_t b)
{
#if FXRT_MUL_SPLIT && FXRT_NUMBER == FXRT_NUMBER_FIXED
    return fx__mul_u64_split(a, b);
#else
    return (uint64_t)a * b;
#endif
}

/* v >> s, and the top word of v << s, for s < 64.  Cortex-M0 calls libgcc
 * (__aeabi_llsr, __aeabi_llsl) for a 64-bit shift by a variable; on the halves
 * it is a branch and three 32-bit shifts. */
FX_INLINE uint64_t fx__shr_u64(uint64_t v, unsigned s)
{
#if FXRT_MUL_SPLIT
    uint32_t hi = (uint32_t)(v >> 32), lo = (uint32_t)v;
    if (s >= 32)
        return hi >> (s - 32);
    if (s == 0)
        return v;
    return ((uint64_t)(hi >> s) << 32) | (hi << (32 - s)) | (lo >> s);
#else
    return v >> s;
#endif
}
FX_INLINE uint32_t fx__top_shl_u64(uint64_t v, unsigned s)
{
#if FXRT_MUL_SPLIT
    uint32_t hi = (uint32_t)(v >> 32), lo = (uint32_t)v;
    if (s >= 32)
        return lo << (s - 32);
    if (s == 0)
        return hi;
    return (hi << s) | (lo >> (32 - s));
#else
    return (uint32_t)((v << s) >> 32);
#endif
}

/* 1/sqrt(m / 2^32) in Q30 for m in [2^30, 2^32): a value in (1, 2], to about
 * 30 bits; shared by the square roots and the normalisation, whose bits depend
 * on it exactly. */
uint32_t fx__rsqrt_q30(uint32_t m);

/* floor(n / d) with its remainder, for d != 0 and n < d * 2^32 (the quotient fits
 * in 32 bits).  fx__udiv64_narrow uses only 32/32-bit divides. */
uint32_t fx__udiv64_narrow(uint64_t n, uint32_t d, uint32_t *rem);

FX_INLINE uint32_t fx__udiv64(uint64_t n, uint32_t d, uint32_t *rem)
{
#if FXRT_DIV_WIDE
    *rem = (uint32_t)(n % d);
    return (uint32_t)(n / d);
#else
    return fx__udiv64_narrow(n, d, rem);
#endif
}

#endif /* FX_INTERNAL_H */
