// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 the fxrt authors
// test_stress.cpp - the fixed build's intersection routines and BVH under hostile numbers:
// coordinates up to the ends of the number range, primitives from a few ulps to
// the whole range, zero, tiny and non-unit directions, rays starting on, inside
// and far outside, t_min and t_max at their extremes.  In the sanitizer
// configurations any undefined behaviour ends the run; in every configuration a
// reported hit must lie within (t_min, t_max], and a BVH over the same
// primitives must agree with brute force.
#include "test_support.h"

#include <random>
#include <vector>

#include "fxrt_bvh.h"
#include "fxrt_intersect.h"

// The fixed build's promise (integers only, no undefined behaviour for any
// input); the float builds compute with infinities and NaNs there instead.
#if FXRT_NUMBER == FXRT_NUMBER_FIXED

namespace {

// A value of every magnitude: zero, ulps, units, up to the ends of the range.
fx_real any_value(std::mt19937 &rng)
{
    switch (rng() % 8) {
    case 0: return 0;
    case 1: return (fx_real)(rng() % 64) - 32;                      // a few ulps
    case 2: return from_ld(((long double)(rng() % 2001) - 1000) / 100); // units
    case 3: return (fx_real)(int32_t)rng();                         // anything
    case 4: return rng() & 1 ? FX_MAX : FX_MIN;                     // the ends
    case 5: return (fx_real)((int32_t)rng() >> (rng() % 31));       // any magnitude
    case 6: return from_ld(((long double)(rng() % 2001) - 1000) * 16); // the coordinate limit
    default: return (fx_real)(rng() % 65536) - 32768;               // below one
    }
}

fx_vec3 any_vector(std::mt19937 &rng) { return fx_vec3_make(any_value(rng), any_value(rng), any_value(rng)); }

// Mostly unit directions (as the tracer makes them), some not.
fx_vec3 any_direction(std::mt19937 &rng)
{
    fx_vec3 v = any_vector(rng);
    return rng() % 4 == 0 ? v : fx_vec3_normalize(v);
}

fxrt_ray any_ray(std::mt19937 &rng)
{
    fxrt_ray r;
    r.origin = any_vector(rng);
    r.direction = any_direction(rng);
    r.t_min = rng() % 3 == 0 ? any_value(rng) : FX_EPSILON;
    return r;
}

} // namespace

TEST(Stress, PrimitivesUnderExtremeNumbers)
{
    std::mt19937 rng(2026);
    long hits = 0;
    for (int k = 0; k < 200000; k++) {
        fxrt_ray ray = any_ray(rng);
        fx_real t_max = rng() % 2 ? FX_MAX : any_value(rng), t = t_max;
        int two_sided = (int)(rng() & 1), hit = 0;
        switch (k % 5) {
        case 0: {
            fxrt_sphere s = {any_vector(rng), any_value(rng), 0};
            hit = fxrt_hit_sphere(&s, two_sided, &ray, &t);
            break;
        }
        case 1: {
            fxrt_plane p = {any_direction(rng), any_value(rng), 0}; // not always unit
            hit = fxrt_hit_plane(&p, two_sided, &ray, &t);
            break;
        }
        case 2: {
            fx_vec3 v[4] = {any_vector(rng), any_vector(rng), any_vector(rng), any_vector(rng)};
            if (rng() % 3 == 0) v[1] = v[0];  // coincident
            if (rng() % 3 == 0) v[2] = fx_vec3_make(v[0].x / 2 + v[1].x / 2, v[0].y / 2 + v[1].y / 2,
                                                    v[0].z / 2 + v[1].z / 2); // collinear
            fxrt_plane_fit fit;
            uint32_t n = 3 + (uint32_t)(rng() % 2);
            fxrt_fit_polygon(v, n, &fit);
            hit = fxrt_hit_polygon(v, n, &fit, two_sided, &ray, &t);
            break;
        }
        case 3: {
            fxrt_patch p;
            for (int i = 0; i < 3; i++) {
                p.vertex[i] = any_vector(rng);
                p.normal[i] = any_direction(rng);
            }
            p.material = 0;
            fxrt_plane_fit fit;
            fxrt_fit_polygon(p.vertex, 3, &fit);
            fx_vec3 normal;
            hit = fxrt_hit_patch(&p, &fit, two_sided, &ray, &t, &normal);
            break;
        }
        default: {
            fxrt_cone c;
            c.base = any_vector(rng);
            c.apex = rng() % 4 == 0 ? c.base : any_vector(rng);
            c.base_radius = any_value(rng);
            c.apex_radius = any_value(rng);
            c.material = 0;
            fxrt_cone_fit fit;
            fxrt_fit_cone(&c, &fit);
            hit = fxrt_hit_cone(&c, &fit, two_sided, &ray, &t);
            if (hit) (void)fxrt_cone_normal(&c, &fit, fxrt_ray_at(&ray, t));
            break;
        }
        }
        ASSERT_TRUE(hit == 0 || hit == 1) << k;
        if (hit) {
            hits++;
            ASSERT_GT(t, ray.t_min) << "case " << k;
            ASSERT_LE(t, t_max) << "case " << k;
        } else {
            ASSERT_EQ(t, t_max) << "a miss leaves t alone, case " << k;
        }
    }
    EXPECT_GT(hits, 1000) << "the cases should hit now and then";
}

