// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 the fxrt authors
// test_bvh.cpp - the BVH against brute force: for random rays in every SPD
// scene (every size, from FXRT_SPD_DIR, default ../shared/spd) and in the
// built-in scenes, the nearest hit (t, kind, index) and the shadow answer are the
// same with and without the tree, and with and without a shadow cache; the build
// stays within its node capacity and its depth bound, and every primitive is in
// one leaf, or is a copy of one that is.
#include "test_support.h"
#include <memory>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "fxrt_builtin.h"
#include "fxrt_bvh.h"
#include "fxrt_intersect.h"
#include "fxrt_nff.h"
#include "fxrt_render.h"

#include <dirent.h>

namespace {

struct Tree {
    std::vector<fxrt_bvh_node> nodes;
    std::vector<fxrt_bvh_ref> refs;
    fxrt_bvh bvh{};
    fxrt_status build(const fxrt_scene &scene)
    {
        uint32_t n = fxrt_bvh_primitive_count(&scene);
        nodes.assign(n ? 2 * n - 1 : 1, fxrt_bvh_node{});
        refs.assign(n ? n : 1, fxrt_bvh_ref{});
        return fxrt_bvh_build(&bvh, &scene, nodes.data(), (uint32_t)nodes.size(), refs.data(), n);
    }
};

// What makes primitives copies to the tree: kind, the bits of their numbers,
// and the sides they are seen from.
std::vector<uint64_t> shape_key(const fxrt_scene &scene, uint8_t kind, uint32_t index)
{
    std::vector<uint64_t> key{kind};
    auto add = [&](fx_real v) {
        uint64_t bits = 0;
        std::memcpy(&bits, &v, sizeof v);
        key.push_back(bits);
    };
    auto add_vec = [&](fx_vec3 v) { add(v.x), add(v.y), add(v.z); };
    uint16_t material = 0;
    if (kind == FXRT_KIND_SPHERE) {
        const fxrt_sphere &x = scene.spheres[index];
        add_vec(x.center), add(x.radius), material = x.material;
    } else if (kind == FXRT_KIND_POLYGON) {
        const fxrt_polygon &x = scene.polygons[index];
        key.push_back(x.count);
        for (uint32_t i = 0; i < x.count; i++) add_vec(scene.vertices[x.first + i]);
        material = x.material;
    } else if (kind == FXRT_KIND_PATCH) {
        const fxrt_patch &x = scene.patches[index];
        for (int k = 0; k < 3; k++) add_vec(x.vertex[k]), add_vec(x.normal[k]);
        material = x.material;
    } else {
        const fxrt_cone &x = scene.cones[index];
        add_vec(x.base), add_vec(x.apex), add(x.base_radius), add(x.apex_radius), material = x.material;
    }
    const fxrt_material &m = scene.materials[material];
    key.push_back(m.two_sided || m.transmit > 0);
    return key;
}

// Every primitive at most once in the leaves, and one that is in none a copy of
// one of lower index that is (two of them, for a sphere: a shadow feeler may
// skip one); children after their parents, depth and node count within bounds.
// Returns how many primitives the leaves hold.
uint32_t check_structure(const fxrt_scene &scene, const fxrt_bvh &bvh, const std::string &what)
{
    uint32_t n = fxrt_bvh_primitive_count(&scene);
    EXPECT_EQ(bvh.ref_count, n) << what;
    if (n == 0 || bvh.ref_count != n) return 0;
    EXPECT_LE(bvh.node_count, 2 * n - 1) << what;
    EXPECT_LE(bvh.depth, (uint32_t)FXRT_BVH_MAX_DEPTH) << what;
    std::set<std::pair<int, uint32_t>> seen;
    std::vector<std::pair<uint32_t, uint32_t>> todo{{0, 0}};
    uint32_t deepest = 0, leaf_refs = 0;
    while (!todo.empty()) {
        auto [i, d] = todo.back();
        todo.pop_back();
        EXPECT_LT(i, bvh.node_count) << what;
        if (i >= bvh.node_count) return 0;
        const fxrt_bvh_node &node = bvh.nodes[i];
        deepest = std::max(deepest, d);
        if (node.count == 0) {
            EXPECT_GT(node.index, i) << what;
            EXPECT_LT(node.index + 1, bvh.node_count) << what;
            if (node.index <= i || node.index + 1 >= bvh.node_count) return 0;
            todo.push_back({node.index, d + 1});
            todo.push_back({node.index + 1, d + 1});
        } else {
            EXPECT_LE(node.index + node.count, bvh.ref_count) << what;
            if (node.index + node.count > bvh.ref_count) return 0;
            for (uint32_t k = node.index; k < node.index + node.count; k++)
                seen.insert({bvh.refs[k].kind, bvh.refs[k].index});
            leaf_refs += node.count;
        }
    }
    EXPECT_EQ(deepest, bvh.depth) << what;
    EXPECT_EQ(seen.size(), (size_t)leaf_refs) << what << ": a primitive in two leaves";
    if (leaf_refs == n) return leaf_refs;
    // the ones left out: copies of ones in the leaves
    std::map<std::vector<uint64_t>, std::vector<uint32_t>> in_leaves; // indices, ascending
    for (const auto &p : seen) in_leaves[shape_key(scene, (uint8_t)p.first, p.second)].push_back(p.second);
    std::set<std::pair<int, uint32_t>> all;
    for (uint32_t k = 0; k < bvh.ref_count; k++) all.insert({bvh.refs[k].kind, bvh.refs[k].index});
    EXPECT_EQ(all.size(), (size_t)n) << what << ": the references name every primitive once";
    for (const auto &p : all) {
        if (seen.count(p)) continue;
        const std::vector<uint32_t> &copies = in_leaves[shape_key(scene, (uint8_t)p.first, p.second)];
        size_t lower = (size_t)(std::lower_bound(copies.begin(), copies.end(), p.second) - copies.begin());
        EXPECT_GE(lower, p.first == FXRT_KIND_SPHERE ? 2u : 1u)
            << what << ": kind " << p.first << " index " << p.second << " is in no leaf, with " << lower
            << " copies of lower index in one";
    }
    return leaf_refs;
}

long double lerp(long double a, long double b, long double u) { return a + (b - a) * u; }

fx_vec3 unit_direction(std::mt19937 &rng)
{
    std::uniform_real_distribution<double> u(-1, 1);
    std::uniform_int_distribution<int> pick(0, 9);
    int p = pick(rng);
    if (p == 0) { // along an axis: two zero components
        int axis = (int)(rng() % 3);
        fx_real s = rng() & 1 ? FX_ONE : -FX_ONE;
        return fx_vec3_make(axis == 0 ? s : 0, axis == 1 ? s : 0, axis == 2 ? s : 0);
    }
    for (;;) {
        double x = u(rng), y = u(rng), z = u(rng);
        if (p == 1) x = 0; // one zero component
        if (p == 2) { y = 1e-4 * y; } // a tiny one (below the reciprocal's range in fixed point)
        double l = x * x + y * y + z * z;
        if (l < 0.01 || l > 1) continue;
        fx_vec3 d = fx_vec3_normalize(fx_vec3_make(from_ld(x), from_ld(y), from_ld(z)));
        if (fx_vec3_dot(d, d) > 0) return d;
    }
}

struct Counts {
    long rays = 0, hits = 0, blocked = 0, cached = 0; // cached: blocked by the cached occluder
};

// Random rays from inside and around the root box, and from surface points.
void compare(const fxrt_scene &brute, const std::string &what, int rays, Counts *counts)
{
    Tree tree;
    ASSERT_EQ(tree.build(brute), FXRT_OK) << what;
    check_structure(brute, tree.bvh, what);
    fxrt_scene fast = brute;
    fast.bvh = &tree.bvh;
    long double lo[3], hi[3];
    for (int a = 0; a < 3; a++) {
        lo[a] = tree.bvh.node_count ? to_ld(tree.nodes[0].lo[a]) : -1;
        hi[a] = tree.bvh.node_count ? to_ld(tree.nodes[0].hi[a]) : 1;
    }
    std::mt19937 rng(12345);
    std::uniform_real_distribution<double> u(0, 1);
    fx_vec3 last_point = fx_vec3_make(0, 0, 0);
    bool have_point = false;
    fxrt_occluder cache_brute = FXRT_NO_OCCLUDER, cache_fast = FXRT_NO_OCCLUDER;
    for (int k = 0; k < rays; k++) {
        fxrt_ray ray;
        int mode = (int)(rng() % 3);
        if (mode == 2 && have_point) {
            ray.origin = last_point;
        } else {
            long double grow = mode == 0 ? 0 : 1; // outside: the box grown by its size each way
            fx_real c[3];
            for (int a = 0; a < 3; a++) {
                long double e = (hi[a] - lo[a]) * grow;
                c[a] = from_ld(lerp(lo[a] - e, hi[a] + e, u(rng)));
            }
            ray.origin = fx_vec3_make(c[0], c[1], c[2]);
        }
        ray.direction = unit_direction(rng);
        ray.t_min = rng() % 4 == 0 ? FX_CONST(0.01) : FX_EPSILON;
        fx_real t_max = rng() % 4 == 0 ? from_ld(u(rng) * (hi[0] - lo[0] + hi[1] - lo[1])) : FX_MAX;
        fxrt_hit a{}, b{};
        fxrt_counts counts_a{}, counts_b{};
        int ha = fxrt_scene_hit(&brute, &ray, t_max, &a, &counts_a);
        int hb = fxrt_scene_hit(&fast, &ray, t_max, &b, &counts_b);
        ASSERT_EQ(ha, hb) << what << " ray " << k;
        ASSERT_EQ(counts_a.box_tests, 0u) << what;
        ASSERT_EQ(counts_a.tests[FXRT_KIND_SPHERE], brute.sphere_count) << what;
        if (tree.bvh.node_count > 0) {
            ASSERT_GE(counts_b.box_tests, 1u) << what << " ray " << k;
        }
        ASSERT_LE(counts_b.node_visits, counts_b.box_tests) << what << " ray " << k;
        if (ha) {
            ASSERT_EQ(a.t, b.t) << what << " ray " << k;
            ASSERT_EQ(a.kind, b.kind) << what << " ray " << k;
            ASSERT_EQ(a.index, b.index) << what << " ray " << k;
            ASSERT_EQ(a.material, b.material) << what << " ray " << k;
            ASSERT_EQ(a.normal.x, b.normal.x) << what << " ray " << k;
            ASSERT_EQ(a.normal.y, b.normal.y) << what << " ray " << k;
            ASSERT_EQ(a.normal.z, b.normal.z) << what << " ray " << k;
            last_point = a.point;
            have_point = true;
            counts->hits++;
        }
        int32_t skip = brute.sphere_count && rng() % 2 ? (int32_t)(rng() % brute.sphere_count) : -1;
        int ba = fxrt_scene_blocked(&brute, &ray, t_max, skip, nullptr, nullptr);
        int bb = fxrt_scene_blocked(&fast, &ray, t_max, skip, nullptr, nullptr);
        ASSERT_EQ(ba, bb) << what << " ray " << k << " skip " << skip;
        // the shadow cache: what blocked an earlier ray is tried first, same answers
        fxrt_occluder before = cache_brute;
        ASSERT_EQ(fxrt_scene_blocked(&brute, &ray, t_max, skip, &cache_brute, nullptr), ba)
            << what << " ray " << k << " cached " << before;
        before = cache_fast;
        ASSERT_EQ(fxrt_scene_blocked(&fast, &ray, t_max, skip, &cache_fast, nullptr), ba)
            << what << " ray " << k << " cached " << before;
        if (ba) {
            ASSERT_NE(cache_fast, FXRT_NO_OCCLUDER) << what << " ray " << k;
            counts->cached += cache_fast == before;
        }
        counts->blocked += ba;
        counts->rays++;
    }
}

// An SPD scene loaded into arrays of the size it needs.
struct NffScene {
    std::unique_ptr<NffArrays> storage;
    fxrt_scene scene{};
    fxrt_nff_info info{};
    fxrt_status load(const std::string &text, const fxrt_nff_options &o)
    {
        fxrt_nff_arrays none{};
        fxrt_status s = fxrt_nff_load_buffer(text.data(), text.size(), &o, &none, &scene, &info);
        if (s != FXRT_ERR_CAPACITY) return s;
        storage.reset(new NffArrays(info.needed));
        return fxrt_nff_load_buffer(text.data(), text.size(), &o, &storage->arrays, &scene, &info);
    }
};

// The reader's options of these tests: polygons without area left out, and
// opaque surfaces seen from one side or both.
fxrt_nff_options reader_options(int two_sided)
{
    fxrt_nff_options o;
    fxrt_nff_defaults(&o);
    o.drop_degenerate = 1;
    o.two_sided = (uint8_t)two_sided;
    return o;
}

} // namespace

