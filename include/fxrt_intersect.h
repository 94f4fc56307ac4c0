/* fxrt_intersect.h - ray-primitive intersection routines.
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
 */
#ifndef FXRT_INTERSECT_H
#define FXRT_INTERSECT_H

#include "fxrt_scene.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The range of coordinates the fixed build accepts (scenes are scaled into it). */
#define FXRT_COORD_LIMIT FX_CONST(16384.0)

typedef struct fxrt_ray {
    fx_vec3 origin;
    fx_vec3 direction; /* unit length */
    fx_real t_min;     /* hits at or before this distance do not count */
} fxrt_ray;

static inline fx_vec3 fxrt_ray_at(const fxrt_ray *ray, fx_real t)
{
    return fx_vec3_add(ray->origin, fx_vec3_scale(ray->direction, t));
}

int fxrt_hit_sphere(const fxrt_sphere *sphere, int two_sided, const fxrt_ray *ray, fx_real *t);
int fxrt_hit_plane(const fxrt_plane *plane, int two_sided, const fxrt_ray *ray, fx_real *t);
/* vertices: the polygon's `count` vertices; fit: its supporting plane */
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

#ifdef __cplusplus
}
#endif

#endif /* FXRT_INTERSECT_H */
