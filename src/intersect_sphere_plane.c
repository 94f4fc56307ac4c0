/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* intersect_sphere_plane.c - where a ray meets a sphere or a plane.  The
 * sphere's code is left out with FXRT_SPHERES 0; the plane's with FXRT_PLANES 0
 * unless polygons or patches, which meet their supporting planes with it, are in. */
/* its own copies of the split products (fxrt_real.h) */
#define FX__LOCAL_PRODUCTS 1
#include "intersect_internal.h"

/* ---- sphere ------------------------------------------------------------- */

#if FXRT_SPHERES

#if FXRT_NUMBER == FXRT_NUMBER_FIXED && FXRT_SPHERE_PRETEST
/* Whether the centre lies so far from the ray's line that the exact test below
 * must miss, from 16-bit values and 32-bit products (one instruction each on
 * Cortex-M0, where the exact test's 64-bit products take about twenty): most
 * tests of a render end here.  l = C - O is taken in a coarse unit u = 2^s ulps
 * that brings every |l_i| / u below 2^14, the direction in Q1.14.  For a unit
 * direction (|e| <= 2^-14, checked), the floors of l, d and the products leave b
 * within 7.5 of L.D / |d|^2 and v = l - b d within 14 of the centre's offset
 * from the line, in units of u; the exact test's own roundings move that offset
 * by 11 ulps at most.  So |v| > r / u + 16 + 32 / u means a miss there too: the
 * answers are the same with and without this test, only sooner.  Beyond those
 * bounds (a direction far from unit length) it decides nothing. */
#ifndef FXRT__PRETEST_SLACK
/* 16 + 32 / u of the bound above, and the 2 that the floors of r / u and 32 / u
 * take away (scripts/check_sphere_pretest.sh builds it smaller to see that its
 * test catches a slack too small) */
#define FXRT__PRETEST_SLACK 18u
#endif
static int far_from_line(fx_vec3 l, fx_vec3 d, fx_real radius, int32_t e)
{
    uint32_t m = fx__magnitude(l.x) | fx__magnitude(l.y) | fx__magnitude(l.z), q, reach;
    int32_t x, y, z, dx = d.x >> 2, dy = d.y >> 2, dz = d.z >> 2, b;
    unsigned s = 0;
    if (fx__magnitude(e) > ((uint32_t)1 << 18))
        return 0;
    while (m >> s >= ((uint32_t)1 << 14))
        s += 2;
    x = l.x >> s;
    y = l.y >> s;
    z = l.z >> s;
    b = (x * dx + y * dy + z * dz) >> 14; /* |products| < 2^29 */
    if (fx__magnitude(b) >= ((uint32_t)1 << 15))
        return 0;
    x -= (b * dx) >> 14;
    y -= (b * dy) >> 14;
    z -= (b * dz) >> 14;
    if ((fx__magnitude(x) | fx__magnitude(y) | fx__magnitude(z)) >= ((uint32_t)1 << 15))
        return 0;
    q = (uint32_t)(x * x) + (uint32_t)(y * y) + (uint32_t)(z * z);
    reach = (fx__magnitude(radius) >> s) + FXRT__PRETEST_SLACK + ((uint32_t)32 >> s);
    return reach < ((uint32_t)1 << 15) && q > reach * reach;
}
#endif

