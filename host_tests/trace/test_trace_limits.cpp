// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 the fxrt authors
// test_trace_limits.cpp - the tracer's and the renderer's limits: the render
// workspace at exactly its size (in an array of that size, so the sanitizer
// builds catch a write one past it; one byte fewer is a capacity error that
// writes nothing), the trace stack at FXRT_MAX_DEPTH, the shadow cache's lights
// and levels, material indices of 16 bits, the fits of a built-in scene.
#include "test_support.h"

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "fxrt_builtin.h"
#include "fxrt_render.h"

// The workspace, for every sampling mode and a few widths: exactly
// fxrt_render_workspace_size bytes render (in an array of exactly that size),
// one byte fewer is a capacity error that writes nothing and sends no row; the
// static FXRT_RENDER_WORKSPACE(width) is enough for every mode.
TEST(Limits, RenderWorkspace)
{
    BuiltinScene l(&fxrt_builtin_card);
    const fxrt_scene &scene = l.scene;
    fxrt_render_options &o = l.options;
    for (uint32_t width : {1u, 7u, 33u}) {
        for (uint8_t sampling = FXRT_SAMPLING_CENTER; sampling <= FXRT_SAMPLING_ADAPTIVE; sampling++) {
            o.width = width;
            o.height = 3;
            o.sampling = sampling;
            std::string what = std::to_string(width) + " wide, sampling " + std::to_string(sampling);
            size_t size = fxrt_render_workspace_size(&o);
            ASSERT_GT(size, 0u);
            EXPECT_LE(size, FXRT_RENDER_WORKSPACE(width)) << what;
            std::vector<uint8_t> exact(size);
            Image rows;
            fxrt_row_output out = {keep_row, &rows};
            EXPECT_EQ(fxrt_render(&scene, &o, exact.data(), exact.size(), &out, nullptr), FXRT_OK) << what;
            EXPECT_EQ(rows.rows, 3u) << what;
            std::vector<uint8_t> less(size - 1, 0xAB);
            Image none;
            fxrt_row_output out2 = {keep_row, &none};
            EXPECT_EQ(fxrt_render(&scene, &o, less.data(), less.size(), &out2, nullptr), FXRT_ERR_CAPACITY) << what;
            EXPECT_EQ(none.rows, 0u) << what;
            for (uint8_t byte : less) ASSERT_EQ(byte, 0xAB) << what << ": the refused workspace was written";
            // bad options are argument errors whatever the workspace
            fxrt_render_options bad = o;
            bad.trace.depth = FXRT_MAX_DEPTH + 1;
            EXPECT_EQ(fxrt_render(&scene, &bad, less.data(), less.size(), &out2, nullptr), FXRT_ERR_ARGUMENT);
        }
    }
    // the widest image: one row of FXRT_MAX_IMAGE_SIZE pixels, corners sampled
    o.width = FXRT_MAX_IMAGE_SIZE;
    o.height = 1;
    o.sampling = FXRT_SAMPLING_CORNERS;
    size_t size = fxrt_render_workspace_size(&o);
    EXPECT_EQ(size, FXRT_RENDER_WORKSPACE(FXRT_MAX_IMAGE_SIZE));
    std::vector<uint8_t> exact(size);
    Image rows;
    fxrt_row_output out = {keep_row, &rows};
    EXPECT_EQ(fxrt_render(&scene, &o, exact.data(), size, &out, nullptr), FXRT_OK);
    EXPECT_EQ(rows.rgb.size(), 3u * FXRT_MAX_IMAGE_SIZE);
    EXPECT_EQ(fxrt_render(&scene, &o, exact.data(), size - 1, &out, nullptr), FXRT_ERR_CAPACITY);
    // beyond it, or 0 wide: no workspace size (it would wrap a 32-bit size_t
    // from about 1.4 billion pixels), and an argument error
    for (uint32_t w : {0u, FXRT_MAX_IMAGE_SIZE + 1, 0x55555556u, UINT32_MAX}) {
        o.width = w;
        EXPECT_EQ(fxrt_render_workspace_size(&o), 0u) << w;
        EXPECT_EQ(fxrt_render(&scene, &o, exact.data(), size, &out, nullptr), FXRT_ERR_ARGUMENT) << w;
    }
    o.width = 8;
    o.height = FXRT_MAX_IMAGE_SIZE + 1;
    EXPECT_EQ(fxrt_render(&scene, &o, exact.data(), size, &out, nullptr), FXRT_ERR_ARGUMENT);
}

namespace {
// Concentric glass shells around the eye (radii 1, 2, ...): every ray of the
// tree hits one, reflects and refracts (ior 1: no total internal reflection),
// so the tree is full and the trace stack as deep as it gets.
struct Shells : VectorScene {
    explicit Shells(int count)
    {
        fxrt_material glass = plain_material();
        glass.reflect = FX_HALF;
        glass.transmit = FX_HALF;
        glass.diffuse = 0;
        materials = {glass};
        for (int i = 1; i <= count; i++) spheres.push_back({fx_vec3_make(0, 0, 0), fx_from_int(i), 0});
    }
};
fxrt_trace_options full_tree(uint32_t depth) { return fxrt_trace_options{depth, 0, 0, 0}; }
} // namespace

