// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 the fxrt authors
// test_nff.cpp - the NFF reader: every keyword, exact conversion at every scale,
// chunked sources against the buffer, capacities, the corpus of bad files in
// host_tests/nff/nff_bad (each names its expected error, line and column on its
// first line), the SPD files (from FXRT_SPD_DIR, default ../shared/spd), and
// renders of the project's own NFF scenes.
#include "test_support.h"

#include <dirent.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "fxrt_builtin.h"
#include "fxrt_nff.h"
#include "fxrt_render.h"

namespace {

// A byte source that hands out at most `chunk` bytes per call.
struct Chunked {
    std::string text;
    size_t at = 0, chunk = 1;
    int calls = 0, rewinds = 0;
    long fail_after = -1; // calls before it reports an error; -1: never
    static long read(void *context, char *buffer, size_t capacity)
    {
        Chunked *c = static_cast<Chunked *>(context);
        if (c->fail_after >= 0 && c->calls >= c->fail_after) return -1;
        c->calls++;
        size_t n = std::min({c->chunk, capacity, c->text.size() - c->at});
        std::memcpy(buffer, c->text.data() + c->at, n);
        c->at += n;
        return (long)n;
    }
    static int rewind(void *context)
    {
        Chunked *c = static_cast<Chunked *>(context);
        c->at = 0;
        c->rewinds++;
        return 0;
    }
};

void load_chunked(Loaded &l, Chunked &c, const fxrt_nff_options &o, bool can_rewind = true)
{
    fxrt_nff_source source = {Chunked::read, can_rewind ? Chunked::rewind : nullptr, &c};
    l.status = fxrt_nff_load(&source, &o, &l.storage.arrays, &l.scene, &l.info);
}

// Two loaded scenes are the same, primitive by primitive; with `distribution`
// also in what the #fxrt directives set (gloss, Abbe numbers, area lights, lens).
void expect_same_scene(const Loaded &a, const Loaded &b, const std::string &what, bool distribution = true)
{
    const fxrt_scene &s = a.scene, &t = b.scene;
    ASSERT_EQ(a.status, b.status) << what;
    EXPECT_EQ(a.info.scale_log2, b.info.scale_log2) << what;
    EXPECT_EQ(a.info.error.status, b.info.error.status) << what;
    EXPECT_EQ(a.info.error.problem, b.info.error.problem) << what;
    EXPECT_EQ(a.info.error.line, b.info.error.line) << what;
    EXPECT_EQ(a.info.error.column, b.info.error.column) << what;
    EXPECT_STREQ(a.info.error.message, b.info.error.message) << what;
    EXPECT_EQ(a.info.scale_line, b.info.scale_line) << what;
    EXPECT_EQ(a.info.scale_column, b.info.scale_column) << what;
    EXPECT_EQ(a.info.dropped, b.info.dropped) << what;
    ASSERT_EQ(a.info.warning_count, b.info.warning_count) << what;
    for (uint32_t i = 0; i < FXRT_NFF_WARNINGS; i++) {
        const fxrt_nff_warning &w = a.info.warnings[i], &v = b.info.warnings[i];
        EXPECT_TRUE(w.code == v.code && w.kind == v.kind && w.line == v.line && w.column == v.column &&
                    w.value == v.value)
            << what << " warning " << i;
    }
    ASSERT_EQ(s.material_count, t.material_count) << what;
    ASSERT_EQ(s.sphere_count, t.sphere_count) << what;
    ASSERT_EQ(s.polygon_count, t.polygon_count) << what;
    ASSERT_EQ(s.vertex_count, t.vertex_count) << what;
    ASSERT_EQ(s.patch_count, t.patch_count) << what;
    ASSERT_EQ(s.cone_count, t.cone_count) << what;
    ASSERT_EQ(s.light_count, t.light_count) << what;
    for (uint32_t i = 0; i < s.material_count; i++) {
        const fxrt_material &m = s.materials[i], &n = t.materials[i];
        EXPECT_TRUE(same(m.color, n.color) && m.diffuse == n.diffuse && m.specular == n.specular &&
                    m.shine == n.shine && m.reflect == n.reflect && m.transmit == n.transmit &&
                    m.ior == n.ior && m.ambient == n.ambient && m.two_sided == n.two_sided)
            << what << " material " << i;
        if (distribution) {
            EXPECT_TRUE(m.gloss == n.gloss && m.abbe == n.abbe) << what << " material " << i;
        }
    }
    for (uint32_t i = 0; i < s.sphere_count; i++)
        EXPECT_TRUE(same(s.spheres[i].center, t.spheres[i].center) && s.spheres[i].radius == t.spheres[i].radius &&
                    s.spheres[i].material == t.spheres[i].material)
            << what << " sphere " << i;
    for (uint32_t i = 0; i < s.polygon_count; i++)
        EXPECT_TRUE(s.polygons[i].first == t.polygons[i].first && s.polygons[i].count == t.polygons[i].count &&
                    s.polygons[i].material == t.polygons[i].material)
            << what << " polygon " << i;
    for (uint32_t i = 0; i < s.vertex_count; i++)
        EXPECT_TRUE(same(s.vertices[i], t.vertices[i])) << what << " vertex " << i;
    for (uint32_t i = 0; i < s.patch_count; i++)
        for (int k = 0; k < 3; k++)
            EXPECT_TRUE(same(s.patches[i].vertex[k], t.patches[i].vertex[k]) &&
                        same(s.patches[i].normal[k], t.patches[i].normal[k]))
                << what << " patch " << i;
    for (uint32_t i = 0; i < s.cone_count; i++)
        EXPECT_TRUE(same(s.cones[i].base, t.cones[i].base) && same(s.cones[i].apex, t.cones[i].apex) &&
                    s.cones[i].base_radius == t.cones[i].base_radius &&
                    s.cones[i].apex_radius == t.cones[i].apex_radius)
            << what << " cone " << i;
    for (uint32_t i = 0; i < s.light_count; i++) {
        const fxrt_light &l = s.lights[i], &m = t.lights[i];
        EXPECT_TRUE(same(l.position, m.position) && same(l.color, m.color) && l.sphere == m.sphere)
            << what << " light " << i;
        if (distribution) {
            EXPECT_TRUE(l.shape == m.shape && l.samples == m.samples && l.radius == m.radius &&
                        same(l.edge_u, m.edge_u) && same(l.edge_v, m.edge_v))
                << what << " light " << i;
        }
    }
    EXPECT_TRUE(same(s.camera.from, t.camera.from) && same(s.camera.at, t.camera.at) &&
                same(s.camera.up, t.camera.up) && s.camera.fov == t.camera.fov &&
                s.camera.hither == t.camera.hither)
        << what;
    if (distribution) {
        EXPECT_TRUE(s.camera.lens_radius == t.camera.lens_radius && s.camera.focus == t.camera.focus) << what;
    }
    EXPECT_TRUE(same(s.background, t.background) && same(s.ambient, t.ambient)) << what;
}

// `text` read through a byte source, in chunks of each size of `chunks`, into
// arrays of the room `expected` had: the same scene and info as `expected`
// loaded from the buffer with options `o`; a load of the auto scale that
// succeeds reads the text twice (one rewind).
void expect_same_in_chunks(const Loaded &expected, const std::string &text, std::initializer_list<size_t> chunks,
                           const fxrt_nff_options &o, const std::string &what)
{
    for (size_t chunk : chunks) {
        Chunked c;
        c.text = text;
        c.chunk = chunk;
        Loaded l(expected.storage.arrays.capacity);
        load_chunked(l, c, o);
        expect_same_scene(expected, l, what + " in chunks of " + std::to_string(chunk));
        if (o.auto_scale && expected.status == FXRT_OK) {
            EXPECT_EQ(c.rewinds, 1) << what << ": the auto scale reads twice";
        }
    }
}

long double ld(fx_real v) { return to_ld(v); }
// The file's value of a scene coordinate: scene / 2^scale.
long double unscaled(fx_real v, int scale) { return std::ldexp(to_ld(v), -scale); }

// A tolerance for values of the number type: a fixed ulp, or relative.
long double tol(long double magnitude)
{
    return kFixed ? kUlp : std::max(1e-30L, std::fabs(magnitude) * (sizeof(fx_real) == 4 ? 2e-7L : 1e-15L));
}

const char *const every_keyword = R"(# every keyword of NFF, with comments between and inside
v
from 1 -10 2   # the eye
at 0 0 1
up 0 0 1
angle 40
hither 0.5
resolution 64 48
b 0.1 0.2 0.3
l 4 -3 6
l -4 -3 6 0.5 0.25 1
s 0 0 -1 0.5        # a sphere before any f: the default material
f 1 0.75 0.5 0.6 0.3 12.5 0 1
s 1 0 1 0.75
c 0 0 0 0.5 0 0 2 0.25
f 0.2 0.3 0.4 0.1 0.1 100000 0.8 1.5
c -1 0 0 0.3
  -1 0 2 0.3
p 4
-3 -3 0
3 -3 0
3 3 0
-3 3 0
pp 3
0 1 0 0 0 1
1 1 0 0 0 2
0 2 0 0 0 0.5
pp 4
0 0 3 0 0 1
1 0 3 0 0 1
1 1 3 0 0 1
0 1 3 0 0 1
)";

// A light of radius 1e8 lowers the scale to 2^-14 (it must lie within 8192):
// each primitive of about 1 is then a few ulps across.
const char *const small_primitives = R"(v from 0 -5 0 at 0 0 0 up 0 0 1 angle 40
#fxrt light sphere 1e8 16
l 2 -4 3
s 0 0 0 1
c 0 0 0 1
  0 0 1 1
p 3
0 0 0
1 0 0
0 1 0
pp 3
0 0 0 0 0 1
3 0 0 0 0 1
0 3 0 0 0 1
s 1 1 1 0.5
s 1 1 1 8
s 2 2 2 0.25
)";

} // namespace