// Every SPD file of NFF.md: the size-1 files with both sidedness conventions and
// many rays, the benchmark sizes (up to 9,400 primitives, each brute-force ray
// testing all of them) with fewer.
TEST(BvhSpd, SameHitsAsBruteForce)
{
    const char *names[] = {"balls_1", "balls_2", "balls_3", "balls_4", "gears_1", "gears_4",
                           "mount_1", "mount_6", "rings_1", "rings_7", "teapot_1", "teapot_6",
                           "tetra_1", "tetra_6", "tree_1", "tree_11"};
    // under the sanitizers every brute-force test costs ten times as much
    const bool sanitized = std::string(FXRT_TEST_CONFIG).find("asan") != std::string::npos;
    const int large_rays = sanitized ? 200 : 1000;
    bool ok = false;
    std::string text = read_file(spd_dir() + "/balls_1.nff", &ok);
    if (!ok)
        GTEST_SKIP() << "the SPD files are not in " << spd_dir() << " (set FXRT_SPD_DIR)";
    Counts counts;
    for (const char *name : names) {
        text = read_file(spd_dir() + "/" + name + ".nff", &ok);
        ASSERT_TRUE(ok) << name;
        bool small = std::string(name).back() == '1';
        for (int two_sided = 0; two_sided < 2; two_sided++) {
            if (!small && two_sided != (std::string(name).compare(0, 2, "te") == 0)) // teapot, tetra: two-sided
                continue;
            fxrt_nff_options o = reader_options(two_sided);
            NffScene s;
            ASSERT_EQ(s.load(text, o), FXRT_OK) << name << ": " << s.info.error.message;
            compare(s.scene, std::string(name) + (two_sided ? " two-sided" : " one-sided"),
                    small ? 3000 : large_rays, &counts);
        }
    }
    EXPECT_GT(counts.hits, counts.rays / 10) << "the rays should hit something often";
    EXPECT_GT(counts.blocked, counts.rays / 10);
    EXPECT_GT(counts.cached, 0) << "some feelers should be blocked by the cached occluder";
}

