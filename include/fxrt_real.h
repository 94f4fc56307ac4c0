/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* fxrt_real.h - the number type of the tracer, chosen at compile time.
 *
 * All arithmetic of fxrt goes through the functions of this header, so the same
 * sources build in three number types (FXRT_NUMBER in fxrt_options.h):
 *
 *   fixed  - Q16.16 in int32_t: 16 integer bits, 16 fraction bits, range about
 *            +-32767.99998, resolution 1/65536 (one "ulp").  Products and sums use
 *            int64_t intermediates and are rounded back to nearest; results that do
 *            not fit saturate to +-FX_MAX.  INT32_MIN is never produced, so the range
 *            is symmetric and fx_neg cannot overflow.  No floating point at all.
 *   float  - IEEE single, through <math.h>: what a user would otherwise write.
 *   double - IEEE double: the accuracy reference for the fixed build.
 *
 * Contracts shared by all three: fx_div(a, 0) saturates to +-FX_MAX (0 for 0/0);
 * fx_sqrt of a negative is 0; fx_rsqrt(a <= 0) is FX_MAX; fx_pow(x, 0) is 1, and
 * fx_pow(x <= 0, p) is 0 for p > 0 and FX_MAX for p < 0; fx_log2(x <= 0) is FX_MIN;
 * fx_acos clamps its argument to [-1, 1].
 * Fixed-point accuracy (measured by host_tests, table in README.md): mul, div,
 * sqrt, rsqrt and exp(-x) are correctly rounded (<= 0.5 ulp); see the table for
 * the others.
 * The fx__ and FX__ names of the marked implementation blocks are what the inline
 * functions are made of, not part of the API (the library's other helpers are in
 * src/fx_internal.h).
 */
#ifndef FXRT_REAL_H
#define FXRT_REAL_H

#include <stddef.h>
#include <stdint.h>

#include "fxrt_options.h"
#include "fxrt_status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- implementation of the inline functions below: not part of the API, may change ---- */
#if !defined(FX__LOCAL_PRODUCTS) && FXRT_NUMBER == FXRT_NUMBER_FIXED && FXRT_MUL_SPLIT &&                 \
    !FXRT_FORCE_INLINE && !defined(__cplusplus) && defined(__STDC_VERSION__) &&                       \
    __STDC_VERSION__ >= 199901L && !defined(__GNUC_GNU_INLINE__)
/* FX__SHARED_INLINE: how the split products (fx__mul_s64_split below,
 * fx__mul_hi_split of src/fx_internal.h) are declared.  Without forced inlining
 * (Cortex-M0, fixed) a C99 inline definition: the calls the compiler does not
 * inline share one copy (fx_mul.c) instead of one per file.  A source that
 * defines FX__LOCAL_PRODUCTS before its includes keeps static copies of its own:
 * the plane and sphere tests, where gcc allocates the callers' registers around
 * a local copy's calls better (64 instructions a pixel fewer in the microbit's
 * whitted scene). */
#define FX__SHARED_INLINE inline
#define FX__SHARED_COPY 1
#else
#define FX__SHARED_INLINE FX_INLINE
#define FX__SHARED_COPY 0
#endif
/* ---- end of the implementation ---- */

#if FXRT_NUMBER == FXRT_NUMBER_FIXED

typedef int32_t fx_real;

#define FX_FRAC_BITS 16
#define FX_ONE ((fx_real)0x10000)
#define FX_HALF ((fx_real)0x8000)
#define FX_MAX ((fx_real)INT32_MAX)
#define FX_MIN ((fx_real)-INT32_MAX)
#define FX_EPSILON ((fx_real)1) /* the smallest positive value */
/* A constant written in decimal, rounded to nearest.  For constant expressions
 * only (tables, initialisers): the compiler folds it, no floating point remains. */
#define FX_CONST(c) ((fx_real)((c) >= 0 ? (c)*65536.0 + 0.5 : (c)*65536.0 - 0.5))

/* ---- implementation of the inline functions below: not part of the API, may change ---- */

FX_INLINE fx_real fx__saturate(int64_t v)
{
    return v > INT32_MAX ? FX_MAX : v < -INT32_MAX ? FX_MIN : (fx_real)v;
}

