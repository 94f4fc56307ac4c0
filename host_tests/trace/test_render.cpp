// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 the fxrt authors
// test_render.cpp - fxrt_render and its helpers on the built-in scenes: row
// bands equal the rows of the whole image, a sink's failure stops the render, the
// workspace may start at any address, the shadow cache changes no colour, and
// fxrt_stats_add sums every count, and progressive order gives the same rows.
#include "test_support.h"

#include <cstddef>
#include <cstring>
#include <vector>

#include "fxrt_builtin.h"
#include "fxrt_render.h"

TEST(Render, RowBandsAndSinkFailure)
{
    BuiltinScene l(&fxrt_builtin_gallery);
    l.options.width = 40;
    l.options.height = 30;
    l.options.sampling = FXRT_SAMPLING_CORNERS;
    Image whole, band, stopped;
    ASSERT_EQ(render(l.scene, l.options, &whole), FXRT_OK);
    fxrt_render_options o = l.options;
    o.row_begin = 7;
    o.row_end = 19;
    ASSERT_EQ(render(l.scene, o, &band), FXRT_OK);
    ASSERT_EQ(band.rows, 12u);
    EXPECT_TRUE(std::equal(band.rgb.begin(), band.rgb.end(), whole.rgb.begin() + 7 * 40 * 3));
    stopped.fail_at = 3;
    EXPECT_EQ(render(l.scene, l.options, &stopped), FXRT_ERR_OUTPUT);
    EXPECT_EQ(stopped.rows, 3u) << "nothing is rendered after the sink says stop";
    // bad options are refused, not rendered
    o = l.options;
    o.trace.depth = 0;
    Image none;
    EXPECT_EQ(render(l.scene, o, &none), FXRT_ERR_ARGUMENT);
    o = l.options;
    o.row_begin = 30;
    EXPECT_EQ(render(l.scene, o, &none), FXRT_ERR_ARGUMENT);
    std::vector<uint8_t> tiny(4);
    fxrt_row_output out = {keep_row, &none};
    EXPECT_EQ(fxrt_render(&l.scene, &l.options, tiny.data(), tiny.size(), &out, nullptr), FXRT_ERR_CAPACITY);
    EXPECT_EQ(none.rows, 0u);
}

// The workspace may start at any address (a byte array on a board), and the
// static size FXRT_RENDER_WORKSPACE covers every sampling mode; one byte less
// than fxrt_render_workspace_size is refused as a capacity error.
TEST(Render, WorkspaceOfAnyAlignment)
{
    BuiltinScene l(&fxrt_builtin_whitted);
    l.options.width = 20;
    l.options.height = 12;
    for (uint8_t sampling = FXRT_SAMPLING_CENTER; sampling <= FXRT_SAMPLING_ADAPTIVE; sampling++) {
        l.options.sampling = sampling;
        size_t size = fxrt_render_workspace_size(&l.options);
        ASSERT_LE(size, FXRT_RENDER_WORKSPACE(20)) << int(sampling);
        Image first;
        ASSERT_EQ(render(l.scene, l.options, &first), FXRT_OK);
        for (size_t offset = 0; offset < 8; offset++) {
            std::vector<uint8_t> buffer(size + offset);
            Image image;
            fxrt_row_output out = {keep_row, &image};
            ASSERT_EQ(fxrt_render(&l.scene, &l.options, buffer.data() + offset, size, &out, nullptr), FXRT_OK)
                << int(sampling) << " offset " << offset;
            EXPECT_EQ(image.rgb, first.rgb) << int(sampling) << " offset " << offset;
            EXPECT_EQ(fxrt_render(&l.scene, &l.options, buffer.data() + offset, size - 1, &out, nullptr),
                      FXRT_ERR_CAPACITY);
        }
    }
}

