// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 the fxrt authors
// test_bvh_limits.cpp - the BVH's arrays stay within their capacity: a build
// with one node or reference too few is an error that says which array and how
// much it needs, and writes nothing beyond it (the arrays are exactly as long as
// the capacity given, so the sanitizer builds catch a write one past it); the
// built-in scenes' trees at exactly their size; FXRT_BVH_MAX_PRIMITIVES.
#include "test_support.h"

#include <cstring>
#include <vector>

#include "fxrt_builtin.h"
#include "fxrt_bvh.h"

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