#if defined(__GNUC__) || defined(__clang__)
/* The same saturation, from the overflow flag: two instructions where the
 * 64-bit sum takes six; the only overflow-free result that differs, INT32_MIN,
 * is mapped to FX_MIN as fx__saturate does.  On ARM an overflow's saturated
 * sign is the opposite of the wrapped sum's and INT32_MIN is told by the
 * overflow of s - 1: an instruction fewer on Cortex-M0 and M3; RV32 takes
 * fewer with the sign of a and the compare. */
#if defined(__arm__)
#define FX__OVERFLOWED(a, s) ((s) < 0 ? FX_MAX : FX_MIN)
FX_INLINE fx_real fx__not_min(fx_real s)
{
    fx_real t;
    return __builtin_sub_overflow(s, 1, &t) ? FX_MIN : s;
}
#else
#define FX__OVERFLOWED(a, s) ((a) < 0 ? FX_MIN : FX_MAX)
FX_INLINE fx_real fx__not_min(fx_real s) { return s == INT32_MIN ? FX_MIN : s; }
#endif
FX_INLINE fx_real fx__add(fx_real a, fx_real b)
{
    fx_real s;
    if (__builtin_add_overflow(a, b, &s))
        return FX__OVERFLOWED(a, s);
    return fx__not_min(s);
}
FX_INLINE fx_real fx__sub(fx_real a, fx_real b)
{
    fx_real s;
    if (__builtin_sub_overflow(a, b, &s))
        return FX__OVERFLOWED(a, s);
    return fx__not_min(s);
}
#else
FX_INLINE fx_real fx__add(fx_real a, fx_real b) { return fx__saturate((int64_t)a + b); }
FX_INLINE fx_real fx__sub(fx_real a, fx_real b) { return fx__saturate((int64_t)a - b); }
#endif

/* The exact 32x32->64-bit signed product.  Cortex-M0 (FXRT_MUL_SPLIT) has only
 * a 32x32->32 multiply, and a 64-bit product in C calls libgcc's __aeabi_lmul
 * (~44 instructions plus the widening of both factors); four 16x16->32 products
 * and their carries are about half that.  Elsewhere the plain C product.  The
 * split one takes signed high halves (ah = a >> 16) and unsigned low ones:
 * a b = ah bh 2^32 + (c1 + c2) 2^16 + al bl, c1 = ah bl and c2 = al bh; each
 * term is split at bit 16, and the middle column, below 3 2^16, carries into
 * the high word with one shift, where a carry test after each add takes more. */
FX__SHARED_INLINE int64_t fx__mul_s64_split(int32_t a, int32_t b)
{
    int32_t ah = a >> 16, bh = b >> 16;
    uint32_t al = (uint32_t)a & 0xFFFFu, bl = (uint32_t)b & 0xFFFFu;
    int32_t c1 = ah * (int32_t)bl, c2 = (int32_t)al * bh;
    uint32_t lo = al * bl;
    uint32_t mid = (lo >> 16) + ((uint32_t)c1 & 0xFFFFu) + ((uint32_t)c2 & 0xFFFFu);
    uint32_t hi = (uint32_t)(ah * bh) + (uint32_t)(c1 >> 16) + (uint32_t)(c2 >> 16) + (mid >> 16);
    /* to int64_t modulo 2^64, as gcc and clang define the conversion */
    return (int64_t)(((uint64_t)hi << 32) | (mid << 16) | (lo & 0xFFFFu));
}
#if FXRT_MUL_SPLIT
FX_INLINE int64_t fx__mul_s64(int32_t a, int32_t b) { return fx__mul_s64_split(a, b); }
#else
FX_INLINE int64_t fx__mul_s64(int32_t a, int32_t b) { return (int64_t)a * b; }
#endif

/* fx_mul from the exact 64-bit product of its factors. */
FX_INLINE fx_real fx__mul_round(int64_t product)
{
    /* p = a b + 2^15 fits after >> 16 exactly when its high word is in
     * [-2^15, 2^15): one add and one shift test that, where comparing the
     * shifted 64-bit value with both bounds takes eight instructions. */
    int64_t p = product + 0x8000;
#if UINTPTR_MAX > 0xFFFFFFFFu
    /* A 64-bit host tests the shifted value with one unsigned compare, which
     * also sends INT32_MIN to FX_MIN: the same results, three instructions fewer. */
    int64_t q = p >> 16;
    if ((uint64_t)(q + INT32_MAX) > 2 * (uint64_t)INT32_MAX)
        return q < 0 ? FX_MIN : FX_MAX;
    return (fx_real)q;
#else
    int32_t r;
    if (((uint32_t)((uint64_t)p >> 32) + 0x8000u) >> 16)
        return p < 0 ? FX_MIN : FX_MAX;
    r = (int32_t)(p >> 16); /* in range now */
    return r == INT32_MIN ? FX_MIN : r;
#endif
}
FX_INLINE fx_real fx__mul_wide(fx_real a, fx_real b) { return fx__mul_round((int64_t)a * b); }
fx_real fx__mul_split(fx_real a, fx_real b); /* same result, 16x16-bit products only */

