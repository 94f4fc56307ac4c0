// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 the fxrt authors
// test_limits.cpp - every array the library writes stays within its capacity,
// and one entry too few is an error that says which array and how much it
// needs: the BVH's nodes and references, the render workspace, the NFF
// reader's arrays and message, the fits of a built-in scene.  The arrays here
// are exactly as long as the capacity given (so the sanitizer builds catch a
// write one past it), with guards where a test looks for stray writes.  And
// the limits that are not capacities: the trace stack at FXRT_MAX_DEPTH, the
// shadow cache's lights and levels, material and vertex indices of 16 bits,
// FXRT_BVH_MAX_PRIMITIVES, the adaptive levels, the weight of many lights.
#include "test_support.h"

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "fxrt_builtin.h"
#include "fxrt_bvh.h"
#include "fxrt_nff.h"
#include "fxrt_ppm.h"
#include "fxrt_render.h"

namespace {

// Spheres, polygons, patches and cones scattered over a few hundred units.
void fill_mixed(VectorScene &s, int n)
{
    std::mt19937 g(7);
    auto coord = [&] { return (long double)((int)(g() % 400) - 200); };
    for (int i = 0; i < n; i++) {
        fx_vec3 c = vec(coord(), coord(), coord());
        fx_vec3 a = fx_vec3_add(c, vec(3, 0, 0)), b = fx_vec3_add(c, vec(0, 4, 1));
        switch (i % 4) {
        case 0: s.spheres.push_back({c, from_ld(1 + g() % 5), 0}); break;
        case 1:
            s.polygons.push_back({(uint32_t)s.vertices.size(), 3, 0});
            s.vertices.insert(s.vertices.end(), {c, a, b});
            break;
        case 2: {
            fxrt_patch p{};
            p.vertex[0] = c, p.vertex[1] = a, p.vertex[2] = b;
            for (auto &nn : p.normal) nn = fx_vec3_make(0, 0, FX_ONE);
            s.patches.push_back(p);
            break;
        }
        default: s.cones.push_back({c, b, FX_ONE, FX_HALF, 0}); break;
        }
    }
}

bool same_node(const fxrt_bvh_node &a, const fxrt_bvh_node &b)
{
    return std::memcmp(a.lo, b.lo, sizeof a.lo) == 0 && std::memcmp(a.hi, b.hi, sizeof a.hi) == 0 &&
           a.index == b.index && a.count == b.count;
}

} // namespace

