/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* band_cuts.c - the rows where fxrt --bands cuts an image (see band_cuts.h). */
#include "band_cuts.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The probe rows' costs are scaled down until each is at most 2^24, so that the
 * sums below fit 64 bits: a cumulative cost is at most 2^24 x 32 probe rows x
 * 2^14 image rows = 2^43, times at most 2^14 bands 2^57. */
#define COST_MAX ((uint64_t)1 << 24)

static int discard_row(void *context, uint32_t row, const uint8_t *rgb, uint32_t width)
{
    (void)context, (void)row, (void)rgb, (void)width;
    return 0;
}

static uint64_t row_cost(const fxrt_stats *s)
{
    uint64_t cost = 1 + s->primary_rays + s->shadow_rays + s->reflected_rays + s->refracted_rays + s->box_tests;
    int k;
    for (k = 0; k < 5; k++)
        cost += s->tests[k];
    return cost;
}

/* The probe: each of its rows' cost into cost[0..rows-1].  0, or 1 with a
 * message. */
static int probe_costs(const char *program, const fxrt_scene *scene, const fxrt_render_options *options,
                       uint32_t rows, uint64_t *cost)
{
    fxrt_render_options probe = *options;
    fxrt_row_output output;
    size_t size;
    void *workspace;
    uint32_t r, width = (uint32_t)(((uint64_t)options->width * rows + options->height / 2) / options->height);
    probe.width = width < 1 ? 1 : width > BAND_CUTS_PROBE_WIDTH ? BAND_CUTS_PROBE_WIDTH : width;
    probe.height = rows;
    size = fxrt_render_workspace_size(&probe);
    workspace = malloc(size ? size : 1);
    if (!workspace) {
        fprintf(stderr, "%s: out of memory for the bands' pre-pass\n", program);
        return 1;
    }
    output.sink = discard_row;
    output.context = NULL;
    for (r = 0; r < rows; r++) {
        fxrt_stats stats;
        fxrt_status status;
        memset(&stats, 0, sizeof stats);
        probe.row_begin = r;
        probe.row_end = r + 1;
        status = fxrt_render(scene, &probe, workspace, size, &output, &stats);
        if (status != FXRT_OK) {
            fprintf(stderr, "%s: the bands' pre-pass failed: %s\n", program, fxrt_status_text(status));
            free(workspace);
            return 1;
        }
        cost[r] = row_cost(&stats);
    }
    free(workspace);
    return 0;
}

/* The cost of the image's rows 0 to y-1 (times the image's height): image row y
 * spans [y x probe rows, (y+1) x probe rows) on a line on which probe row r
 * spans [r x height, (r+1) x height); before[r] is the cost of probe rows 0 to
 * r-1. */
static uint64_t cost_above(const uint64_t *before, const uint64_t *cost, uint32_t probe_rows, uint32_t height,
                           uint32_t y)
{
    uint64_t at = (uint64_t)y * probe_rows;
    uint32_t r = (uint32_t)(at / height);
    uint64_t sum = before[r] * height;
    if (r < probe_rows)
        sum += cost[r] * (at % height);
    return sum;
}

int band_cuts(const char *program, const fxrt_scene *scene, const fxrt_render_options *options, uint32_t bands,
              uint32_t *cuts)
{
    uint64_t cost[BAND_CUTS_PROBE_ROWS], before[BAND_CUTS_PROBE_ROWS + 1], largest = 0, total;
    uint32_t height = options->height, rows = height < BAND_CUTS_PROBE_ROWS ? height : BAND_CUTS_PROBE_ROWS;
    uint32_t r, k, y = 0;
    if (probe_costs(program, scene, options, rows, cost))
        return 1;
    for (r = 0; r < rows; r++)
        largest = cost[r] > largest ? cost[r] : largest;
    while (largest > COST_MAX) { /* the same shift for every row keeps their proportions */
        largest >>= 1;
        for (r = 0; r < rows; r++)
            cost[r] = (cost[r] >> 1) + 1;
    }
    before[0] = 0;
    for (r = 0; r < rows; r++)
        before[r + 1] = before[r] + cost[r];
    total = before[rows] * height;
    cuts[0] = 0;
    for (k = 1; k < bands; k++) {
        uint64_t target = total * k; /* compared with a row's cumulative cost times bands */
        uint32_t last = height - (bands - k); /* the rows below keep one a band */
        y = cuts[k - 1] + 1;
        while (y < last && cost_above(before, cost, rows, height, y) * bands < target)
            y++;
        if (y > cuts[k - 1] + 1) { /* the nearer of the two boundaries about the target */
            uint64_t at = cost_above(before, cost, rows, height, y) * bands;
            uint64_t previous = cost_above(before, cost, rows, height, y - 1) * bands;
            if (at >= target && target - previous < at - target)
                y--;
        }
        cuts[k] = y;
    }
    cuts[bands] = height;
    return 0;
}
