/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* intersect_polygon.c - where a ray meets a polygon or a patch, and the plane
 * that holds one (fxrt_fit_polygon). */
#include "intersect_internal.h"
#include "scene_read.h"

#if FXRT_POLYGONS || FXRT_PATCHES
static fx_real axis_of(fx_vec3 v, unsigned axis)
{
    return axis == 0 ? v.x : axis == 1 ? v.y : v.z;
}

/* The supporting plane of a polygon or patch, as a plane.  (Through the public
 * routine: a static helper gets split into scalars by the compiler, and its
 * callers' frames become dynamic.) */
static int fit_distance(const fxrt_plane_fit *fit, int two_sided, const fxrt_ray *ray, fx_real *t)
{
    fxrt_plane plane;
    plane.normal = fit->normal;
    plane.offset = fit->offset;
    plane.material = 0;
    return fxrt_hit_plane(&plane, two_sided, ray, t);
}

/* ---- polygons and patches ------------------------------------------------ */

/* (b - a) x (p - a) in 2D, for the two kept axes of the points a, b and p: which
 * side of the edge a->b the point p lies on.  Exact in the fixed build. */
static fxrt__wide edge_side(fx_real au, fx_real av, fx_real bu, fx_real bv, fx_real pu, fx_real pv)
{
#if FXRT_NUMBER == FXRT_NUMBER_FIXED
    /* Differences that fit 32 bits (everything within FXRT_COORD_LIMIT) take two
     * 32x32 products, whose difference cannot overflow 64 bits.  Beyond that the
     * differences (up to 2^32) are quartered first: the products are then below
     * 2^60, and the side is right but where it is nearly zero. */
    fx_real du, dv, eu, ev;
    if (fxrt__difference(bu, au, &du) && fxrt__difference(pv, av, &dv) && fxrt__difference(bv, av, &ev) &&
        fxrt__difference(pu, au, &eu))
        return fx__mul_s64(du, dv) - fx__mul_s64(ev, eu);
    return (((int64_t)bu - au) / 4) * (((int64_t)pv - av) / 4) -
           (((int64_t)bv - av) / 4) * (((int64_t)pu - au) / 4);
#else
    return (bu - au) * (pv - av) - (bv - av) * (pu - au);
#endif
}

/* edge_side of three points, given as vectors and the two kept axes */
#define EDGE_SIDE(a, b, p, u, v)                                                                   \
    edge_side(axis_of(a, u), axis_of(a, v), axis_of(b, u), axis_of(b, v), axis_of(p, u), axis_of(p, v))

#endif

#if FXRT_POLYGONS
/* The crossing test: a ray from p along +u crosses the edges an odd number of
 * times exactly when p is inside; works for concave polygons. */
static int inside_polygon(const fx_vec3 *vertices, uint32_t count, unsigned axis, const fx_vec3 *point)
{
    fx_vec3 p = *point;
    unsigned u = (axis + 1) % 3, v = (axis + 2) % 3;
    fx_real pv = axis_of(p, v);
    int inside = 0;
    uint32_t i, j;
    for (i = 0, j = count - 1; i < count; j = i++) {
        fx_vec3 a, b; /* (the vertices may be in flash: scene_read.h) */
        FXRT_SCENE_READ(a, &vertices[j]);
        FXRT_SCENE_READ(b, &vertices[i]);
        if ((axis_of(a, v) > pv) != (axis_of(b, v) > pv)) {
            /* the edge straddles the line; p is left of the crossing point when
             * the edge side test agrees with the edge's direction in v */
            fxrt__wide side = EDGE_SIDE(a, b, p, u, v);
            if ((axis_of(b, v) > axis_of(a, v)) ? side > 0 : side < 0)
                inside = !inside;
        }
    }
    return inside;
}

int fxrt_hit_polygon(const fx_vec3 *vertices, uint32_t count, const fxrt_plane_fit *fit,
                     int two_sided, const fxrt_ray *ray, fx_real *t)
{
    fx_real d = *t;
    if (!fit->valid || !fit_distance(fit, two_sided, ray, &d))
        return 0;
    {
        fx_vec3 p = fxrt_ray_at(ray, d);
        if (!inside_polygon(vertices, count, fit->axis, &p))
            return 0;
    }
    *t = d;
    return 1;
}

#else
/* left out (fxrt_intersect.h): no hit */
int fxrt_hit_polygon(const fx_vec3 *vertices, uint32_t count, const fxrt_plane_fit *fit,
                     int two_sided, const fxrt_ray *ray, fx_real *t)
{
    (void)vertices;
    (void)count;
    (void)fit;
    (void)two_sided;
    (void)ray;
    (void)t;
    return 0;
}
#endif

#if FXRT_PATCHES
/* num / den for two fxrt__wide values, as a fraction of the number type. */
static fx_real wide_ratio(fxrt__wide num, fxrt__wide den)
{
#if FXRT_NUMBER == FXRT_NUMBER_FIXED
    while (den > INT32_MAX || den < -INT32_MAX || num > INT32_MAX || num < -INT32_MAX) {
        num /= 2; /* both shrink together: the ratio keeps ~30 bits */
        den /= 2;
    }
    return fx_div((fx_real)num, (fx_real)den);
#else
    return den != 0 ? num / den : 0;
#endif
}

