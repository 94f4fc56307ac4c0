/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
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

/* The largest scene file read: the SPD generators' largest sizes make files of
 * tens of MB; a stream without end (/dev/zero) is refused instead of filling
 * the memory. */
#define MAX_FILE_BYTES ((size_t)256 << 20)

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
            if (cap >= MAX_FILE_BYTES) { /* /dev/zero, or a file no scene needs */
                fprintf(stderr, "%s: %s: %u MiB or more, larger than any scene file fxrt reads\n", program,
                        path, (unsigned)(MAX_FILE_BYTES >> 20));
                free(text);
                fclose(f);
                return NULL;
            }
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

/* count + 1 entries of size bytes (one more, so that none is empty), or NULL
 * when that many bytes do not fit a size_t: count + 1 in uint32_t would wrap
 * to 0 for a saturated count, and the product could wrap on a 32-bit host. */
static void *room_for(uint32_t count, size_t size)
{
    size_t n = (size_t)count + 1u;
    if (n == 0 || n > SIZE_MAX / size)
        return NULL;
    return malloc(n * size);
}

/* Room for c entries of every array. */
static int allocate(fxrt_nff_arrays *a, const fxrt_nff_counts *c)
{
    a->materials = room_for(c->materials, sizeof *a->materials);
    a->spheres = room_for(c->spheres, sizeof *a->spheres);
    a->polygons = room_for(c->polygons, sizeof *a->polygons);
    a->vertices = room_for(c->vertices, sizeof *a->vertices);
    a->patches = room_for(c->patches, sizeof *a->patches);
    a->cones = room_for(c->cones, sizeof *a->cones);
    a->lights = room_for(c->lights, sizeof *a->lights);
    a->polygon_fits = room_for(c->polygons, sizeof *a->polygon_fits);
    a->patch_fits = room_for(c->patches, sizeof *a->patch_fits);
    a->cone_fits = room_for(c->cones, sizeof *a->cone_fits);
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

/* " at the scale 2^K set by PATH:LINE:COLUMN" (or "given", or "the largest") */
static void print_scale(const char *path, const fxrt_nff_options *options, const fxrt_nff_info *info)
{
    fprintf(stderr, " at the scale 2^%d", (int)info->scale_log2);
    if (info->scale_line)
        fprintf(stderr, " set by %s:%u:%u", path, info->scale_line, info->scale_column);
    else
        fprintf(stderr, options->auto_scale ? " (the largest)" : " (given)");
}

/* The reader's warnings, PATH:LINE:COLUMN: warning: ..., the first few and a count. */
static void print_warnings(const char *path, const fxrt_nff_options *options, const fxrt_nff_info *info)
{
    uint32_t i, kept = info->warning_count < FXRT_NFF_WARNINGS ? info->warning_count : FXRT_NFF_WARNINGS;
    for (i = 0; i < kept; i++) {
        const fxrt_nff_warning *w = &info->warnings[i];
        const char *kind = w->kind < FXRT_KINDS ? fxrt_kind_name((uint8_t)w->kind) : "primitive";
        fprintf(stderr, "%s:%u:%u: warning: ", path, w->line, w->column);
        if (w->code == FXRT_NFF_WARNING_SMALL) {
            fprintf(stderr, "the %s is %u ulps across", kind, w->value);
            print_scale(path, options, info);
            fprintf(stderr, ", under %d: it renders blocky%s\n", FXRT_NFF_SMALL_ULPS,
                    options->small_is_error ? "" : " (--strict makes this an error)");
        } else if (w->kind == FXRT_KIND_PATCH) {
            fprintf(stderr, "%u triangle%s of this pp without area left out\n", w->value, w->value == 1 ? "" : "s");
        } else {
            fprintf(stderr, "a polygon without area left out\n");
        }
    }
    if (info->warning_count > kept)
        fprintf(stderr, "%s: warning: ... and %u more warning%s\n", path, info->warning_count - kept,
                info->warning_count - kept == 1 ? "" : "s");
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
        /* the class (the problem, or the status when it has none) once:
         * "unknown keyword 'sphere'", not "unknown keyword: unknown keyword
         * 'sphere'", when the message begins with it */
        const char *problem = fxrt_nff_problem_name(info->error.problem);
        const char *name = problem[0] ? problem : fxrt_status_text(info->error.status);
        const char *message = info->error.message;
        size_t n = strlen(name);
        int named = strncmp(message, name, n) == 0 && (message[n] == ' ' || message[n] == ':' || !message[n]);
        if (info->error.line)
            fprintf(stderr, "%s:%u:%u: ", path, info->error.line, info->error.column);
        else
            fprintf(stderr, "%s: ", path);
        fprintf(stderr, "%s%s%s\n", named ? "" : name, named ? "" : ": ", message);
        nff_file_free(arrays);
        return 1;
    }
    print_warnings(path, options, info);
    if (info->dropped) /* under --strict: triangles of a pp's fan that the rest of it covers */
        fprintf(stderr, "%s: %s: left out %u polygon%s without area%s\n", program, path, info->dropped,
                info->dropped == 1 ? "" : "s", options->drop_degenerate ? " (--strict makes this an error)" : "");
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
        options->trace.spd = 1;
    }
}

