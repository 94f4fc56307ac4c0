/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* band_cuts.h - where fxrt --bands N cuts an image into N bands of rows of
 * about equal cost, so that N processes (GNU parallel's jobs, an array job's
 * tasks) given a band each finish at about the same time.
 *
 * The cost of the rows is estimated by a pre-pass: the scene rendered at a
 * small size (at most BAND_CUTS_PROBE_ROWS rows and BAND_CUTS_PROBE_WIDTH
 * columns, the image's shape kept where these allow), one row at a time, with
 * the image's sampling, depth and BVH.  A probe row's cost is what fxrt_stats
 * counts for it: the rays of every kind, the intersection tests of every kind,
 * the BVH's box tests, plus 1 (a row that counts nothing still costs a little).
 * A row of the image costs the probe rows it covers in proportion to the
 * overlap (image row y covers [y, y+1) x probe rows / image rows).  Band K of N
 * ends at the row boundary where the cumulative cost comes closest to K/N of the
 * whole, every band keeping at least one row.  Everything is counted in whole
 * numbers, so the cuts depend only on the scene, the options and the number
 * type of the build: not on the machine, the time or the threads. */
#ifndef BAND_CUTS_H
#define BAND_CUTS_H

#include <stdint.h>

#include "fxrt_render.h"

#define BAND_CUTS_PROBE_ROWS 32u
#define BAND_CUTS_PROBE_WIDTH 128u

/* The first rows of the N = `bands` bands of the image of the options into
 * cuts[0..bands]: band K (1..N) is rows cuts[K-1] to cuts[K]-1, cuts[0] = 0 and
 * cuts[N] = options->height.  bands is 1..options->height.  0, or 1 with a
 * message ("PROGRAM: ...") on standard error. */
int band_cuts(const char *program, const fxrt_scene *scene, const fxrt_render_options *options, uint32_t bands,
              uint32_t *cuts);

#endif