int fxrt_hit_patch(const fxrt_patch *patch, const fxrt_plane_fit *fit, int two_sided,
                   const fxrt_ray *ray, fx_real *t, fx_vec3 *normal)
{
    unsigned u, v;
    fx_vec3 p;
    fx_real d = *t;
    fxrt__wide e0, e1, e2, area;
    if (!fit->valid || !fit_distance(fit, two_sided, ray, &d))
        return 0;
    p = fxrt_ray_at(ray, d);
    u = (fit->axis + 1u) % 3u;
    v = (fit->axis + 2u) % 3u;
    /* edge functions: all of one sign inside; they are also the barycentric
     * weights of the opposite vertices, times the area */
    e0 = EDGE_SIDE(patch->vertex[1], patch->vertex[2], p, u, v);
    e1 = EDGE_SIDE(patch->vertex[2], patch->vertex[0], p, u, v);
    e2 = EDGE_SIDE(patch->vertex[0], patch->vertex[1], p, u, v);
    if (!((e0 >= 0 && e1 >= 0 && e2 >= 0) || (e0 <= 0 && e1 <= 0 && e2 <= 0)))
        return 0;
    area = e0 + e1 + e2;
    if (area == 0)
        return 0;
    *normal = fx_vec3_normalize(fx_vec3_add(
        fx_vec3_add(fx_vec3_scale(patch->normal[0], wide_ratio(e0, area)),
                    fx_vec3_scale(patch->normal[1], wide_ratio(e1, area))),
        fx_vec3_scale(patch->normal[2], wide_ratio(e2, area))));
    if (fx_vec3_dot(*normal, fit->normal) < 0) /* vertex normals against the winding */
        *normal = fx_vec3_neg(*normal);
    *t = d;
    return 1;
}

#else
/* left out (fxrt_intersect.h): no hit */
int fxrt_hit_patch(const fxrt_patch *patch, const fxrt_plane_fit *fit, int two_sided,
                   const fxrt_ray *ray, fx_real *t, fx_vec3 *normal)
{
    (void)patch;
    (void)fit;
    (void)two_sided;
    (void)ray;
    (void)t;
    (void)normal;
    return 0;
}
#endif

#if FXRT_POLYGONS || FXRT_PATCHES
int fxrt_fit_polygon(const fx_vec3 *vertices, uint32_t count, fxrt_plane_fit *fit)
{
    /* Newell's normal, robust for concave polygons: n = sum (v_i - v_j) x (v_i + v_j)
     * componentwise, taken relative to the first vertex for precision. */
    fxrt__wide n[3] = {0, 0, 0};
    fx_vec3 unit;
    uint32_t i, j;
    fit->valid = 0;
    if (count < 3)
        return 0;
#if FXRT_NUMBER == FXRT_NUMBER_FIXED
    {
        /* relative coordinates, shifted so that the sums of products fit 64 bits */
        int64_t extent = 0;
        unsigned shift = 0;
        for (i = 0; i < count; i++) {
            int64_t dx = (int64_t)vertices[i].x - vertices[0].x, dy = (int64_t)vertices[i].y - vertices[0].y,
                    dz = (int64_t)vertices[i].z - vertices[0].z;
            extent |= (dx < 0 ? -dx : dx) | (dy < 0 ? -dy : dy) | (dz < 0 ? -dz : dz);
        }
        while ((extent >> shift) >= ((int64_t)1 << 22))
            shift++;
        for (i = 0, j = count - 1; i < count; j = i++) {
            int64_t xi = ((int64_t)vertices[i].x - vertices[0].x) >> shift;
            int64_t yi = ((int64_t)vertices[i].y - vertices[0].y) >> shift;
            int64_t zi = ((int64_t)vertices[i].z - vertices[0].z) >> shift;
            int64_t xj = ((int64_t)vertices[j].x - vertices[0].x) >> shift;
            int64_t yj = ((int64_t)vertices[j].y - vertices[0].y) >> shift;
            int64_t zj = ((int64_t)vertices[j].z - vertices[0].z) >> shift;
            n[0] += (yj - yi) * (zj + zi);
            n[1] += (zj - zi) * (xj + xi);
            n[2] += (xj - xi) * (yj + yi);
        }
        /* bring the components into 32 bits, keeping their ratios */
        while (n[0] > INT32_MAX / 2 || n[0] < -INT32_MAX / 2 || n[1] > INT32_MAX / 2 ||
               n[1] < -INT32_MAX / 2 || n[2] > INT32_MAX / 2 || n[2] < -INT32_MAX / 2) {
            n[0] /= 2;
            n[1] /= 2;
            n[2] /= 2;
        }
        unit = fx_vec3_make((fx_real)n[0], (fx_real)n[1], (fx_real)n[2]);
    }
#else
    for (i = 0, j = count - 1; i < count; j = i++) {
        fx_vec3 a = fx_vec3_sub(vertices[j], vertices[0]), b = fx_vec3_sub(vertices[i], vertices[0]);
        n[0] += (a.y - b.y) * (a.z + b.z);
        n[1] += (a.z - b.z) * (a.x + b.x);
        n[2] += (a.x - b.x) * (a.y + b.y);
    }
    unit = fx_vec3_make(n[0], n[1], n[2]);
#endif
    if (unit.x == 0 && unit.y == 0 && unit.z == 0)
        return 0; /* collinear or coincident vertices */
    unit = fx_vec3_normalize(unit);
    fit->normal = unit;
    fit->offset = fx_vec3_dot(unit, vertices[0]);
    {
        fx_real ax = fx_abs(unit.x), ay = fx_abs(unit.y), az = fx_abs(unit.z);
        fit->axis = (uint8_t)(ax >= ay && ax >= az ? 0 : ay >= az ? 1 : 2);
    }
    fit->valid = 1;
    return 1;
}
#else
/* left out (fxrt_intersect.h): marked invalid */
int fxrt_fit_polygon(const fx_vec3 *vertices, uint32_t count, fxrt_plane_fit *fit)
{
    (void)vertices;
    (void)count;
    fit->valid = 0;
    return 0;
}
#endif
