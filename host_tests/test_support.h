/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
// test_support.h - what every host test shares: the library headers, conversions
// between fx_real and long double, and the accuracy table the fixed tests fill.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "fxrt.h"
#include "fxrt_builtin.h"
extern "C" {
#include "fx_internal.h"
}

#ifndef FXRT_TEST_CONFIG
#define FXRT_TEST_CONFIG "unnamed"
#endif

constexpr bool kFixed = FXRT_NUMBER == FXRT_NUMBER_FIXED;
constexpr long double kUlp = 1.0L / 65536; // one unit of Q16.16

inline long double to_ld(fx_real v)
{
#if FXRT_NUMBER == FXRT_NUMBER_FIXED
    return (long double)v / 65536;
#else
    return (long double)v;
#endif
}

// The nearest fx_real to d (saturating in the fixed build).
inline fx_real from_ld(long double d)
{
#if FXRT_NUMBER == FXRT_NUMBER_FIXED
    long double r = std::floor(d * 65536 + 0.5L);
    if (r > INT32_MAX) return FX_MAX;
    if (r < -INT32_MAX) return FX_MIN;
    return (fx_real)r;
#else
    return (fx_real)d;
#endif
}

// The largest error seen, in ulps of Q16.16, and the input where it was seen.
struct MaxError {
    long double worst = 0;
    std::string where;
    long samples = 0;
    void add(long double got, long double exact, const std::string &input)
    {
        samples++;
        long double e = std::fabs(got - exact) / kUlp;
        if (e > worst || where.empty()) {
            worst = e;
            where = input;
        }
    }
    template <class F> void add_lazy(long double got, long double exact, F describe)
    {
        samples++;
        long double e = std::fabs(got - exact) / kUlp;
        if (e > worst || where.empty()) {
            worst = e;
            where = describe();
        }
    }
};

// One row of the accuracy table (docs/ACCURACY.md): written by main.cpp at exit.
void record_accuracy(const std::string &function, const std::string &domain, long samples,
                     const std::string &max_error, const std::string &where,
                     const std::string &goal, bool met);
std::string ulps(long double e); // "0.500 ulp"

// Random numbers: main.cpp seeds the generator at the start of every test from
// the test's full name, so every run of a test draws the same inputs.
inline std::mt19937_64 &rng()
{
    static std::mt19937_64 g(20261214);
    return g;
}
// A random int32 whose magnitude is spread over all bit lengths.
inline int32_t random_q16()
{
    uint64_t r = rng()();
    int bits = (int)(r % 32);                         // 0..31 bits of magnitude
    uint32_t m = (uint32_t)(r >> 8) & ((bits == 0) ? 0u : (0xFFFFFFFFu >> (32 - bits)));
    if (m > (uint32_t)INT32_MAX) m = INT32_MAX;
    return (r & (1ull << 6)) ? -(int32_t)m : (int32_t)m;
}
// A point light at p of colour c.
inline fxrt_light point_light(fx_vec3 p, fx_vec3 c)
{
    fxrt_light l{};
    l.position = p;
    l.color = c;
    l.shape = FXRT_LIGHT_POINT;
    l.samples = 1;
    return l;
}

inline fx_vec3 vec(long double x, long double y, long double z) { return fx_vec3_make(from_ld(x), from_ld(y), from_ld(z)); }

// A white diffuse material.
inline fxrt_material plain_material()
{
    fxrt_material m{};
    m.color = fx_vec3_make(FX_ONE, FX_ONE, FX_ONE);
    m.diffuse = FX_HALF;
    m.ior = FX_ONE;
    return m;
}

// A scene of the caller's vectors (a plain material 0, a white background, a
// camera at the origin looking down -z), prepared.
struct VectorScene {
    std::vector<fxrt_material> materials{plain_material()};
    std::vector<fxrt_sphere> spheres;
    std::vector<fxrt_plane> planes;
    std::vector<fxrt_polygon> polygons;
    std::vector<fx_vec3> vertices;
    std::vector<fxrt_patch> patches;
    std::vector<fxrt_cone> cones;
    std::vector<fxrt_light> lights;
    std::vector<fxrt_plane_fit> polygon_fits, patch_fits;
    std::vector<fxrt_cone_fit> cone_fits;
    fxrt_scene scene{};
    fxrt_status prepare()
    {
        polygon_fits.resize(polygons.size());
        patch_fits.resize(patches.size());
        cone_fits.resize(cones.size());
        scene = fxrt_scene{};
        scene.materials = materials.data();
        scene.spheres = spheres.data();
        scene.planes = planes.data();
        scene.polygons = polygons.data();
        scene.vertices = vertices.data();
        scene.patches = patches.data();
        scene.cones = cones.data();
        scene.lights = lights.data();
        scene.material_count = (uint32_t)materials.size();
        scene.sphere_count = (uint32_t)spheres.size();
        scene.plane_count = (uint32_t)planes.size();
        scene.polygon_count = (uint32_t)polygons.size();
        scene.vertex_count = (uint32_t)vertices.size();
        scene.patch_count = (uint32_t)patches.size();
        scene.cone_count = (uint32_t)cones.size();
        scene.light_count = (uint32_t)lights.size();
        scene.background = fx_vec3_make(FX_ONE, FX_ONE, FX_ONE);
        scene.camera.from = fx_vec3_make(0, 0, 0);
        scene.camera.at = fx_vec3_make(0, 0, -FX_ONE);
        scene.camera.up = fx_vec3_make(0, FX_ONE, 0);
        scene.camera.fov = fx_from_int(60);
        fxrt_scene_fits fits = {polygon_fits.data(), patch_fits.data(), cone_fits.data()};
        return fxrt_scene_prepare(&scene, &fits, nullptr);
    }
};


inline std::string q16_str(int32_t v) { return std::to_string((double)v / 65536); }

// A built-in scene copied and prepared, with its own render options.
struct BuiltinScene {
    fxrt_scene scene;
    fxrt_plane_fit polygon_fits[FXRT_BUILTIN_MAX_FITS], patch_fits[FXRT_BUILTIN_MAX_FITS];
    fxrt_cone_fit cone_fits[FXRT_BUILTIN_MAX_FITS];
    fxrt_render_options options;
    explicit BuiltinScene(const fxrt_builtin *b)
    {
        fxrt_scene_fits fits = {polygon_fits, patch_fits, cone_fits};
        EXPECT_EQ(fxrt_builtin_load(b, &scene, &fits, &options), FXRT_OK) << b->name;
    }
    // Seen through camera `kind` (enum fxrt_camera_kind), with a view that suits it:
    // a fish-eye of 180 degrees, an orthographic view 8 units wide.
    void use_camera(uint8_t kind)
    {
        scene.camera.kind = kind;
        if (kind == FXRT_CAMERA_FISHEYE) scene.camera.fov = fx_from_int(180);
        if (kind == FXRT_CAMERA_ORTHO) scene.camera.fov = fx_from_int(8);
    }
};