// The nodes: a build without room says the exact count of its tree; that many
// work and give the tree that 2n - 1 gives; one fewer is refused with the same
// count, an empty tree, and nothing written beyond the capacity.  The
// references: n work, n - 1 are refused with n, and 2n - 1 nodes as the bound.
TEST(Limits, BvhSaysWhichArrayAndHowMuch)
{
    for (int n : {1, 2, 3, 5, 57, 400}) {
        VectorScene s;
        fill_mixed(s, n);
        ASSERT_EQ(s.prepare(), FXRT_OK);
        uint32_t prims = fxrt_bvh_primitive_count(&s.scene);
        ASSERT_EQ(prims, (uint32_t)n);
        std::string what = std::to_string(n) + " primitives";

        // room for any tree: FXRT_BVH_NODE_CAPACITY(n)
        std::vector<fxrt_bvh_node> bound(FXRT_BVH_NODE_CAPACITY(prims));
        std::vector<fxrt_bvh_ref> refs(prims);
        fxrt_bvh full{};
        ASSERT_EQ(fxrt_bvh_build(&full, &s.scene, bound.data(), (uint32_t)bound.size(), refs.data(), prims), FXRT_OK);
        EXPECT_EQ(full.nodes_needed, full.node_count) << what;
        EXPECT_EQ(full.refs_needed, prims) << what;
        EXPECT_LE(full.node_count, 2 * prims - 1) << what;

        // no room for nodes at all: a measurement
        fxrt_bvh probe{};
        std::vector<fxrt_bvh_ref> refs2(prims);
        EXPECT_EQ(fxrt_bvh_build(&probe, &s.scene, nullptr, 0, refs2.data(), prims), FXRT_ERR_CAPACITY) << what;
        EXPECT_EQ(probe.nodes_needed, full.node_count) << what;
        EXPECT_EQ(probe.refs_needed, prims) << what;
        EXPECT_EQ(probe.node_count, 0u) << "a failed build leaves an empty tree";

        // exactly that many nodes: the same tree, node for node
        uint32_t m = probe.nodes_needed;
        std::vector<fxrt_bvh_node> exact(m);
        fxrt_bvh tree{};
        ASSERT_EQ(fxrt_bvh_build(&tree, &s.scene, exact.data(), m, refs2.data(), prims), FXRT_OK) << what;
        ASSERT_EQ(tree.node_count, full.node_count) << what;
        for (uint32_t i = 0; i < m; i++) EXPECT_TRUE(same_node(exact[i], bound[i])) << what << " node " << i;
        for (uint32_t i = 0; i < prims; i++) {
            EXPECT_EQ(refs2[i].index, refs[i].index) << what;
            EXPECT_EQ(refs2[i].kind, refs[i].kind) << what;
        }

        // one node fewer: refused, and the guards behind the capacity untouched
        if (m > 1) {
            std::vector<fxrt_bvh_node> shortv(m - 1 + 8);
            for (auto &nd : shortv) nd.index = nd.count = 0xDEADBEEFu;
            fxrt_bvh small{};
            EXPECT_EQ(fxrt_bvh_build(&small, &s.scene, shortv.data(), m - 1, refs2.data(), prims), FXRT_ERR_CAPACITY)
                << what;
            EXPECT_EQ(small.nodes_needed, m) << what;
            EXPECT_EQ(small.refs_needed, prims) << what;
            EXPECT_EQ(small.node_count, 0u) << what;
            for (size_t i = m - 1; i < shortv.size(); i++) {
                EXPECT_EQ(shortv[i].index, 0xDEADBEEFu) << what << ": a node written beyond the capacity";
                EXPECT_EQ(shortv[i].count, 0xDEADBEEFu) << what;
            }
            // what was written below the capacity is the tree's own
            for (uint32_t i = 0; i + 1 < m; i++) EXPECT_TRUE(same_node(shortv[i], bound[i])) << what << " node " << i;
        }

        // one reference fewer: refused before anything is built
        std::vector<fxrt_bvh_ref> few(prims - 1 + 1);
        few.back().index = 0xDEADBEEFu;
        fxrt_bvh norefs{};
        EXPECT_EQ(fxrt_bvh_build(&norefs, &s.scene, bound.data(), (uint32_t)bound.size(), few.data(), prims - 1),
                  FXRT_ERR_CAPACITY)
            << what;
        EXPECT_EQ(norefs.refs_needed, prims) << what;
        EXPECT_EQ(norefs.nodes_needed, FXRT_BVH_NODE_CAPACITY(prims)) << what;
        EXPECT_EQ(norefs.node_count, 0u) << what;
        EXPECT_EQ(few.back().index, 0xDEADBEEFu) << what << ": a reference written beyond the capacity";
    }
    // static arrays: the macro is a constant expression
    static fxrt_bvh_node table[FXRT_BVH_NODE_CAPACITY(4)];
    EXPECT_EQ(sizeof table / sizeof table[0], 7u);
    EXPECT_EQ(FXRT_BVH_NODE_CAPACITY(0), 1u);
}

// The built-in scenes, with planes (outside the tree), polygons, patches and cones.
TEST(Limits, BvhOfBuiltinScenesAtExactSize)
{
    for (uint32_t b = 0; fxrt_builtin_at(b); b++) {
        fxrt_scene scene;
        fxrt_plane_fit pf[FXRT_BUILTIN_MAX_FITS], tf[FXRT_BUILTIN_MAX_FITS];
        fxrt_cone_fit cf[FXRT_BUILTIN_MAX_FITS];
        fxrt_scene_fits fits = {pf, tf, cf};
        fxrt_render_options o;
        ASSERT_EQ(fxrt_builtin_load(fxrt_builtin_at(b), &scene, &fits, &o), FXRT_OK);
        uint32_t n = fxrt_bvh_primitive_count(&scene);
        std::vector<fxrt_bvh_ref> refs(n);
        fxrt_bvh probe{};
        ASSERT_EQ(fxrt_bvh_build(&probe, &scene, nullptr, 0, refs.data(), n), FXRT_ERR_CAPACITY);
        std::vector<fxrt_bvh_node> nodes(probe.nodes_needed);
        fxrt_bvh bvh{};
        EXPECT_EQ(fxrt_bvh_build(&bvh, &scene, nodes.data(), probe.nodes_needed, refs.data(), n), FXRT_OK);
        if (probe.nodes_needed > 1) {
            std::vector<fxrt_bvh_node> fewer(probe.nodes_needed - 1);
            EXPECT_EQ(fxrt_bvh_build(&bvh, &scene, fewer.data(), probe.nodes_needed - 1, refs.data(), n),
                      FXRT_ERR_CAPACITY);
            EXPECT_EQ(bvh.nodes_needed, probe.nodes_needed);
        }
    }
}