TEST(Nff, EveryKeyword)
{
    Loaded l(16);
    l.load(every_keyword, nff_options());
    ASSERT_EQ(l.status, FXRT_OK) << l.info.error.message;
    const fxrt_scene &s = l.scene;
    int k = l.info.scale_log2;
    EXPECT_EQ(k, 6) << "the largest coordinate is 10: 10 x 2^6 = 640 <= 1024 < 10 x 2^7";
    EXPECT_EQ(l.info.width, 64u);
    EXPECT_EQ(l.info.height, 48u);
    EXPECT_EQ(l.info.has_view, 1);
    EXPECT_EQ(l.info.lines, 32u);
    EXPECT_EQ(s.material_count, 3u) << "a default material, then two f";
    EXPECT_EQ(s.sphere_count, 2u);
    EXPECT_EQ(s.cone_count, 2u);
    EXPECT_EQ(s.polygon_count, 1u);
    EXPECT_EQ(s.vertex_count, 4u);
    EXPECT_EQ(s.patch_count, 3u) << "a triangle, and a quadrilateral as a fan of two";
    EXPECT_EQ(s.light_count, 2u);
    EXPECT_EQ(s.plane_count, 0u);
    // the view
    EXPECT_NEAR((double)unscaled(s.camera.from.y, k), -10, 1e-9);
    EXPECT_NEAR((double)unscaled(s.camera.at.z, k), 1, 1e-9);
    EXPECT_NEAR((double)ld(s.camera.up.z), 1, 1e-9) << "up is a unit vector";
    EXPECT_NEAR((double)ld(s.camera.fov), 40, 1e-9) << "angles do not scale";
    EXPECT_NEAR((double)unscaled(s.camera.hither, k), 0.5, 1e-9);
    EXPECT_NEAR((double)ld(s.background.z), 0.3, 1e-4);
    // lights: 1/sqrt(2) of their colours; the first is white
    EXPECT_NEAR((double)ld(s.lights[0].color.x), 1 / std::sqrt(2.0), 2e-5);
    EXPECT_NEAR((double)ld(s.lights[1].color.y), 0.25 / std::sqrt(2.0), 2e-5);
    EXPECT_NEAR((double)unscaled(s.lights[1].position.x, k), -4, 1e-9);
    EXPECT_EQ(s.lights[0].shape, FXRT_LIGHT_POINT);
    // materials: the default one (white, Kd 1) first
    EXPECT_EQ(s.spheres[0].material, 0);
    EXPECT_EQ(s.materials[0].diffuse, FX_ONE);
    EXPECT_EQ(s.materials[0].ambient, 0) << "1 - Kd";
    const fxrt_material &m = s.materials[1];
    EXPECT_NEAR((double)ld(m.color.y), 0.75, 1e-9);
    EXPECT_NEAR((double)ld(m.diffuse), 0.6, 2e-5);
    EXPECT_EQ(m.specular, m.reflect) << "Ks is both the highlight and the mirror";
    EXPECT_NEAR((double)ld(m.reflect), 0.3, 2e-5);
    EXPECT_NEAR((double)ld(m.shine), 12.5, 1e-9);
    EXPECT_NEAR((double)ld(m.ambient), 0.1, 2e-5) << "1 - Kd - Ks - T";
    EXPECT_EQ(m.transmit, 0);
    EXPECT_EQ(m.ior, FX_ONE) << "the ior of an opaque surface does not matter";
    EXPECT_EQ(m.two_sided, 1);
    EXPECT_EQ(m.fresnel, FXRT_FRESNEL_OFF);
    const fxrt_material &glass = s.materials[2];
    EXPECT_NEAR((double)ld(glass.shine), 32767, 1e-9) << "Shine 100000 is read as the largest that fits";
    EXPECT_NEAR((double)ld(glass.transmit), 0.8, 2e-5);
    EXPECT_NEAR((double)ld(glass.ior), 1.5, 1e-9);
    EXPECT_EQ(glass.ambient, 0);
    // primitives
    EXPECT_EQ(s.spheres[1].material, 1);
    EXPECT_NEAR((double)unscaled(s.spheres[1].radius, k), 0.75, 1e-9);
    EXPECT_NEAR((double)unscaled(s.cones[0].apex_radius, k), 0.25, 1e-9);
    EXPECT_NEAR((double)unscaled(s.cones[1].base.x, k), -1, 1e-9) << "c on two lines";
    EXPECT_EQ(s.cones[1].material, 2);
    EXPECT_EQ(s.polygons[0].count, 4);
    EXPECT_EQ(s.polygons[0].material, 2);
    EXPECT_NEAR((double)unscaled(s.vertices[2].x, k), 3, 1e-9);
    EXPECT_NEAR((double)ld(s.patches[0].normal[1].z), 1, 2e-5) << "vertex normals are normalised";
    EXPECT_TRUE(same(s.patches[2].vertex[0], s.patches[1].vertex[0])) << "the fan shares the first vertex";
    EXPECT_TRUE(same(s.patches[2].vertex[1], s.patches[1].vertex[2]));
    // the fits are prepared: the scene renders as it is
    EXPECT_EQ(s.polygon_fits, l.storage.polygon_fits.data());
    EXPECT_EQ(s.polygon_fits[0].valid, 1);
    EXPECT_NEAR((double)ld(s.polygon_fits[0].normal.z), 1, 2e-5) << "counter-clockwise: the front faces +z";
}

// The fields of distribution ray tracing get their plain values (a perfect
// mirror, no dispersion, point lights, a pin-hole) also in arrays that held
// garbage: the desktop programs' arrays come from malloc.
TEST(Nff, DistributionFieldsAreSetInArraysOfGarbage)
{
    Loaded l(16);
    NffArrays &st = l.storage;
    std::memset((void *)st.materials.data(), 0xa5, st.materials.size() * sizeof st.materials[0]);
    std::memset((void *)st.lights.data(), 0xa5, st.lights.size() * sizeof st.lights[0]);
    std::memset((void *)&l.scene, 0xa5, sizeof l.scene);
    l.load(every_keyword, nff_options());
    ASSERT_EQ(l.status, FXRT_OK) << l.info.error.message;
    for (uint32_t i = 0; i < l.scene.material_count; i++) {
        EXPECT_EQ(l.scene.materials[i].gloss, 0) << i;
        EXPECT_EQ(l.scene.materials[i].abbe, 0) << i;
    }
    for (uint32_t i = 0; i < l.scene.light_count; i++) {
        const fxrt_light &light = l.scene.lights[i];
        EXPECT_EQ(light.shape, FXRT_LIGHT_POINT) << i;
        EXPECT_EQ(light.samples, 1) << i;
        EXPECT_EQ(light.radius, 0) << i;
        EXPECT_TRUE(same(light.edge_u, fx_vec3_make(0, 0, 0)) && same(light.edge_v, fx_vec3_make(0, 0, 0))) << i;
    }
    EXPECT_EQ(l.scene.camera.lens_radius, 0);
    EXPECT_EQ(l.scene.camera.focus, 0);
    // a failed load leaves the default camera, also its lens
    Loaded bad(16);
    std::memset((void *)&bad.scene, 0xa5, sizeof bad.scene);
    bad.load("s 0 0", nff_options());
    ASSERT_NE(bad.status, FXRT_OK);
    EXPECT_EQ(bad.scene.camera.lens_radius, 0);
    EXPECT_EQ(bad.scene.camera.focus, 0);
}

TEST(Nff, LightingConventionsAndSides)
{
    const std::string text = "l 0 0 5\nl 1 0 5\nl 2 0 5\nl 3 0 5 0.5 0.5 0.5\nf 1 1 1 0.25 0.25 3 0.25 1.5\ns 0 0 0 1\n";
    struct Case {
        uint8_t lighting, two_sided;
        double light, ambient_light, ambient_weight;
    } cases[] = {{FXRT_NFF_LIGHTING_SPD, 1, 0.5, 1, 0.25},
                 {FXRT_NFF_LIGHTING_NOTES, 0, 0.25, 0.25, 1},
                 {FXRT_NFF_LIGHTING_RAW, 0, 1, 0, 1}};
    for (const Case &c : cases) {
        Loaded l(8);
        fxrt_nff_options o = nff_options();
        o.lighting = c.lighting;
        o.two_sided = c.two_sided;
        l.load(text, o);
        ASSERT_EQ(l.status, FXRT_OK) << l.info.error.message;
        EXPECT_NEAR((double)ld(l.scene.lights[0].color.x), c.light, 2e-5) << int(c.lighting);
        EXPECT_NEAR((double)ld(l.scene.lights[3].color.x), c.light / 2, 2e-5) << int(c.lighting);
        EXPECT_NEAR((double)ld(l.scene.ambient.y), c.ambient_light, 2e-5) << int(c.lighting);
        EXPECT_NEAR((double)ld(l.scene.materials[0].ambient), c.ambient_weight, 2e-5) << int(c.lighting);
        EXPECT_EQ(l.scene.materials[0].two_sided, c.two_sided);
    }
}

TEST(Nff, TextDetails)
{
    // CRLF, tabs, comments glued to numbers, signs and exponents, no newline at the end
    Loaded l(4);
    l.load("#first\r\n\tf 1 1 1 1 0 0 0 0#c\r\ns\t+1.5e0 -0.25 .5E+1 2.#x\r\n s 1e-2 0 0 1", nff_options());
    ASSERT_EQ(l.status, FXRT_OK) << l.info.error.message;
    int k = l.info.scale_log2;
    EXPECT_EQ(l.scene.sphere_count, 2u);
    EXPECT_NEAR((double)unscaled(l.scene.spheres[0].center.x, k), 1.5, 1e-9);
    EXPECT_NEAR((double)unscaled(l.scene.spheres[0].center.y, k), -0.25, 1e-9);
    EXPECT_NEAR((double)unscaled(l.scene.spheres[0].center.z, k), 5, 1e-9);
    EXPECT_NEAR((double)unscaled(l.scene.spheres[0].radius, k), 2, 1e-9);
    EXPECT_NEAR((double)unscaled(l.scene.spheres[1].center.x, k), 0.01, 1e-6);
    EXPECT_EQ(l.info.lines, 4u);
    EXPECT_EQ(l.info.has_view, 0) << "no v: the default camera";
    // negative cone radii (NFF: only the inside shows) are drawn as positive
    Loaded c(4);
    c.load("c 0 0 0 -1 0 0 1 -0.5\n", nff_options());
    ASSERT_EQ(c.status, FXRT_OK) << c.info.error.message;
    EXPECT_GT(c.scene.cones[0].base_radius, 0);
    EXPECT_GT(c.scene.cones[0].apex_radius, 0);
    // a sphere far smaller than the scale's limit: the largest scale
    Loaded t(1);
    t.load("s 0 0 0 0.001\n", nff_options());
    ASSERT_EQ(t.status, FXRT_OK) << t.info.error.message;
    EXPECT_EQ(t.info.scale_log2, FXRT_NFF_SCALE_MAX);
    EXPECT_EQ(t.info.scale_line, 0u) << "no token set it: the scale can go no higher";
}

