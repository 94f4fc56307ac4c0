/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* bvh_internal.h - the BVH's traversal (bvh_traverse.c), which fxrt_scene_hit and
 * fxrt_scene_blocked (scene.c) call for a scene with a tree, and what its build
 * (bvh_build.c) takes from bvh_copies.c (private). */
#ifndef FXRT_BVH_INTERNAL_H
#define FXRT_BVH_INTERNAL_H

#include "fxrt_bvh.h"
#include "fxrt_intersect.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The nearest bounded primitive along the ray that beats the hit already in the
 * query (when found != 0) - nearer, or as near and earlier in the brute-force
 * order.  Returns whether it changed. */
typedef struct fxrt__bvh_query {
    fx_real t;            /* the nearest hit so far, or t_max */
    uint32_t index;       /* of the nearest hit so far */
    uint8_t kind;
    uint8_t found;
    fx_vec3 patch_normal; /* of a patch hit */
    fxrt_counts *counts;  /* NULL, or what to add the work to */
} fxrt__bvh_query;
int fxrt__bvh_nearest(const fxrt_scene *scene, const fxrt_ray *ray, fxrt__bvh_query *query);
/* Whether a bounded primitive other than sphere skip_sphere lies along the ray
 * with ray->t_min < t < t_max; *found gets the first one found. */
int fxrt__bvh_blocked(const fxrt_scene *scene, const fxrt_ray *ray, fx_real t_max,
                      int32_t skip_sphere, fxrt_occluder *found, fxrt_counts *counts);

FX_INLINE void fxrt__bvh_swap_refs(fxrt_bvh_ref *a, fxrt_bvh_ref *b)
{
    fxrt_bvh_ref t = *a;
    *a = *b;
    *b = t;
}
/* Of refs r[0, count), whose boxes are all alike, moves to the front the ones a
 * ray can tell apart (of each set of copies the lowest index, and of spheres the
 * second too), the rest to the back; returns how many are kept (bvh_copies.c). */
uint32_t fxrt__bvh_keep_distinct(const fxrt_scene *scene, fxrt_bvh_ref *r, uint32_t count);

#ifdef __cplusplus
}
#endif

#endif /* FXRT_BVH_INTERNAL_H */
