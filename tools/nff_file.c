/* nff_file.c - an NFF file read into heap arrays, for the desktop programs. */
#define _POSIX_C_SOURCE 200809L
#include "nff_file.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double seconds_now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + (double)t.tv_nsec * 1e-9;
}

/* The whole file in memory, or NULL with a message. */
static char *read_file(const char *program, const char *path, size_t *size)
{
    FILE *f = fopen(path, "rb");
    char *text = NULL, *bigger;
    size_t cap = 0, got;
    *size = 0;
    if (!f) {
        fprintf(stderr, "%s: cannot open %s: %s\n", program, path, strerror(errno));
        return NULL;
    }
    do {
        if (*size == cap) {
            bigger = realloc(text, cap = cap ? 2 * cap : 65536);
            if (!bigger) {
                fprintf(stderr, "%s: out of memory reading %s\n", program, path);
                free(text);
                fclose(f);
                return NULL;
            }
            text = bigger;
        }
        got = fread(text + *size, 1, cap - *size, f);
        *size += got;
    } while (got > 0);
    if (ferror(f)) {
        fprintf(stderr, "%s: cannot read %s: %s\n", program, path, strerror(errno));
        free(text);
        fclose(f);
        return NULL;
    }
    fclose(f);
    return text;
}

/* Room for c entries of every array (one more, so that none is empty). */
static int allocate(fxrt_nff_arrays *a, const fxrt_nff_counts *c)
{
    a->materials = malloc((c->materials + 1) * sizeof *a->materials);
    a->spheres = malloc((c->spheres + 1) * sizeof *a->spheres);
    a->polygons = malloc((c->polygons + 1) * sizeof *a->polygons);
    a->vertices = malloc((c->vertices + 1) * sizeof *a->vertices);
    a->patches = malloc((c->patches + 1) * sizeof *a->patches);
    a->cones = malloc((c->cones + 1) * sizeof *a->cones);
    a->lights = malloc((c->lights + 1) * sizeof *a->lights);
    a->polygon_fits = malloc((c->polygons + 1) * sizeof *a->polygon_fits);
    a->patch_fits = malloc((c->patches + 1) * sizeof *a->patch_fits);
    a->cone_fits = malloc((c->cones + 1) * sizeof *a->cone_fits);
    a->capacity = *c;
    return a->materials && a->spheres && a->polygons && a->vertices && a->patches && a->cones &&
           a->lights && a->polygon_fits && a->patch_fits && a->cone_fits;
}

void nff_file_free(nff_file_arrays *arrays)
{
    fxrt_nff_arrays *a = &arrays->arrays;
    free(a->materials);
    free(a->spheres);
    free(a->polygons);
    free(a->vertices);
    free(a->patches);
    free(a->cones);
    free(a->lights);
    free(a->polygon_fits);
    free(a->patch_fits);
    free(a->cone_fits);
    memset(a, 0, sizeof *a);
}

int nff_file_load(const char *program, const char *path, const fxrt_nff_options *options,
                  nff_file_arrays *arrays, fxrt_scene *scene, fxrt_nff_info *info)
{
    size_t size;
    char *text = read_file(program, path, &size);
    fxrt_status status;
    double start;

    memset(arrays, 0, sizeof *arrays);
    if (!text)
        return 1;
    arrays->bytes = size;
    start = seconds_now();
    status = fxrt_nff_load_buffer(text, size, options, &arrays->arrays, scene, info);
    if (status == FXRT_ERR_CAPACITY || status == FXRT_OK) {
        fxrt_nff_counts needed = info->needed;
        if (!allocate(&arrays->arrays, &needed)) {
            fprintf(stderr, "%s: out of memory for the scene of %s\n", program, path);
            nff_file_free(arrays);
            free(text);
            return 1;
        }
        status = fxrt_nff_load_buffer(text, size, options, &arrays->arrays, scene, info);
    }
    arrays->seconds = seconds_now() - start;
    free(text);
    if (status != FXRT_OK) {
        if (info->error.line)
            fprintf(stderr, "%s:%u:%u: %s: %s\n", path, info->error.line, info->error.column,
                    fxrt_nff_error_name(info->error.code), info->error.message);
        else
            fprintf(stderr, "%s: %s: %s\n", path, fxrt_nff_error_name(info->error.code),
                    info->error.message);
        nff_file_free(arrays);
        return 1;
    }
    if (info->dropped)
        fprintf(stderr, "%s: %s: left out %u polygon%s without area (--strict makes this an error)\n",
                program, path, info->dropped, info->dropped == 1 ? "" : "s");
    return 0;
}

void nff_file_render_options(const fxrt_nff_info *info, int spd, fxrt_render_options *options)
{
    fxrt_render_defaults(options);
    options->width = info->width ? info->width : 512;
    options->height = info->height ? info->height : 512;
    if (spd) { /* NFF.md: the SPD test procedure */
        options->width = options->height = 512;
        options->sampling = FXRT_SAMPLING_CORNERS;
        options->trace.depth = 5;
        options->trace.min_weight = 0;
    }
}