// Every coordinate is the decimal value times 2^k rounded once to nearest, ties
// to even (in the fixed build bit for bit; fx_parse is the oracle, fed the
// exact decimal of value x 2^k).
TEST(Nff, ExactConversionAtEveryScale)
{
    std::mt19937_64 g(5);
    struct Case {
        const char *anchor; // fixes the scale
        int scale;
    } cases[] = {{"5000", -3}, {"3", 8}, {"0.01", 16}, {"200000", -8}, {"100", 3}, {"9000", -4}, {"1000", 0}};
    for (const Case &c : cases) {
        std::string text = std::string("l ") + c.anchor + " 0 0\n";
        std::vector<std::string> exact;
        for (int i = 0; i < 300; i++) {
            // up to 9 significant digits, 0 to 8 decimals, within the anchor
            uint64_t m = g() % 1000000000ull;
            int e = (int)(g() % 9);
            long double v = (long double)m / std::pow(10.0L, e);
            if (v * 2 >= std::atof(c.anchor)) continue;
            bool negative = g() & 1;
            char buf[64];
            std::snprintf(buf, sizeof buf, "%s%llu.%0*llu", negative ? "-" : "", (unsigned long long)(m / (uint64_t)std::pow(10, e)),
                          e, (unsigned long long)(m % (uint64_t)std::pow(10, e)));
            if (e == 0) std::snprintf(buf, sizeof buf, "%s%llu", negative ? "-" : "", (unsigned long long)m);
            char radius[32];
            std::snprintf(radius, sizeof radius, "%g", std::atof(c.anchor) / 4);
            text += std::string("s ") + buf + " 0 0 " + radius + "\n";
            // the exact decimal of value x 2^k: m x 2^k / 10^e, or m x 5^-k / 10^(e - k)
            uint64_t digits = m;
            int point = e;
            if (c.scale >= 0)
                digits <<= c.scale;
            else
                for (int j = 0; j < -c.scale; j++) digits *= 5, point++;
            std::string d = std::to_string(digits);
            if ((int)d.size() <= point) d = std::string(point - d.size() + 1, '0') + d;
            d.insert(d.size() - point, ".");
            exact.push_back((negative ? "-" : "") + d);
        }
        // and one sphere at the origin, so that no case is without geometry
        char last[64];
        std::snprintf(last, sizeof last, "s 0 0 0 %g\n", std::atof(c.anchor) / 4);
        text += last;
        Loaded l(400);
        l.load(text, nff_options());
        ASSERT_EQ(l.status, FXRT_OK) << l.info.error.message;
        ASSERT_EQ(l.info.scale_log2, c.scale) << c.anchor;
        ASSERT_EQ(l.scene.sphere_count, exact.size() + 1);
        for (size_t i = 0; i < exact.size(); i++) {
            fx_real want;
            ASSERT_EQ(fx_parse(exact[i].data(), exact[i].size(), &want, nullptr), FXRT_OK) << exact[i];
            if (kFixed)
                ASSERT_EQ(l.scene.spheres[i].center.x, want) << exact[i] << " at scale " << c.scale;
            else
                ASSERT_NEAR((double)ld(l.scene.spheres[i].center.x), (double)ld(want), (double)tol(ld(want)))
                    << exact[i];
        }
    }
    // long numbers (more than 19 digits or 9 decimals, exponents) take the
    // general path: at scale 0 each is fx_parse of its own text
    {
        std::string text;
        std::vector<std::string> numbers;
        for (int i = 0; i < 400; i++) {
            std::string n = (g() & 1) ? "-" : "";
            n += std::to_string(g() % 16000) + ".";
            int decimals = 10 + (int)(g() % 25);
            for (int j = 0; j < decimals; j++) n += char('0' + g() % 10);
            if (i % 4 == 1) n += "e-" + std::to_string(g() % 4);
            if (i % 8 == 3) n = "0.000" + std::to_string(g()) + std::to_string(g()); // 40 digits
            numbers.push_back(n);
            text += "s " + n + " 0 0 1\n";
        }
        fxrt_nff_options fixed_scale = nff_options();
        fixed_scale.auto_scale = 0;
        fixed_scale.scale_log2 = 0;
        Loaded l(400);
        l.load(text, fixed_scale);
        ASSERT_EQ(l.status, FXRT_OK) << l.info.error.message;
        for (size_t i = 0; i < numbers.size(); i++) {
            fx_real want;
            ASSERT_EQ(fx_parse(numbers[i].data(), numbers[i].size(), &want, nullptr), FXRT_OK);
            if (kFixed)
                ASSERT_EQ(l.scene.spheres[i].center.x, want) << numbers[i];
            else
                ASSERT_NEAR((double)ld(l.scene.spheres[i].center.x), (double)ld(want), (double)tol(ld(want)))
                    << numbers[i];
        }
    }
    // ties go to even: 2^-17 and 3 x 2^-17 at scale 0
    Loaded t(4);
    fxrt_nff_options o = nff_options();
    o.auto_scale = 0;
    o.scale_log2 = 0;
    t.load("s 0.00000762939453125 0.00002288818359375 0 1\n", o);
    ASSERT_EQ(t.status, FXRT_OK) << t.info.error.message;
    if (kFixed) {
        EXPECT_EQ(t.scene.spheres[0].center.x, 0) << "half an ulp rounds to 0 (even)";
        EXPECT_EQ(t.scene.spheres[0].center.y, 2) << "1.5 ulps round to 2 (even)";
    }
}

// Scaling a file by a power of two gives the same scene: only the scale differs.
TEST(Nff, ScaleInvariance)
{
    Loaded a(8), b(8);
    a.load("v from 0 -6 1 at 0 0 0.5 up 0 0 1 angle 30 hither 0.125\nl 2 -3 4\ns 0 0 0.5 0.5\n"
           "c 1 0 0 0.25 1 0 1.5 0.125\np 3 -1 -1 0 1 -1 0 0 2 0\n", nff_options());
    b.load("v from 0 -6144 1024 at 0 0 512 up 0 0 1 angle 30 hither 128\nl 2048 -3072 4096\n"
           "s 0 0 512 512\nc 1024 0 0 256 1024 0 1536 128\np 3 -1024 -1024 0 1024 -1024 0 0 2048 0\n",
           nff_options());
    ASSERT_EQ(a.status, FXRT_OK) << a.info.error.message;
    ASSERT_EQ(b.status, FXRT_OK) << b.info.error.message;
    EXPECT_EQ(a.info.scale_log2, b.info.scale_log2 + 10);
    Loaded &bb = b;
    bb.info.scale_log2 = a.info.scale_log2;
    expect_same_scene(a, bb, "scaled by 1024");
}

TEST(Nff, ChunkedSourceGivesTheBufferResult)
{
    std::vector<std::string> texts = {every_keyword};
    // and a few bad files
    for (const char *bad : {"capacity_spheres.nff", "malformed_exponent.nff", "zero_normal.nff", "end_of_file.nff",
                            "missing_numbers_directive_word.nff", "end_of_file_light_directive.nff",
                            "unknown_keyword_directive_empty.nff"})
        texts.push_back(read_file(std::string("host_tests/nff/nff_bad/") + bad));
    texts.push_back(read_file("host_tests/nff/nff_distribution.nff")); // every #fxrt directive
    texts.push_back(small_primitives);                                // warnings
    texts.push_back("\xEF\xBB\xBF#fxrt gloss 5\nf 1 1 1 1 0 0 0 1\ns 0 0 0 1\n"); // a byte-order mark
    texts.push_back("\xEF\xBBs 0 0 0 1\n");                          // part of one: text
    for (const std::string &text : texts) {
        Loaded buffer(16);
        buffer.load(text, nff_options());
        expect_same_in_chunks(buffer, text, {1, 2, 3, 5, 7, 13, 64, 1000}, nff_options(), text.substr(0, 40));
    }
    // a fixed scale reads once and needs no rewind
    fxrt_nff_options o = nff_options();
    o.auto_scale = 0;
    o.scale_log2 = 6;
    Loaded buffer(16), once(16), twice(16);
    buffer.load(every_keyword, o);
    ASSERT_EQ(buffer.status, FXRT_OK);
    Chunked c;
    c.text = every_keyword;
    c.chunk = 10;
    load_chunked(once, c, o, false);
    expect_same_scene(buffer, once, "fixed scale, one pass");
    twice.load(every_keyword, nff_options());
    EXPECT_EQ(twice.info.scale_line, 3u) << "the auto scale names the token that set it: from's";
    twice.info.scale_line = twice.info.scale_column = 0;
    expect_same_scene(buffer, twice, "the auto scale picks 6 too");
    // the auto scale needs rewind
    Chunked n;
    n.text = every_keyword;
    Loaded norewind(16);
    load_chunked(norewind, n, nff_options(), false);
    EXPECT_EQ(norewind.status, FXRT_ERR_ARGUMENT);
    EXPECT_EQ(norewind.info.error.status, FXRT_ERR_ARGUMENT);
    EXPECT_EQ(norewind.info.error.problem, (uint32_t)FXRT_NFF_PROBLEM_NONE);
    // a source that fails
    Chunked f;
    f.text = every_keyword;
    f.chunk = 16;
    f.fail_after = 3;
    Loaded failed(16);
    load_chunked(failed, f, nff_options());
    EXPECT_EQ(failed.status, FXRT_ERR_INPUT);
    EXPECT_EQ(failed.info.error.status, FXRT_ERR_INPUT);
    EXPECT_EQ(failed.info.error.problem, (uint32_t)FXRT_NFF_PROBLEM_NONE);
    EXPECT_EQ(failed.info.error.line, 1u) << "where it stopped: after 48 bytes";
    EXPECT_EQ(failed.info.error.column, 49u);
    EXPECT_EQ(failed.scene.sphere_count + failed.scene.material_count, 0u);
}

TEST(Nff, Capacities)
{
    Loaded probe(0);
    probe.load(every_keyword, nff_options());
    EXPECT_EQ(probe.status, FXRT_ERR_CAPACITY);
    EXPECT_EQ(probe.info.error.status, FXRT_ERR_CAPACITY);
    EXPECT_EQ(probe.info.error.problem, (uint32_t)FXRT_NFF_PROBLEM_NONE);
    EXPECT_STREQ(probe.info.error.message, "too many lights: room for 0, the file needs 2 (and 6 more arrays are too small)");
    EXPECT_EQ(probe.info.error.line, 10u) << "the first entity that did not fit";
    const fxrt_nff_counts n = probe.info.needed;
    EXPECT_EQ(n.materials, 3u);
    EXPECT_EQ(n.spheres, 2u);
    EXPECT_EQ(n.polygons, 1u);
    EXPECT_EQ(n.vertices, 4u);
    EXPECT_EQ(n.patches, 3u);
    EXPECT_EQ(n.cones, 2u);
    EXPECT_EQ(n.lights, 2u);
    EXPECT_EQ(probe.scene.sphere_count, 0u) << "the scene stays empty";
    // exactly enough room
    Loaded exact(n);
    exact.load(every_keyword, nff_options());
    EXPECT_EQ(exact.status, FXRT_OK) << exact.info.error.message;
    // one too few in each array in turn: that array is named
    const char *names[] = {"materials", "spheres", "polygons", "polygon vertices", "patches", "cones", "lights"};
    for (int which = 0; which < 7; which++) {
        fxrt_nff_counts c = n;
        uint32_t *field[] = {&c.materials, &c.spheres, &c.polygons, &c.vertices, &c.patches, &c.cones, &c.lights};
        (*field[which])--;
        Loaded l(c);
        l.load(every_keyword, nff_options());
        EXPECT_EQ(l.status, FXRT_ERR_CAPACITY) << names[which];
        EXPECT_NE(std::string(l.info.error.message).find(std::string("too many ") + names[which]), std::string::npos)
            << l.info.error.message;
        EXPECT_EQ(l.info.needed.spheres, 2u);
        EXPECT_EQ(l.scene.material_count + l.scene.patch_count, 0u);
    }
    // bad arguments
    Loaded bad(1);
    fxrt_nff_arrays none = bad.storage.arrays;
    none.spheres = nullptr;
    EXPECT_EQ(fxrt_nff_load_buffer("s 0 0 0 1", 9, nullptr, &none, &bad.scene, &bad.info), FXRT_ERR_ARGUMENT);
    EXPECT_EQ(fxrt_nff_load_buffer("s 0 0 0 1", 9, nullptr, nullptr, &bad.scene, nullptr), FXRT_ERR_ARGUMENT);
    EXPECT_EQ(fxrt_nff_load_buffer("s 0 0 0 1", 9, nullptr, &bad.storage.arrays, nullptr, nullptr), FXRT_ERR_ARGUMENT);
    EXPECT_EQ(fxrt_nff_load(nullptr, nullptr, &bad.storage.arrays, &bad.scene, nullptr), FXRT_ERR_ARGUMENT);
    fxrt_nff_options o = nff_options();
    o.auto_scale = 0;
    o.scale_log2 = 17;
    EXPECT_EQ(fxrt_nff_load_buffer("", 0, &o, &bad.storage.arrays, &bad.scene, &bad.info), FXRT_ERR_ARGUMENT);
    EXPECT_STREQ(fxrt_nff_problem_name(FXRT_NFF_PROBLEM_ZERO_NORMAL), "zero-length normal");
    EXPECT_STREQ(fxrt_nff_problem_name(FXRT_NFF_PROBLEM_NONE), "");
    EXPECT_STREQ(fxrt_nff_problem_name(FXRT_NFF_PROBLEMS), "unknown problem");
}

