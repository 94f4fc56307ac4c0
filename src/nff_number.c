/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* nff_number.c - the NFF reader's numbers: each converted as its role asks,
 * exactly (fx_decimal.h), at the scale of the pass. */
#include "nff_internal.h"

#if FXRT_NUMBER != FXRT_NUMBER_FIXED
/* The value times 2^bits in the float or double build, within a few ulps of
 * double. */
static fx_real to_real(const fx__decimal *d, int bits)
{
    double v = fx__decimal_real(d, bits);
    return (fx_real)(d->negative ? -v : v);
}
#endif

/* Converts the number just read into a slot, as its role asks. */
void fxrt__nff_convert(reader *r, slot *s, uint8_t role)
{
    const fx__decimal *d = &r->lex.number;
    uint64_t m = 0;
    int exact = 1, fits;
    s->nonzero = d->count != 0;
    s->rounded = 0;
    s->value = 0;
    switch (role) {
    case R_WHOLE:
        if (!fx__decimal_scaled(d, 0, &m, &exact) || !exact || m > INT32_MAX) {
            fxrt__nff_out_of_range(r, " is not a whole number from 0 to 2147483647");
            return;
        }
        s->value = fx_from_int((int32_t)m);
        break;
    case R_COORD:
    case R_RADIUS:
    case R_DISTANCE:
        if (r->measuring) {
            if (!fx__decimal_scaled(d, 16, &m, &exact))
                m = MAGNITUDE_LIMIT;
            break;
        }
        if (!fx__decimal_scaled(d, 16 + (int)r->scale, &m, &exact) || m >= LIMIT) {
            fxrt__nff_out_of_range(r, " is too large for the scale 2^");
            fxrt__nff_say_int(r, r->scale);
            fxrt__nff_say(r, " (");
            fxrt__nff_say_u64(r, LIMIT >> 16);
            fxrt__nff_say(r, " or more)");
            return;
        }
        s->rounded = (uint8_t)!exact;
#if FXRT_NUMBER != FXRT_NUMBER_FIXED
        s->value = to_real(d, (int)r->scale);
#endif
        break;
#if FXRT_NFF_DIRECTIVES && FXRT_LENS /* (the role of #fxrt lens's focus only) */
    case R_FOCUS: /* it only aims the lens rays: one beyond the range is the largest it holds */
        if (r->measuring)
            return;
        fits = fx__decimal_scaled(d, 16 + (int)r->scale, &m, &exact) && m <= (uint64_t)FOCUS_LARGEST << 16;
        if (!fits)
            m = (uint64_t)FOCUS_LARGEST << 16;
#if FXRT_NUMBER != FXRT_NUMBER_FIXED
        s->value = fits ? to_real(d, (int)r->scale) : (fx_real)(d->negative ? -FOCUS_LARGEST : FOCUS_LARGEST);
#endif
        break;
#endif
    case R_PLAIN:
    case R_SHINE:
        if (r->measuring)
            return;
        fits = fx__decimal_scaled(d, 16, &m, &exact) && m <= INT32_MAX;
        if (!fits && role == R_SHINE && !d->negative) {
            m = BIG_SHINE; /* "very large means no highlight": the largest that fits */
        } else if (!fits) {
            fxrt__nff_out_of_range(r, " is beyond the range of +-32767.99998");
            return;
        }
#if FXRT_NUMBER != FXRT_NUMBER_FIXED
        s->value = fits ? to_real(d, 0) : (fx_real)32767;
#endif
        break;
    default: /* R_DIRECTION: the vector is normalised when complete */
        if (r->measuring)
            return;
        if (!fx__decimal_scaled(d, 30, &m, &exact)) {
            fxrt__nff_out_of_range(r, " is too large for a direction (at most 2^32)");
            return;
        }
#if FXRT_NUMBER != FXRT_NUMBER_FIXED
        s->value = to_real(d, 0);
#endif
        break;
    }
    s->q = d->negative ? -(int64_t)m : (int64_t)m;
#if FXRT_NUMBER == FXRT_NUMBER_FIXED
    /* a coordinate, focus or plain value of the second pass is its integer
     * (below 2^31); a whole number's value was set, a direction has none */
    if (!r->measuring && role != R_WHOLE && role != R_DIRECTION)
        s->value = (fx_real)s->q;
#endif
}

/* The unit vector of three R_DIRECTION slots; 0 when it has no length. */
int fxrt__nff_direction(const reader *r, uint32_t first, fx_vec3 *out)
{
    const slot *s = &r->values[first];
    if (s[0].q == 0 && s[1].q == 0 && s[2].q == 0)
        return 0;
#if FXRT_NUMBER == FXRT_NUMBER_FIXED
    {
        /* Q30 components, brought within 32 bits keeping their ratios */
        uint64_t largest = fxrt__nff_magnitude(s[0].q);
        int64_t c[3];
        unsigned shift = 0, i;
        if (fxrt__nff_magnitude(s[1].q) > largest)
            largest = fxrt__nff_magnitude(s[1].q);
        if (fxrt__nff_magnitude(s[2].q) > largest)
            largest = fxrt__nff_magnitude(s[2].q);
        while ((largest >> shift) >= ((uint64_t)1 << 30))
            shift++;
        for (i = 0; i < 3; i++) {
            uint64_t m = fxrt__nff_magnitude(s[i].q);
            if (shift)
                m = (m + ((uint64_t)1 << (shift - 1))) >> shift;
            c[i] = s[i].q < 0 ? -(int64_t)m : (int64_t)m;
        }
        *out = fx_vec3_normalize(fx_vec3_make((fx_real)c[0], (fx_real)c[1], (fx_real)c[2]));
    }
#else
    *out = fx_vec3_normalize(fxrt__nff_slot_vec(r, first));
#endif
    return 1;
}
