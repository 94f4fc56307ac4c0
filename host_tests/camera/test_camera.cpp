// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 the fxrt authors
// test_camera.cpp - the cameras and the sampling modes: every built-in scene
// through every camera and sampling mode, rendered through the library API into
// memory (in the sanitizer configurations the whole tracer under ASan and UBSan)
// and repeatable; the sample offset within the pixel; the eye rays of a narrow
// view of a wide image; the fields of view each camera kind takes; the adaptive
// sampler's levels.
#include "test_support.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "fxrt_builtin.h"
#include "fxrt_render.h"

TEST(Render, EveryBuiltinCameraAndSampling)
{
    for_each_builtin_view(24, 18, [](BuiltinScene &l, const std::string &what) {
        Image a, again;
        fxrt_stats stats = {};
        ASSERT_EQ(render(l.scene, l.options, &a, &stats), FXRT_OK) << what;
        ASSERT_EQ(a.rows, 18u);
        ASSERT_EQ(render(l.scene, l.options, &again), FXRT_OK);
        EXPECT_EQ(a.rgb, again.rgb) << "a render is repeatable";
        EXPECT_GT(stats.primary_rays, 0u);
        EXPECT_LE(stats.primary_hits, stats.primary_rays);
        EXPECT_LE(stats.shadow_hits, stats.shadow_rays);
        EXPECT_LE(stats.secondary_hits, stats.reflected_rays + stats.refracted_rays);
    });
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

// fxrt_camera_fov_valid gives each kind's range, and fxrt_view_setup takes a
// field of view exactly where it says so (at a size where every fov in range
// resolves).
TEST(Camera, FovValidIsWhatViewSetupTakes)
{
    const double fovs[] = {-1, 0, 0.5, 90, 179, 180, 360, 361};
    struct Expect {
        uint8_t kind;
        int valid[8];
    } expect[] = {
        {FXRT_CAMERA_PINHOLE, {0, 0, 1, 1, 1, 0, 0, 0}},  {FXRT_CAMERA_ORTHO, {0, 0, 1, 1, 1, 1, 1, 1}},
        {FXRT_CAMERA_FISHEYE, {0, 0, 1, 1, 1, 1, 1, 0}},  {FXRT_CAMERA_DOME, {1, 1, 1, 1, 1, 1, 1, 1}},
        {FXRT_CAMERA_PANORAMA, {1, 1, 1, 1, 1, 1, 1, 1}}, {FXRT_CAMERA_CYLINDER, {0, 0, 1, 1, 1, 0, 0, 0}},
        {FXRT_CAMERA_KINDS, {0, 0, 0, 0, 0, 0, 0, 0}},
    };
    for (const Expect &e : expect) {
        for (int i = 0; i < 8; i++) {
            fxrt_camera camera = {};
            camera.at = fx_vec3_make(0, 0, fx_from_int(-1));
            camera.up = fx_vec3_make(0, FX_ONE, 0);
            camera.fov = from_ld(fovs[i]);
            camera.kind = e.kind;
            fxrt_view view;
            EXPECT_EQ(fxrt_camera_fov_valid(e.kind, camera.fov), e.valid[i])
                << "kind " << int(e.kind) << " fov " << fovs[i];
            EXPECT_EQ(fxrt_view_setup(&camera, 64, 48, &view), e.valid[i] ? FXRT_OK : FXRT_ERR_ARGUMENT)
                << "kind " << int(e.kind) << " fov " << fovs[i];
        }
    }
}

// The adaptive sampler's stack holds 3 x FXRT_ADAPTIVE_MAX_LEVELS + 1 squares:
// more levels are refused, not clamped in silence.
TEST(Limits, AdaptiveLevels)
{
    BuiltinScene l(&fxrt_builtin_whitted);
    const fxrt_scene &scene = l.scene;
    fxrt_render_options &o = l.options;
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