TEST(Bvh, BuiltinScenesSameHitsAsBruteForce)
{
    Counts counts;
    for (uint32_t i = 0; fxrt_builtin_at(i); i++) {
        const fxrt_builtin *b = fxrt_builtin_at(i);
        fxrt_scene scene;
        fxrt_plane_fit polygon_fits[FXRT_BUILTIN_MAX_FITS], patch_fits[FXRT_BUILTIN_MAX_FITS];
        fxrt_cone_fit cone_fits[FXRT_BUILTIN_MAX_FITS];
        fxrt_scene_fits fits = {polygon_fits, patch_fits, cone_fits};
        fxrt_render_options options;
        ASSERT_EQ(fxrt_builtin_load(b, &scene, &fits, &options), FXRT_OK) << b->name;
        EXPECT_EQ(scene.bvh, nullptr) << b->name << ": built-in scenes come without a tree";
        compare(scene, b->name, 4000, &counts);
    }
    EXPECT_GT(counts.hits, counts.rays / 10);
}

// What the fuzzer found (fuzz/findings/*.nff, make fuzz): each file loaded both
// ways round (one- and two-sided), its random rays against brute force, and its
// image with the tree and without the same, in every sampling mode.
TEST(BvhRegressions, FuzzFindings)
{
    const std::string dir = "fuzz/findings";
    DIR *d = opendir(dir.c_str());
    ASSERT_NE(d, nullptr) << "run the tests from the project's root (" << dir << ")";
    std::vector<std::string> files;
    while (dirent *e = readdir(d)) {
        std::string name = e->d_name;
        if (name.size() > 4 && name.substr(name.size() - 4) == ".nff") files.push_back(dir + "/" + name);
    }
    closedir(d);
    ASSERT_FALSE(files.empty());
    Counts counts;
    for (const std::string &file : files) {
        bool ok = false;
        std::string text = read_file(file, &ok);
        ASSERT_TRUE(ok) << file;
        for (int two_sided = 0; two_sided < 2; two_sided++) {
            fxrt_nff_options o = reader_options(two_sided);
            NffScene s;
            ASSERT_EQ(s.load(text, o), FXRT_OK) << file << ": " << s.info.error.message;
            compare(s.scene, file, 3000, &counts);
            Tree tree;
            ASSERT_EQ(tree.build(s.scene), FXRT_OK);
            // 8x6 is fuzz_render's size, whose pixels hit the rays it found
            for (unsigned run = 0; run < 8; run++) {
                uint8_t sampling = (uint8_t)(run % 4);
                fxrt_render_options r;
                fxrt_render_defaults(&r);
                r.width = run < 4 ? 8 : 32;
                r.height = run < 4 ? 6 : 24;
                r.trace.depth = 5;
                r.trace.min_weight = 0;
                r.sampling = sampling;
                std::vector<uint8_t> images[2];
                for (int use_tree = 0; use_tree < 2; use_tree++) {
                    fxrt_scene scene = s.scene;
                    scene.bvh = use_tree ? &tree.bvh : nullptr;
                    images[use_tree] = render_rgb(scene, r);
                }
                EXPECT_EQ(images[0], images[1]) << file << " " << r.width << "x" << r.height << " sampling "
                                                << int(sampling) << " two-sided " << two_sided;
            }
        }
    }
}

