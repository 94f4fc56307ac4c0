/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* nff_scale.c - the auto scale: the first pass measures the magnitudes of
 * the positions and the reaches of area lights and the lens, and the scale is
 * the largest that keeps them in range. */
#include "nff_internal.h"

/* magnitudes in units of 2^-16 */
/* Where the auto scale puts the largest coordinate: (512, 1024].  The fixed
 * build's images against the double build's are as close (within 1.5 dB) for a
 * largest coordinate of 128 as of 8192 on the SPD scenes, and worse below 32; the
 * float build needs it small, since its resolution at 8192 (0.001) is coarser
 * than FXRT_SURFACE_OFFSET (0.00024) and secondary rays then start inside their
 * surfaces (rings_1: 7.8 dB at 8192, 76 dB at 1024, float against double). */
#define TARGET ((uint64_t)1024 << 16)
/* Where the reach of an area light or the lens must lie (fxrt_nff.h): half
 * LIMIT, so that the rounding of its two or three terms at the scale, a few
 * ulps, cannot carry it to LIMIT. */
#define REACH_TARGET (LIMIT / 2)

/* a point of three coordinate slots, grown by a radius (a slot, or none) */
void fxrt__nff_extent_of(reader *r, uint32_t first, int radius)
{
    uint64_t m = fxrt__nff_magnitude(r->values[first].q);
    uint32_t i;
    if (!r->measuring)
        return;
    for (i = 1; i < 3; i++)
        if (fxrt__nff_magnitude(r->values[first + i].q) > m)
            m = fxrt__nff_magnitude(r->values[first + i].q);
    if (radius >= 0)
        m = fxrt__nff_add_magnitudes(m, fxrt__nff_magnitude(r->values[radius].q));
    if (m > r->extent) {
        r->extent = m;
        r->extent_line = r->values[first].line;
        r->extent_column = r->values[first].column;
    }
}

/* a magnitude the scene must hold, found at that place */
static void extent_value(reader *r, uint64_t m, uint32_t line, uint32_t column)
{
    if (r->measuring && m > r->extent) {
        r->extent = m;
        r->extent_line = line;
        r->extent_column = column;
    }
}

/* a single coordinate slot (hither) */
void fxrt__nff_extent_one(reader *r, uint32_t index)
{
    extent_value(r, fxrt__nff_magnitude(r->values[index].q), r->values[index].line, r->values[index].column);
}

#if FXRT_NFF_DIRECTIVES /* (what reaches is a directive's) */
/* how far an area light or the lens reaches, found at that place (its first length) */
void fxrt__nff_reach_value(reader *r, uint64_t m, uint32_t line, uint32_t column)
{
    if (r->measuring && m > r->reach) {
        r->reach = m;
        r->reach_line = line;
        r->reach_column = column;
    }
}
#endif

/* The largest k with the extent times 2^k within target; 0 when none is. */
static int choose_scale(uint64_t extent, uint64_t target, int32_t *scale)
{
    uint64_t e = extent + 1; /* the magnitudes were rounded */
    int32_t k;
    if (extent >= MAGNITUDE_LIMIT)
        return 0;
    for (k = FXRT_NFF_SCALE_MAX; k >= FXRT_NFF_SCALE_MIN; k--) {
        uint64_t scaled = k >= 0 ? e : (e + ((uint64_t)1 << -k) - 1) >> -k;
        if (k >= 0 ? scaled <= (target >> k) : scaled <= target) {
            *scale = k;
            return 1;
        }
    }
    return 0;
}

/* No scale brings `magnitude` (Q16, the largest of its kind, found at line:column) into range. */
static void too_large(reader *r, const char *what, uint64_t magnitude, uint32_t line, uint32_t column)
{
    fxrt__nff_fail_at(r, F_RANGE, line, column);
    fxrt__nff_say(r, "the scene is too large for fixed point: ");
    fxrt__nff_say(r, what);
    fxrt__nff_say_u64(r, magnitude >> 16);
    fxrt__nff_say(r, magnitude >= MAGNITUDE_LIMIT ? " or more" : "");
}

/* The auto scale, after the first pass: the largest that keeps the positions
 * within TARGET and the reaches within REACH_TARGET, and the token that set it
 * (line 0: none did). */
void fxrt__nff_auto_scale(reader *r, int32_t *scale, uint32_t *line, uint32_t *column)
{
    int32_t reach_scale = 0;
    if (!choose_scale(r->extent, TARGET, scale)) {
        too_large(r, "a coordinate of ", r->extent, r->extent_line, r->extent_column);
    } else if (FXRT_NFF_DIRECTIVES && !choose_scale(r->reach, REACH_TARGET, &reach_scale)) {
        /* (only directives reach: without them the reach is 0) */
        too_large(r, "a light or lens reaching ", r->reach, r->reach_line, r->reach_column);
    } else {
        /* the token that set the scale: the one that keeps it from the next
         * larger, the lengths of directives only when they do */
        if (FXRT_NFF_DIRECTIVES && reach_scale < *scale) {
            *scale = reach_scale;
            *line = r->reach_line;
            *column = r->reach_column;
        } else if (*scale < FXRT_NFF_SCALE_MAX) {
            *line = r->extent_line;
            *column = r->extent_column;
        }
    }
}
