// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 the fxrt authors
// test_path.cpp - camera paths (fxrt_path.h): an orbit keeps the eye's distance
// from the centre and its height along up and turns it by the frame's share of
// the angle, counter-clockwise seen from above; keyframes are linear between
// their frames and held before the first and after the last; bad arguments are
// refused with the camera untouched.
#include "test_support.h"

#include <cmath>
#include <type_traits>

#include "fxrt_path.h"

namespace {
fxrt_camera base_camera()
{
    fxrt_camera c = {};
    c.from = vec(3, 2, -10);
    c.at = vec(1, 0.5, 0);
    c.up = vec(0, 2, 0); // not unit: the orbit normalises it
    c.fov = from_ld(45);
    c.kind = FXRT_CAMERA_PINHOLE;
    return c;
}
const bool fixed = std::is_same<fx_real, int32_t>::value;
} // namespace

TEST(CameraPath, OrbitTurnsTheEyeAboutTheCentre)
{
    fxrt_camera base = base_camera(), c;
    const uint32_t frames = 12;
    for (uint32_t k = 0; k < frames; k++) {
        ASSERT_EQ(fxrt_camera_orbit(&base, from_ld(360), k, frames, &c), FXRT_OK) << k;
        // the double of the same turn about the y axis through at
        long double a = 2 * 3.14159265358979323846L * k / frames;
        long double vx = 3 - 1, vz = -10 - 0;
        // counter-clockwise seen from +y: (x, z) -> (x cos + z sin, -x sin + z cos)
        long double x = 1 + vx * std::cos(a) + vz * std::sin(a), z = 0 + -vx * std::sin(a) + vz * std::cos(a);
        long double tolerance = fixed ? 1e-3L : 1e-4L;
        EXPECT_NEAR(to_ld(c.from.x), x, tolerance) << k;
        EXPECT_NEAR(to_ld(c.from.y), 2, tolerance) << k << ": the height along up stays";
        EXPECT_NEAR(to_ld(c.from.z), z, tolerance) << k;
        EXPECT_EQ(c.at.x, base.at.x);
        EXPECT_EQ(c.up.y, base.up.y);
        EXPECT_EQ(c.fov, base.fov);
    }
    ASSERT_EQ(fxrt_camera_orbit(&base, from_ld(360), 0, frames, &c), FXRT_OK);
    EXPECT_EQ(c.from.x, base.from.x) << "frame 0 is the scene's own camera";
    EXPECT_EQ(c.from.z, base.from.z);
    // a quarter turn of the eye on -z about +y lands on -x
    fxrt_camera q = base;
    q.from = vec(0, 0, -10);
    q.at = vec(0, 0, 0);
    ASSERT_EQ(fxrt_camera_orbit(&q, from_ld(90), 1, 2, &c), FXRT_OK);
    EXPECT_NEAR(to_ld(c.from.x), -7.0710678118654752L, fixed ? 1e-3L : 1e-5L)
        << "45 degrees: half of 90 over the frames 0 and 1 of 2";
    EXPECT_NEAR(to_ld(c.from.z), -7.0710678118654752L, fixed ? 1e-3L : 1e-5L);
    EXPECT_NEAR(to_ld(c.from.y), 0, fixed ? 1e-4L : 1e-6L);
}

TEST(CameraPath, OrbitRefusesBadArguments)
{
    fxrt_camera base = base_camera(), c = base;
    c.from.x = from_ld(99);
    EXPECT_EQ(fxrt_camera_orbit(&base, from_ld(360), 0, 0, &c), FXRT_ERR_ARGUMENT);
    EXPECT_EQ(fxrt_camera_orbit(&base, from_ld(360), 5, 5, &c), FXRT_ERR_ARGUMENT);
    EXPECT_EQ(fxrt_camera_orbit(&base, from_ld(32768), 0, 5, &c), FXRT_ERR_ARGUMENT);
    EXPECT_EQ(fxrt_camera_orbit(nullptr, from_ld(360), 0, 5, &c), FXRT_ERR_ARGUMENT);
    EXPECT_EQ(fxrt_camera_orbit(&base, from_ld(360), 0, 5, nullptr), FXRT_ERR_ARGUMENT);
    fxrt_camera flat = base;
    flat.up = vec(0, 0, 0);
    EXPECT_EQ(fxrt_camera_orbit(&flat, from_ld(360), 0, 5, &c), FXRT_ERR_ARGUMENT);
    EXPECT_EQ(to_ld(c.from.x), 99) << "a refused call leaves the camera as it was";
}

TEST(CameraPath, KeyframesAreLinearAndHeld)
{
    fxrt_camera base = base_camera(), c;
    fxrt_keyframe keys[3] = {};
    keys[0] = {10, vec(0, 0, -10), vec(0, 0, 0), from_ld(40)};
    keys[1] = {20, vec(10, 0, -10), vec(1, 1, 1), from_ld(60)};
    keys[2] = {40, vec(10, 20, -10), vec(1, 1, 1), from_ld(20)};
    struct Case {
        uint32_t frame;
        long double x, y, fov;
    } cases[] = {{0, 0, 0, 40}, {10, 0, 0, 40}, {15, 5, 0, 50}, {20, 10, 0, 60},
                 {30, 10, 10, 40}, {39, 10, 19, 22}, {40, 10, 20, 20}, {1000, 10, 20, 20}};
    for (const Case &k : cases) {
        ASSERT_EQ(fxrt_camera_keyframes(&base, keys, 3, k.frame, &c), FXRT_OK) << k.frame;
        EXPECT_NEAR(to_ld(c.from.x), k.x, 1e-4L) << k.frame;
        EXPECT_NEAR(to_ld(c.from.y), k.y, 1e-4L) << k.frame;
        EXPECT_NEAR(to_ld(c.fov), k.fov, 1e-3L) << k.frame;
        EXPECT_EQ(c.up.y, base.up.y) << "up and the rest are the base camera's";
        EXPECT_EQ(c.kind, base.kind);
    }
    // keyframes far apart: halfway between frames 0 and 100000 is halfway
    fxrt_keyframe far[2] = {keys[0], keys[1]};
    far[0].frame = 0;
    far[1].frame = 100000;
    ASSERT_EQ(fxrt_camera_keyframes(&base, far, 2, 50000, &c), FXRT_OK);
    EXPECT_NEAR(to_ld(c.from.x), 5, 1e-3L) << "a gap beyond 32767 frames";
    ASSERT_EQ(fxrt_camera_keyframes(&base, keys, 1, 99, &c), FXRT_OK);
    EXPECT_EQ(c.fov, keys[0].fov) << "one keyframe holds for every frame";
    keys[2].frame = 20;
    c.fov = from_ld(7);
    EXPECT_EQ(fxrt_camera_keyframes(&base, keys, 3, 5, &c), FXRT_ERR_ARGUMENT) << "frames must ascend";
    EXPECT_EQ(fxrt_camera_keyframes(&base, keys, 0, 5, &c), FXRT_ERR_ARGUMENT);
    EXPECT_EQ(fxrt_camera_keyframes(&base, nullptr, 3, 5, &c), FXRT_ERR_ARGUMENT);
    EXPECT_EQ(to_ld(c.fov), 7) << "a refused call leaves the camera as it was";
}