int fxrt_hit_sphere(const fxrt_sphere *sphere, int two_sided, const fxrt_ray *ray, fx_real *t)
{
    fx_real t_min = ray->t_min, t_max = *t;
    /* The stable form (Ray Tracing Gems, ch. 7): with L = C - O and b = L.D, the
     * squared distance of the centre from the ray is |L - bD|^2, which stays exact
     * where r^2 - |L|^2 + b^2 would cancel. */
    fx_vec3 l, v, d = ray->direction;
    fx_real b, h, near, far, reach;
#if FXRT_NUMBER == FXRT_NUMBER_FIXED
    int32_t e;
    int64_t exact_b;
    uint64_t l2, bb, d2, r2 = fx__sqr_u64(sphere->radius);
    /* The products below need a unit direction; one far from unit length, which
     * the tracer never makes, misses. */
    if (fxrt__bits_beyond_two(d))
        return 0;
    /* |d|^2 = 1 + e, e in Q32 (exact while |e| < 1/2; it wraps beyond, where the
     * answer is unspecified but defined).  The tracer's directions are unit to
     * |e| < 2^-15 when made, but mirror bounces add their rounding (five of them
     * up to 2^-12). */
    e = fxrt__low_word(d);
    if (!fxrt__difference(sphere->center.x, ray->origin.x, &l.x) ||
        !fxrt__difference(sphere->center.y, ray->origin.y, &l.y) ||
        !fxrt__difference(sphere->center.z, ray->origin.z, &l.z))
        return 0;
#if FXRT_SPHERE_PRETEST
    if (far_from_line(l, d, sphere->radius, e))
        return 0;
#endif
    /* L.D in Q32, rounded once; beyond the range of t, the sphere is out of reach */
    exact_b = (FXRT__WIDE_MUL(l.x, d.x) + FXRT__WIDE_MUL(l.y, d.y) + FXRT__WIDE_MUL(l.z, d.z) + 0x8000) >> 16;
    if (exact_b > INT32_MAX || exact_b < -INT32_MAX)
        return 0;
    b = (fx_real)exact_b;
    /* Most tests miss: reject them first, cheaply, with |L|^2 - b^2, the squared
     * distance of the centre from the ray up to the rounding of b (2 |b| 2^-17
     * units^2) and the error of |d|^2 (b^2 |e| <= b^2 2^-15 for a fresh direction;
     * the margin holds to |e| = 2^-14, beyond which the exact test decides):
     * only where that is clearly beyond r^2, so the exact test would reject them
     * too. */
    l2 = fx__sqr_u64(l.x) + fx__sqr_u64(l.y) + fx__sqr_u64(l.z);
    bb = fx__sqr_u64(b);
    if (l2 > bb + r2 + (bb >> 13) + 4 * (uint64_t)fx__magnitude(b) + 0x10000u &&
        fx__magnitude(e) <= ((uint32_t)1 << 18))
        return 0;
    /* A Q16.16 unit vector is unit only to ~1e-5, which 100 units away moves the
     * hit by ~60 ulps: divide by |d|^2 = 1 + e to first order, b/(1 + e) ~ b - b e
     * and sqrt(disc / (1 + e)) ~ h - h e / 2. */
    b = fx_sub(b, fx__mul_hi(b, e));
    /* Both roots b -+ h lie within reach of b, h <= r (1 + |e|) (+ the rounding of
     * the square root and of h e): a sphere wholly behind t_min or beyond t_max is
     * missed here exactly when the roots below would be. */
    /* (|r| |e| 2^-32 <= 2^30: the + 4 ulps cannot overflow) */
    reach = fx_add(sphere->radius, (fx_real)fx__mul_hi(sphere->radius, (int32_t)fx__magnitude(e)) + 4 * FX_EPSILON);
    if (fx_add(b, reach) <= t_min || fx_sub(b, reach) >= t_max)
        return 0;
#else
    l = fx_vec3_sub(sphere->center, ray->origin);
    b = fx_vec3_dot(l, d);
    /* Both roots lie within r of b (the margin covers the rounding): a sphere
     * wholly behind t_min or beyond t_max is missed without the rest. */
    reach = fx_add(sphere->radius, fx_add(fx_abs(b) / 16384, 2 * FX_EPSILON));
    if (fx_add(b, reach) <= t_min || fx_sub(b, reach) >= t_max)
        return 0;
#endif
#if FXRT_NUMBER == FXRT_NUMBER_FIXED
    v = fx_vec3_sub(l, fx_vec3_scale(d, b));
    d2 = fx__sqr_u64(v.x) + fx__sqr_u64(v.y) + fx__sqr_u64(v.z);
    if (d2 > r2)
        return 0;
    h = (fx_real)fx__sqrt_u64(r2 - d2);
    h = fx_sub(h, fx__mul_hi(h, e / 2));
#else
    v = fx_vec3_sub(l, fx_vec3_scale(d, b));
    fx_real disc = sphere->radius * sphere->radius - fx_vec3_dot(v, v);
    if (disc < 0)
        return 0;
    h = fx_sqrt(disc);
#endif
    near = fx_sub(b, h);
    far = fx_add(b, h);
    if (near > t_min && near < t_max) { /* entering: the outside faces the ray */
        *t = near;
        return 1;
    }
    if (two_sided && far > t_min && far < t_max) { /* leaving, seen from inside */
        *t = far;
        return 1;
    }
    return 0;
}