// A full ray tree of FXRT_MAX_DEPTH levels: 2^(D-1) - 1 reflected and as many
// refracted rays (the stack holds D of them at its deepest); a deeper request
// is traced as FXRT_MAX_DEPTH, depth 0 as the eye ray alone.
TEST(Limits, TraceStackAtMaxDepth)
{
    Shells s(FXRT_MAX_DEPTH + 2);
    ASSERT_EQ(s.prepare(), FXRT_OK);
    const uint64_t secondary = (1ull << (FXRT_MAX_DEPTH - 1)) - 1;
    for (const fx_vec3 &dir : {fx_vec3_make(0, 0, -FX_ONE), fx_vec3_normalize(vec(1, 2, -3))}) {
        fxrt_ray eye = {fx_vec3_make(0, 0, 0), dir, 0};
        fxrt_stats st{};
        fxrt_trace_options t = full_tree(FXRT_MAX_DEPTH);
        fx_vec3 c = fxrt_trace(&s.scene, &eye, &t, nullptr, &st, nullptr);
        EXPECT_EQ(st.primary_hits, 1u);
        EXPECT_EQ(st.reflected_rays, secondary);
        EXPECT_EQ(st.refracted_rays, secondary);
        EXPECT_EQ(st.secondary_hits, 2 * secondary) << "every ray of the tree hits a shell";
        for (uint32_t deeper : {FXRT_MAX_DEPTH + 1u, FXRT_MAX_DEPTH + 7u, 255u, UINT32_MAX}) {
            fxrt_stats st2{};
            fxrt_trace_options t2 = full_tree(deeper);
            fx_vec3 c2 = fxrt_trace(&s.scene, &eye, &t2, nullptr, &st2, nullptr);
            EXPECT_EQ(st2.reflected_rays, secondary) << deeper;
            EXPECT_EQ(std::memcmp(&c, &c2, sizeof c), 0) << deeper;
        }
        fxrt_stats st0{};
        fxrt_trace_options t0 = full_tree(0);
        fxrt_trace(&s.scene, &eye, &t0, nullptr, &st0, nullptr);
        EXPECT_EQ(st0.primary_rays, 1u);
        EXPECT_EQ(st0.reflected_rays + st0.refracted_rays, 0u);
    }
}

// The shadow cache has FXRT_SHADOW_CACHE_LEVELS x FXRT_SHADOW_CACHE_LIGHTS
// entries.  With 10 lights and a full tree of FXRT_MAX_DEPTH levels (lights
// inside the innermost shell: every feeler from an outer shell is blocked) the
// entries beyond it are never written, and the colour is the same without it.
TEST(Limits, ShadowCacheLightsAndLevels)
{
    Shells s(FXRT_MAX_DEPTH + 2);
    for (int i = 0; i < 10; i++) s.lights.push_back(point_light(vec(0.08L * i - 0.4L, 0.3L, 0.1L), vec(0.1L, 0.1L, 0.1L)));
    ASSERT_EQ(s.prepare(), FXRT_OK);
    struct Guarded {
        fxrt_shadow_cache cache;
        fxrt_occluder guard[64];
    } g;
    for (auto &level : g.cache.last)
        for (auto &o : level) o = FXRT_NO_OCCLUDER;
    for (auto &w : g.guard) w = 0xA5A5A5A5u;
    fxrt_trace_options t = full_tree(FXRT_MAX_DEPTH);
    uint64_t shadow_rays = 0;
    for (int k = 0; k < 20; k++) {
        fxrt_ray eye = {fx_vec3_make(0, 0, 0), fx_vec3_normalize(vec(k - 10, 3, -7)), 0};
        fxrt_stats with{}, without{};
        fx_vec3 a = fxrt_trace(&s.scene, &eye, &t, &g.cache, &with, nullptr);
        fx_vec3 b = fxrt_trace(&s.scene, &eye, &t, nullptr, &without, nullptr);
        EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0) << k;
        EXPECT_EQ(with.shadow_hits, without.shadow_hits) << k;
        shadow_rays += with.shadow_rays;
    }
    EXPECT_GT(shadow_rays, 1000u) << "the scene sends feelers at every level";
    for (auto w : g.guard) ASSERT_EQ(w, 0xA5A5A5A5u) << "written beyond the shadow cache";
    int used = 0;
    for (auto &level : g.cache.last)
        for (auto o : level) used += o != FXRT_NO_OCCLUDER;
    EXPECT_GT(used, 0) << "the cache was used";
}