// Spheres only: the tree needs no fits.
struct Spheres {
    fxrt_material material{};
    std::vector<fxrt_sphere> spheres;
    fxrt_scene scene{};
    explicit Spheres(std::vector<fxrt_sphere> s) : spheres(std::move(s))
    {
        material.color = fx_vec3_make(FX_ONE, FX_ONE, FX_ONE);
        material.diffuse = FX_ONE;
        scene.materials = &material;
        scene.material_count = 1;
        scene.spheres = spheres.data();
        scene.sphere_count = (uint32_t)spheres.size();
    }
};

// Copies of a primitive that no box can tell apart, of every kind (a flared cone
// too), one- and two-sided, among concentric spheres (boxes about one centre, of every size)
// and distinct ones: the same hits and shadows as brute force, the skipped
// sphere of a shadow feeler among them, and the copies' references in no leaf
// but the lowest (two for spheres).
TEST(BvhCopies, SameHitsAsBruteForce)
{
    VectorScene v;
    fxrt_material two_sided = plain_material();
    two_sided.two_sided = 1;
    v.materials.push_back(two_sided);
    std::mt19937 rng(16);
    fx_vec3 tri[3] = {vec(-1, 0, -4), vec(1, 0.2L, -4.5L), vec(0, 1.5L, -4)};
    for (int i = 0; i < 300; i++) {
        uint16_t m = (uint16_t)(i % 3 == 0);
        v.spheres.push_back({vec(0.5L, 0.5L, -5), FX_HALF, m});
        v.polygons.push_back({(uint32_t)v.vertices.size(), 3, m});
        v.vertices.insert(v.vertices.end(), tri, tri + 3);
        fxrt_patch p{};
        for (int k = 0; k < 3; k++) p.vertex[k] = fx_vec3_add(tri[k], vec(0, -1, 0)), p.normal[k] = vec(0, 0, 1);
        p.normal[1] = fx_vec3_normalize(vec(0.3L, 0, 1));
        p.material = m;
        v.patches.push_back(p);
        v.cones.push_back({vec(-1, -1, -5), vec(-1, 0, -5.5L), FX_CONST(0.4), FX_CONST(0.1), m});
        v.cones.push_back({vec(1, 1, -5), vec(1, 1.05L, -5), FX_CONST(0.1), FX_CONST(0.9), m}); // flared: slope 16
        v.spheres.push_back({vec(1, -1, -6), from_ld(0.01L + i / 400.0L), m}); // concentric
    }
    for (int i = 0; i < 50; i++) {
        long double x = (long double)(rng() % 400) / 100 - 2, y = (long double)(rng() % 400) / 100 - 2;
        long double z = -4 - (long double)(rng() % 300) / 100;
        v.spheres.push_back({vec(x, y, z), FX_CONST(0.1), (uint16_t)(rng() % 2)});
    }
    ASSERT_EQ(v.prepare(), FXRT_OK);
    Tree tree;
    ASSERT_EQ(tree.build(v.scene), FXRT_OK);
    uint32_t in_leaves = check_structure(v.scene, tree.bvh, "copies");
    std::printf("copies: %u of %u primitives in the leaves, %u nodes, depth %u\n", in_leaves,
                fxrt_bvh_primitive_count(&v.scene), tree.bvh.node_count, tree.bvh.depth);
    // of each set of copies, one- and two-sided, the lowest (of spheres two), the
    // concentric and the distinct spheres all
    EXPECT_EQ(in_leaves, 2u * 2 + 2 * 4 + 300 + 50) << "the copies should be left out";
    Counts counts;
    compare(v.scene, "copies", 4000, &counts);
    EXPECT_GT(counts.hits, counts.rays / 10);
    EXPECT_GT(counts.blocked, counts.rays / 10);
}