// The shadow cache changes no colour: every pixel of every built-in scene traced
// with one cache kept across the image, and without.
TEST(Render, ShadowCacheChangesNothing)
{
    for (uint32_t i = 0; fxrt_builtin_at(i); i++) {
        BuiltinScene l(fxrt_builtin_at(i));
        fxrt_view view;
        ASSERT_EQ(fxrt_view_setup(&l.scene.camera, 64, 48, &view), FXRT_OK);
        fxrt_shadow_cache cache;
        for (auto &level : cache.last)
            for (auto &o : level) o = FXRT_NO_OCCLUDER;
        fxrt_stats with{}, without{};
        for (uint32_t y = 0; y < 48; y++)
            for (uint32_t x = 0; x < 64; x++) {
                fxrt_ray ray;
                if (!fxrt_view_ray(&view, fx_from_int((int32_t)x) + FX_HALF, fx_from_int((int32_t)y) + FX_HALF, &ray))
                    continue;
                fx_vec3 a = fxrt_trace(&l.scene, &ray, &l.options.trace, &cache, &with, nullptr);
                fx_vec3 b = fxrt_trace(&l.scene, &ray, &l.options.trace, nullptr, &without, nullptr);
                ASSERT_EQ(a.x, b.x) << fxrt_builtin_at(i)->name << " " << x << "," << y;
                ASSERT_EQ(a.y, b.y);
                ASSERT_EQ(a.z, b.z);
            }
        EXPECT_EQ(with.shadow_rays, without.shadow_rays);
        EXPECT_EQ(with.shadow_hits, without.shadow_hits);
    }
}

// fxrt_stats_add sums every count, and progressive order gives the same rows.and keeps the deeper stack: each count of
// the part and the total starts at a value of its own, so a count left out, or
// added to another, shows.  The structured binding stops the build when the
// struct gains a member, so that this test, and fxrt_stats_add, take it in.
TEST(Render, StatsAddSumsEveryCount)
{
    static_assert(offsetof(fxrt_stats, deepest_stack) % sizeof(uint64_t) == 0, "the counts come first");
    static_assert(sizeof(fxrt_stats) <= offsetof(fxrt_stats, deepest_stack) + sizeof(uint64_t),
                  "deepest_stack comes last");
    const size_t counts = offsetof(fxrt_stats, deepest_stack) / sizeof(uint64_t);
    fxrt_stats total, part;
    auto &[primary_rays, primary_hits, shadow_rays, shadow_hits, reflected_rays, refracted_rays, secondary_hits,
           tests, box_tests, node_visits, deepest_stack] = part;
    EXPECT_EQ(reinterpret_cast<char *>(&tests) - reinterpret_cast<char *>(&part), offsetof(fxrt_stats, tests));
    EXPECT_EQ(counts, 7u + sizeof tests / sizeof tests[0] + 2u);
    (void)primary_rays, (void)primary_hits, (void)shadow_rays, (void)shadow_hits, (void)reflected_rays;
    (void)refracted_rays, (void)secondary_hits, (void)box_tests, (void)node_visits, (void)deepest_stack;
    for (uint32_t deeper : {0u, 1u}) {
        std::vector<uint64_t> t(counts), p(counts);
        for (size_t i = 0; i < counts; i++) {
            t[i] = UINT64_C(1000003) * (i + 1) + (UINT64_C(1) << 40);
            p[i] = UINT64_C(7) << (2 * i);
        }
        t[0] = UINT64_MAX; // wraps to p[0] - 1
        std::memcpy(&total, t.data(), counts * sizeof(uint64_t));
        std::memcpy(&part, p.data(), counts * sizeof(uint64_t));
        total.deepest_stack = 5;
        part.deepest_stack = deeper ? 9u : 3u;
        fxrt_stats_add(&total, &part);
        std::vector<uint64_t> sum(counts);
        std::memcpy(sum.data(), &total, counts * sizeof(uint64_t));
        for (size_t i = 0; i < counts; i++) EXPECT_EQ(sum[i], t[i] + p[i]) << "count " << i;
        EXPECT_EQ(total.deepest_stack, deeper ? 9u : 5u);
    }
}

