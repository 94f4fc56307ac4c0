/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* fxrt_builtin.h - the built-in scenes: const tables (in flash on a board), each
 * with the render settings it is meant to be seen with.
 *
 * A part of its own (scenes/), built on the library's API as any scene of a
 * program is; fxrt.h does not include this header, a program that uses the
 * scenes does. */
#ifndef FXRT_BUILTIN_H
#define FXRT_BUILTIN_H

#include "fxrt_render.h"
#include "fxrt_scene.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Room for the derived data of any built-in scene (polygons, patches, cones). */
#define FXRT_BUILTIN_MAX_FITS 16

typedef struct fxrt_builtin {
    const char *name;
    const char *description;
    const fxrt_scene *scene; /* without its fits (copy it, then fxrt_scene_prepare), or
                              * with them (prepared: the tables of tools/nff2c) */
    uint32_t width, height;  /* the size it is meant to be seen at */
    uint8_t depth;
    uint8_t sampling;        /* enum fxrt_sampling */
    fx_real sample_offset;
    fx_real min_weight;
    uint8_t prepared;        /* 1: the scene comes with its fits, checked when they were made */
    uint8_t grid;            /* rays per side for FXRT_SAMPLING_GRID */
    uint8_t spd;             /* 1: the SPD test procedure's ray tree (fxrt_trace_options.spd) */
} fxrt_builtin;

/* The built-in scene of that name, or NULL. */
const fxrt_builtin *fxrt_builtin_find(const char *name);
/* The i-th built-in scene (0 is the default, `whitted`), or NULL past the last. */
const fxrt_builtin *fxrt_builtin_at(uint32_t i);

/* Copies the scene, prepares (and so checks) it into `fits` (each array
 * FXRT_BUILTIN_MAX_FITS long; not used, and may be NULL, for a prepared scene)
 * and sets *options to the scene's own render settings.  FXRT_ERR_CAPACITY
 * when the scene has more polygons, patches or cones than FXRT_BUILTIN_MAX_FITS
 * (builtin->scene's counts say how many), before anything is written. */
fxrt_status fxrt_builtin_load(const fxrt_builtin *builtin, fxrt_scene *scene,
                              const fxrt_scene_fits *fits, fxrt_render_options *options);

extern const fxrt_builtin fxrt_builtin_whitted;
extern const fxrt_builtin fxrt_builtin_card;
extern const fxrt_builtin fxrt_builtin_gallery;
extern const fxrt_builtin fxrt_builtin_soft;
extern const fxrt_builtin fxrt_builtin_prism;
extern const fxrt_builtin fxrt_builtin_tiny;

#ifdef __cplusplus
}
#endif

#endif /* FXRT_BUILTIN_H */