namespace {
struct Expectation {
    std::string file, code, says; // code: the class word of "# expect:"
    uint32_t line = 0, column = 0;
};

std::vector<Expectation> corpus()
{
    std::vector<Expectation> all;
    const std::string dir = "host_tests/nff/nff_bad";
    DIR *d = opendir(dir.c_str());
    if (!d) return all;
    while (dirent *e = readdir(d)) {
        std::string name = e->d_name;
        if (name.size() < 5 || name.substr(name.size() - 4) != ".nff") continue;
        Expectation x;
        x.file = dir + "/" + name;
        std::istringstream text(read_file(x.file));
        std::string first, second;
        std::getline(text, first);
        std::getline(text, second);
        std::istringstream f(first);
        std::string hash, expect;
        f >> hash >> expect >> x.code >> x.line >> x.column;
        if (second.rfind("# says: ", 0) == 0) x.says = second.substr(8);
        all.push_back(x);
    }
    closedir(d);
    std::sort(all.begin(), all.end(), [](const Expectation &a, const Expectation &b) { return a.file < b.file; });
    return all;
}

// What each class word of "# expect:" means: the status fxrt_nff_load returns
// and the problem beside it (fxrt_nff.h: syntax and scene errors have one).
struct Class {
    fxrt_status status;
    uint32_t problem;
};

std::map<std::string, Class> bad_file_classes()
{
    return {{"unknown_keyword", {FXRT_ERR_SYNTAX, FXRT_NFF_PROBLEM_UNKNOWN_KEYWORD}},
            {"missing_numbers", {FXRT_ERR_SYNTAX, FXRT_NFF_PROBLEM_MISSING_NUMBERS}},
            {"extra_numbers", {FXRT_ERR_SYNTAX, FXRT_NFF_PROBLEM_EXTRA_NUMBERS}},
            {"malformed_number", {FXRT_ERR_SYNTAX, FXRT_NFF_PROBLEM_MALFORMED_NUMBER}},
            {"end_of_file", {FXRT_ERR_SYNTAX, FXRT_NFF_PROBLEM_END_OF_FILE}},
            {"out_of_range", {FXRT_ERR_RANGE, FXRT_NFF_PROBLEM_NONE}},
            {"capacity", {FXRT_ERR_CAPACITY, FXRT_NFF_PROBLEM_NONE}},
            {"degenerate", {FXRT_ERR_SCENE, FXRT_NFF_PROBLEM_DEGENERATE}},
            {"zero_normal", {FXRT_ERR_SCENE, FXRT_NFF_PROBLEM_ZERO_NORMAL}},
            {"empty_scene", {FXRT_ERR_SCENE, FXRT_NFF_PROBLEM_EMPTY_SCENE}}};
}
} // namespace

TEST(Nff, CorpusOfBadFiles)
{
    const std::map<std::string, Class> classes = bad_file_classes();
    std::vector<Expectation> all = corpus();
    ASSERT_GE(all.size(), 40u) << "run the tests from the project's root (host_tests/nff/nff_bad)";
    std::map<std::string, int> per_class;
    for (const Expectation &x : all) {
        ASSERT_TRUE(classes.count(x.code)) << x.file << ": unknown class '" << x.code << "' on its first line";
        const Class want = classes.at(x.code);
        per_class[x.code]++;
        Loaded l(16);
        std::string text = read_file(x.file);
        l.load(text, nff_options());
        EXPECT_EQ(l.status, want.status) << x.file;
        EXPECT_EQ(l.info.error.status, want.status) << x.file;
        EXPECT_EQ(l.info.error.problem, want.problem) << x.file << ": " << l.info.error.message;
        EXPECT_EQ(l.info.error.line, x.line) << x.file << ": " << l.info.error.message;
        EXPECT_EQ(l.info.error.column, x.column) << x.file << ": " << l.info.error.message;
        EXPECT_NE(std::string(l.info.error.message).find(x.says), std::string::npos)
            << x.file << ": '" << l.info.error.message << "' does not say '" << x.says << "'";
        EXPECT_EQ(std::string(l.info.error.message).find('\n'), std::string::npos) << "one line";
        EXPECT_LT(std::strlen(l.info.error.message), (size_t)FXRT_NFF_MESSAGE_SIZE);
        // empty and consistent afterwards
        const fxrt_scene &s = l.scene;
        EXPECT_EQ(s.material_count + s.sphere_count + s.plane_count + s.polygon_count + s.vertex_count +
                      s.patch_count + s.cone_count + s.light_count,
                  0u)
            << x.file;
        EXPECT_EQ(l.info.scale_log2, 0);
        // and it renders (the background)
        fxrt_render_options o;
        fxrt_render_defaults(&o);
        o.width = 4;
        o.height = 3;
        std::vector<uint8_t> ws(fxrt_render_workspace_size(&o));
        fxrt_row_output out = {[](void *, uint32_t, const uint8_t *, uint32_t) { return 0; }, nullptr};
        EXPECT_EQ(fxrt_render(&s, &o, ws.data(), ws.size(), &out, nullptr), FXRT_OK) << x.file;
    }
    for (const auto &c : classes)
        EXPECT_GE(per_class[c.first], 1) << "no bad file of class " << c.first;
}


// Every SPD file loads, with the primitives NFF.md lists.
TEST(NffSpd, EveryFileLoads)
{
    struct Count {
        const char *name;
        uint32_t spheres, polygons, patches, cones, lights;
    } counts[] = {
        {"balls_1", 10, 1, 0, 0, 3},      {"balls_2", 91, 1, 0, 0, 3},        {"balls_3", 820, 1, 0, 0, 3},
        {"balls_4", 7381, 1, 0, 0, 3},    {"gears_1", 0, 147, 0, 0, 5},       {"gears_4", 0, 9345, 0, 0, 5},
        {"mount_1", 4, 8, 0, 0, 1},       {"mount_6", 4, 8192, 0, 0, 1},      {"rings_1", 30, 1, 0, 30, 3},
        {"rings_7", 4200, 1, 0, 4200, 3}, {"teapot_1", 0, 1, 52, 0, 2},       {"teapot_6", 0, 36, 2256, 0, 2},
        {"tetra_1", 0, 4, 0, 0, 1},       {"tetra_6", 0, 4096, 0, 0, 1},      {"tree_1", 3, 1, 0, 3, 7},
        {"tree_11", 4095, 1, 0, 4095, 7},
    };
    bool ok = false;
    read_file(spd_dir() + "/balls_1.nff", &ok);
    if (!ok) GTEST_SKIP() << "the SPD files are not in " << spd_dir() << " (set FXRT_SPD_DIR)";
    for (const Count &c : counts) {
        std::string text = read_file(spd_dir() + "/" + c.name + ".nff", &ok);
        ASSERT_TRUE(ok) << spd_dir() << "/" << c.name << ".nff is missing";
        Loaded probe(0);
        probe.load(text, nff_options(1));
        ASSERT_EQ(probe.status, FXRT_ERR_CAPACITY) << c.name << ": " << probe.info.error.message;
        Loaded l(probe.info.needed);
        l.load(text, nff_options(1));
        ASSERT_EQ(l.status, FXRT_OK) << c.name << ": " << l.info.error.message;
        EXPECT_EQ(l.scene.sphere_count, c.spheres) << c.name;
        EXPECT_EQ(l.scene.polygon_count, c.polygons) << c.name;
        EXPECT_EQ(l.scene.patch_count, c.patches) << c.name;
        EXPECT_EQ(l.scene.cone_count, c.cones) << c.name;
        EXPECT_EQ(l.scene.light_count, c.lights) << c.name;
        EXPECT_EQ(l.info.width, 512u);
        EXPECT_EQ(l.info.has_view, 1);
        EXPECT_GE(l.info.scale_log2, 3) << c.name << ": SPD scenes are small, so they scale up";
        EXPECT_EQ(l.info.dropped, std::string(c.name) == "teapot_1" ? 4u : 0u) << c.name;
        // no primitive is small at the scale: the only warnings are teapot_1's four triangles
        EXPECT_EQ(l.info.warning_count, std::string(c.name) == "teapot_1" ? 4u : 0u) << c.name;
        for (uint32_t i = 0; i < l.info.warning_count && i < FXRT_NFF_WARNINGS; i++) {
            EXPECT_EQ(l.info.warnings[i].code, FXRT_NFF_WARNING_LEFT_OUT) << c.name;
            EXPECT_EQ(l.info.warnings[i].line, 163u + 4 * i) << c.name;
        }
        if (text.size() < 40000) // and through a byte source, 7 bytes at a time
            expect_same_in_chunks(l, text, {7}, nff_options(1), c.name);
    }
    // teapot_1 has degenerate triangles: without drop_degenerate they are errors
    Loaded strict(64);
    strict.load(read_file(spd_dir() + "/teapot_1.nff"), nff_options(0));
    EXPECT_EQ(strict.status, FXRT_ERR_SCENE);
    EXPECT_EQ(strict.info.error.line, 163u);
    EXPECT_EQ(strict.info.error.column, 1u);
}

// The project's own NFF scenes load and render: something is hit and lit.
TEST(NffScenes, OwnScenesRender)
{
    for (const char *name : {"scenes/whitted.nff", "scenes/gallery.nff"}) {
        bool ok = false;
        std::string text = read_file(name, &ok);
        ASSERT_TRUE(ok) << name;
        Loaded probe(0);
        probe.load(text, nff_options());
        Loaded l(probe.info.needed);
        l.load(text, nff_options());
        ASSERT_EQ(l.status, FXRT_OK) << name << ":" << l.info.error.line << ": " << l.info.error.message;
        fxrt_stats stats{};
        const std::vector<uint8_t> rgb = render_rgb(l.scene, 32, 24, &stats);
        ASSERT_EQ(rgb.size(), 32u * 24u * 3u);
        EXPECT_GT(stats.primary_hits, stats.primary_rays / 2) << name;
        EXPECT_GT(stats.shadow_rays, 0u) << name;
        EXPECT_GT(stats.reflected_rays + stats.refracted_rays, 0u) << name;
        std::set<uint32_t> colours;
        for (size_t i = 0; i < rgb.size(); i += 3) colours.insert(rgb[i] << 16 | rgb[i + 1] << 8 | rgb[i + 2]);
        EXPECT_GT(colours.size(), 50u) << name << ": a picture, not a flat colour";
    }
}

