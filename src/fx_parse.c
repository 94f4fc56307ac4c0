/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* fx_parse.c - decimal text to the number type, with no floating point in the
 * fixed build.
 *
 * The text is scanned into its significant decimal digits and the position of
 * the decimal point (fx_decimal.h), as far as it can be a number.  The fixed
 * build rounds the exact value once at 2^-16, to nearest with ties to even;
 * the float and double builds convert it within a few ulps of double.
 */
#include "fx_decimal.h"
#include "fx_internal.h"

#if FXRT_TEXT
static fxrt_status to_number(const fx__decimal *d, fx_real *value)
{
#if FXRT_NUMBER == FXRT_NUMBER_FIXED
    uint64_t magnitude;
    int exact;
    if (!fx__decimal_scaled(d, 16, &magnitude, &exact) || magnitude > (uint64_t)INT32_MAX)
        return FXRT_ERR_RANGE;
    *value = d->negative ? -(fx_real)magnitude : (fx_real)magnitude;
#else
    double result = fx__decimal_real(d, 0);
    if (!(result <= (double)FX_MAX))
        return FXRT_ERR_RANGE;
    *value = (fx_real)(d->negative ? -result : result);
#endif
    return FXRT_OK;
}

fxrt_status fx_parse(const char *text, size_t length, fx_real *value, size_t *consumed)
{
    fx__decimal d;
    size_t i, used = 0;
    fxrt_status status;

    if (consumed)
        *consumed = 0;
    if (!text || !value)
        return FXRT_ERR_ARGUMENT;
    /* the longest start of the text that is a number: an exponent counts only
     * when digits follow, as in strtod (an e without them adds 0) */
    fx__decimal_reset(&d);
    for (i = 0; i < length && fx__decimal_char(&d, text[i]); i++)
        if (fx__decimal_complete(&d))
            used = i + 1;
    if (used == 0)
        return FXRT_ERR_SYNTAX;
    (void)fx__decimal_end(&d);
    status = to_number(&d, value);
    if (status == FXRT_OK && consumed)
        *consumed = used;
    return status;
}
#else
/* FXRT_TEXT 0: no text is read (fxrt_options.h) */
fxrt_status fx_parse(const char *text, size_t length, fx_real *value, size_t *consumed)
{
    (void)text;
    (void)length;
    (void)value;
    if (consumed)
        *consumed = 0;
    return FXRT_ERR_FEATURE;
}
#endif