// A ninth light has no cache entry: its feelers never touch the next level's
// entries (which is where last[0][8] would land).  One level (depth 1), nine
// lights, only the ninth blocked.
TEST(Limits, NinthLightIsNotCached)
{
    VectorScene s;
    s.planes.push_back({fx_vec3_make(0, FX_ONE, 0), 0, 0}); // the floor y = 0
    s.spheres.push_back({vec(0, 5, -5), FX_ONE, 0});        // between the floor's origin and light 8
    for (int i = 0; i < 8; i++) s.lights.push_back(point_light(vec(i - 4, 10, 5), vec(0.1L, 0.1L, 0.1L)));
    s.lights.push_back(point_light(vec(0, 10, -10), vec(0.1L, 0.1L, 0.1L)));
    ASSERT_EQ(s.prepare(), FXRT_OK);
    fxrt_shadow_cache cache;
    for (auto &level : cache.last)
        for (auto &o : level) o = FXRT_NO_OCCLUDER;
    fxrt_ray eye = {vec(0, 1, 5), fx_vec3_normalize(vec(0, -1, -5)), 0};
    fxrt_trace_options t = full_tree(1);
    fxrt_stats st{};
    fxrt_trace(&s.scene, &eye, &t, &cache, &st, nullptr);
    EXPECT_EQ(st.shadow_rays, 9u);
    EXPECT_EQ(st.shadow_hits, 1u) << "the ninth light is blocked";
    for (int level = 0; level < FXRT_SHADOW_CACHE_LEVELS; level++)
        for (int light = 0; light < FXRT_SHADOW_CACHE_LIGHTS; light++)
            EXPECT_EQ(cache.last[level][light], FXRT_NO_OCCLUDER) << level << " " << light;
}

// Material indices are 16 bits, and all 65536 are materials: a ray inside
// material 65535 is attenuated as inside any other (the tracer once used
// 0xFFFF to mean "in no medium").
TEST(Limits, MaterialIndex65535)
{
    fxrt_material glass = plain_material();
    glass.diffuse = 0;
    glass.transmit = FX_ONE;
    glass.absorption = fx_vec3_make(FX_ONE, FX_HALF, 0);
    fx_vec3 colour[2];
    for (int k = 0; k < 2; k++) {
        VectorScene s;
        s.materials.assign(65536, plain_material());
        uint16_t index = k == 0 ? 65535 : 7;
        s.materials[index] = glass;
        s.spheres.push_back({vec(0, 0, -3), FX_ONE, index});
        ASSERT_EQ(s.prepare(), FXRT_OK);
        fxrt_ray eye = {fx_vec3_make(0, 0, 0), fx_vec3_make(0, 0, -FX_ONE), 0};
        fxrt_trace_options t = full_tree(3);
        colour[k] = fxrt_trace(&s.scene, &eye, &t, nullptr, nullptr, nullptr);
    }
    EXPECT_EQ(std::memcmp(&colour[0], &colour[1], sizeof colour[0]), 0);
    EXPECT_NEAR((double)to_ld(colour[0].x), std::exp(-2.0), 1e-3) << "e^-2 through the sphere's diameter";
    EXPECT_NEAR((double)to_ld(colour[0].y), std::exp(-1.0), 1e-3);
    EXPECT_NEAR((double)to_ld(colour[0].z), 1.0, 1e-3);
}

// The fits of a built-in scene: FXRT_BUILTIN_MAX_FITS polygons, patches or
// cones load; one more is a capacity error (the scene's count says how many).
TEST(Limits, BuiltinFits)
{
    for (int kind = 0; kind < 3; kind++)
        for (uint32_t count : {(uint32_t)FXRT_BUILTIN_MAX_FITS, FXRT_BUILTIN_MAX_FITS + 1u}) {
            VectorScene s;
            s.vertices = {vec(0, 0, -5), vec(1, 0, -5), vec(0, 1, -5)};
            for (uint32_t i = 0; i < count; i++) {
                if (kind == 0) s.polygons.push_back({0, 3, 0});
                if (kind == 1) {
                    fxrt_patch p{};
                    for (int v = 0; v < 3; v++) p.vertex[v] = s.vertices[v], p.normal[v] = fx_vec3_make(0, 0, FX_ONE);
                    s.patches.push_back(p);
                }
                if (kind == 2) s.cones.push_back({vec(0, 0, -5), vec(0, 1, -5), FX_ONE, FX_HALF, 0});
            }
            ASSERT_EQ(s.prepare(), FXRT_OK);
            fxrt_builtin b{};
            b.name = "limits";
            b.description = "";
            b.scene = &s.scene;
            b.width = 4;
            b.height = 3;
            b.depth = 1;
            struct {
                fxrt_plane_fit pf[FXRT_BUILTIN_MAX_FITS], tf[FXRT_BUILTIN_MAX_FITS];
                fxrt_cone_fit cf[FXRT_BUILTIN_MAX_FITS];
            } room;
            fxrt_scene_fits fits = {room.pf, room.tf, room.cf};
            fxrt_scene scene;
            fxrt_render_options o;
            EXPECT_EQ(fxrt_builtin_load(&b, &scene, &fits, &o),
                      count <= FXRT_BUILTIN_MAX_FITS ? FXRT_OK : FXRT_ERR_CAPACITY)
                << "kind " << kind << ", " << count;
        }
}
