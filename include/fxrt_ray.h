/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* fxrt_ray.h - a ray: where it starts, where it goes, from what distance on
 * hits count. */
#ifndef FXRT_RAY_H
#define FXRT_RAY_H

#include "fxrt_real.h"
#include "fxrt_vec.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct fxrt_ray {
    fx_vec3 origin;
    fx_vec3 direction; /* unit length */
    fx_real t_min;     /* hits at or before this distance do not count */
} fxrt_ray;

/* The point at distance t along the ray. */
static inline fx_vec3 fxrt_ray_at(const fxrt_ray *ray, fx_real t)
{
    return fx_vec3_add(ray->origin, fx_vec3_scale(ray->direction, t));
}

#ifdef __cplusplus
}
#endif

#endif /* FXRT_RAY_H */
