// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 the fxrt authors
// test_nff_limits.cpp - the NFF reader's limits: its arrays at exactly the room
// a file needs (arrays exactly as long as the capacity given, so the sanitizer
// builds catch a write one past it; one entry fewer in any one array is a
// capacity error naming the array, its room and what the file needs), its
// message cut visibly, the resolution at the image limit, vertex counts and
// material indices of 16 bits, the weight of many lights.
#include "test_support.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "fxrt_nff.h"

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