// ---- #fxrt directives: distribution effects in comments ----

namespace {
// The text with its #fxrt lines emptied (the line numbers stay): what another
// NFF reader sees.
std::string without_directives(const std::string &text)
{
    std::istringstream in(text);
    std::string line, out;
    while (std::getline(in, line)) {
        size_t first = line.find_first_not_of(" \t");
        if (first != std::string::npos && line.compare(first, 6, "#fxrt ") == 0) line.clear();
        out += line + "\n";
    }
    return out;
}

fxrt_nff_options scale_given(int k)
{
    fxrt_nff_options o = nff_options();
    o.auto_scale = 0;
    o.scale_log2 = (int8_t)k;
    return o;
}

// The largest coordinate is from's 20: scale 5 (640), so every length shows
// whether it was scaled.
const char *const every_directive = R"(v
from 0 -20 5
at 0 0 0
up 0 0 1
angle 30
#fxrt lens 0.375 18.5
#fxrt gloss 12.5
	#fxrt abbe 35
f 1 1 1 0.5 0.5 20 0.5 1.5
s 0 0 0 1
f 1 1 1 0.5 0.5 20 0.5 1.5
  #fxrt	abbe	4
s 1 0 0 1
f 0.5 0.5 0.5 1 0 0 0 1
#fxrt light sphere 0.75 5
l 1 2 3
l 4 5 6
#fxrt light rect 2 0 0 0 0 1.5 16
l -1 -2 3 0.5 0.5 0.5
#fxrt light rect -1 0.5 0 0 0 -0.25 1
l 0 0 9
)";
} // namespace

// Each directive sets its fields, scaled like coordinates (by the auto scale
// and by a scale given), and only on the next f or l.
TEST(NffDirectives, EachSetsItsFields)
{
    for (int given : {0, 1}) {
        Loaded l(16);
        l.load(every_directive, given ? scale_given(-2) : nff_options());
        ASSERT_EQ(l.status, FXRT_OK) << l.info.error.message;
        const fxrt_scene &s = l.scene;
        int k = l.info.scale_log2;
        ASSERT_EQ(k, given ? -2 : 5);
        ASSERT_EQ(s.material_count, 3u);
        ASSERT_EQ(s.light_count, 4u);
        // materials: gloss and abbe together on the first f; nothing on the
        // second; abbe waits across an s for the third
        EXPECT_NEAR((double)ld(s.materials[0].gloss), 12.5, 1e-9) << "exponents do not scale";
        EXPECT_NEAR((double)ld(s.materials[0].abbe), 35, 1e-9);
        EXPECT_EQ(s.materials[1].gloss, 0);
        EXPECT_EQ(s.materials[1].abbe, 0);
        EXPECT_EQ(s.materials[2].gloss, 0);
        EXPECT_EQ(s.materials[2].abbe, FXRT_MIN_ABBE);
        // lights
        const fxrt_light &sphere = s.lights[0], &point = s.lights[1], &rect = s.lights[2], &thin = s.lights[3];
        EXPECT_EQ(sphere.shape, FXRT_LIGHT_SPHERE);
        EXPECT_EQ(sphere.samples, 5);
        EXPECT_NEAR((double)unscaled(sphere.radius, k), 0.75, 1e-9);
        EXPECT_NEAR((double)unscaled(sphere.position.z, k), 3, 1e-9);
        EXPECT_EQ(point.shape, FXRT_LIGHT_POINT) << "the directive was for the l before";
        EXPECT_EQ(point.samples, 1);
        EXPECT_EQ(point.radius, 0);
        EXPECT_EQ(rect.shape, FXRT_LIGHT_RECT);
        EXPECT_EQ(rect.samples, 16);
        EXPECT_EQ(rect.radius, 0);
        EXPECT_NEAR((double)unscaled(rect.edge_u.x, k), 2, 1e-9);
        EXPECT_EQ(rect.edge_u.y, 0);
        EXPECT_NEAR((double)unscaled(rect.edge_v.z, k), 1.5, 1e-9);
        EXPECT_NEAR((double)ld(rect.color.x), 0.5 / 2, 2e-5) << "1/sqrt(4) of the file's colour, as a point light";
        EXPECT_EQ(thin.shape, FXRT_LIGHT_RECT);
        EXPECT_EQ(thin.samples, 1);
        EXPECT_NEAR((double)unscaled(thin.edge_u.x, k), -1, 1e-9);
        EXPECT_NEAR((double)unscaled(thin.edge_u.y, k), 0.5, 1e-9);
        EXPECT_NEAR((double)unscaled(thin.edge_v.z, k), -0.25, 1e-9);
        // the lens (before a directive's f: it is the camera's)
        EXPECT_NEAR((double)unscaled(s.camera.lens_radius, k), 0.375, 1e-9);
        EXPECT_NEAR((double)unscaled(s.camera.focus, k), 18.5, 1e-9);
        EXPECT_NEAR((double)unscaled(s.camera.from.y, k), -20, 1e-9);
        fxrt_scene_fault fault;
        EXPECT_EQ(fxrt_scene_check(&s, &fault), FXRT_OK);
    }
    // a lens without focus; before the v (anywhere); without any v
    for (const char *text : {"v from 0 -4 0 at 0 0 0 up 0 0 1 angle 40\n#fxrt lens 0.5\ns 0 0 0 1\n",
                             "#fxrt lens 0.5 0\nv from 0 -4 0 at 0 0 0 up 0 0 1 angle 40\ns 0 0 0 1\n",
                             "s 0 0 0 1\n#fxrt lens 0.5\n"}) {
        Loaded l(4);
        l.load(text, nff_options());
        ASSERT_EQ(l.status, FXRT_OK) << text << ": " << l.info.error.message;
        EXPECT_NEAR((double)unscaled(l.scene.camera.lens_radius, l.info.scale_log2), 0.5, 1e-9) << text;
        EXPECT_EQ(l.scene.camera.focus, 0) << text << ": 0, the distance from 'from' to 'at'";
    }
}

// Area lights get the lighting convention of point lights: the same weight
// of their colour (which their shadow rays share).
TEST(NffDirectives, AreaLightsFollowTheLightingConvention)
{
    const std::string text = "l 0 0 5\n#fxrt light sphere 1 3\nl 1 0 5\n#fxrt light rect 1 0 0 0 1 0 2\n"
                             "l 2 0 5 0.5 0.5 0.5\nf 1 1 1 0.25 0.25 3 0.25 1.5\ns 0 0 0 1\n";
    for (uint8_t lighting : {FXRT_NFF_LIGHTING_SPD, FXRT_NFF_LIGHTING_NOTES, FXRT_NFF_LIGHTING_RAW}) {
        fxrt_nff_options o = nff_options();
        o.lighting = lighting;
        Loaded l(8), plain(8);
        l.load(text, o);
        plain.load(without_directives(text), o);
        ASSERT_EQ(l.status, FXRT_OK) << l.info.error.message;
        ASSERT_EQ(plain.status, FXRT_OK);
        for (uint32_t i = 0; i < 3; i++)
            EXPECT_TRUE(same(l.scene.lights[i].color, plain.scene.lights[i].color)) << int(lighting) << " light " << i;
        EXPECT_TRUE(same(l.scene.ambient, plain.scene.ambient)) << int(lighting);
        EXPECT_EQ(l.scene.lights[1].shape, FXRT_LIGHT_SPHERE);
        EXPECT_EQ(l.scene.lights[2].shape, FXRT_LIGHT_RECT);
    }
}

// Comments that are not directives stay comments, even ones that would be bad
// directives: '#' not first on its line, a blank after '#', other letters.
TEST(NffDirectives, PlainCommentsStayComments)
{
    const std::string comments = "# fxrt gloss -5\n#fxrtgloss 5\n#FXRT gloss 5\n#fxrt_gloss 5\n##fxrt gloss 5\n"
                                 "#  #fxrt gloss 5\n"
                                 "f 1 1 1 0.5 0.5 10 0 1 #fxrt gloss -5\n"
                                 "s 0 0 0 1#fxrt light cube\n"
                                 "l 1 2 3 # #fxrt lens -1\n";
    const std::string plain = "\n\n\n\n\n\nf 1 1 1 0.5 0.5 10 0 1\ns 0 0 0 1\nl 1 2 3\n";
    Loaded a(4), b(4);
    a.load(comments, nff_options());
    b.load(plain, nff_options());
    ASSERT_EQ(a.status, FXRT_OK) << a.info.error.line << ": " << a.info.error.message;
    expect_same_scene(a, b, "plain comments");
    EXPECT_EQ(a.scene.materials[0].gloss, 0);
    EXPECT_EQ(a.scene.lights[0].shape, FXRT_LIGHT_POINT);
    EXPECT_EQ(a.scene.camera.lens_radius, 0);
    EXPECT_EQ(a.info.lines, 9u);
    // and a directive may end in a comment, or at the end of the text
    Loaded c(4);
    c.load("#fxrt gloss 7 # seven\nf 1 1 1 0.5 0.5 10 0 1\ns 0 0 0 1\n#fxrt lens 2", nff_options());
    ASSERT_EQ(c.status, FXRT_OK) << c.info.error.message;
    EXPECT_NEAR((double)ld(c.scene.materials[0].gloss), 7, 1e-9);
    EXPECT_NEAR((double)unscaled(c.scene.camera.lens_radius, c.info.scale_log2), 2, 1e-9);
}

