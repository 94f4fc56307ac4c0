// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 the fxrt authors
// test_render.cpp - every built-in scene through every camera and sampling mode,
// rendered through the library API into memory.  In the sanitizer
// configurations this runs the whole tracer under ASan and UBSan; in every
// configuration it checks that renders are repeatable, that row bands equal the
// rows of the whole image, and that a sink's failure stops the render.
#include "test_support.h"

#include <cmath>
#include <cstddef>
#include <cstring>
#include <vector>

#include "fxrt_builtin.h"
#include "fxrt_render.h"

TEST(Render, EveryBuiltinCameraAndSampling)
{
    for (uint32_t i = 0; fxrt_builtin_at(i); i++) {
        const fxrt_builtin *b = fxrt_builtin_at(i);
        for (uint8_t camera = FXRT_CAMERA_PINHOLE; camera <= FXRT_CAMERA_CYLINDER; camera++)
            for (uint8_t sampling = FXRT_SAMPLING_CENTER; sampling <= FXRT_SAMPLING_ADAPTIVE; sampling++) {
                BuiltinScene l(b);
                l.use_camera(camera);
                l.options.width = 24;
                l.options.height = 18;
                l.options.sampling = sampling;
                Image a, again;
                fxrt_stats stats = {};
                ASSERT_EQ(render(l.scene, l.options, &a, &stats), FXRT_OK)
                    << b->name << " camera " << int(camera) << " sampling " << int(sampling);
                ASSERT_EQ(a.rows, 18u);
                ASSERT_EQ(render(l.scene, l.options, &again), FXRT_OK);
                EXPECT_EQ(a.rgb, again.rgb) << "a render is repeatable";
                EXPECT_GT(stats.primary_rays, 0u);
                EXPECT_LE(stats.primary_hits, stats.primary_rays);
                EXPECT_LE(stats.shadow_hits, stats.shadow_rays);
                EXPECT_LE(stats.secondary_hits, stats.reflected_rays + stats.refracted_rays);
            }
    }
}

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