// v with every component within +-limit.
fx_vec3 within(fx_vec3 v, fx_real limit)
{
    auto c = [limit](fx_real x) { return x > limit ? limit : x < -limit ? -limit : x; };
    return fx_vec3_make(c(v.x), c(v.y), c(v.z));
}

// Spheres of every size and place, a tree over them, rays of every kind: nothing
// overflows in the build or the slab test, whatever the numbers; and where the
// scene and the rays stay within FXRT_COORD_LIMIT (the range the fixed build
// promises answers for: beyond it a hit point itself may not be representable),
// the tree and brute force agree, for any t_min.
TEST(Stress, BvhOverExtremeSpheres)
{
    std::mt19937 rng(77);
    long negative_hits = 0;
    for (int round = 0; round < 40; round++) {
        const bool valid = round % 2 == 0;
        const fx_real half = FXRT_COORD_LIMIT / 2;
        std::vector<fxrt_sphere> spheres(1 + rng() % 60);
        for (auto &s : spheres) {
            s = {any_vector(rng), fx_abs(any_value(rng)), 0};
            if (valid) {
                s.center = within(s.center, half);
                s.radius = s.radius > half ? half : s.radius;
            }
        }
        fxrt_material m{};
        m.diffuse = FX_ONE;
        fxrt_scene scene{};
        scene.materials = &m;
        scene.material_count = 1;
        scene.spheres = spheres.data();
        scene.sphere_count = (uint32_t)spheres.size();
        std::vector<fxrt_bvh_node> nodes(2 * spheres.size());
        std::vector<fxrt_bvh_ref> refs(spheres.size());
        fxrt_bvh bvh;
        ASSERT_EQ(fxrt_bvh_build(&bvh, &scene, nodes.data(), (uint32_t)nodes.size(), refs.data(),
                                 (uint32_t)refs.size()),
                  FXRT_OK);
        fxrt_scene fast = scene;
        fast.bvh = &bvh;
        for (int k = 0; k < 2000; k++) {
            fxrt_ray ray = any_ray(rng);
            if (rng() % 2) ray.direction = fx_vec3_normalize(any_vector(rng));
            fxrt_hit a{}, b{};
            int ha = fxrt_scene_hit(&scene, &ray, FX_MAX, &a, nullptr);
            int hb = fxrt_scene_hit(&fast, &ray, FX_MAX, &b, nullptr);
            if (!valid) {
                fxrt_occluder cache = FXRT_NO_OCCLUDER;
                (void)fxrt_scene_blocked(&fast, &ray, FX_MAX, -1, &cache, nullptr);
                continue; /* beyond the range: no undefined behaviour is all that counts */
            }
            /* the tracer's rays: within the range, a unit direction (any t_min: one
             * below 0 sees hits behind the origin, also through the tree) */
            ray.origin = within(ray.origin, FXRT_COORD_LIMIT);
            ray.direction = fx_vec3_normalize(ray.direction);
            if (fx_vec3_dot(ray.direction, ray.direction) < FX_HALF)
                continue; /* a zero vector has no direction */
            ha = fxrt_scene_hit(&scene, &ray, FX_MAX, &a, nullptr);
            hb = fxrt_scene_hit(&fast, &ray, FX_MAX, &b, nullptr);
            ASSERT_EQ(ha, hb) << "round " << round << " ray " << k << ": o " << ray.origin.x << " "
                              << ray.origin.y << " " << ray.origin.z << " d " << ray.direction.x << " "
                              << ray.direction.y << " " << ray.direction.z << " t_min " << ray.t_min
                              << "; brute: sphere " << a.index << " (" << spheres[a.index].center.x << " "
                              << spheres[a.index].center.y << " " << spheres[a.index].center.z << " r "
                              << spheres[a.index].radius << ") t " << a.t;
            if (ha && a.t < 0) negative_hits++;
            if (ha) {
                ASSERT_EQ(a.t, b.t);
                ASSERT_EQ(a.index, b.index);
            }
            fxrt_occluder cache = FXRT_NO_OCCLUDER;
            ASSERT_EQ(fxrt_scene_blocked(&scene, &ray, FX_MAX, -1, nullptr, nullptr),
                      fxrt_scene_blocked(&fast, &ray, FX_MAX, -1, &cache, nullptr))
                << "round " << round << " ray " << k;
        }
    }
    EXPECT_GT(negative_hits, 100) << "rays with a negative t_min should see hits behind them";
}

#endif // FXRT_NUMBER == FXRT_NUMBER_FIXED