// A file with directives is the file without them (what other NFF readers see)
// but for the fields the directives set; chunked reading gives the same.
TEST(NffDirectives, SameSceneAsWithoutThemButForTheirFields)
{
    bool ok = false;
    const std::string text = read_file("host_tests/nff/nff_distribution.nff", &ok);
    ASSERT_TRUE(ok) << "run the tests from the project's root";
    Loaded with(16), without(16);
    with.load(text, nff_options());
    without.load(without_directives(text), nff_options());
    ASSERT_EQ(with.status, FXRT_OK) << with.info.error.line << ": " << with.info.error.message;
    ASSERT_EQ(without.status, FXRT_OK) << without.info.error.message;
    ASSERT_NE(with.info.scale_log2, 0) << "a scene whose lengths scale";
    EXPECT_EQ(with.info.scale_log2, without.info.scale_log2) << "the area lights and the lens fit in its range";
    expect_same_scene(with, without, "without the directives", false);
    const fxrt_scene &s = with.scene, &t = without.scene;
    int k = with.info.scale_log2;
    // exactly the directives' fields differ
    EXPECT_NEAR((double)ld(s.materials[0].gloss), 40, 1e-9);
    EXPECT_NEAR((double)ld(s.materials[1].abbe), 20, 1e-9);
    EXPECT_EQ(s.materials[0].abbe, 0);
    EXPECT_EQ(s.materials[1].gloss, 0);
    EXPECT_EQ(s.materials[2].gloss + s.materials[2].abbe, 0);
    EXPECT_EQ(s.lights[0].shape, FXRT_LIGHT_SPHERE);
    EXPECT_EQ(s.lights[0].samples, 3);
    EXPECT_NEAR((double)unscaled(s.lights[0].radius, k), 1.5, 1e-9);
    EXPECT_EQ(s.lights[1].shape, FXRT_LIGHT_RECT);
    EXPECT_EQ(s.lights[1].samples, 2);
    EXPECT_NEAR((double)unscaled(s.lights[1].edge_u.x, k), 3, 1e-9);
    EXPECT_NEAR((double)unscaled(s.lights[1].edge_v.z, k), 2, 1e-9);
    EXPECT_NEAR((double)unscaled(s.camera.lens_radius, k), 0.25, 1e-9);
    EXPECT_NEAR((double)unscaled(s.camera.focus, k), 11.5, 1e-9);
    for (uint32_t i = 0; i < t.material_count; i++) EXPECT_EQ(t.materials[i].gloss + t.materials[i].abbe, 0);
    for (uint32_t i = 0; i < t.light_count; i++) EXPECT_EQ(t.lights[i].shape, FXRT_LIGHT_POINT);
    EXPECT_EQ(t.camera.lens_radius + t.camera.focus, 0);
    // through a byte source, in chunks that split "#fxrt" and its numbers
    expect_same_in_chunks(with, text, {1, 2, 3, 5, 64}, nff_options(), "every directive");
    // and the effects happen: the area lights send more shadow rays
    fxrt_stats a{}, b{};
    render_rgb(s, 12, 12, &a);
    render_rgb(t, 12, 12, &b);
    EXPECT_GT(a.shadow_rays, 2 * b.shadow_rays) << "3x3 and 2x2 rays instead of 1 and 1";
}

// The lengths of directives are no positions of geometry: an area light's and
// the lens's reach count for the auto scale only as far as they must fit
// (within 8192), the focus distance not at all (one beyond the range is read as
// 16383); info names the token that set the scale; a scale given must hold the
// reaches: an area light or a lens beyond 16384 is an error, not a wrap.
TEST(NffDirectives, LengthsCountOnlyAsFarAsTheyMust)
{
    struct Case {
        const char *text;
        int scale;
        uint32_t line, column; // of the token that set the scale
    } cases[] = {
        {"s 0 0 0 1\nl 1 0 0\n", 9, 1, 3}, // the largest is 1 (and the rounding: 1024 is out)
        {"s 0 0 0 1\n#fxrt light sphere 100 1\nl 1 0 0\n", 6, 2, 20},          // 101 x 64 <= 8192
        {"s 0 0 0 1\n#fxrt light rect 30 0 0 0 -40 0 1\nl 1 0 0\n", 7, 2, 18}, // |u| + |v| per axis: 40
        {"s 0 0 0 1\n#fxrt light sphere 4 1\nl 1 0 0\n", 9, 1, 3},             // 5 x 512 fits: no change
        {"v from 0 -10 0 at 0 0 0 up 0 0 1 angle 40\n#fxrt lens 100\ns 0 0 0 1\n", 6, 1, 8}, // 110 x 64 fits
        {"#fxrt lens 100\nv from 0 -10 0 at 0 0 0 up 0 0 1 angle 40\ns 0 0 0 1\n", 6, 2, 8},
        {"#fxrt lens 1000\nv from 0 -10 0 at 0 0 0 up 0 0 1 angle 40\ns 0 0 0 1\n", 3, 1, 12}, // 1010 x 8
        {"#fxrt lens 1 500\ns 0 0 0 1\n", 9, 2, 3},                              // the focus does not count
        // the issue's files: a far focus leaves the scale alone; a huge light lowers it only as far as it must
        {"v from 0 -5 0 at 0 0 0 up 0 0 1 angle 40\n#fxrt lens 0.1 1e7\ns 0 0 0 1\nl 2 -4 3\n", 7, 1, 8},
        {"v from 0 -5 0 at 0 0 0 up 0 0 1 angle 40\n#fxrt light sphere 1e7 16\nl 2 -4 3\ns 0 0 0 1\n", -11, 2, 20},
    };
    for (const Case &c : cases) {
        Loaded l(4);
        l.load(c.text, nff_options());
        ASSERT_EQ(l.status, FXRT_OK) << c.text << l.info.error.message;
        EXPECT_EQ(l.info.scale_log2, c.scale) << c.text;
        EXPECT_EQ(l.info.scale_line, c.line) << c.text;
        EXPECT_EQ(l.info.scale_column, c.column) << c.text;
        EXPECT_EQ(l.info.warning_count, 0u) << c.text;
        fxrt_scene_fault fault;
        EXPECT_EQ(fxrt_scene_check(&l.scene, &fault), FXRT_OK) << c.text;
    }
    // a focus beyond the range is the largest whole number in it, at the auto
    // scale and at one given, in every build
    for (int given : {0, 1}) {
        Loaded l(4);
        l.load("#fxrt lens 1 500\ns 0 0 0 1\n", given ? scale_given(10) : nff_options());
        ASSERT_EQ(l.status, FXRT_OK) << l.info.error.message;
        EXPECT_EQ(l.scene.camera.focus, fx_from_int(16383)) << given;
        EXPECT_EQ(l.info.scale_line, given ? 0u : 2u) << "a scale given: no token set it";
    }
    Loaded near(4);
    near.load("#fxrt lens 1 15.5\ns 0 0 0 1\n", scale_given(10));
    ASSERT_EQ(near.status, FXRT_OK) << near.info.error.message;
    EXPECT_NEAR((double)unscaled(near.scene.camera.focus, 10), 15.5, 1e-9) << "one within the range is kept";
    struct Bad {
        const char *text;
        uint32_t line, column;
        const char *says;
    } bad[] = {
        {"s 0 0 0 1\n#fxrt light sphere 10 1\nl 10 0 0\n", 3, 1, "the area light reaches 16384 or more at the scale 2^10"},
        {"#fxrt light rect 0 0 6 0 0 -6 1\nl 0 0 5\ns 0 0 0 1\n", 2, 1, "the area light reaches 16384 or more"},
        {"v from 10 0 0 at 0 0 0 up 0 0 1 angle 40\n#fxrt lens 6.5\ns 0 0 0 1\n", 2, 12,
         "the lens reaches 16384 or more around 'from'"},
        {"#fxrt lens 16\ns 0 0 0 1\n", 1, 12, "is too large for the scale 2^10 (16384 or more)"},
    };
    for (const Bad &b : bad) {
        Loaded l(4);
        l.load(b.text, scale_given(10));
        EXPECT_EQ(l.status, FXRT_ERR_RANGE) << b.text;
        EXPECT_EQ(l.info.error.status, FXRT_ERR_RANGE) << b.text;
        EXPECT_EQ(l.info.error.problem, (uint32_t)FXRT_NFF_PROBLEM_NONE) << b.text;
        EXPECT_EQ(l.info.error.line, b.line) << b.text << l.info.error.message;
        EXPECT_EQ(l.info.error.column, b.column) << b.text << l.info.error.message;
        EXPECT_NE(std::string(l.info.error.message).find(b.says), std::string::npos) << l.info.error.message;
        Loaded fits(4); // and at the auto scale they fit
        fits.load(b.text, nff_options());
        EXPECT_EQ(fits.status, FXRT_OK) << b.text << fits.info.error.message;
    }
}

// Values at the reader's resolution are the same in every build: what rounds
// to 0 at 2^-16 is 0 (no gloss, no dispersion, a pin-hole), an Abbe number
// that rounds to 4 is 4 (the float value below it would fail the scene check).
TEST(NffDirectives, ValuesAtTheResolutionAgreeInEveryBuild)
{
    Loaded l(4);
    l.load("#fxrt gloss 0.000000001\n#fxrt abbe 3.9999999999\nf 1 1 1 0.5 0.5 10 0.5 1.5\n"
           "#fxrt abbe 0.000000001\nf 1 1 1 0.5 0.5 10 0.5 1.5\n#fxrt lens 0.0000000000001\ns 0 0 0 1\n",
           scale_given(0));
    ASSERT_EQ(l.status, FXRT_OK) << l.info.error.message;
    EXPECT_EQ(l.scene.materials[0].gloss, 0);
    EXPECT_EQ(l.scene.materials[0].abbe, FXRT_MIN_ABBE);
    EXPECT_EQ(l.scene.materials[1].abbe, 0);
    EXPECT_EQ(l.scene.camera.lens_radius, 0);
}

// ---- warnings, scenes without geometry, the byte-order mark ----

// A primitive under 64 ulps across at the scale is warned of, with its keyword's
// position, its size and the token that set the scale; the first four are kept
// and all counted; the sizes are the exact integers', so every build warns alike.
TEST(NffWarnings, SmallPrimitivesAtTheScale)
{
    Loaded l(16);
    l.load(small_primitives, nff_options());
    ASSERT_EQ(l.status, FXRT_OK) << l.info.error.message;
    EXPECT_EQ(l.info.scale_log2, -14);
    EXPECT_EQ(l.info.scale_line, 2u) << "the light's radius set it";
    EXPECT_EQ(l.info.scale_column, 20u);
    EXPECT_EQ(l.info.warning_count, 6u) << "all but the sphere of radius 8 (256 ulps across)";
    struct Want {
        uint16_t kind;
        uint32_t line, value;
    } want[FXRT_NFF_WARNINGS] = {{FXRT_KIND_SPHERE, 4, 8},   // a diameter of 2: 2 x 2^16 x 2^-14
                                 {FXRT_KIND_CONE, 5, 4},     // its length, 1, is less than its diameter
                                 {FXRT_KIND_POLYGON, 7, 4},  // the box around its vertices: 1
                                 {FXRT_KIND_PATCH, 11, 12}}; // 3
    for (uint32_t i = 0; i < FXRT_NFF_WARNINGS; i++) {
        const fxrt_nff_warning &w = l.info.warnings[i];
        EXPECT_EQ(w.code, FXRT_NFF_WARNING_SMALL) << i;
        EXPECT_EQ(w.kind, want[i].kind) << i;
        EXPECT_EQ(w.line, want[i].line) << i;
        EXPECT_EQ(w.column, 1u) << i;
        EXPECT_EQ(w.value, want[i].value) << i;
    }
    EXPECT_EQ(l.scene.sphere_count, 4u) << "warned of, and kept";
    // under small_is_error the first is an error, which names the scale's token
    fxrt_nff_options strict = nff_options();
    strict.small_is_error = 1;
    Loaded e(16);
    e.load(small_primitives, strict);
    EXPECT_EQ(e.status, FXRT_ERR_SCENE);
    EXPECT_EQ(e.info.error.status, FXRT_ERR_SCENE);
    EXPECT_EQ(e.info.error.problem, (uint32_t)FXRT_NFF_PROBLEM_DEGENERATE);
    EXPECT_EQ(e.info.error.line, 4u);
    EXPECT_EQ(e.info.error.column, 1u);
    EXPECT_STREQ(e.info.error.message, "the sphere is 8 ulps across at the scale 2^-14 (set by 2:20), under 64");
    EXPECT_EQ(e.info.warning_count, 0u) << "an error leaves no warnings";
    EXPECT_EQ(e.scene.sphere_count, 0u);
}