void nff_file_flags_init(nff_file_flags *flags)
{
    memset(flags, 0, sizeof *flags);
    flags->lighting = FXRT_NFF_LIGHTING_SPD;
}

int nff_file_flag(cli *c, nff_file_flags *flags)
{
    const char *value;
    char *end;
    long k;
    if (cli_flag(c, "--spd"))
        return flags->spd = 1;
    if (cli_flag(c, "--two-sided"))
        return flags->two_sided = 1;
    if (cli_flag(c, "--strict"))
        return flags->strict = 1;
    if ((value = cli_value(c, "--scale")) != NULL) {
        errno = 0;
        k = strtol(value, &end, 10);
        if (errno || end == value || *end || k < FXRT_NFF_SCALE_MIN || k > FXRT_NFF_SCALE_MAX)
            c->fail("--scale needs a whole number from %d to %d, not '%s'", FXRT_NFF_SCALE_MIN, FXRT_NFF_SCALE_MAX,
                    value);
        flags->scale = (int)k;
        flags->have_scale = 1;
        return 1;
    }
    if ((value = cli_value(c, "--lighting")) != NULL) {
        uint8_t lighting;
        if (fxrt_nff_lighting_from_name(value, &lighting) != FXRT_OK) {
            char names[64];
            cli_names(names, sizeof names, fxrt_nff_lighting_name, FXRT_NFF_LIGHTINGS);
            c->fail("--lighting is %s, not '%s'", names, value);
        }
        flags->lighting = lighting;
        return 1;
    }
    return 0;
}

int nff_file_flags_given(const nff_file_flags *flags)
{
    return flags->spd || flags->two_sided || flags->strict || flags->have_scale ||
           flags->lighting != FXRT_NFF_LIGHTING_SPD;
}

void nff_file_options(const nff_file_flags *flags, fxrt_nff_options *options)
{
    fxrt_nff_defaults(options);
    options->two_sided = (uint8_t)(!flags->spd || flags->two_sided);
    options->lighting = (uint8_t)flags->lighting;
    options->drop_degenerate = (uint8_t)!flags->strict;
    options->small_is_error = (uint8_t)flags->strict;
    if (flags->have_scale) {
        options->auto_scale = 0;
        options->scale_log2 = (int8_t)flags->scale;
    }
}

void nff_file_name(const char *path, char *name, size_t size)
{
    const char *base = strrchr(path, '/') ? strrchr(path, '/') + 1 : path;
    size_t n = strlen(base);
    if (n > 4 && strcmp(base + n - 4, ".nff") == 0)
        n -= 4;
    if (n >= size)
        n = size - 1;
    memcpy(name, base, n);
    name[n] = '\0';
}
