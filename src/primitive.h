/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* primitive.h - one intersection test of a primitive given by kind and index,
 * shared by the brute-force search and the shadow cache (scene.c) and the BVH's
 * leaves (bvh_traverse.c); inline, since it is the innermost call of both (private). */
#ifndef FXRT_PRIMITIVE_H
#define FXRT_PRIMITIVE_H

#include "fxrt_intersect.h"
#include "fxrt_scene.h"
#include "scene_read.h"

/* Transparent and two-sided materials are hit from both sides. */
FX_INLINE int fxrt__two_sided(const fxrt_scene *scene, uint16_t material)
{
    FXRT_SCENE_ENTRY(fxrt_material, m, &scene->materials[material]);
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
    case FXRT_KIND_SPHERE: {
        if (!FXRT_SPHERES || i >= scene->sphere_count)
            return 0;
        FXRT_SCENE_ENTRY(fxrt_sphere, s, &scene->spheres[i]);
        return fxrt_hit_sphere(s, shadow || fxrt__two_sided(scene, s->material), ray, t);
    }
    case FXRT_KIND_PLANE: {
        if (!FXRT_PLANES || i >= scene->plane_count)
            return 0;
        FXRT_SCENE_ENTRY(fxrt_plane, p, &scene->planes[i]);
        return fxrt_hit_plane(p, shadow || fxrt__two_sided(scene, p->material), ray, t);
    }
    case FXRT_KIND_POLYGON: {
        if (!FXRT_POLYGONS || i >= scene->polygon_count)
            return 0;
        FXRT_SCENE_ENTRY(fxrt_polygon, p, &scene->polygons[i]);
        FXRT_SCENE_ENTRY(fxrt_plane_fit, fit, &scene->polygon_fits[i]);
        return fxrt_hit_polygon(scene->vertices + p->first, p->count, fit,
                                shadow || fxrt__two_sided(scene, p->material), ray, t);
    }
    case FXRT_KIND_PATCH: {
        if (!FXRT_PATCHES || i >= scene->patch_count)
            return 0;
        FXRT_SCENE_ENTRY(fxrt_patch, p, &scene->patches[i]);
        FXRT_SCENE_ENTRY(fxrt_plane_fit, fit, &scene->patch_fits[i]);
        return fxrt_hit_patch(p, fit, shadow || fxrt__two_sided(scene, p->material), ray, t,
                              patch_normal);
    }
    case FXRT_KIND_CONE: {
        if (!FXRT_CONES || i >= scene->cone_count)
            return 0;
        FXRT_SCENE_ENTRY(fxrt_cone, c, &scene->cones[i]);
        FXRT_SCENE_ENTRY(fxrt_cone_fit, fit, &scene->cone_fits[i]);
        return fxrt_hit_cone(c, fit, shadow || fxrt__two_sided(scene, c->material), ray, t);
    }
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