// The bounds, at the scale 2^0 (an ulp is 2^-16): 64 ulps across is not small,
// 63 is; a cone's length is exact (a diagonal of 40, 40: 56.57, so 56).
TEST(NffWarnings, SmallMeansUnder64Ulps)
{
    const double u = 1.0 / 65536;
    struct Case {
        std::string text;
        uint32_t warnings, value;
    } cases[] = {
        {"s 0 0 0 " + std::to_string(32 * u) + "\n", 0, 0},
        {"s 0 0 0 " + std::to_string(31.5 * u) + "\n", 0, 0}, // rounds to 32 (ties to even)
        {"s 0 0 0 " + std::to_string(31 * u) + "\n", 1, 62},
        {"c 0 0 0 1 0 0 " + std::to_string(64 * u) + " 1\n", 0, 0},
        {"c 0 0 0 1 0 0 " + std::to_string(63 * u) + " 1\n", 1, 63},
        {"c 0 0 0 1 " + std::to_string(40 * u) + " " + std::to_string(40 * u) + " 0 1\n", 1, 56},
        {"c 0 0 0 1 " + std::to_string(46 * u) + " " + std::to_string(46 * u) + " 0 1\n", 0, 0}, // 65.05
        {"c 0 0 0 " + std::to_string(31 * u) + " 0 0 1 0\n", 1, 62}, // its larger diameter
        {"p 3 0 0 0 " + std::to_string(64 * u) + " 0 0 0 " + std::to_string(10 * u) + " 0\n", 0, 0},
        {"p 3 0 0 0 " + std::to_string(63 * u) + " 0 0 0 " + std::to_string(10 * u) + " 0\n", 1, 63},
    };
    for (const Case &c : cases) {
        Loaded l(4);
        l.load(c.text, scale_given(0));
        ASSERT_EQ(l.status, FXRT_OK) << c.text << l.info.error.message;
        EXPECT_EQ(l.info.warning_count, c.warnings) << c.text;
        if (c.warnings) {
            EXPECT_EQ(l.info.warnings[0].value, c.value) << c.text;
        }
    }
}

// Polygons and pp triangles without area, left out (drop_degenerate), are
// each named at its keyword, with how many triangles; info->dropped counts them.
TEST(NffWarnings, PolygonsLeftOutAreNamed)
{
    const std::string text = "s 0 0 0 1\n"
                             "p 3 0 0 0 1 1 1 2 2 2\n"                           // line 2: collinear
                             "pp 3 0 0 0 0 0 1 0 0 0 0 0 1 1 0 0 0 0 1\n"        // 3: a repeated vertex
                             "pp 4 0 0 0 0 0 1 1 0 0 0 0 1 2 0 0 0 0 1 0 1 0 0 0 1\n" // 4: one fan triangle
                             "p 4 0 0 0 1 0 0 1 1 0 0 1 0\n"                     // 5: a good one
                             "p 3 5 5 5 5 5 5 5 5 5\n"                           // 6
                             "  p 3 1 1 1 2 2 2 3 3 3\n";                        // 7, column 3
    Loaded l(16);
    l.load(text, nff_options(1));
    ASSERT_EQ(l.status, FXRT_OK) << l.info.error.message;
    EXPECT_EQ(l.scene.polygon_count, 1u);
    EXPECT_EQ(l.scene.patch_count, 1u) << "the pp of 4 keeps its other triangle";
    EXPECT_EQ(l.info.dropped, 5u);
    EXPECT_EQ(l.info.warning_count, 5u);
    struct Want {
        uint16_t kind;
        uint32_t line, column, value;
    } want[FXRT_NFF_WARNINGS] = {{FXRT_KIND_POLYGON, 2, 1, 1}, {FXRT_KIND_PATCH, 3, 1, 1},
                                 {FXRT_KIND_PATCH, 4, 1, 1}, {FXRT_KIND_POLYGON, 6, 1, 1}};
    for (uint32_t i = 0; i < FXRT_NFF_WARNINGS; i++) {
        const fxrt_nff_warning &w = l.info.warnings[i];
        EXPECT_EQ(w.code, FXRT_NFF_WARNING_LEFT_OUT) << i;
        EXPECT_EQ(w.kind, want[i].kind) << i;
        EXPECT_EQ(w.line, want[i].line) << i;
        EXPECT_EQ(w.column, want[i].column) << i;
        EXPECT_EQ(w.value, want[i].value) << i;
    }
    // without drop_degenerate the first is an error
    Loaded e(16);
    e.load(text, nff_options(0));
    EXPECT_EQ(e.status, FXRT_ERR_SCENE);
    EXPECT_EQ(e.info.error.line, 2u);
    EXPECT_EQ(e.info.warning_count, 0u);
}

// What the scale makes degenerate names the scale and the token that set it.
TEST(NffWarnings, ScaleErrorsNameTheTokenThatSetIt)
{
    struct Case {
        const char *text;
        uint32_t line, column;
        const char *says;
    } cases[] = {
        {"c 0 0 0 1 0 0 0.00001 1\ns 100000 0 0 1\n", 1, 1,
         "the cone's base and apex are the same point at the scale 2^-7 (set by 2:3)"},
        {"c 0 0 0 1 0 0 0 1\n", 1, 1, "the cone's base and apex are the same point"},
        {"v from 0 0 0.00001 at 0 0 0 up 0 1 0 angle 40\ns 100000 0 0 1\n", 1, 1,
         "'from' and 'at' are the same point at the scale 2^-7 (set by 2:3)"},
    };
    for (const Case &c : cases) {
        Loaded l(4);
        l.load(c.text, nff_options());
        EXPECT_EQ(l.status, FXRT_ERR_SCENE) << c.text;
        EXPECT_EQ(l.info.error.line, c.line) << c.text;
        EXPECT_EQ(l.info.error.column, c.column) << c.text;
        EXPECT_NE(std::string(l.info.error.message).find(c.says), std::string::npos) << l.info.error.message;
    }
    Loaded exact(4); // the same point in the file, exactly: no scale to blame
    exact.load("c 0 0 0 1 0 0 0 1\ns 100000 0 0 1\n", nff_options());
    EXPECT_STREQ(exact.info.error.message, "the cone's base and apex are the same point");
    // a polygon's area is checked in the number type (src/nff.c): its vertices
    // are one point in the fixed build only; elsewhere it is a polygon 0 ulps across
    Loaded p(4);
    p.load("p 3 0 0 0 0.00001 0 0 0 0.00001 0\ns 100000 0 0 1\n", nff_options());
    if (kFixed) {
        EXPECT_EQ(p.status, FXRT_ERR_SCENE);
        EXPECT_EQ(p.info.error.line, 1u);
        EXPECT_STREQ(p.info.error.message, "the triangle has no area at the scale 2^-7 (set by 2:3)");
    } else {
        ASSERT_EQ(p.status, FXRT_OK) << p.info.error.message;
        ASSERT_EQ(p.info.warning_count, 1u);
        EXPECT_EQ(p.info.warnings[0].code, FXRT_NFF_WARNING_SMALL);
        EXPECT_EQ(p.info.warnings[0].value, 0u);
    }
}

// A light colour of 16384 or more is a range error at that number, in every
// build (fxrt_scene_check's bound in the fixed build); just below is accepted.
TEST(Nff, LightColourRange)
{
    Loaded big(4), below(4);
    big.load("s 0 0 0 1\nl 1 2 3 1 16384 1\n", nff_options());
    EXPECT_EQ(big.status, FXRT_ERR_RANGE);
    EXPECT_EQ(big.info.error.line, 2u);
    EXPECT_EQ(big.info.error.column, 11u);
    EXPECT_STREQ(big.info.error.message, "a light colour must be below 16384");
    fxrt_nff_options raw = nff_options();
    raw.lighting = FXRT_NFF_LIGHTING_RAW; // the colour as the file gives it
    below.load("s 0 0 0 1\nl 1 2 3 1 16383.99998 1\n", raw);
    ASSERT_EQ(below.status, FXRT_OK) << below.info.error.message;
    fxrt_scene_fault fault;
    EXPECT_EQ(fxrt_scene_check(&below.scene, &fault), FXRT_OK);
}

// A file with nothing to render is refused: empty, comments only, a view and
// lights only, or every polygon left out.
TEST(Nff, NoGeometryIsAnError)
{
    for (const char *text : {"", "# a comment\n\n", "\xEF\xBB\xBF", "v from 0 0 5 at 0 0 0 up 0 1 0 angle 40\nl 1 2 3\n",
                             "f 1 1 1 1 0 0 0 1\n#fxrt lens 1\n"}) {
        Loaded l(4);
        l.load(text, nff_options());
        EXPECT_EQ(l.status, FXRT_ERR_SCENE) << text;
        EXPECT_EQ(l.info.error.status, FXRT_ERR_SCENE) << text;
        EXPECT_EQ(l.info.error.problem, (uint32_t)FXRT_NFF_PROBLEM_EMPTY_SCENE) << text;
        EXPECT_EQ(l.info.error.line, 0u) << text;
        EXPECT_STREQ(l.info.error.message, "the file has no geometry: no s, c, p or pp") << text;
        EXPECT_EQ(l.scene.material_count + l.scene.light_count, 0u) << text;
    }
    Loaded dropped(8);
    dropped.load("p 3 0 0 0 1 1 1 2 2 2\np 3 0 0 0 0 0 0 1 0 0\n", nff_options(1));
    EXPECT_EQ(dropped.status, FXRT_ERR_SCENE);
    EXPECT_STREQ(dropped.info.error.message, "the file has no geometry left: 2 polygons without area were left out");
    EXPECT_STREQ(fxrt_nff_problem_name(FXRT_NFF_PROBLEM_EMPTY_SCENE), "empty scene");
}

// A UTF-8 byte-order mark at the start is skipped, taking no column; its bytes
// anywhere else, or only some of them, are text.
TEST(Nff, ByteOrderMark)
{
    const std::string mark = "\xEF\xBB\xBF", plain = "#fxrt gloss 5\nf 1 1 1 1 0 0 0 1\ns 0 0 0 1\n";
    Loaded a(4), b(4);
    a.load(mark + plain, nff_options());
    b.load(plain, nff_options());
    ASSERT_EQ(a.status, FXRT_OK) << a.info.error.message;
    expect_same_scene(a, b, "with a byte-order mark");
    EXPECT_NEAR((double)ld(a.scene.materials[0].gloss), 5, 1e-9) << "the directive on its line is one";
    struct Bad {
        std::string text;
        uint32_t line, column;
    } bad[] = {{mark + "s 0 0 0 1\nsphere\n", 2, 1}, {mark + "  sphere\n", 1, 3},
               {"\xEF\xBBs 0 0 0 1\n", 1, 1}, {"s 0 0 0 1\n" + mark + "\n", 2, 1}, {"\xEF", 1, 1}};
    for (const Bad &x : bad) {
        Loaded l(4);
        l.load(x.text, nff_options());
        EXPECT_EQ(l.info.error.status, FXRT_ERR_SYNTAX) << x.text;
        EXPECT_EQ(l.info.error.problem, (uint32_t)FXRT_NFF_PROBLEM_UNKNOWN_KEYWORD) << x.text;
        EXPECT_EQ(l.info.error.line, x.line) << x.text;
        EXPECT_EQ(l.info.error.column, x.column) << x.text;
        expect_same_in_chunks(l, x.text, {1, 2, 4}, nff_options(), x.text); // the mark split between reads
    }
}