/* ---- end of the implementation ---- */

FX_INLINE fx_real fx_from_int(int32_t i)
{
    return fx__saturate((int64_t)i * 65536);
}
/* Nearest integer, ties toward +infinity. */
FX_INLINE int32_t fx_round_int(fx_real a)
{
    return (int32_t)(((int64_t)a + 0x8000) >> 16);
}
FX_INLINE int32_t fx_floor_int(fx_real a) { return a >> 16; }

#if FXRT_FORCE_INLINE
FX_INLINE fx_real fx_add(fx_real a, fx_real b) { return fx__add(a, b); }
FX_INLINE fx_real fx_sub(fx_real a, fx_real b) { return fx__sub(a, b); }
#else
/* Out of line anyway without forced inlining (Cortex-M0): one copy (fx_mul.c),
 * not one per source file. */
fx_real fx_add(fx_real a, fx_real b);
fx_real fx_sub(fx_real a, fx_real b);
#endif
/* -a, and FX_MAX for INT32_MIN (what saturating the 64-bit negation gives):
 * a compare on one word, where the 64-bit form takes several on two. */
FX_INLINE fx_real fx_neg(fx_real a) { return a == INT32_MIN ? FX_MAX : -a; }
FX_INLINE fx_real fx_abs(fx_real a) { return a < 0 ? fx_neg(a) : a; }

/* Multiply, rounded to nearest (ties toward +infinity), saturating. */
FX_INLINE fx_real fx_mul(fx_real a, fx_real b)
{
#if FXRT_MUL_SPLIT
    return fx__mul_split(a, b);
#else
    return fx__mul_wide(a, b);
#endif
}
/* Times a plain integer, saturating. */
FX_INLINE fx_real fx_mul_int(fx_real a, int32_t n) { return fx__saturate(fx__mul_s64(a, n)); }

/* a / b rounded to nearest (ties toward +infinity), saturating; see the contracts. */
fx_real fx_div(fx_real a, fx_real b);
/* num / den of two plain integers, e.g. fx_ratio(1, 3). */
FX_INLINE fx_real fx_ratio(int32_t num, int32_t den) { return fx_div(num, den); }
FX_INLINE fx_real fx_recip(fx_real a) { return fx_div(FX_ONE, a); }

fx_real fx_sqrt(fx_real a);
fx_real fx_rsqrt(fx_real a);
fx_real fx_exp(fx_real x);
fx_real fx_log2(fx_real x); /* x <= 0 gives FX_MIN */
fx_real fx_pow(fx_real x, fx_real p);
fx_real fx_sin(fx_real x);
fx_real fx_cos(fx_real x);
fx_real fx_tan(fx_real x);
fx_real fx_atan2(fx_real y, fx_real x);
fx_real fx_acos(fx_real x);

#else /* float and double */

#include <float.h>
#include <math.h>

#if FXRT_NUMBER == FXRT_NUMBER_FLOAT
typedef float fx_real;
#define FX_MAX FLT_MAX
#define FX_EPSILON FLT_MIN
#else
typedef double fx_real;
#define FX_MAX DBL_MAX
#define FX_EPSILON DBL_MIN
#endif

#define FX_ONE ((fx_real)1)
#define FX_HALF ((fx_real)0.5)
#define FX_MIN (-FX_MAX)
#define FX_CONST(c) ((fx_real)(c))

/* ---- implementation of the inline functions below: not part of the API, may change ---- */

#if FXRT_NUMBER == FXRT_NUMBER_FLOAT
#define FX__M(fn) fn##f /* the float version of a <math.h> function */
#else
#define FX__M(fn) fn
#endif

