/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* fx_parse.c - decimal text to the number type, with no floating point in the
 * fixed build.
 *
 * The text is first scanned into its significant decimal digits and the position
 * of the decimal point.  The fixed build then rounds the exact value: the whole
 * part is at most 5 digits, and 18 fraction digits decide the rounding exactly,
 * because every value on a rounding boundary, k / 2^17, has at most 17 fraction
 * digits; any further nonzero digit only says "above the boundary".
 */
#include "fx_internal.h"

#define MAX_DIGITS 24    /* 5 whole + 18 fraction + 1: all that rounding can need */
#define POINT_LIMIT 100000L /* |decimal exponent| beyond which any value is 0 or huge */

typedef struct decimal {
    int negative;
    unsigned char digit[MAX_DIGITS]; /* significant digits, the first nonzero first */
    int count;                       /* how many of them are stored */
    int sticky;                      /* a nonzero digit was dropped after those */
    long point;                      /* value = 0.d1 d2 d3 ... * 10^point */
} decimal;

static int is_digit(char c) { return c >= '0' && c <= '9'; }

static void add_digit(decimal *d, int value)
{
    if (d->count < MAX_DIGITS)
        d->digit[d->count++] = (unsigned char)value;
    else if (value != 0)
        d->sticky = 1;
}

/* Scans one number; returns the bytes it used, 0 when no number starts the text. */
static size_t scan(const char *text, size_t length, decimal *d)
{
    size_t i = 0, mantissa_digits = 0;

    d->negative = 0;
    d->count = 0;
    d->sticky = 0;
    d->point = 0;
    if (i < length && (text[i] == '+' || text[i] == '-'))
        d->negative = text[i++] == '-';
    for (; i < length && is_digit(text[i]); i++, mantissa_digits++) {
        if (d->count == 0 && text[i] == '0')
            continue; /* a leading zero */
        add_digit(d, text[i] - '0');
        if (d->point < POINT_LIMIT)
            d->point++;
    }
    if (i < length && text[i] == '.') {
        for (i++; i < length && is_digit(text[i]); i++, mantissa_digits++) {
            if (d->count == 0 && text[i] == '0') {
                if (d->point > -POINT_LIMIT)
                    d->point--; /* a zero between the point and the first digit */
                continue;
            }
            add_digit(d, text[i] - '0');
        }
    }
    if (mantissa_digits == 0)
        return 0;
    if (i < length && (text[i] == 'e' || text[i] == 'E')) {
        /* an exponent counts only when digits follow, as in strtod */
        size_t j = i + 1;
        int exponent_negative = 0;
        long exponent = 0;
        if (j < length && (text[j] == '+' || text[j] == '-'))
            exponent_negative = text[j++] == '-';
        if (j < length && is_digit(text[j])) {
            for (; j < length && is_digit(text[j]); j++)
                if (exponent < POINT_LIMIT)
                    exponent = exponent * 10 + (text[j] - '0');
            d->point += exponent_negative ? -exponent : exponent;
            i = j;
        }
    }
    return i;
}

#if FXRT_NUMBER == FXRT_NUMBER_FIXED

static int digit_at(const decimal *d, long index)
{
    return index >= 0 && index < d->count ? d->digit[index] : 0;
}

static fxrt_status to_number(const decimal *d, fx_real *value)
{
    /* 10^18 / 2^17 = 2 * 5^18: dividing the 18 fraction digits by it gives the
     * fraction in units of 2^-17, that is, the Q16 value and one rounding bit. */
    const uint64_t half_ulp = UINT64_C(7629394531250);
    uint32_t whole = 0;
    uint64_t fraction = 0, bits, magnitude;
    int sticky = d->sticky;
    long i;

    if (d->count == 0) {
        *value = 0;
        return FXRT_OK;
    }
    if (d->point > 5)
        return FXRT_ERR_RANGE;
    for (i = 0; i < d->point; i++)
        whole = whole * 10 + (uint32_t)digit_at(d, i);
    for (i = 0; i < 18; i++)
        fraction = fraction * 10 + (uint64_t)digit_at(d, d->point + i);
    for (i = d->point + 18 > 0 ? d->point + 18 : 0; i < d->count; i++)
        if (d->digit[i] != 0)
            sticky = 1;
    bits = fraction / half_ulp;
    if (fraction % half_ulp != 0)
        sticky = 1;
    /* round to nearest, ties to even */
    magnitude = ((uint64_t)whole << 16) + (bits >> 1);
    if ((bits & 1) && (sticky || (magnitude & 1)))
        magnitude++;
    if (magnitude > (uint64_t)INT32_MAX)
        return FXRT_ERR_RANGE;
    *value = d->negative ? -(fx_real)magnitude : (fx_real)magnitude;
    return FXRT_OK;
}

#else

static fxrt_status to_number(const decimal *d, fx_real *value)
{
    /* The first 19 digits as an integer, scaled by a power of ten: within a few
     * ulps of double, which is all the float and double builds need. */
    double mantissa = 0, scale = 1, result;
    long exponent;
    int i, n = d->count < 19 ? d->count : 19;

    for (i = 0; i < n; i++)
        mantissa = mantissa * 10 + d->digit[i];
    exponent = d->point - n;
    if (d->count == 0 || exponent < -400) {
        *value = 0;
        return FXRT_OK;
    }
    if (exponent > 400)
        return FXRT_ERR_RANGE;
    for (i = 0; i < (exponent < 0 ? -exponent : exponent); i++)
        scale *= 10;
    result = exponent < 0 ? mantissa / scale : mantissa * scale;
    if (!(result <= (double)FX_MAX))
        return FXRT_ERR_RANGE;
    *value = (fx_real)(d->negative ? -result : result);
    return FXRT_OK;
}

#endif

fxrt_status fx_parse(const char *text, size_t length, fx_real *value, size_t *consumed)
{
    decimal d;
    size_t used;
    fxrt_status status;

    if (consumed)
        *consumed = 0;
    if (!text || !value)
        return FXRT_ERR_ARGUMENT;
    used = scan(text, length, &d);
    if (used == 0)
        return FXRT_ERR_SYNTAX;
    status = to_number(&d, value);
    if (status == FXRT_OK && consumed)
        *consumed = used;
    return status;
}