// Memory per primitive kind, for docs/NFF.md (the fixed build on any target).
TEST(Nff, MemoryPerPrimitive)
{
    std::printf("bytes per entry [%s]: material %zu, sphere %zu, polygon %zu + %zu per vertex + fit %zu, "
                "patch %zu + fit %zu, cone %zu + fit %zu, light %zu\n",
                FXRT_TEST_CONFIG, sizeof(fxrt_material), sizeof(fxrt_sphere), sizeof(fxrt_polygon),
                sizeof(fx_vec3), sizeof(fxrt_plane_fit), sizeof(fxrt_patch), sizeof(fxrt_plane_fit),
                sizeof(fxrt_cone), sizeof(fxrt_cone_fit), sizeof(fxrt_light));
    if (kFixed) {
        EXPECT_EQ(sizeof(fxrt_sphere), 20u);
        EXPECT_EQ(sizeof(fxrt_polygon), 8u);
        EXPECT_EQ(sizeof(fxrt_patch), 76u);
        EXPECT_EQ(sizeof(fxrt_cone), 36u);
    }
}

// An angle too narrow for any view (in Q16.16, below about 0.0002 degrees, its
// tangent rounds to 0) is refused where it is written, as out of range, and not
// after the whole file as a degenerate primitive (fxrt_scene_check, which the
// reader's scene passes, refuses such a view); the float builds resolve it.
TEST(Nff, AngleTooNarrowForAnyView)
{
    for (const char *angle : {"0.0001", "0.1"}) {
        std::string text = std::string("v\nfrom 0 -5 1\nat 0 0 0\nup 0 0 1\nangle ") + angle +
                           "\nhither 0\nresolution 16 16\nl 1 1 1\nf 1 1 1 1 0 0 0 0\ns 0 0 0 1\n";
        Loaded l(16);
        l.load(text.c_str(), nff_options());
        if (kFixed && std::string(angle) == "0.0001") {
            EXPECT_EQ(l.status, FXRT_ERR_RANGE) << angle;
            EXPECT_EQ(l.info.error.status, FXRT_ERR_RANGE) << angle;
            EXPECT_EQ(l.info.error.problem, (uint32_t)FXRT_NFF_PROBLEM_NONE) << angle;
            EXPECT_EQ(l.info.error.line, 5u) << angle;
            EXPECT_EQ(l.info.error.column, 7u) << angle;
            EXPECT_STREQ(l.info.error.message, "the angle is too narrow for any view (its tangent rounds to 0)");
        } else {
            EXPECT_EQ(l.status, FXRT_OK) << angle << ": " << l.info.error.message;
            fxrt_scene_fault fault{};
            EXPECT_EQ(fxrt_scene_check(&l.scene, &fault), FXRT_OK) << angle;
        }
    }
}

// One status: on every error path the status in info->error is the one the
// load returned, and its problem is one of that status's (fxrt_nff.h: syntax
// and scene errors may have one, the other statuses none).  Every bad file, read
// from a buffer and from a byte source, with the auto scale and a scale given;
// the argument errors; a source that fails; and a success after an error.
TEST(Nff, ErrorStatusIsTheReturnedOne)
{
    const std::map<uint32_t, fxrt_status> owner = {
        {FXRT_NFF_PROBLEM_UNKNOWN_KEYWORD, FXRT_ERR_SYNTAX}, {FXRT_NFF_PROBLEM_MISSING_NUMBERS, FXRT_ERR_SYNTAX},
        {FXRT_NFF_PROBLEM_EXTRA_NUMBERS, FXRT_ERR_SYNTAX},   {FXRT_NFF_PROBLEM_MALFORMED_NUMBER, FXRT_ERR_SYNTAX},
        {FXRT_NFF_PROBLEM_END_OF_FILE, FXRT_ERR_SYNTAX},     {FXRT_NFF_PROBLEM_DEGENERATE, FXRT_ERR_SCENE},
        {FXRT_NFF_PROBLEM_ZERO_NORMAL, FXRT_ERR_SCENE},      {FXRT_NFF_PROBLEM_EMPTY_SCENE, FXRT_ERR_SCENE}};
    EXPECT_EQ(owner.size(), (size_t)FXRT_NFF_PROBLEMS - 1) << "every problem but NONE has its status";
    auto check = [&](fxrt_status returned, const fxrt_nff_info &info, const std::string &what) {
        EXPECT_NE(returned, FXRT_OK) << what;
        EXPECT_EQ(info.error.status, returned) << what << ": " << info.error.message;
        EXPECT_NE(info.error.message[0], 0) << what;
        if (info.error.problem == FXRT_NFF_PROBLEM_NONE) {
            EXPECT_TRUE(returned != FXRT_ERR_SYNTAX && returned != FXRT_ERR_SCENE)
                << what << ": a syntax or scene error names its problem";
            EXPECT_STREQ(fxrt_nff_problem_name(info.error.problem), "") << what;
        } else {
            ASSERT_TRUE(owner.count(info.error.problem)) << what << ": problem " << info.error.problem;
            EXPECT_EQ(owner.at(info.error.problem), returned) << what << ": " << info.error.message;
            EXPECT_STRNE(fxrt_nff_problem_name(info.error.problem), "") << what;
        }
    };
    std::vector<Expectation> all = corpus();
    ASSERT_GE(all.size(), 40u) << "run the tests from the project's root (host_tests/nff/nff_bad)";
    std::set<uint32_t> seen;
    for (const Expectation &x : all) {
        const std::string text = read_file(x.file);
        for (int given = 0; given < 2; given++) {
            fxrt_nff_options o = nff_options();
            o.auto_scale = (uint8_t)!given;
            Loaded buffer(16), chunked(16);
            buffer.load(text, o);
            if (buffer.status == FXRT_OK) { // a file whose error only its auto scale finds
                EXPECT_EQ(given, 1) << x.file;
                EXPECT_EQ(buffer.info.error.status, FXRT_OK) << x.file;
                continue;
            }
            check(buffer.status, buffer.info, x.file + (given ? " (scale given)" : ""));
            seen.insert(buffer.info.error.problem);
            Chunked c;
            c.text = text;
            c.chunk = 7;
            load_chunked(chunked, c, o);
            check(chunked.status, chunked.info, x.file + " (byte source)");
        }
    }
    EXPECT_EQ(seen.size(), (size_t)FXRT_NFF_PROBLEMS) << "the bad files show every problem, and NONE";
    // argument errors, and a source that fails to read or to start again
    Loaded l(1);
    fxrt_nff_arrays no_spheres = l.storage.arrays;
    no_spheres.spheres = nullptr;
    fxrt_nff_options lighting = nff_options(), scale = nff_options();
    lighting.lighting = FXRT_NFF_LIGHTINGS;
    scale.auto_scale = 0;
    scale.scale_log2 = FXRT_NFF_SCALE_MAX + 1;
    const fxrt_nff_options d = nff_options();
    Chunked c;
    c.text = "s 0 0 0 1\n";
    fxrt_nff_source no_read = {nullptr, Chunked::rewind, &c}, no_rewind = {Chunked::read, nullptr, &c};
    fxrt_nff_source stuck = {Chunked::read, [](void *) { return -1; }, &c};
    struct Case {
        const char *what;
        std::function<fxrt_status()> load;
        fxrt_status status;
    } cases[] = {
        {"arrays NULL", [&] { return fxrt_nff_load_buffer("s 0 0 0 1", 9, &d, nullptr, &l.scene, &l.info); },
         FXRT_ERR_ARGUMENT},
        {"scene NULL", [&] { return fxrt_nff_load_buffer("s 0 0 0 1", 9, &d, &l.storage.arrays, nullptr, &l.info); },
         FXRT_ERR_ARGUMENT},
        {"an array NULL", [&] { return fxrt_nff_load_buffer("s 0 0 0 1", 9, &d, &no_spheres, &l.scene, &l.info); },
         FXRT_ERR_ARGUMENT},
        {"text NULL", [&] { return fxrt_nff_load_buffer(nullptr, 9, &d, &l.storage.arrays, &l.scene, &l.info); },
         FXRT_ERR_ARGUMENT},
        {"bad lighting",
         [&] { return fxrt_nff_load_buffer("s 0 0 0 1", 9, &lighting, &l.storage.arrays, &l.scene, &l.info); },
         FXRT_ERR_ARGUMENT},
        {"bad scale", [&] { return fxrt_nff_load_buffer("s 0 0 0 1", 9, &scale, &l.storage.arrays, &l.scene, &l.info); },
         FXRT_ERR_ARGUMENT},
        {"source NULL", [&] { return fxrt_nff_load(nullptr, &d, &l.storage.arrays, &l.scene, &l.info); },
         FXRT_ERR_ARGUMENT},
        {"no read", [&] { return fxrt_nff_load(&no_read, &d, &l.storage.arrays, &l.scene, &l.info); },
         FXRT_ERR_ARGUMENT},
        {"no rewind", [&] { return fxrt_nff_load(&no_rewind, &d, &l.storage.arrays, &l.scene, &l.info); },
         FXRT_ERR_ARGUMENT},
        {"rewind fails", [&] { return fxrt_nff_load(&stuck, &d, &l.storage.arrays, &l.scene, &l.info); },
         FXRT_ERR_INPUT},
    };
    for (const Case &k : cases) {
        c.at = 0;
        fxrt_status s = k.load();
        EXPECT_EQ(s, k.status) << k.what;
        check(s, l.info, k.what);
        EXPECT_EQ(l.info.error.problem, (uint32_t)FXRT_NFF_PROBLEM_NONE) << k.what;
    }
    Chunked failing;
    failing.text = "s 0 0 0 1\n";
    failing.fail_after = 0;
    Loaded f(1);
    load_chunked(f, failing, d);
    EXPECT_EQ(f.status, FXRT_ERR_INPUT);
    check(f.status, f.info, "a source that fails");
    // a success after an error in the same info: FXRT_OK and no problem
    l.load("s 0 0 0 1\n", d);
    ASSERT_EQ(l.status, FXRT_OK) << l.info.error.message;
    EXPECT_EQ(l.info.error.status, FXRT_OK);
    EXPECT_EQ(l.info.error.problem, (uint32_t)FXRT_NFF_PROBLEM_NONE);
}
