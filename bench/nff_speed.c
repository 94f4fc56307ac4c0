/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* nff_speed.c - the NFF reader's speed on the desktop: each file is read into
 * memory, loaded once to learn what it needs, then loaded repeatedly (both
 * passes of the auto scale, and the fits) for at least a second; the fastest
 * load counts (the machine may be busy with other work).
 * Usage: nff-speed FILE.nff...   (make bench-nff runs it on the SPD files) */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "fxrt_nff.h"

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + (double)t.tv_nsec * 1e-9;
}

#define ROOM(n, type) ((type *)malloc(((size_t)(n) + 1) * sizeof(type)))

int main(int argc, char **argv)
{
    int a;
    double total_bytes = 0, total_seconds = 0;
    for (a = 1; a < argc; a++) {
        FILE *f = fopen(argv[a], "rb");
        char *text;
        long size;
        fxrt_nff_arrays arrays;
        fxrt_nff_counts c;
        fxrt_nff_info info;
        fxrt_nff_options options;
        fxrt_scene scene;
        double start, seconds = 1e30;
        if (!f || fseek(f, 0, SEEK_END) != 0 || (size = ftell(f)) < 0) {
            fprintf(stderr, "nff-speed: cannot read %s\n", argv[a]);
            return 1;
        }
        rewind(f);
        text = malloc((size_t)size + 1);
        if (!text || fread(text, 1, (size_t)size, f) != (size_t)size) {
            fprintf(stderr, "nff-speed: cannot read %s\n", argv[a]);
            return 1;
        }
        fclose(f);
        fxrt_nff_defaults(&options);
        options.drop_degenerate = 1;
        memset(&arrays, 0, sizeof arrays);
        fxrt_nff_load_buffer(text, (size_t)size, &options, &arrays, &scene, &info);
        c = info.needed;
        arrays.materials = ROOM(c.materials, fxrt_material);
        arrays.spheres = ROOM(c.spheres, fxrt_sphere);
        arrays.polygons = ROOM(c.polygons, fxrt_polygon);
        arrays.vertices = ROOM(c.vertices, fx_vec3);
        arrays.patches = ROOM(c.patches, fxrt_patch);
        arrays.cones = ROOM(c.cones, fxrt_cone);
        arrays.lights = ROOM(c.lights, fxrt_light);
        arrays.polygon_fits = ROOM(c.polygons, fxrt_plane_fit);
        arrays.patch_fits = ROOM(c.patches, fxrt_plane_fit);
        arrays.cone_fits = ROOM(c.cones, fxrt_cone_fit);
        arrays.capacity = c;
        start = now();
        do {
            double t = now();
            if (fxrt_nff_load_buffer(text, (size_t)size, &options, &arrays, &scene, &info) != FXRT_OK) {
                fprintf(stderr, "%s:%u:%u: %s\n", argv[a], info.error.line, info.error.column, info.error.message);
                return 1;
            }
            t = now() - t;
            if (t < seconds)
                seconds = t;
        } while (now() - start < 1.0);
        printf("%-40s %9ld bytes %6u lines  %8.2f ms  %6.1f MB/s\n", argv[a], size, info.lines, seconds * 1e3,
               (double)size / 1e6 / seconds);
        total_bytes += (double)size;
        total_seconds += seconds;
        free(text);
    }
    if (argc > 2)
        printf("%-40s %9.0f bytes                %8.2f ms  %6.1f MB/s\n", "all", total_bytes, total_seconds * 1e3,
               total_bytes / 1e6 / total_seconds);
    return 0;
}
