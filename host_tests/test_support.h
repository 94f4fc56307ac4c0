/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
// test_support.h - what the host tests share: the library headers, conversions
// between fx_real and long double, the accuracy table the fixed tests fill, the
// random generator, scenes of the caller's vectors, renders into memory, and the
// NFF reader's arrays, files and SPD directory.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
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
// Whether two vectors hold the same bits.
inline bool same(fx_vec3 a, fx_vec3 b) { return a.x == b.x && a.y == b.y && a.z == b.z; }

// A white diffuse material.
inline fxrt_material plain_material()
{
    fxrt_material m{};
    m.color = fx_vec3_make(FX_ONE, FX_ONE, FX_ONE);
    m.diffuse = FX_HALF;
    m.ior = FX_ONE;
    return m;
}

// The parts of a scene in vectors, with their fits: all but the planes, which
// the NFF reader has none of.
struct PartVectors {
    std::vector<fxrt_material> materials;
    std::vector<fxrt_sphere> spheres;
    std::vector<fxrt_polygon> polygons;
    std::vector<fx_vec3> vertices;
    std::vector<fxrt_patch> patches;
    std::vector<fxrt_cone> cones;
    std::vector<fxrt_light> lights;
    std::vector<fxrt_plane_fit> polygon_fits, patch_fits;
    std::vector<fxrt_cone_fit> cone_fits;
};

// A scene of the caller's vectors (a plain material 0, a white background, a
// camera at the origin looking down -z), prepared.
struct VectorScene : PartVectors {
    std::vector<fxrt_plane> planes;
    fxrt_scene scene{};
    VectorScene() { materials = {plain_material()}; }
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

// Calls each(l, what) for every built-in scene seen through every camera kind
// (BuiltinScene::use_camera) with every sampling mode, at width x height pixels:
// l is the scene loaded afresh with those options, what names the three for
// messages.  Stops at the first fatal failure, as a loop with ASSERTs would.
template <class F> void for_each_builtin_view(uint32_t width, uint32_t height, F each)
{
    for (uint32_t i = 0; fxrt_builtin_at(i); i++)
        for (uint8_t camera = FXRT_CAMERA_PINHOLE; camera <= FXRT_CAMERA_CYLINDER; camera++)
            for (uint8_t sampling = FXRT_SAMPLING_CENTER; sampling <= FXRT_SAMPLING_ADAPTIVE; sampling++) {
                const fxrt_builtin *b = fxrt_builtin_at(i);
                BuiltinScene l(b);
                l.use_camera(camera);
                l.options.width = width;
                l.options.height = height;
                l.options.sampling = sampling;
                each(l, std::string(b->name) + " camera " + std::to_string(camera) + " sampling " +
                            std::to_string(sampling));
                if (::testing::Test::HasFatalFailure())
                    return;
            }
}

// The rows of a render, kept in memory: `rows` counts them; the sink refuses the
// row `fail_at` (the render stops there with FXRT_ERR_OUTPUT).
struct Image {
    uint32_t width = 0;
    std::vector<uint8_t> rgb;
    uint32_t rows = 0, fail_at = UINT32_MAX;
};

inline int keep_row(void *context, uint32_t row, const uint8_t *rgb, uint32_t width)
{
    Image *image = static_cast<Image *>(context);
    if (row == image->fail_at) return 1;
    image->rgb.insert(image->rgb.end(), rgb, rgb + 3 * width);
    image->rows++;
    return 0;
}

// `scene` rendered with `options` into *image, in a workspace of the size they need.
inline fxrt_status render(const fxrt_scene &scene, const fxrt_render_options &options, Image *image,
                          fxrt_stats *stats = nullptr)
{
    std::vector<uint8_t> workspace(fxrt_render_workspace_size(&options));
    fxrt_row_output out = {keep_row, image};
    image->width = options.width;
    return fxrt_render(&scene, &options, workspace.data(), workspace.size(), &out, stats);
}

// The RGB bytes of a render that must succeed.
inline std::vector<uint8_t> render_rgb(const fxrt_scene &scene, const fxrt_render_options &options,
                                       fxrt_stats *stats = nullptr)
{
    Image image;
    EXPECT_EQ(render(scene, options, &image, stats), FXRT_OK);
    return image.rgb;
}

// The same at width x height with the default options.
inline std::vector<uint8_t> render_rgb(const fxrt_scene &scene, uint32_t width, uint32_t height,
                                       fxrt_stats *stats = nullptr)
{
    fxrt_render_options options;
    fxrt_render_defaults(&options);
    options.width = width;
    options.height = height;
    return render_rgb(scene, options, stats);
}

// ---- the NFF reader ----

// The caller's arrays for the reader, of the capacities `c`; each array holds
// `spare` entries beyond its capacity (with none, the sanitizer builds catch a
// write one past the capacity).
struct NffArrays : PartVectors {
    fxrt_nff_arrays arrays{};
    explicit NffArrays(const fxrt_nff_counts &c, uint32_t spare = 1)
    {
        materials.resize(c.materials + spare);
        spheres.resize(c.spheres + spare);
        polygons.resize(c.polygons + spare);
        vertices.resize(c.vertices + spare);
        patches.resize(c.patches + spare);
        cones.resize(c.cones + spare);
        lights.resize(c.lights + spare);
        polygon_fits.resize(c.polygons + spare);
        patch_fits.resize(c.patches + spare);
        cone_fits.resize(c.cones + spare);
        arrays = {materials.data(), spheres.data(), polygons.data(), vertices.data(), patches.data(),
                  cones.data(), lights.data(), polygon_fits.data(), patch_fits.data(), cone_fits.data(), c};
    }
    explicit NffArrays(uint32_t n) : NffArrays(fxrt_nff_counts{n, n, n, n, n, n, n}) {}
};

// The reader's default options; `drop` sets drop_degenerate.
inline fxrt_nff_options nff_options(int drop = 0)
{
    fxrt_nff_options o;
    fxrt_nff_defaults(&o);
    o.drop_degenerate = (uint8_t)drop;
    return o;
}

// A scene the reader loads into NffArrays, with what the load returned and says.
struct Loaded {
    NffArrays storage;
    fxrt_scene scene{};
    fxrt_nff_info info{};
    fxrt_status status = FXRT_OK;
    explicit Loaded(const fxrt_nff_counts &c, uint32_t spare = 1) : storage(c, spare) {}
    explicit Loaded(uint32_t n) : storage(n) {}
    Loaded(const Loaded &) = delete;
    fxrt_status load(const std::string &text, const fxrt_nff_options &o = nff_options())
    {
        status = fxrt_nff_load_buffer(text.data(), text.size(), &o, &storage.arrays, &scene, &info);
        return status;
    }
};

// The whole file, and in *ok whether it could be read.
inline std::string read_file(const std::string &path, bool *ok = nullptr)
{
    std::ifstream f(path, std::ios::binary);
    std::stringstream s;
    s << f.rdbuf();
    if (ok) *ok = bool(f);
    return s.str();
}

// The SPD files: FXRT_SPD_DIR, by default ../shared/spd.
inline std::string spd_dir()
{
    const char *d = std::getenv("FXRT_SPD_DIR");
    return d ? d : "../shared/spd";
}
