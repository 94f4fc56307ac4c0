/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* fxrt_intersect.h - a ray against one primitive, or against a prepared scene.
 *
 * Each fxrt_hit_* takes in *t the distance beyond which hits do not count; it
 * returns 1 and stores in *t the nearest distance t, ray->t_min < t < *t, at
 * which the ray meets the surface, or returns 0 and leaves *t alone.  (Six
 * arguments at most, everywhere in the library: a seventh would be passed on the
 * stack, and the caller's frame would become dynamic.)  A
 * one-sided surface (two_sided == 0) is seen only from its front, where its
 * normal faces the ray (for a sphere or cone, from outside).  Directions are of
 * unit length.  In the fixed build every coordinate must lie within
 * +-FXRT_COORD_LIMIT, so that differences and products of two of them fit.
 * fxrt_scene_hit and fxrt_scene_blocked ask the same of every primitive of a
 * prepared scene (through its BVH, when it has one: fxrt_bvh.h).
 * A build that leaves a kind out (FXRT_SPHERES, FXRT_PLANES, FXRT_POLYGONS,
 * FXRT_PATCHES, FXRT_CONES 0: fxrt_options.h) keeps its functions declared and
 * defined, doing nothing: its fxrt_hit_* returns 0 (no hit), its fxrt_fit_*
 * marks the fit invalid and returns 0, its normal is the zero vector.  (Its
 * scenes never get here: fxrt_scene_check refuses them.)  fxrt_hit_plane stays
 * while polygons or patches are in, which meet their planes with it.
 */
#ifndef FXRT_INTERSECT_H
#define FXRT_INTERSECT_H

#include "fxrt_ray.h"
#include "fxrt_scene.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The range of coordinates the fixed build accepts (scenes are scaled into it). */
#define FXRT_COORD_LIMIT FX_CONST(16384.0)

int fxrt_hit_sphere(const fxrt_sphere *sphere, int two_sided, const fxrt_ray *ray, fx_real *t);
int fxrt_hit_plane(const fxrt_plane *plane, int two_sided, const fxrt_ray *ray, fx_real *t);
/* vertices: the polygon's `count` vertices (with FXRT_SCENE_IN_FLASH 1 they
 * may be in program memory; every other argument of these functions is in
 * RAM); fit: its supporting plane */
int fxrt_hit_polygon(const fx_vec3 *vertices, uint32_t count, const fxrt_plane_fit *fit,
                     int two_sided, const fxrt_ray *ray, fx_real *t);
/* also stores the interpolated unit normal at the hit in *normal */
int fxrt_hit_patch(const fxrt_patch *patch, const fxrt_plane_fit *fit, int two_sided,
                   const fxrt_ray *ray, fx_real *t, fx_vec3 *normal);
int fxrt_hit_cone(const fxrt_cone *cone, const fxrt_cone_fit *fit, int two_sided,
                  const fxrt_ray *ray, fx_real *t);

/* Outward unit normals at a point on the surface. */
fx_vec3 fxrt_sphere_normal(const fxrt_sphere *sphere, fx_vec3 point);
fx_vec3 fxrt_cone_normal(const fxrt_cone *cone, const fxrt_cone_fit *fit, fx_vec3 point);

/* Derived data (what fxrt_scene_prepare stores): 1 when the primitive is valid. */
int fxrt_fit_polygon(const fx_vec3 *vertices, uint32_t count, fxrt_plane_fit *fit);
int fxrt_fit_cone(const fxrt_cone *cone, fxrt_cone_fit *fit);

/* ---- a ray against a prepared scene ---- */

typedef struct fxrt_hit {
    fx_real t;
    fx_vec3 point;
    fx_vec3 normal; /* unit, on the front (outward) side of the surface */
    uint32_t index; /* of the primitive in the array of its kind */
    uint16_t material;
    uint8_t kind;   /* enum fxrt_kind */
} fxrt_hit;

/* What the searches did, for statistics: intersection tests per enum fxrt_kind,
 * and in a BVH the boxes tested and the nodes visited (entered: their children's
 * boxes or their primitives tested). */
typedef struct fxrt_counts {
    uint32_t tests[5];
    uint32_t box_tests;
    uint32_t node_visits;
} fxrt_counts;

/* A primitive that blocked a shadow feeler: (kind + 1) << 28 | index, or
 * FXRT_NO_OCCLUDER.  Primitives of index 2^28 or more are not remembered. */
typedef uint32_t fxrt_occluder;
#define FXRT_NO_OCCLUDER 0u

/* The nearest hit along the ray with ray->t_min < t < t_max; 0 when there is
 * none.  `counts`, when not NULL, adds up the work done (in a build with
 * statistics: FXRT_STATS 0 counts nothing, here and in fxrt_scene_blocked). */
int fxrt_scene_hit(const fxrt_scene *scene, const fxrt_ray *ray, fx_real t_max,
                   fxrt_hit *hit, fxrt_counts *counts);
/* Whether anything lies along the ray with ray->t_min < t < t_max: stops at the
 * first occluder.  The sphere of index `skip_sphere` (or none, when negative) is
 * ignored.  `last` (may be NULL) is a shadow cache: the occluder it names is
 * tested first, and it is set to what blocks the ray, or to FXRT_NO_OCCLUDER when
 * nothing does.  Neighbouring feelers toward one light are mostly blocked by the
 * same object, so a shadowed run usually ends after one test, and a lit run
 * costs no extra test; the answer is the same with or without it. */
int fxrt_scene_blocked(const fxrt_scene *scene, const fxrt_ray *ray, fx_real t_max,
                       int32_t skip_sphere, fxrt_occluder *last, fxrt_counts *counts);

#ifdef __cplusplus
}
#endif

#endif /* FXRT_INTERSECT_H */