// sample_offset, where the centre ray crosses its pixel, from 0 (the pixel's
// corner, as the card scene's rays) to 1 (the next corner); beyond, the ray
// would belong to another pixel or leave the image: refused by fxrt_render and
// fxrt_trace_pixel, also where the sampling mode does not use it.
TEST(Render, SampleOffsetWithinThePixel)
{
    BuiltinScene l(&fxrt_builtin_whitted);
    l.options.width = 16;
    l.options.height = 12;
    for (fx_real offset : {(fx_real)0, FX_EPSILON, FX_HALF, FX_ONE - FX_EPSILON, FX_ONE}) {
        fxrt_render_options o = l.options;
        o.sample_offset = offset;
        Image image;
        EXPECT_EQ(render(l.scene, o, &image), FXRT_OK) << (double)to_ld(offset);
        EXPECT_EQ(image.rows, 12u);
    }
    fxrt_render_options o = l.options;
    o.sample_offset = 0;
    Image corner, next;
    ASSERT_EQ(render(l.scene, o, &corner), FXRT_OK);
    o.sample_offset = FX_ONE;
    ASSERT_EQ(render(l.scene, o, &next), FXRT_OK);
    EXPECT_NE(corner.rgb, next.rgb) << "0 and 1 are the pixel's opposite corners";
#if FXRT_NUMBER == FXRT_NUMBER_FIXED
    const fx_real above_one = FX_ONE + FX_EPSILON;
#else
    const fx_real above_one = std::nextafter(FX_ONE, (fx_real)2);
#endif
    for (fx_real offset : {-FX_EPSILON, above_one, (fx_real)-30000 * FX_ONE, fx_from_int(2)}) {
        for (uint8_t sampling : {(uint8_t)FXRT_SAMPLING_CENTER, (uint8_t)FXRT_SAMPLING_GRID}) {
            fxrt_render_options bad = l.options;
            bad.sample_offset = offset;
            bad.sampling = sampling;
            Image none;
            EXPECT_EQ(render(l.scene, bad, &none), FXRT_ERR_ARGUMENT) << (double)to_ld(offset);
            EXPECT_EQ(none.rows, 0u);
            fx_vec3 color;
            EXPECT_EQ(fxrt_trace_pixel(&l.scene, &bad, 0, 0, nullptr, &color), FXRT_ERR_ARGUMENT)
                << (double)to_ld(offset);
        }
    }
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

// fxrt_stats_add sums every count and keeps the deeper stack: each count of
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

// A narrow view of a wide image puts the pin-hole's image plane farther than
// the number type holds in pixels (8192 / tan(5 deg) = 93,600 at 16384 pixels
// and 10 degrees): the eye rays must still point where the angle says, across
// the whole width, for the pin-hole and the cylinder, and a view too narrow to
// resolve the image is refused.
TEST(Camera, NarrowViewOfAWideImage)
{
    const long double pi = 3.14159265358979323846264338327950288L;
    for (uint8_t kind : {(uint8_t)FXRT_CAMERA_PINHOLE, (uint8_t)FXRT_CAMERA_CYLINDER}) {
        for (double fov : {60.0, 10.0, 1.0, 0.1, 0.01}) {
            fxrt_camera camera = {};
            camera.at = fx_vec3_make(0, 0, fx_from_int(-1));
            camera.up = fx_vec3_make(0, FX_ONE, 0);
            camera.fov = from_ld(fov);
            camera.kind = kind;
            const uint32_t width = FXRT_MAX_IMAGE_SIZE, height = FXRT_MAX_IMAGE_SIZE;
            fxrt_view view;
            ASSERT_EQ(fxrt_view_setup(&camera, width, height, &view), FXRT_OK) << fov;
            long double focal = (kind == FXRT_CAMERA_PINHOLE ? width : height) / 2.0L /
                                std::tan(to_ld(camera.fov) * pi / 360.0L);
            for (uint32_t x : {0u, 1u, width / 4, width / 2 + 1, width - 1}) {
                for (uint32_t y : {0u, height / 3, height - 1}) {
                    fxrt_ray ray;
                    ASSERT_TRUE(fxrt_view_ray(&view, fx_from_int((int32_t)x), fx_from_int((int32_t)y), &ray));
                    long double dx = x - width / 2.0L, dy = height / 2.0L - y, want[3];
                    if (kind == FXRT_CAMERA_PINHOLE) {
                        want[0] = dx, want[1] = dy, want[2] = -focal;
                    } else { // around the up axis by dx / (width / 2) x 180 degrees
                        long double lon = dx / (width / 2.0L) * pi;
                        want[0] = focal * std::sin(lon), want[1] = dy, want[2] = -focal * std::cos(lon);
                    }
                    long double norm = std::sqrt(want[0] * want[0] + want[1] * want[1] + want[2] * want[2]);
                    long double got[3] = {to_ld(ray.direction.x), to_ld(ray.direction.y), to_ld(ray.direction.z)};
                    long double off = 0;
                    for (int i = 0; i < 3; i++) off = std::max(off, std::fabs(got[i] - want[i] / norm));
                    // a unit vector in Q16.16 is good to a few 2^-16; the
                    // cylinder's longitude goes through fx_sin and fx_cos
                    EXPECT_LT(off, 8.0L / 65536) << "kind " << int(kind) << " fov " << fov << " pixel " << x << ","
                                                 << y;
                }
            }
        }
        fxrt_camera camera = {};
        camera.at = fx_vec3_make(0, 0, fx_from_int(-1));
        camera.up = fx_vec3_make(0, FX_ONE, 0);
        camera.fov = from_ld(0.0005);
        camera.kind = kind;
        fxrt_view view;
        EXPECT_EQ(fxrt_view_setup(&camera, FXRT_MAX_IMAGE_SIZE, FXRT_MAX_IMAGE_SIZE, &view), FXRT_ERR_ARGUMENT);
    }
}
