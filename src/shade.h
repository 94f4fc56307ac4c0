/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* shade.h - the local lighting model and the optics of the ray tree (private). */
#ifndef FXRT_SHADE_H
#define FXRT_SHADE_H

#include "random.h"
#include "fxrt_trace.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The surface colour at a point: the material's colour, or its pattern. */
fx_vec3 fxrt__surface_color(const fxrt_material *m, fx_vec3 point);

/* What shading counts for statistics, and records: feelers in stats, their work
 * in counts, each feeler in tree (any may be NULL) as a child of record number
 * `parent`, whose weight is `weight`.  One pointer: with one more argument gcc
 * gives the callers of fxrt__shade_local dynamic stack frames. */
typedef struct fxrt__tally {
    fxrt_stats *stats;
    fxrt_counts *counts;
    fxrt_ray_tree *tree;
    uint32_t parent;
    fx_vec3 weight;
    uint32_t seed; /* the random numbers of the ray being shaded (area lights) */
} fxrt__tally;

/* The next record of the tree, or NULL when it is full; *number gets its number
 * either way (the tree's count of records so far). */
fxrt_ray_record *fxrt__ray_tree_add(fxrt_ray_tree *tree, uint32_t *number);

/* Emission + ambient + the sum over lights that the point sees of
 * (kd cos phi color + ks cos^shine theta) * light.  *n faces the viewer, *d is
 * the viewing ray's direction.  Shadow feelers go only where cos phi > 0.
 * shadow_cache (may be NULL) holds the last occluder of each of the first
 * FXRT_SHADOW_CACHE_LIGHTS lights. */
fx_vec3 fxrt__shade_local(const fxrt_scene *scene, const fxrt_hit *hit, const fx_vec3 *n,
                          const fx_vec3 *d, fxrt_occluder *shadow_cache, const fxrt__tally *tally);

/* n FXRT_SURFACE_OFFSET for a unit normal n (|n_i| <= 1 + a few ulps, as every
 * normal of the tracer is): how far a secondary ray starts off the surface.  In
 * the fixed build such a product cannot overflow, so it is fx_mul's rounding
 * without its saturation (a shift). */
FX_INLINE fx_vec3 fxrt__surface_offset(fx_vec3 n)
{
#if FXRT_NUMBER == FXRT_NUMBER_FIXED
    return fx_vec3_make((n.x * FXRT_SURFACE_OFFSET + 0x8000) >> 16,
                        (n.y * FXRT_SURFACE_OFFSET + 0x8000) >> 16,
                        (n.z * FXRT_SURFACE_OFFSET + 0x8000) >> 16);
#else
    return fx_vec3_scale(n, FXRT_SURFACE_OFFSET);
#endif
}

/* r = d - 2 (d.n) n */
fx_vec3 fxrt__reflect(fx_vec3 d, fx_vec3 n);
/* Snell: eta = n1 / n2, n faces the incoming ray.  Returns 0 on total internal
 * reflection; else stores the refracted direction and cos of the refracted angle. */
int fxrt__refract(const fx_vec3 *d, const fx_vec3 *n, fx_real eta, fx_vec3 *t, fx_real *cos_t);
/* The reflected fraction of light at an interface, by enum fxrt_fresnel (not
 * compiled with FXRT_EXACT_FRESNEL and FXRT_SCHLICK_FRESNEL both 0). */
fx_real fxrt__fresnel(int mode, fx_real cos_i, fx_real cos_t, fx_real eta);

/* A direction of the Phong lobe cos^gloss around the unit mirror direction,
 * picked by the two 16-bit halves of `bits`, on the side of the surface n faces
 * (a direction below it is mirrored in the surface).  Not compiled with
 * FXRT_GLOSS 0. */
fx_vec3 fxrt__glossy(fx_vec3 mirror, fx_vec3 n, fx_real gloss, uint32_t bits);

/* Dispersion (dispersion.c): the red, green and blue share of band 1..FXRT_BANDS,
 * and the index of refraction there of a glass of index ior at the d line and
 * Abbe number abbe. */
fx_vec3 fxrt__band_share(uint32_t band);
fx_real fxrt__band_ior(fx_real ior, fx_real abbe, uint32_t band);

#ifdef __cplusplus
}
#endif

#endif
