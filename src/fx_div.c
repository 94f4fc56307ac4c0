/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* fx_div.c - correctly rounded fixed-point division.
 *
 * a / b in Q16.16 is the integer quotient (|a| * 2^16) / |b|: a 48-bit dividend.
 * A 64-bit host divides that in one instruction (the wide path).  A 32-bit core
 * has at most a 32/32-bit divide (Cortex-M3/M4, RV32M; M0 has none), and C's
 * 64-bit '/' would call a ~500-instruction library routine, so the narrow path
 * does schoolbook long division in base 2^16 with two 32/32-bit divides (Knuth's
 * algorithm D for a two-digit quotient).  Both paths give the same bits.
 */
#include "fx_internal.h"

#if FXRT_NUMBER == FXRT_NUMBER_FIXED

/* One digit of the quotient in base 2^16: ((t << 16) | next) / d for a
 * normalised d = d1 2^16 + d0 and a partial remainder t < d.  The estimate
 * t / d1, at most 2 too large, is corrected by Knuth's step D3 (tested again
 * while its remainder r stays below 2^16); both digits of the quotient take
 * this step. */
FX_INLINE uint32_t quotient_digit(uint32_t t, uint32_t next, uint32_t d1, uint32_t d0)
{
    uint32_t q = t / d1, r = t - q * d1;
    while (q > 0xFFFFu || q * d0 > ((r << 16) | next)) {
        q--;
        r += d1;
        if (r > 0xFFFFu)
            break;
    }
    return q;
}

uint32_t fx__udiv64_narrow(uint64_t n, uint32_t d, uint32_t *rem)
{
    uint32_t hi = (uint32_t)(n >> 32), lo = (uint32_t)n;
    uint32_t d1, d0, l1, l0, q1, q0, mid;
    unsigned s;

    if (hi == 0) {
        *rem = lo % d;
        return lo / d;
    }
    /* Normalise so the divisor's top bit is set: then each estimated quotient digit
     * is at most 2 too large, and quotient_digit corrects it. */
    s = fx__clz32(d);
    if (s) {
        d <<= s;
        hi = (hi << s) | (lo >> (32 - s));
        lo <<= s;
    }
    d1 = d >> 16;
    d0 = d & 0xFFFFu;
    l1 = lo >> 16;
    l0 = lo & 0xFFFFu;

    q1 = quotient_digit(hi, l1, d1, d0);
    mid = ((hi << 16) | l1) - q1 * d; /* exact modulo 2^32: the true value is < d */
    q0 = quotient_digit(mid, l0, d1, d0);
    *rem = (((mid << 16) | l0) - q0 * d) >> s;
    return (q1 << 16) | q0;
}

/* Shared by both paths; `wide` is a constant in every caller, so each caller
 * compiles to one path only. */
static fx_real divide(fx_real a, fx_real b, int wide)
{
    uint32_t ua = fx__magnitude(a), ub = fx__magnitude(b), q, rem;
    int negative = (a < 0) != (b < 0);

    if (b == 0)
        return a > 0 ? FX_MAX : a < 0 ? FX_MIN : 0;
    /* The quotient is at least 2^31 exactly when |a| >= |b| * 2^15. */
    if ((ua >> 15) >= ub)
        return negative ? FX_MIN : FX_MAX;
    if (wide) {
        uint64_t n = (uint64_t)ua << 16;
        q = (uint32_t)(n / ub);
        rem = (uint32_t)(n % ub);
    } else {
        q = fx__udiv64_narrow((uint64_t)ua << 16, ub, &rem);
    }
    /* Round to nearest, ties toward +infinity: a positive quotient goes up on a
     * tie, a negative one (whose magnitude this is) does not. */
    if (negative ? 2 * rem > ub : 2 * rem >= ub)
        q++;
    if (q > (uint32_t)INT32_MAX)
        return negative ? FX_MIN : FX_MAX;
    return negative ? -(fx_real)q : (fx_real)q;
}

fx_real fx__div_wide(fx_real a, fx_real b) { return divide(a, b, 1); }
fx_real fx__div_narrow(fx_real a, fx_real b) { return divide(a, b, 0); }
fx_real fx_div(fx_real a, fx_real b) { return divide(a, b, FXRT_DIV_WIDE); }

#endif
