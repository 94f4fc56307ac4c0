/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* test_intersection.c - a unit test of fxrt's sphere and polygon routines with
 * plain assert(), as a user's own test would be: hits where the geometry puts
 * them, misses where it has none, the far limit and the sides respected.
 * Build it without NDEBUG; a failed assert() stops it with an error. */
#include <assert.h>

#include "fxrt_intersect.h"

/* within 1/1000: the fixed build's hit distances are good to a few 2^-16 */
static int near(fx_real a, fx_real b) { return fx_abs(fx_sub(a, b)) <= FX_CONST(0.001); }

static fxrt_ray ray(fx_vec3 origin, fx_vec3 direction)
{
    fxrt_ray r;
    r.origin = origin;
    r.direction = fx_vec3_normalize(direction);
    r.t_min = 0;
    return r;
}

static void test_sphere(void)
{
    static const fxrt_sphere ball = {.center = FXRT_VEC3(0, 0, 5), .radius = FX_ONE, .material = 0};
    const fx_vec3 origin = FXRT_VEC3(0, 0, 0), ahead = FXRT_VEC3(0, 0, 1), centre = FXRT_VEC3(0, 0, 5);
    fxrt_ray r = ray(origin, ahead);
    fx_real t = FX_MAX;
    assert(fxrt_hit_sphere(&ball, 0, &r, &t) && near(t, FX_CONST(4))); /* its front, z = 4 */
    assert(near(fxrt_sphere_normal(&ball, fxrt_ray_at(&r, t)).z, -FX_ONE));
    t = FX_CONST(3.5); /* hits beyond the limit do not count, and t stays */
    assert(!fxrt_hit_sphere(&ball, 0, &r, &t) && t == FX_CONST(3.5));
    r = ray(origin, fx_vec3_make(FX_CONST(0.3), 0, FX_ONE)); /* passes beside it */
    t = FX_MAX;
    assert(!fxrt_hit_sphere(&ball, 0, &r, &t));
    r = ray(centre, ahead); /* from inside: seen only when two-sided */
    assert(!fxrt_hit_sphere(&ball, 0, &r, &t));
    assert(fxrt_hit_sphere(&ball, 1, &r, &t) && near(t, FX_ONE));
}

static void test_polygon(void)
{
    /* an L in the plane z = 3, counter-clockwise seen from +z (its front) */
    static const fx_vec3 ell[] = {FXRT_VEC3(0, 0, 3), FXRT_VEC3(2, 0, 3), FXRT_VEC3(2, 1, 3),
                                  FXRT_VEC3(1, 1, 3), FXRT_VEC3(1, 2, 3), FXRT_VEC3(0, 2, 3)};
    const fx_vec3 down = FXRT_VEC3(0, 0, -1), up = FXRT_VEC3(0, 0, 1);
    fxrt_plane_fit fit;
    fxrt_ray r;
    fx_real t = FX_MAX;
    assert(fxrt_fit_polygon(ell, FXRT_COUNT(ell), &fit) && near(fit.normal.z, FX_ONE));
    r = ray(fx_vec3_make(FX_CONST(0.5), FX_CONST(1.5), FX_CONST(8)), down); /* the upright */
    assert(fxrt_hit_polygon(ell, FXRT_COUNT(ell), &fit, 0, &r, &t) && near(t, FX_CONST(5)));
    t = FX_CONST(4.9); /* beyond the limit */
    assert(!fxrt_hit_polygon(ell, FXRT_COUNT(ell), &fit, 0, &r, &t) && t == FX_CONST(4.9));
    r = ray(fx_vec3_make(FX_CONST(1.5), FX_CONST(1.5), FX_CONST(8)), down); /* the notch */
    t = FX_MAX;
    assert(!fxrt_hit_polygon(ell, FXRT_COUNT(ell), &fit, 0, &r, &t));
    r = ray(fx_vec3_make(FX_CONST(1.5), FX_CONST(0.5), 0), up); /* from behind */
    assert(!fxrt_hit_polygon(ell, FXRT_COUNT(ell), &fit, 0, &r, &t));
    assert(fxrt_hit_polygon(ell, FXRT_COUNT(ell), &fit, 1, &r, &t) && near(t, FX_CONST(3)));
}

int main(void)
{
    test_sphere();
    test_polygon();
    return 0;
}