// 20,000 copies of one sphere (a tree that kept one leaf of them all would make
// every ray visit every node) cost a ray no more node visits and tests
// than 20,000 distinct spheres in a box of the same size (the goal: at most 10
// times as many), and render the brute-force image at 8x8.
TEST(BvhCopies, CostNoMoreThanDistinctSpheres)
{
    const int n = 20000;
    double per_ray[2][2]; // [copies, distinct][node visits, tests]
    std::mt19937 rng(500000);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int distinct = 0; distinct < 2; distinct++) {
        VectorScene v;
        v.materials[0].specular = FX_CONST(0.3); // mirror rays too
        v.materials[0].reflect = FX_CONST(0.3);
        v.lights.push_back(point_light(vec(3, 4, 0), vec(1, 1, 1)));
        for (int i = 0; i < n; i++) {
            double x = u(rng), y = u(rng), z = u(rng); // in turn (the order of arguments is open)
            v.spheres.push_back(distinct ? fxrt_sphere{vec(x, y, -5 + z), FX_CONST(0.01), 0}
                                         : fxrt_sphere{vec(0, 0, -5), FX_ONE, 0});
        }
        ASSERT_EQ(v.prepare(), FXRT_OK);
        Tree tree;
        ASSERT_EQ(tree.build(v.scene), FXRT_OK);
        fxrt_scene fast = v.scene;
        fast.bvh = &tree.bvh;
        fxrt_stats stats{};
        std::vector<uint8_t> image = render_rgb(fast, 8, 8, &stats);
        double rays = (double)(stats.primary_rays + stats.shadow_rays + stats.reflected_rays + stats.refracted_rays);
        per_ray[distinct][0] = (double)stats.node_visits / rays;
        per_ray[distinct][1] = (double)stats.tests[FXRT_KIND_SPHERE] / rays;
        std::printf("%d %s spheres: %u nodes, %.0f rays, per ray %.2f node visits, %.2f sphere tests\n", n,
                    distinct ? "distinct" : "identical", tree.bvh.node_count, rays, per_ray[distinct][0],
                    per_ray[distinct][1]);
        EXPECT_EQ(image, render_rgb(v.scene, 8, 8)) << (distinct ? "distinct" : "identical")
                                                   << ": the tree changed the image";
    }
    EXPECT_LE(per_ray[0][0], 10 * per_ray[1][0]);
    EXPECT_LE(per_ray[0][1], 10 * per_ray[1][1]);
}