// Progressive order: every row exactly once, in the four passes of rows counted
// from row_begin (0 mod 8, 4 mod 8, 2 mod 4, odd), with the bytes of top-down
// order, in every sampling mode (corner sampling then takes no corners from the
// row above), for the whole image and for a band that starts off a multiple of
// 8; the spans tell how far each row may stand in on a display.
namespace {
struct Ordered {
    uint32_t width = 0;
    std::vector<uint32_t> order;
    std::vector<std::vector<uint8_t>> rows;
};
int keep_ordered(void *context, uint32_t row, const uint8_t *rgb, uint32_t width)
{
    Ordered *o = static_cast<Ordered *>(context);
    o->order.push_back(row);
    o->rows[row].assign(rgb, rgb + 3 * width);
    return 0;
}
} // namespace

TEST(Render, ProgressiveOrderGivesTheSameRows)
{
    BuiltinScene l(&fxrt_builtin_gallery);
    l.options.width = 24;
    l.options.height = 19;
    for (uint8_t sampling = FXRT_SAMPLING_CENTER; sampling <= FXRT_SAMPLING_ADAPTIVE; sampling++)
        for (uint32_t begin : {0u, 3u}) {
            fxrt_render_options o = l.options;
            o.sampling = sampling;
            o.row_begin = begin;
            o.row_end = 19;
            std::vector<uint8_t> top_down = render_rgb(l.scene, o);
            o.order = FXRT_ORDER_PROGRESSIVE;
            Ordered got;
            got.rows.resize(19);
            std::vector<uint8_t> workspace(fxrt_render_workspace_size(&o));
            fxrt_row_output out = {keep_ordered, &got};
            ASSERT_EQ(fxrt_render(&l.scene, &o, workspace.data(), workspace.size(), &out, nullptr), FXRT_OK);
            std::vector<uint32_t> expected;
            for (uint32_t r = 0; r < 19 - begin; r += 8) expected.push_back(begin + r);
            for (uint32_t r = 4; r < 19 - begin; r += 8) expected.push_back(begin + r);
            for (uint32_t r = 2; r < 19 - begin; r += 4) expected.push_back(begin + r);
            for (uint32_t r = 1; r < 19 - begin; r += 2) expected.push_back(begin + r);
            EXPECT_EQ(got.order, expected) << int(sampling) << " from row " << begin;
            std::vector<uint8_t> joined;
            for (uint32_t y = begin; y < 19; y++) joined.insert(joined.end(), got.rows[y].begin(), got.rows[y].end());
            EXPECT_EQ(joined, top_down) << int(sampling) << " from row " << begin;
        }
    fxrt_render_options o = l.options;
    o.row_begin = 3;
    o.row_end = 19;
    EXPECT_EQ(fxrt_render_row_span(&o, 3), 1u) << "top-down: each row stands for itself";
    o.order = FXRT_ORDER_PROGRESSIVE;
    const uint32_t spans[] = {8, 1, 2, 1, 4, 1, 2, 1, 8, 1, 2, 1, 4, 1, 2, 1};
    for (uint32_t y = 3; y < 19; y++) EXPECT_EQ(fxrt_render_row_span(&o, y), spans[y - 3]) << y;
    o.row_end = 17;
    EXPECT_EQ(fxrt_render_row_span(&o, 11), 6u) << "cut at the end of the rows asked for";
    EXPECT_EQ(fxrt_render_row_span(&o, 2), 0u);
    EXPECT_EQ(fxrt_render_row_span(&o, 17), 0u);
    o.order = FXRT_ORDERS;
    EXPECT_EQ(fxrt_render_row_span(&o, 3), 0u);
    Image none;
    EXPECT_EQ(render(l.scene, o, &none), FXRT_ERR_ARGUMENT) << "an order of none is refused";
    EXPECT_STREQ(fxrt_row_order_name(FXRT_ORDER_PROGRESSIVE), "progressive");
    EXPECT_STREQ(fxrt_row_order_name(FXRT_ORDERS), "unknown");
}