/* Clamped to the int32_t range first: converting a float beyond it is undefined. */
FX_INLINE int32_t fx__to_int32(fx_real a)
{
    return a >= (fx_real)2147483520.0 ? INT32_MAX : a <= (fx_real)-2147483520.0 ? -INT32_MAX : (int32_t)a;
}

/* ---- end of the implementation ---- */

FX_INLINE fx_real fx_from_int(int32_t i) { return (fx_real)i; }
FX_INLINE int32_t fx_round_int(fx_real a) { return fx__to_int32(FX__M(floor)(a + FX_HALF)); }
FX_INLINE int32_t fx_floor_int(fx_real a) { return fx__to_int32(FX__M(floor)(a)); }
FX_INLINE fx_real fx_add(fx_real a, fx_real b) { return a + b; }
FX_INLINE fx_real fx_sub(fx_real a, fx_real b) { return a - b; }
FX_INLINE fx_real fx_neg(fx_real a) { return -a; }
FX_INLINE fx_real fx_abs(fx_real a) { return FX__M(fabs)(a); }
FX_INLINE fx_real fx_mul(fx_real a, fx_real b) { return a * b; }
FX_INLINE fx_real fx_mul_int(fx_real a, int32_t n) { return a * (fx_real)n; }
FX_INLINE fx_real fx_div(fx_real a, fx_real b)
{
    if (b == 0)
        return a > 0 ? FX_MAX : a < 0 ? FX_MIN : 0;
    return a / b;
}
FX_INLINE fx_real fx_ratio(int32_t num, int32_t den)
{
    return fx_div((fx_real)num, (fx_real)den);
}
FX_INLINE fx_real fx_recip(fx_real a) { return fx_div(FX_ONE, a); }
FX_INLINE fx_real fx_sqrt(fx_real a) { return a > 0 ? FX__M(sqrt)(a) : 0; }
FX_INLINE fx_real fx_rsqrt(fx_real a) { return a > 0 ? FX_ONE / FX__M(sqrt)(a) : FX_MAX; }
FX_INLINE fx_real fx_exp(fx_real x) { return FX__M(exp)(x); }
#if defined(__AVR__) /* avr-libc has no log2 (C99): log2 x = ln x / ln 2 */
FX_INLINE fx_real fx_log2(fx_real x) { return x > 0 ? (fx_real)FX__M(log)(x) * (fx_real)1.4426950408889634 : FX_MIN; }
#else
FX_INLINE fx_real fx_log2(fx_real x) { return x > 0 ? FX__M(log2)(x) : FX_MIN; }
#endif
FX_INLINE fx_real fx_pow(fx_real x, fx_real p)
{
    if (p == 0)
        return FX_ONE;
    if (x <= 0)
        return p > 0 ? 0 : FX_MAX;
    return FX__M(pow)(x, p);
}
FX_INLINE fx_real fx_sin(fx_real x) { return FX__M(sin)(x); }
FX_INLINE fx_real fx_cos(fx_real x) { return FX__M(cos)(x); }
FX_INLINE fx_real fx_tan(fx_real x) { return FX__M(tan)(x); }
FX_INLINE fx_real fx_atan2(fx_real y, fx_real x) { return FX__M(atan2)(y, x); }
FX_INLINE fx_real fx_acos(fx_real x)
{
    return FX__M(acos)(x > FX_ONE ? FX_ONE : x < -FX_ONE ? -FX_ONE : x);
}

#endif /* number type */

/* Converts text to the number type: optional sign, digits with an optional
 * decimal point, optional exponent (1e-3, 2.5E+2).  Reads at most `length` bytes
 * and stores the number of bytes it used in *consumed (may be NULL).  The fixed
 * build rounds the exact decimal value to nearest, ties to even.
 * Returns FXRT_ERR_SYNTAX when no number starts the text, FXRT_ERR_RANGE when it
 * is too large for the type; *value is then left unchanged. */
fxrt_status fx_parse(const char *text, size_t length, fx_real *value, size_t *consumed);

/* Helpers that read the same in every number type. */
FX_INLINE fx_real fx_min(fx_real a, fx_real b) { return a < b ? a : b; }
FX_INLINE fx_real fx_max(fx_real a, fx_real b) { return a > b ? a : b; }
FX_INLINE fx_real fx_clamp(fx_real a, fx_real lo, fx_real hi)
{
    return a < lo ? lo : a > hi ? hi : a;
}

#ifdef __cplusplus
}
#endif

#endif /* FXRT_REAL_H */