TEST(Bvh, CapacityAndDepthBound)
{
    std::mt19937 rng(7);
    std::vector<std::pair<std::string, std::vector<fxrt_sphere>>> cases;
    std::vector<fxrt_sphere> same(1000), line(3000), random(2000), one(1);
    for (auto &s : same) s = {fx_vec3_make(FX_ONE, 2 * FX_ONE, 3 * FX_ONE), FX_HALF, 0};
    for (size_t i = 0; i < line.size(); i++) { // ever closer together: lopsided SAH splits
        long double x = 16000.0L * (1 - std::pow(0.995L, (long double)i));
        line[i] = {fx_vec3_make(from_ld(x), 0, 0), FX_CONST(0.001), 0};
    }
    for (auto &s : random)
        s = {fx_vec3_make(from_ld((int)(rng() % 20000) - 10000), from_ld((int)(rng() % 200) - 100),
                          from_ld((int)(rng() % 20000) - 10000)),
             from_ld(1 + rng() % 50), 0};
    one[0] = {fx_vec3_make(0, 0, 0), FX_ONE, 0};
    cases = {{"same centre", same}, {"line", line}, {"random", random}, {"one", one}};
    Counts counts;
    for (auto &c : cases) {
        Spheres s(c.second);
        uint32_t n = (uint32_t)c.second.size();
        // room for exactly 2n - 1 nodes, and a guard behind it that must stay untouched
        std::vector<fxrt_bvh_node> nodes(2 * n - 1 + 4);
        std::vector<fxrt_bvh_ref> refs(n + 4);
        for (size_t i = 2 * n - 1; i < nodes.size(); i++) nodes[i].index = nodes[i].count = 0xDEADBEEFu;
        for (size_t i = n; i < refs.size(); i++) refs[i].index = 0xDEADBEEFu;
        fxrt_bvh bvh;
        ASSERT_EQ(fxrt_bvh_build(&bvh, &s.scene, nodes.data(), 2 * n - 1, refs.data(), n), FXRT_OK) << c.first;
        for (size_t i = 2 * n - 1; i < nodes.size(); i++) EXPECT_EQ(nodes[i].index, 0xDEADBEEFu) << c.first;
        for (size_t i = n; i < refs.size(); i++) EXPECT_EQ(refs[i].index, 0xDEADBEEFu) << c.first;
        check_structure(s.scene, bvh, c.first);
        // too small: an error, and nothing written beyond the capacity given
        uint32_t used = bvh.node_count;
        if (used > 1) {
            for (auto &nd : nodes) nd.index = nd.count = 0xDEADBEEFu;
            EXPECT_EQ(fxrt_bvh_build(&bvh, &s.scene, nodes.data(), used - 1, refs.data(), n), FXRT_ERR_CAPACITY)
                << c.first;
            for (size_t i = used - 1; i < nodes.size(); i++) EXPECT_EQ(nodes[i].index, 0xDEADBEEFu) << c.first;
            EXPECT_EQ(bvh.node_count, 0u) << "a failed build leaves an empty tree";
        }
        EXPECT_EQ(fxrt_bvh_build(&bvh, &s.scene, nodes.data(), 2 * n - 1, refs.data(), n - 1), FXRT_ERR_CAPACITY);
        compare(s.scene, c.first, 500, &counts);
    }
    // the empty scene and bad arguments
    Spheres none({});
    fxrt_bvh bvh;
    EXPECT_EQ(fxrt_bvh_build(&bvh, &none.scene, nullptr, 0, nullptr, 0), FXRT_OK);
    EXPECT_EQ(bvh.node_count, 0u);
    fxrt_scene fast = none.scene;
    fast.bvh = &bvh;
    fxrt_ray ray = {fx_vec3_make(0, 0, 0), fx_vec3_make(0, 0, FX_ONE), FX_EPSILON};
    fxrt_hit hit;
    EXPECT_EQ(fxrt_scene_hit(&fast, &ray, FX_MAX, &hit, nullptr), 0);
    EXPECT_EQ(fxrt_scene_blocked(&fast, &ray, FX_MAX, -1, nullptr, nullptr), 0);
    EXPECT_EQ(fxrt_bvh_build(nullptr, &none.scene, nullptr, 0, nullptr, 0), FXRT_ERR_ARGUMENT);
    EXPECT_EQ(fxrt_bvh_build(&bvh, nullptr, nullptr, 0, nullptr, 0), FXRT_ERR_ARGUMENT);
}
