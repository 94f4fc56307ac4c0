/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* fx_decimal.c - decimal text to an exactly rounded binary fixed-point integer
 * (fx_decimal.h), with integers only; and, in the float and double builds, to
 * double.
 *
 * Every value on a rounding boundary at 2^-b has at most b fraction digits, so
 * FX__DECIMAL_DIGITS significant digits decide the rounding exactly at the
 * scales the library asks for; any further nonzero digit only says "above the
 * boundary" (the sticky bit).
 */
#include "fx_decimal.h"

#define FRACTION_LIMBS 4 /* 36 fraction digits converted exactly; later ones only say "more" */
#define LIMB 1000000000u

void fx__decimal_reset(fx__decimal *d)
{
    d->count = 0;
    d->negative = 0;
    d->sticky = 0;
    d->state = FX__N_START;
    d->exponent_negative = 0;
    d->point = 0;
    d->exponent = 0;
}

int fx__decimal_complete(const fx__decimal *d)
{
    return d->state == FX__N_INT || d->state == FX__N_FRAC || d->state == FX__N_EXP;
}

int fx__decimal_end(fx__decimal *d)
{
    d->point += d->exponent_negative ? -d->exponent : d->exponent;
    d->exponent = 0;
    return fx__decimal_complete(d);
}

static unsigned digit_at(const fx__decimal *d, int32_t index)
{
    return index >= 0 && index < d->count ? d->digit[index] : 0u;
}

static const uint32_t FXRT_FLASH powers_of_ten[10] = {1u, 10u, 100u, 1000u, 10000u, 100000u, 1000000u,
                                                      10000000u, 100000000u, 1000000000u};

/* t = floor(|d| x 2^b) and whether anything was dropped, for the usual number:
 * at most 19 digits, of which at most 9 after the point, and 0 <= b <= 33; then
 * the digits as one integer M = q 10^f + r, and t = q 2^b + r 2^b / 10^f exactly
 * in 64 bits.  Returns 0 for any other number. */
static int scaled_short(const fx__decimal *d, int b, uint64_t *t, int *sticky)
{
    int32_t f = d->count - d->point; /* digits after the point */
    uint64_t m = 0, q, r, p;
    int32_t i;
    if (d->count > 19 || f < 0 || f > 9 || b < 0 || b > 33)
        return 0;
    for (i = 0; i < d->count; i++)
        m = m * 10u + d->digit[i];
    p = FXRT_FLASH_U32(&powers_of_ten[f]);
    q = m / p;
    r = m % p;
    if ((q >> (62 - b)) != 0)
        return 0;
    *t = (q << b) | ((r << b) / p);
    *sticky = ((r << b) % p) != 0;
    return 1;
}

/* The same for any number: the fraction digits, in base-10^9 limbs, times 2^b
 * in steps of up to 30 bits; what carries out of the top limb are the next bits
 * of the binary fraction.  Returns 0 when t would reach 2^63. */
static int scaled_long(const fx__decimal *d, int b, uint64_t *t, int *sticky)
{
    uint32_t limb[FRACTION_LIMBS];
    uint64_t whole = 0;
    int j;
    int32_t i;
    if (d->point > 19)
        return 0; /* 10^19 or more */
    for (i = 0; i < d->point; i++)
        whole = whole * 10u + digit_at(d, i);
    for (j = 0; j < FRACTION_LIMBS; j++)
        limb[j] = 0;
    for (j = 0; j < 9 * FRACTION_LIMBS; j++)
        limb[j / 9] = limb[j / 9] * 10u + digit_at(d, d->point + j);
    for (i = d->point + 9 * FRACTION_LIMBS > 0 ? d->point + 9 * FRACTION_LIMBS : 0; i < d->count; i++)
        if (d->digit[i] != 0)
            *sticky = 1;
    if (b >= 0) {
        uint64_t fraction = 0;
        int left = b;
        if (b > 62 || (whole >> (62 - b)) != 0)
            return 0;
        while (left > 0) {
            int step = left < 30 ? left : 30;
            uint64_t carry = 0;
            for (j = FRACTION_LIMBS - 1; j >= 0; j--) {
                uint64_t x = ((uint64_t)limb[j] << step) + carry;
                limb[j] = (uint32_t)(x % LIMB);
                carry = x / LIMB;
            }
            fraction = (fraction << step) | carry;
            left -= step;
        }
        *t = (whole << b) | fraction;
    } else {
        int s = -b;
        *t = s >= 64 ? 0 : whole >> s;
        if (s >= 64 ? whole != 0 : (whole & (((uint64_t)1 << s) - 1)) != 0)
            *sticky = 1;
    }
    for (j = 0; j < FRACTION_LIMBS; j++)
        if (limb[j] != 0)
            *sticky = 1;
    return 1;
}

int fx__decimal_scaled(const fx__decimal *d, int bits, uint64_t *magnitude, int *exact)
{
    uint64_t t = 0, r; /* floor(|d| x 2^(bits + 1)): the result and a rounding bit */
    int b = bits + 1, sticky = d->sticky;
    *exact = 1;
    *magnitude = 0;
    if (d->count == 0)
        return 1;
    if (!scaled_short(d, b, &t, &sticky) && !scaled_long(d, b, &t, &sticky))
        return 0;
    r = t >> 1;
    if ((t & 1) && (sticky || (r & 1)))
        r++;
    *exact = !(t & 1) && !sticky;
    if (r >= FX__DECIMAL_MAGNITUDE_LIMIT)
        return 0;
    *magnitude = r;
    return 1;
}

#if FXRT_NUMBER != FXRT_NUMBER_FIXED
double fx__decimal_real(const fx__decimal *d, int bits)
{
    double mantissa = 0, scale = 1, v;
    int32_t exponent, i, n = d->count < 19 ? d->count : 19;
    for (i = 0; i < n; i++)
        mantissa = mantissa * 10 + d->digit[i];
    exponent = d->point - n;
    if (n == 0 || exponent < -400)
        return 0;
    if (exponent > 400)
        exponent = 400;
    for (i = 0; i < (exponent < 0 ? -exponent : exponent); i++)
        scale *= 10;
    v = exponent < 0 ? mantissa / scale : mantissa * scale;
    for (; bits > 0; bits--)
        v *= 2;
    for (; bits < 0; bits++)
        v /= 2;
    return v;
}
#endif
