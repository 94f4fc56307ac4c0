/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* fx_decimal.h - decimal numbers read one character at a time, and rounded
 * exactly at a binary scale: the one converter of fx_parse and the NFF reader
 * (private).
 *
 * A number is its significant decimal digits and the position of its decimal
 * point.  fx__decimal_scaled rounds it exactly, with integers only, at any
 * binary scale 2^bits: the decimal fraction, in base-10^9 limbs, is multiplied
 * by a power of two (its integer part is the binary fraction), and the result is
 * rounded once, to nearest with ties to even.  The float and double builds also
 * take fx__decimal_real, within a few ulps of double.
 */
#ifndef FX_DECIMAL_H
#define FX_DECIMAL_H

#include <stdint.h>

#include "fxrt_real.h" /* FX_INLINE, the number type */

#ifdef __cplusplus
extern "C" {
#endif

/* Significant digits kept: all that rounding at 2^-34 can need (the NFF
 * reader's finest scale: 2^-(16 + 16) for a coordinate, and its rounding bit
 * and sticky bit); every digit after them only says "more". */
#define FX__DECIMAL_DIGITS 48
/* |decimal exponent| beyond which any value is 0 or huge */
#define FX__DECIMAL_POINT_LIMIT 100000L
/* fx__decimal_scaled's magnitudes are below it */
#define FX__DECIMAL_MAGNITUDE_LIMIT ((uint64_t)1 << 62)

typedef struct fx__decimal {
    uint8_t digit[FX__DECIMAL_DIGITS]; /* significant digits, the first nonzero first */
    uint8_t count;                     /* how many are stored */
    uint8_t negative, sticky;          /* sticky: a nonzero digit was dropped after those */
    uint8_t state, exponent_negative;  /* of the scan */
    int32_t point;                     /* value = 0.d1 d2 d3 ... x 10^point */
    int32_t exponent;                  /* the exponent's digits so far */
} fx__decimal;

/* Starts a number. */
void fx__decimal_reset(fx__decimal *d);
/* Takes the next character: fx__decimal_char, below. */
/* Whether the characters so far are a whole number (digits in the mantissa,
 * and after an e, digits in the exponent). */
int fx__decimal_complete(const fx__decimal *d);
/* Ends the number: the exponent read joins the point (none, or 0, after an e
 * without digits).  Returns fx__decimal_complete. */
int fx__decimal_end(fx__decimal *d);

/* round(|d| x 2^bits), to nearest with ties to even, into *magnitude; *exact
 * says whether nothing was rounded off.  Returns 0 when it is
 * FX__DECIMAL_MAGNITUDE_LIMIT (2^62) or more, or |d| is 10^19 or more, and
 * may for one of 2^61 or more; never for any other.
 * bits from -60 to 60; d ended. */
int fx__decimal_scaled(const fx__decimal *d, int bits, uint64_t *magnitude, int *exact);

/* ---- the scan, inline ---- */

/* the states of the scan, in this order: fx__decimal_char compares them */
enum fx__decimal_state {
    FX__N_START, FX__N_SIGN, FX__N_INT, FX__N_DOT, FX__N_FRAC, FX__N_E, FX__N_ESIGN, FX__N_EXP, FX__N_BAD
};

/* One digit of the mantissa, before or after the point. */
FX_INLINE void fx__decimal_digit(fx__decimal *d, int value, int after_point)
{
    if (d->count == 0 && value == 0) { /* a leading zero */
        if (after_point && d->point > -FX__DECIMAL_POINT_LIMIT)
            d->point--;
        return;
    }
    if (d->count < FX__DECIMAL_DIGITS)
        d->digit[d->count++] = (uint8_t)value;
    else if (value != 0)
        d->sticky = 1;
    if (!after_point && d->point < FX__DECIMAL_POINT_LIMIT)
        d->point++;
}

/* Takes the next character of [+-] (digits [. digits] | . digits) [(e|E) [+-]
 * digits]: 1 while the text so far can start a number, 0 from the first
 * character that cannot (which changes nothing of the number read).  Inline:
 * the NFF reader calls it for every byte of a number. */
FX_INLINE int fx__decimal_char(fx__decimal *d, char c)
{
    uint8_t s = d->state;
    if (c >= '0' && c <= '9') {
        if (s <= FX__N_INT) { /* FX__N_START, FX__N_SIGN, FX__N_INT */
            fx__decimal_digit(d, c - '0', 0);
            d->state = FX__N_INT;
        } else if (s <= FX__N_FRAC) { /* FX__N_DOT, FX__N_FRAC */
            fx__decimal_digit(d, c - '0', 1);
            d->state = FX__N_FRAC;
        } else if (s != FX__N_BAD) { /* FX__N_E, FX__N_ESIGN, FX__N_EXP */
            if (d->exponent < FX__DECIMAL_POINT_LIMIT)
                d->exponent = d->exponent * 10 + (c - '0');
            d->state = FX__N_EXP;
        }
    } else if (c == '+' || c == '-') { /* a sign starts the mantissa or the exponent */
        if (s == FX__N_START) {
            d->negative = c == '-';
            d->state = FX__N_SIGN;
        } else if (s == FX__N_E) {
            d->exponent_negative = c == '-';
            d->state = FX__N_ESIGN;
        } else {
            d->state = FX__N_BAD;
        }
    } else if (c == '.') {
        d->state = s <= FX__N_SIGN ? FX__N_DOT : s == FX__N_INT ? FX__N_FRAC : FX__N_BAD;
    } else {
        d->state = (c == 'e' || c == 'E') && (s == FX__N_INT || s == FX__N_FRAC) ? FX__N_E : FX__N_BAD;
    }
    return d->state != FX__N_BAD;
}

#if FXRT_NUMBER != FXRT_NUMBER_FIXED
/* |d| x 2^bits in double, within a few ulps: the first 19 digits, a power of
 * ten and a power of two; 0 below 10^-400, infinite above 10^400. */
double fx__decimal_real(const fx__decimal *d, int bits);
#endif

#ifdef __cplusplus
}
#endif

#endif /* FX_DECIMAL_H */
