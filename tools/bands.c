/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* bands.c - fxrt's render on worker threads (see bands.h). */
#define _POSIX_C_SOURCE 200809L
#include "bands.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

typedef struct progress {
    pthread_mutex_t lock; /* of the queue and the count */
    uint32_t next_row, end_row, threads; /* the queue: rows not yet taken */
    uint32_t done, total;
    int show;
    double start, drawn; /* when the render began, when the bar was last drawn */
} progress;

struct band_job {
    const fxrt_scene *scene;
    fxrt_render_options options; /* the image's; rows set per band */
    uint8_t *image;              /* the whole output, from row image_row */
    uint32_t image_row;
    uint8_t *pixels;             /* the current band's rows of the output */
    uint32_t first_row;          /* the current band's first row */
    void *workspace;             /* fxrt_render's, allocated with the image */
    size_t workspace_size;
    fxrt_stats stats;
    fxrt_status status;
    progress *progress;
};

double bands_clock(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + (double)t.tv_nsec * 1e-9;
}

/* The bar on standard error, redrawn at most 10 times a second: the share of
 * rows done and the time the rest will take at the rate rows were finished so
 * far (measured: rows differ in cost, and threads finish several at once);
 * when the last row is done, the whole time and a newline. */
static void progress_step(progress *p)
{
    double t, elapsed;
    if (!p->show) /* set before the threads start: no row need take the lock */
        return;
    pthread_mutex_lock(&p->lock);
    p->done++;
    t = bands_clock();
    elapsed = t - p->start;
    if (p->done == p->total || t - p->drawn >= 0.1) {
        char tail[40];
        int filled = (int)(30.0 * p->done / p->total);
        if (p->done == p->total)
            snprintf(tail, sizeof tail, "done in %.2f s", elapsed);
        else
            snprintf(tail, sizeof tail, "%.1f s left", elapsed / p->done * (p->total - p->done));
        fprintf(stderr, "\r[%-30.*s] %3u%%  %-20s", filled, "##############################",
                (unsigned)(100.0 * p->done / p->total), tail);
        if (p->done == p->total)
            fputc('\n', stderr);
        fflush(stderr);
        p->drawn = t;
    }
    pthread_mutex_unlock(&p->lock);
}

/* The next band of rows into [*a, *b); 0 when none is left.  With corner
 * sampling each band traces the row of corners above it once more, so bands are
 * not made smaller than 8 rows. */
static int take_band(progress *p, uint32_t *a, uint32_t *b)
{
    uint32_t left, size;
    pthread_mutex_lock(&p->lock);
    left = p->end_row - p->next_row;
    size = p->threads == 1 ? left : left / (2u * p->threads);
    if (size < 8)
        size = left < 8 ? left : 8;
    *a = p->next_row;
    *b = p->next_row + size;
    p->next_row = *b;
    pthread_mutex_unlock(&p->lock);
    return size > 0;
}

static int keep_row(void *context, uint32_t row, const uint8_t *rgb, uint32_t width)
{
    band_job *j = (band_job *)context;
    memcpy(j->pixels + (size_t)(row - j->first_row) * 3u * width, rgb, 3u * (size_t)width);
    progress_step(j->progress);
    return 0;
}

static void *render_bands(void *arg)
{
    band_job *j = (band_job *)arg;
    fxrt_row_output output;
    uint32_t a, b;
    output.sink = keep_row;
    output.context = j;
    while (j->status == FXRT_OK && take_band(j->progress, &a, &b)) {
        j->options.row_begin = a;
        j->options.row_end = b;
        j->first_row = a;
        j->pixels = j->image + (size_t)(a - j->image_row) * 3u * j->options.width;
        j->status = fxrt_render(j->scene, &j->options, j->workspace, j->workspace_size, &output, &j->stats);
    }
    return NULL;
}

uint64_t bands_thread_bytes(size_t workspace_size)
{
    return (uint64_t)workspace_size + sizeof(band_job) + sizeof(pthread_t);
}

int bands_alloc(bands *b, const char *program, const fxrt_render_options *options, uint32_t threads,
                size_t workspace_size)
{
    uint32_t rows = options->row_end - options->row_begin, t;
    b->threads = threads;
    b->workspace_size = workspace_size;
    b->pixels = malloc((size_t)rows * 3u * options->width);
    b->jobs = calloc((size_t)threads, sizeof *b->jobs);
    b->workers = calloc((size_t)threads, sizeof *b->workers);
    for (t = 0; b->jobs && t < threads; t++)
        if (!(b->jobs[t].workspace = malloc(workspace_size)))
            break;
    if (!b->pixels || !b->jobs || !b->workers || t < threads) {
        fprintf(stderr, "%s: out of memory for a %ux%u image\n", program, options->width, rows);
        return 1;
    }
    return 0;
}

int bands_render(bands *b, const char *program, const fxrt_scene *scene, const fxrt_render_options *options,
                 int show_progress, fxrt_stats *stats, double *seconds)
{
    progress prog;
    fxrt_status status = FXRT_OK;
    uint32_t t, started = 0;
    pthread_mutex_init(&prog.lock, NULL);
    prog.next_row = options->row_begin;
    prog.end_row = options->row_end;
    prog.threads = b->threads;
    prog.done = 0;
    prog.total = options->row_end - options->row_begin;
    prog.show = show_progress;
    prog.start = bands_clock();
    prog.drawn = prog.start;
    for (t = 0; t < b->threads; t++) {
        band_job *j = &b->jobs[t];
        j->scene = scene;
        j->options = *options;
        j->image = b->pixels;
        j->image_row = options->row_begin;
        j->workspace_size = b->workspace_size;
        j->status = FXRT_OK;
        j->progress = &prog;
        if (pthread_create(&b->workers[t], NULL, render_bands, j) != 0) {
            fprintf(stderr, "%s: cannot start thread %u\n", program, t);
            break;
        }
        started++;
    }
    if (started < b->threads) {
        /* the threads that run use the image and the scene: empty the queue so
         * that they stop after their band, and wait for them before returning */
        pthread_mutex_lock(&prog.lock);
        prog.next_row = prog.end_row;
        pthread_mutex_unlock(&prog.lock);
        for (t = 0; t < started; t++)
            pthread_join(b->workers[t], NULL);
        return 1;
    }
    memset(stats, 0, sizeof *stats);
    for (t = 0; t < b->threads; t++) {
        pthread_join(b->workers[t], NULL);
        if (b->jobs[t].status != FXRT_OK)
            status = b->jobs[t].status;
        fxrt_stats_add(stats, &b->jobs[t].stats);
    }
    if (status != FXRT_OK) {
        fprintf(stderr, "%s: render failed: %s\n", program, fxrt_status_text(status));
        return 1;
    }
    *seconds = bands_clock() - prog.start;
    return 0;
}

void bands_free(bands *b)
{
    uint32_t t;
    free(b->pixels);
    for (t = 0; b->jobs && t < b->threads; t++)
        free(b->jobs[t].workspace);
    free(b->jobs);
    free(b->workers);
}
