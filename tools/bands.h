/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* bands.h - fxrt's render on worker threads: they take bands of rows from a
 * shared queue, large ones first and smaller ones toward the end so that they
 * finish together (rows differ a lot in cost); every pixel depends only on the
 * scene and its position, so the bytes are the same for any number of
 * threads.  A progress bar on standard error counts the rows done. */
#ifndef BANDS_H
#define BANDS_H

#include <pthread.h>
#include <stddef.h>
#include <stdint.h>

#include "fxrt_render.h"

typedef struct band_job band_job;

typedef struct bands {
    uint8_t *pixels;   /* the rows rendered, RGB888, options.width wide */
    band_job *jobs;    /* one a thread */
    pthread_t *workers;
    uint32_t threads;
    size_t workspace_size; /* fxrt_render's, one a thread */
} bands;

/* Seconds on a monotonic clock. */
double bands_clock(void);

/* The memory the render needs besides the image, per thread, for a workspace
 * of workspace_size bytes. */
uint64_t bands_thread_bytes(size_t workspace_size);

/* Allocates the image of the options' rows and a job and workspace for each of
 * `threads`: 0, or 1 with a message (b is then for bands_free). */
int bands_alloc(bands *b, const char *program, const fxrt_render_options *options, uint32_t threads,
                size_t workspace_size);

/* Renders the options' rows into b->pixels, showing the progress bar when
 * show_progress; their statistics summed into *stats (zeroed first), and the
 * seconds the render took in *seconds.  0, or 1 with a message. */
int bands_render(bands *b, const char *program, const fxrt_scene *scene, const fxrt_render_options *options,
                 int show_progress, fxrt_stats *stats, double *seconds);

/* Frees what bands_alloc allocated; b may be zeroed, or half allocated. */
void bands_free(bands *b);

#endif