// More bounded primitives than FXRT_BVH_MAX_PRIMITIVES: a range error before
// any array is looked at (the sphere array here is far shorter than its count,
// so reading it would be caught).
TEST(Limits, BvhMaxPrimitives)
{
    VectorScene s;
    s.spheres.push_back({fx_vec3_make(0, 0, 0), FX_ONE, 0});
    ASSERT_EQ(s.prepare(), FXRT_OK);
    fxrt_scene big = s.scene;
    big.sphere_count = FXRT_BVH_MAX_PRIMITIVES + 1u;
    EXPECT_EQ(fxrt_bvh_primitive_count(&big), FXRT_BVH_MAX_PRIMITIVES + 1u);
    fxrt_bvh bvh{};
    fxrt_bvh_ref ref;
    fxrt_bvh_node node;
    EXPECT_EQ(fxrt_bvh_build(&bvh, &big, &node, 1, &ref, 1), FXRT_ERR_RANGE);
    EXPECT_EQ(bvh.node_count, 0u);
    // counts beyond 32 bits saturate rather than wrap to a small number
    fxrt_patch patch{};
    fxrt_cone cone{};
    big.patches = &patch;
    big.cones = &cone;
    big.sphere_count = big.patch_count = big.cone_count = 0x7FFFFFFFu;
    EXPECT_EQ(fxrt_bvh_primitive_count(&big), UINT32_MAX);
    EXPECT_EQ(fxrt_bvh_build(&bvh, &big, &node, 1, &ref, 1), FXRT_ERR_RANGE);
}

