/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* primitive.h - one intersection test of a primitive given by kind and index,
 * shared by the brute-force search and the shadow cache (scene.c) and the BVH's
 * leaves (bvh_traverse.c); inline, since it is the innermost call of both (private). */
#ifndef FXRT_PRIMITIVE_H
#define FXRT_PRIMITIVE_H

#include "fxrt_intersect.h"
#include "fxrt_scene.h"

/* Transparent and two-sided materials are hit from both sides. */
FX_INLINE int fxrt__two_sided(const fxrt_scene *scene, uint16_t material)
{
    const fxrt_material *m = &scene->materials[material];
    return m->two_sided || m->transmit > 0;
}

/* Primitive `i` of `kind` along the ray, ray->t_min < t < *t (lowers *t on a
 * hit; 0 for an index out of range and a kind the build leaves out).  Shadow feelers (shadow != 0) see every
 * surface from both sides; otherwise a one-sided opaque surface is hit from the
 * front only.  *patch_normal gets a patch's interpolated normal. */
FX_INLINE int fxrt__hit_primitive(const fxrt_scene *scene, uint32_t kind, uint32_t i, int shadow,
                                  const fxrt_ray *ray, fx_real *t, fx_vec3 *patch_normal)
{
    switch (kind) {
    case FXRT_KIND_SPHERE:
        if (!FXRT_SPHERES || i >= scene->sphere_count)
            return 0;
        return fxrt_hit_sphere(&scene->spheres[i],
                               shadow || fxrt__two_sided(scene, scene->spheres[i].material), ray, t);
    case FXRT_KIND_PLANE:
        if (!FXRT_PLANES || i >= scene->plane_count)
            return 0;
        return fxrt_hit_plane(&scene->planes[i],
                              shadow || fxrt__two_sided(scene, scene->planes[i].material), ray, t);
    case FXRT_KIND_POLYGON: {
        const fxrt_polygon *p;
        if (!FXRT_POLYGONS || i >= scene->polygon_count)
            return 0;
        p = &scene->polygons[i];
        return fxrt_hit_polygon(scene->vertices + p->first, p->count, &scene->polygon_fits[i],
                                shadow || fxrt__two_sided(scene, p->material), ray, t);
    }
    case FXRT_KIND_PATCH:
        if (!FXRT_PATCHES || i >= scene->patch_count)
            return 0;
        return fxrt_hit_patch(&scene->patches[i], &scene->patch_fits[i],
                              shadow || fxrt__two_sided(scene, scene->patches[i].material), ray, t,
                              patch_normal);
    case FXRT_KIND_CONE:
        if (!FXRT_CONES || i >= scene->cone_count)
            return 0;
        return fxrt_hit_cone(&scene->cones[i], &scene->cone_fits[i],
                             shadow || fxrt__two_sided(scene, scene->cones[i].material), ray, t);
    default:
        return 0;
    }
}

/* The occluder that names primitive `index` of `kind` (fxrt_scene.h), and back:
 * (kind + 1) << 28 | index; FXRT_NO_OCCLUDER for an index of 2^28 or more. */
FX_INLINE fxrt_occluder fxrt__occluder(uint32_t kind, uint32_t index)
{
    return index < ((uint32_t)1 << 28) ? (kind + 1u) << 28 | index : FXRT_NO_OCCLUDER;
}
FX_INLINE uint32_t fxrt__occluder_kind(fxrt_occluder o) { return (o >> 28) - 1u; }
FX_INLINE uint32_t fxrt__occluder_index(fxrt_occluder o) { return o & 0x0FFFFFFFu; }

#endif /* FXRT_PRIMITIVE_H */