fx_vec3 fxrt_sphere_normal(const fxrt_sphere *sphere, fx_vec3 point)
{
    return fx_vec3_normalize(fx_vec3_sub(point, sphere->center));
}
#else
/* left out (fxrt_intersect.h): no hit, and no normal */
int fxrt_hit_sphere(const fxrt_sphere *sphere, int two_sided, const fxrt_ray *ray, fx_real *t)
{
    (void)sphere;
    (void)two_sided;
    (void)ray;
    (void)t;
    return 0;
}

fx_vec3 fxrt_sphere_normal(const fxrt_sphere *sphere, fx_vec3 point)
{
    (void)sphere;
    (void)point;
    return fx_vec3_make(0, 0, 0);
}
#endif

/* ---- plane ------------------------------------------------------------- */

#if FXRT_PLANES || FXRT_POLYGONS || FXRT_PATCHES

int fxrt_hit_plane(const fxrt_plane *plane, int two_sided, const fxrt_ray *ray, fx_real *t)
{
    fx_real d, t_min = ray->t_min, t_max = *t;
#if FXRT_NUMBER == FXRT_NUMBER_FIXED
    /* Numerator and cosine exact in Q32: a cosine rounded to Q16.16 would move a
     * hit 50 units away by 25 ulps off the plane. */
    fx_vec3 n = plane->normal, o = ray->origin, dir = ray->direction;
    int64_t facing, num;
    uint64_t nm, fm;
    uint32_t q, rem;
    if (fxrt__bits_beyond_two(n) | fxrt__bits_beyond_two(dir))
        return 0; /* not unit vectors (fxrt_scene_check refuses such a plane) */
    facing = FXRT__WIDE_MUL(n.x, dir.x) + FXRT__WIDE_MUL(n.y, dir.y) + FXRT__WIDE_MUL(n.z, dir.z);
    num = (int64_t)plane->offset * 65536 -
          (FXRT__WIDE_MUL(n.x, o.x) + FXRT__WIDE_MUL(n.y, o.y) + FXRT__WIDE_MUL(n.z, o.z));
    nm = num < 0 ? (uint64_t)-num : (uint64_t)num;
    fm = facing < 0 ? (uint64_t)-facing : (uint64_t)facing;
    if (facing == 0 || (facing > 0 && !two_sided))
        return 0; /* parallel, or seen from behind */
    if ((num < 0) != (facing < 0) && num != 0 && t_min >= 0)
        return 0; /* behind the origin: no divide needed */
    while (fm > 0xFFFFFFFFu) { /* at most 2 halvings: |facing| < 3 * 2^32 */
        fm >>= 1;
        nm >>= 1;
    }
    if ((nm >> 15) >= fm)
        return 0; /* |t| beyond the range */
    if ((num < 0) == (facing < 0) && t_max >= 0 && (nm << 16) >= (uint64_t)t_max * fm + fm)
        return 0; /* beyond t_max by at least an ulp, whatever the rounding */
    q = fx__udiv64(nm << 16, (uint32_t)fm, &rem);
    q += (uint32_t)(2 * (uint64_t)rem >= fm);
    if (q > (uint32_t)INT32_MAX)
        return 0; /* rounded up to 2^31: beyond the range too */
    d = (num < 0) != (facing < 0) ? -(fx_real)q : (fx_real)q;
#else
    fx_real facing = fx_vec3_dot(plane->normal, ray->direction);
    if (facing == 0 || (facing > 0 && !two_sided))
        return 0; /* parallel, or seen from behind */
    d = fx_div(fx_sub(plane->offset, fx_vec3_dot(plane->normal, ray->origin)), facing);
#endif
    if (d <= t_min || d >= t_max)
        return 0;
    *t = d;
    return 1;
}
#else
/* left out (fxrt_intersect.h): no hit */
int fxrt_hit_plane(const fxrt_plane *plane, int two_sided, const fxrt_ray *ray, fx_real *t)
{
    (void)plane;
    (void)two_sided;
    (void)ray;
    (void)t;
    return 0;
}
#endif
