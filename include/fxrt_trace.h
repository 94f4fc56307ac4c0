/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* fxrt_trace.h - the colour seen along one eye ray: the whole Whitted ray tree
 * (reflection, refraction, shadows; distribution effects), traced as a loop over
 * an explicit stack of pending rays, and what it counts.
 */
#ifndef FXRT_TRACE_H
#define FXRT_TRACE_H

#include "fxrt_intersect.h"
#include "fxrt_ray_tree.h"
#include "fxrt_scene.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The distance a secondary ray starts off its surface, along the normal.  The
 * geometry tests bound the distance of a fixed-point hit point from the true
 * surface (a few ulps, in every direction of approach); this is a safe multiple
 * of that bound, and the same in every number type so their images compare. */
#define FXRT_SURFACE_OFFSET FX_CONST(16.0 / 65536.0)

/* Room for pending rays in fxrt_trace's explicit stack: one more than it can
 * hold at most (the bound is proved in trace.c), FXRT_MAX_DEPTH without
 * dispersion, FXRT_BANDS - 1 more with it. */
#if FXRT_DISPERSION
#define FXRT_TRACE_STACK (FXRT_MAX_DEPTH + FXRT_BANDS)
#else
#define FXRT_TRACE_STACK (FXRT_MAX_DEPTH + 1)
#endif

typedef struct fxrt_stats {
    uint64_t primary_rays, primary_hits;
    uint64_t shadow_rays, shadow_hits; /* hits: feelers stopped by an occluder */
    uint64_t reflected_rays, refracted_rays, secondary_hits;
    uint64_t tests[5]; /* intersection tests, per enum fxrt_kind */
    uint64_t box_tests, node_visits; /* of the BVH (fxrt_counts) */
    uint32_t deepest_stack; /* the most rays the trace stack held at once (at most
                             * FXRT_TRACE_STACK) */
} fxrt_stats;

/* Adds the counts of *part to *total (each modulo 2^64); deepest_stack becomes
 * the larger of the two: the statistics of a render done in parts (bands,
 * threads) as one.  With FXRT_STATS 0 (fxrt_options.h), which counts nothing,
 * it leaves *total as it is. */
void fxrt_stats_add(fxrt_stats *total, const fxrt_stats *part);

typedef struct fxrt_trace_options {
    uint32_t depth;     /* the deepest level of the tree, the eye ray being 1 */
    fx_real min_weight; /* rays that would carry less are not traced; 0: all that
                         * carry any light */
    uint32_t seed;      /* the eye ray's random numbers (area lights, gloss): any
                         * value; fxrt_render sets it for each eye ray from its pixel
                         * and sample (fxrt_sample_seed) */
    uint8_t spd;        /* 0: a ray is traced when it carries light (min_weight).
                         * 1: the tree of the SPD's test procedure, whose rays its
                         * statistics count: below the depth limit, every hit on a
                         * reflective or transmitting surface spawns a mirror ray,
                         * also on total internal reflection, and on a transmitting
                         * one a refracted ray unless the light is totally
                         * reflected, whatever their weights (min_weight is not
                         * looked at).  With min_weight 0 the colour is the same,
                         * as the rays added carry nothing (in the float and double
                         * builds up to rounding: the bands of a dispersive split
                         * may be added in another order). */
} fxrt_trace_options;

/* The shadow cache (fxrt_scene_blocked) the tracer keeps from one eye ray to the
 * next: the last occluder of each of the first FXRT_SHADOW_CACHE_LIGHTS lights at
 * each of the first FXRT_SHADOW_CACHE_LEVELS levels of the ray tree (a mirror's
 * feelers start elsewhere than the eye ray's).  Fixed sizes, not options, so
 * that library and program agree on the type.  Lights and levels beyond them
 * are traced without a cache entry (tested in full each time), which is why
 * they need none.  It changes no result, only the time: zero it (all
 * FXRT_NO_OCCLUDER) before the first ray. */
#define FXRT_SHADOW_CACHE_LIGHTS 8
#define FXRT_SHADOW_CACHE_LEVELS 4
typedef struct fxrt_shadow_cache {
    fxrt_occluder last[FXRT_SHADOW_CACHE_LEVELS][FXRT_SHADOW_CACHE_LIGHTS];
} fxrt_shadow_cache;

/* The colour seen along an eye ray: the whole Whitted ray tree, traced as a loop
 * over an explicit stack of pending rays.  cache, stats and tree may be NULL;
 * with a tree, every ray of it is recorded there (fxrt_ray_record).  The stack
 * has room for FXRT_MAX_DEPTH levels: a deeper options->depth is traced as
 * FXRT_MAX_DEPTH (fxrt_render refuses it), and depth 0 as 1, the eye ray. */
fx_vec3 fxrt_trace(const fxrt_scene *scene, const fxrt_ray *eye, const fxrt_trace_options *options,
                   fxrt_shadow_cache *cache, fxrt_stats *stats, fxrt_ray_tree *tree);

/* The seed of eye ray `sample` through pixel (x, y): what fxrt_render gives
 * fxrt_trace_options.seed, so that a caller of fxrt_trace can take the same
 * random numbers as the render. */
uint32_t fxrt_sample_seed(uint32_t x, uint32_t y, uint32_t sample);

#ifdef __cplusplus
}
#endif

#endif /* FXRT_TRACE_H */