// The workspace, for every sampling mode and a few widths: exactly
// fxrt_render_workspace_size bytes render (in an array of exactly that size),
// one byte fewer is a capacity error that writes nothing and sends no row; the
// static FXRT_RENDER_WORKSPACE(width) is enough for every mode.
TEST(Limits, RenderWorkspace)
{
    fxrt_scene scene;
    fxrt_plane_fit pf[FXRT_BUILTIN_MAX_FITS], tf[FXRT_BUILTIN_MAX_FITS];
    fxrt_cone_fit cf[FXRT_BUILTIN_MAX_FITS];
    fxrt_scene_fits fits = {pf, tf, cf};
    fxrt_render_options o;
    ASSERT_EQ(fxrt_builtin_load(&fxrt_builtin_card, &scene, &fits, &o), FXRT_OK);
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

// The adaptive sampler's stack holds 3 x FXRT_ADAPTIVE_MAX_LEVELS + 1 squares:
// more levels are refused, not clamped in silence.
TEST(Limits, AdaptiveLevels)
{
    fxrt_scene scene;
    fxrt_plane_fit pf[FXRT_BUILTIN_MAX_FITS], tf[FXRT_BUILTIN_MAX_FITS];
    fxrt_cone_fit cf[FXRT_BUILTIN_MAX_FITS];
    fxrt_scene_fits fits = {pf, tf, cf};
    fxrt_render_options o;
    ASSERT_EQ(fxrt_builtin_load(&fxrt_builtin_whitted, &scene, &fits, &o), FXRT_OK);
    o.width = 16;
    o.height = 12;
    o.sampling = FXRT_SAMPLING_ADAPTIVE;
    o.adaptive_threshold = 0; // every square splits as deep as it may
    std::vector<uint8_t> ws(fxrt_render_workspace_size(&o));
    for (int levels = 0; levels <= FXRT_ADAPTIVE_MAX_LEVELS + 2; levels++) {
        o.adaptive_levels = (uint8_t)levels;
        Image rows;
        fxrt_row_output out = {keep_row, &rows};
        fxrt_status st = fxrt_render(&scene, &o, ws.data(), ws.size(), &out, nullptr);
        EXPECT_EQ(st, levels <= FXRT_ADAPTIVE_MAX_LEVELS ? FXRT_OK : FXRT_ERR_ARGUMENT) << levels;
    }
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

// A PPM writer not set up by fxrt_ppm_begin (width 0) writes no P3 line at
// line[-1]: it refuses the row.
TEST(Limits, PpmRowOfWidthZero)
{
    fxrt_ppm ppm{};
    ppm.text = 1;
    int calls = 0;
    ppm.sink = [](void *context, const uint8_t *, size_t) {
        ++*static_cast<int *>(context);
        return 0;
    };
    ppm.context = &calls;
    uint8_t rgb[3] = {1, 2, 3};
    EXPECT_NE(fxrt_ppm_row(&ppm, 0, rgb, 0), 0);
    EXPECT_EQ(calls, 0);
}

// Rows go to a PPM file top to bottom, each where it belongs: a row out of turn
// (row 99 of a 2-row image, one again, one skipped) or beyond the height is
// refused with nothing written, in P6 and P3 alike.
TEST(Limits, PpmRowsInTurn)
{
    for (int text = 0; text < 2; text++) {
        std::string bytes;
        fxrt_ppm ppm;
        auto sink = [](void *context, const uint8_t *b, size_t n) {
            static_cast<std::string *>(context)->append(reinterpret_cast<const char *>(b), n);
            return 0;
        };
        ASSERT_EQ(fxrt_ppm_begin(&ppm, sink, &bytes, 2, 2, text), FXRT_OK);
        const size_t header = bytes.size();
        uint8_t rgb[6] = {1, 2, 3, 4, 5, 6};
        EXPECT_NE(fxrt_ppm_row(&ppm, 99, rgb, 2), 0) << "row 99 of a 2-row image";
        EXPECT_NE(fxrt_ppm_row(&ppm, 1, rgb, 2), 0) << "row 1 before row 0";
        EXPECT_NE(fxrt_ppm_row(&ppm, 0, rgb, 3), 0) << "a row of another width";
        EXPECT_EQ(bytes.size(), header) << "nothing written for a refused row";
        EXPECT_EQ(fxrt_ppm_row(&ppm, 0, rgb, 2), 0);
        EXPECT_NE(fxrt_ppm_row(&ppm, 0, rgb, 2), 0) << "row 0 again";
        EXPECT_EQ(fxrt_ppm_row(&ppm, 1, rgb, 2), 0);
        const size_t whole = bytes.size();
        EXPECT_NE(fxrt_ppm_row(&ppm, 2, rgb, 2), 0) << "a row beyond the height";
        EXPECT_EQ(bytes.size(), whole);
        EXPECT_EQ(whole - header, text ? 2 * std::string("1 2 3 4 5 6\n").size() : 12u);
    }
}

// ---- the NFF reader ----

namespace {

const char *const kEveryArray = "v\nfrom 0 0 5\nat 0 0 0\nup 0 1 0\nangle 40\nresolution 8 6\n"
                                "l 1 2 3\nl 4 5 6 0.5 0.5 0.5\n"
                                "f 1 0 0 0.8 0.2 10 0 1\ns 0 0 0 1\ns 2 0 0 0.5\n"
                                "f 0 1 0 0.8 0 0 0.5 1.5\n"
                                "p 4\n-1 -1 -2\n1 -1 -2\n1 1 -2\n-1 1 -2\n"
                                "pp 4\n0 0 1 0 0 1\n1 0 1 0 0 1\n1 1 1 0 0 1\n0 1 1 0 0 1\n"
                                "c\n0 0 0 0.5\n0 1 0 0.25\n"
                                "p 3\n0 0 3\n1 0 3\n0 1 3\n";

std::string repeat(const std::string &line, size_t n)
{
    std::string s;
    s.reserve(line.size() * n);
    for (size_t i = 0; i < n; i++) s += line;
    return s;
}

} // namespace

// Every array of the reader: exactly the room the file needs loads; one entry
// fewer in any one array is a capacity error naming that array, its room and
// what the file needs, with nothing stored (arrays of exactly the capacity).
TEST(Limits, NffArraysAtExactSize)
{
    const fxrt_nff_counts need = {2, 2, 2, 7, 2, 1, 2};
    Loaded probe(fxrt_nff_counts{}, 0);
    EXPECT_EQ(probe.load(kEveryArray), FXRT_ERR_CAPACITY);
    EXPECT_EQ(std::memcmp(&probe.info.needed, &need, sizeof need), 0) << "what the file needs";
    Loaded exact(need, 0);
    ASSERT_EQ(exact.load(kEveryArray), FXRT_OK) << exact.info.error.message;
    EXPECT_EQ(exact.scene.polygon_count, 2u);
    EXPECT_EQ(exact.scene.vertex_count, 7u);
    EXPECT_EQ(exact.scene.patch_count, 2u);
    const char *names[] = {"materials", "spheres", "polygons", "polygon vertices", "patches", "cones", "lights"};
    for (int which = 0; which < 7; which++) {
        fxrt_nff_counts c = need;
        uint32_t *field[] = {&c.materials, &c.spheres, &c.polygons, &c.vertices, &c.patches, &c.cones, &c.lights};
        uint32_t n = *field[which];
        (*field[which])--;
        Loaded l(c, 0);
        EXPECT_EQ(l.load(kEveryArray), FXRT_ERR_CAPACITY) << names[which];
        EXPECT_EQ(l.info.error.status, FXRT_ERR_CAPACITY);
        EXPECT_EQ(l.info.error.problem, (uint32_t)FXRT_NFF_PROBLEM_NONE);
        std::string says = std::string("too many ") + names[which] + ": room for " + std::to_string(n - 1) +
                           ", the file needs " + std::to_string(n);
        EXPECT_EQ(std::string(l.info.error.message), says) << names[which];
        EXPECT_EQ(std::memcmp(&l.info.needed, &need, sizeof need), 0) << names[which];
        EXPECT_EQ(l.scene.material_count + l.scene.sphere_count + l.scene.light_count, 0u);
    }
}

// A message longer than FXRT_NFF_MESSAGE_SIZE ends in "...", never cut off
// unseen; the counts, which come first, are all there.
TEST(Limits, NffMessageCutVisibly)
{
    std::string text = "f 1 1 1 1 0 0 0 1\np 20000\n" + repeat("0 0 0\n", 20000) +
                       "s 0 0 0 1\nc\n0 0 0 1\n0 1 0 1\npp 3\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\nl 0 5 0\n";
    Loaded l(fxrt_nff_counts{1, 0, 1, 10000, 0, 0, 0}, 0);
    EXPECT_EQ(l.load(text), FXRT_ERR_CAPACITY);
    std::string m = l.info.error.message;
    EXPECT_EQ(m.size(), (size_t)FXRT_NFF_MESSAGE_SIZE - 1);
    EXPECT_EQ(m.substr(0, 63), "too many polygon vertices: room for 10000, the file needs 20000") << m;
    EXPECT_EQ(m.substr(m.size() - 3), "...") << m;
    // one that fits has no dots
    Loaded fits(fxrt_nff_counts{1, 1, 1, 10000, 1, 1, 1}, 0);
    EXPECT_EQ(fits.load(text), FXRT_ERR_CAPACITY);
    EXPECT_EQ(std::string(fits.info.error.message), "too many polygon vertices: room for 10000, the file needs 20000");
}

// One image limit for the reader and the renderer: an NFF resolution of
// FXRT_MAX_IMAGE_SIZE a side loads and sets up a view, one pixel more is a range
// error at that number, naming the limit (so fxrt never gets a size that
// fxrt_view_setup and fxrt_render would refuse after the file was read).
TEST(Limits, NffResolutionIsTheImageLimit)
{
    const std::string limit = std::to_string(FXRT_MAX_IMAGE_SIZE), over = std::to_string(FXRT_MAX_IMAGE_SIZE + 1);
    const std::string view = "v\nfrom 0 0 5\nat 0 0 0\nup 0 1 0\nangle 40\n";
    Loaded fits(fxrt_nff_counts{1, 1, 0, 0, 0, 0, 0}, 0);
    ASSERT_EQ(fits.load(view + "resolution " + limit + " " + limit + "\ns 0 0 0 1\n"), FXRT_OK) << fits.info.error.message;
    EXPECT_EQ(fits.info.width, FXRT_MAX_IMAGE_SIZE);
    EXPECT_EQ(fits.info.height, FXRT_MAX_IMAGE_SIZE);
    fxrt_view v;
    EXPECT_EQ(fxrt_view_setup(&fits.scene.camera, fits.info.width, fits.info.height, &v), FXRT_OK);
    EXPECT_EQ(fxrt_view_setup(&fits.scene.camera, fits.info.width + 1, fits.info.height, &v), FXRT_ERR_ARGUMENT);
    for (int which = 0; which < 2; which++) {
        std::string line = "resolution " + (which ? limit + " " + over : over + " " + limit);
        Loaded l(fxrt_nff_counts{1, 1, 0, 0, 0, 0, 0}, 0);
        EXPECT_EQ(l.load(view + line + "\ns 0 0 0 1\n"), FXRT_ERR_RANGE) << line;
        EXPECT_EQ(l.info.error.status, FXRT_ERR_RANGE) << line;
        EXPECT_EQ(l.info.error.problem, (uint32_t)FXRT_NFF_PROBLEM_NONE) << line;
        EXPECT_EQ(l.info.error.line, 6u) << line;
        EXPECT_EQ(l.info.error.column, which ? 12u + limit.size() + 1u : 12u) << line;
        EXPECT_EQ(std::string(l.info.error.message), "the resolution must be from 1 to " + limit + " pixels") << line;
    }
}

// Vertices per polygon are 16 bits: 65535 load (and the count is not wrapped),
// 65536 are an error that says so.
TEST(Limits, NffVerticesPerPolygon)
{
    for (uint32_t n : {65535u, 65536u}) {
        std::string text = "p " + std::to_string(n) + "\n";
        for (uint32_t i = 0; i < n; i++) {
            double a = 2 * std::acos(-1.0) * i / n;
            char line[64];
            std::snprintf(line, sizeof line, "%.6f %.6f 0\n", std::cos(a), std::sin(a));
            text += line;
        }
        Loaded l(fxrt_nff_counts{1, 0, 1, n, 0, 0, 0}, 0);
        fxrt_status st = l.load(text);
        if (n == 65535) {
            ASSERT_EQ(st, FXRT_OK) << l.info.error.message;
            EXPECT_EQ(l.scene.polygons[0].count, 65535u);
        } else {
            EXPECT_EQ(st, FXRT_ERR_RANGE);
            EXPECT_STREQ(l.info.error.message, "a polygon of more than 65535 vertices");
        }
    }
}

// Material indices are 16 bits: 65535 'f' load, 65536 are an error that says so.
TEST(Limits, NffMaterials)
{
    for (uint32_t n : {65535u, 65536u}) {
        std::string text = repeat("f 1 1 1 1 0 0 0 1\n", n) + "s 0 0 0 1\n";
        Loaded l(fxrt_nff_counts{n, 1, 0, 0, 0, 0, 0}, 0);
        fxrt_status st = l.load(text);
        if (n == 65535) {
            ASSERT_EQ(st, FXRT_OK) << l.info.error.message;
            EXPECT_EQ(l.scene.spheres[0].material, 65534u);
        } else {
            EXPECT_EQ(st, FXRT_ERR_RANGE);
            EXPECT_STREQ(l.info.error.message, "more than 65535 materials (f): the index has 16 bits");
        }
    }
}

// Each of n lights gives 1/sqrt(n) of its colour (the SPD convention) also
// beyond 32767 lights, where n is no Q16.16 number (so it must not be clamped).
TEST(Limits, NffWeightOfManyLights)
{
    for (uint32_t n : {1u, 3u, 32767u, 32768u, 40000u, 200000u}) {
        std::string text = repeat("l 0 9 0\n", n) + "s 0 0 0 1\n";
        Loaded l(fxrt_nff_counts{1, 1, 0, 0, 0, 0, n}, 0);
        ASSERT_EQ(l.load(text), FXRT_OK) << n << ": " << l.info.error.message;
        long double exact = 1.0L / std::sqrt((long double)n);
        long double got = to_ld(l.scene.lights[n - 1].color.x);
        if (kFixed)
            EXPECT_LE(std::fabs(got - exact), kUlp) << n;
        else
            EXPECT_NEAR((double)got, (double)exact, 1e-6 * (double)exact) << n;
    }
}
