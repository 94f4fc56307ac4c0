// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 the fxrt authors
// test_distribution.cpp - distribution ray tracing: the random numbers, area
// lights and their soft shadows, glossy reflection, the thin lens, dispersion and
// the trace stack's bound with it.  Each test checks a property the physics or
// the sampling promises (a half-covered light gives half its light, a lobe's
// mean angle, rays of a lens meeting in the plane of focus, white light split
// into bands and joined again is white), in every number type.
#include "test_support.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>
#include <vector>

#include "random.h"
#include "fxrt_render.h"
#include "shade.h"

namespace {

long double dot(fx_vec3 a, fx_vec3 b) { return to_ld(a.x) * to_ld(b.x) + to_ld(a.y) * to_ld(b.y) + to_ld(a.z) * to_ld(b.z); }
long double length(fx_vec3 a) { return std::sqrt(dot(a, a)); }

// A plain material of this colour and diffuse weight; its index.
uint16_t add_material(VectorScene &s, fx_vec3 color, long double diffuse)
{
    fxrt_material m = plain_material();
    m.color = color;
    m.diffuse = from_ld(diffuse);
    s.materials.push_back(m);
    return (uint16_t)(s.materials.size() - 1);
}

// The square |x|, |z| <= half at height y, facing up.
void add_square(VectorScene &s, long double y, long double half, uint16_t m)
{
    uint32_t first = (uint32_t)s.vertices.size();
    for (auto v : {vec(-half, y, -half), vec(-half, y, half), vec(half, y, half), vec(half, y, -half)})
        s.vertices.push_back(v);
    s.polygons.push_back({first, 4, m});
}

fxrt_trace_options options(uint32_t depth = FXRT_MAX_DEPTH, uint32_t seed = 1)
{
    fxrt_trace_options o{};
    o.depth = depth;
    o.min_weight = 0;
    o.seed = seed;
    return o;
}

fxrt_ray ray(fx_vec3 origin, fx_vec3 direction)
{
    fxrt_ray r;
    r.origin = origin;
    r.direction = fx_vec3_normalize(direction);
    r.t_min = 0;
    return r;
}

// The floor of the area-light tests: a white square at y = 0 under a light at
// (0, 10, 0); `cover` puts an opaque square over the half x < 0 at y = 5.
struct UnderALight : VectorScene {
    explicit UnderALight(bool cover)
    {
        uint16_t white = add_material(*this, vec(1, 1, 1), 1);
        add_square(*this, 0, 20, white);
        if (cover) {
            uint32_t first = (uint32_t)vertices.size();
            for (auto v : {vec(-20, 5, -20), vec(-20, 5, 20), vec(0, 5, 20), vec(0, 5, -20)})
                vertices.push_back(v);
            polygons.push_back({first, 4, white});
        }
    }
    // the light at the floor point (x, 0, z), from an eye ray straight down
    long double light_at(long double x, long double z = 0, uint32_t seed = 1)
    {
        fxrt_ray down = ray(vec(x, 1, z), vec(0, -1, 0));
        fxrt_trace_options o = options(1, seed);
        return to_ld(fxrt_trace(&scene, &down, &o, nullptr, nullptr, nullptr).y);
    }
};

fxrt_light light(fx_vec3 position, uint8_t shape, uint8_t samples)
{
    fxrt_light l = point_light(position, vec(1, 1, 1));
    l.shape = shape;
    l.samples = samples;
    return l;
}

} // namespace

// ---- the random numbers ----

TEST(Random, UnitAndStrataHoldWhatTheyPromise)
{
    for (uint32_t k = 0; k < 100000; k++) {
        uint32_t bits = fxrt__random(12345u, k);
        long double u = to_ld(fxrt__unit(bits));
        ASSERT_EQ(u, (long double)(bits & 0xFFFFu) / 65536) << "exact in every number type";
        uint32_t n = 1 + k % 16, i = (k / 16) % n;
        long double s = to_ld(fxrt__stratum(i, n, bits));
        ASSERT_GE(s, (long double)i / n - kUlp) << i << " of " << n << " (its edge rounded down)";
        ASSERT_LT(s, (long double)(i + 1) / n) << i << " of " << n;
    }
}

TEST(Random, NumbersAreUniformAndSeedsDistinct)
{
    // 16 bins of the 16-bit numbers of 64 seeds x 4096 counters: chi-square with
    // 15 degrees of freedom stays below 37.7 (p = 0.001) for a good generator
    std::vector<long> bins(16);
    long double sum = 0;
    const long n = 64 * 4096;
    for (uint32_t seed = 0; seed < 64; seed++)
        for (uint32_t k = 0; k < 4096; k++) {
            uint32_t bits = fxrt__random(fxrt_sample_seed(seed, 7, 0), k);
            bins[(bits & 0xFFFFu) >> 12]++;
            sum += (long double)(bits >> 16) / 65536;
        }
    long double chi2 = 0, expected = n / 16.0L;
    for (long b : bins) chi2 += (b - expected) * (b - expected) / expected;
    EXPECT_LT(chi2, 37.7L);
    EXPECT_NEAR(sum / n, 0.5L, 0.005L);
    // every pixel and sample of a 32 x 32 image with 8 samples gets its own seed
    std::set<uint32_t> seeds;
    for (uint32_t y = 0; y < 32; y++)
        for (uint32_t x = 0; x < 32; x++)
            for (uint32_t s = 0; s < 8; s++) seeds.insert(fxrt_sample_seed(x, y, s));
    EXPECT_EQ(seeds.size(), 32u * 32u * 8u);
    EXPECT_NE(fxrt_sample_seed(1, 2, 3), fxrt_sample_seed(2, 1, 3)) << "x and y do not commute";
}

// ---- area lights ----

TEST(AreaLight, OfNoSizeIsAPointLight)
{
    for (uint8_t shape : {FXRT_LIGHT_SPHERE, FXRT_LIGHT_RECT}) {
        UnderALight point(true), area(true);
        point.lights.push_back(light(vec(0.3L, 10, 0.2L), FXRT_LIGHT_POINT, 1));
        area.lights.push_back(light(vec(0.3L, 10, 0.2L), shape, 4));
        ASSERT_EQ(point.prepare(), FXRT_OK);
        ASSERT_EQ(area.prepare(), FXRT_OK);
        for (long double x = -3; x <= 3; x += 0.25L) {
            long double a = point.light_at(x), b = area.light_at(x);
            if (kFixed) {
                EXPECT_EQ(a, b) << "x " << x << ": 16 equal feelers of 1/16 each, exactly";
            } else {
                EXPECT_NEAR(a, b, 1e-5L) << "x " << x;
            }
        }
    }
}

TEST(AreaLight, HalfCoveredGivesHalfItsLightAndTheShadowIsSoft)
{
    for (uint8_t shape : {FXRT_LIGHT_SPHERE, FXRT_LIGHT_RECT}) {
        UnderALight open(false), covered(true);
        fxrt_light l = light(vec(0, 10, 0), shape, 8);
        l.radius = FX_ONE;                       // a ball of radius 1
        l.edge_u = vec(2, 0, 0);                 // or a 2 x 2 square
        l.edge_v = vec(0, 0, 2);
        open.lights.push_back(l);
        covered.lights.push_back(l);
        ASSERT_EQ(open.prepare(), FXRT_OK);
        ASSERT_EQ(covered.prepare(), FXRT_OK);
        long double full = open.light_at(0);
        ASSERT_GT(full, 0.9L);
        // the cover's edge at y = 5 halves the light straight below it; its
        // shadow on the floor runs from x = -1 (umbra) to x = 1 (all light)
        EXPECT_NEAR(covered.light_at(0) / full, 0.5L, 0.04L) << "shape " << int(shape);
        EXPECT_EQ(covered.light_at(-1.2L), 0) << "umbra";
        EXPECT_NEAR(covered.light_at(1.2L) / open.light_at(1.2L), 1, 1e-4L) << "all of it";
        long double last = 0;
        int levels = 0;
        for (long double x = -1; x <= 1.0001L; x += 0.125L) {
            long double f = covered.light_at(x) / full;
            EXPECT_GE(f, last - 0.03L) << "x " << x << ": more of the light as x grows";
            levels += f > 0.02L && f < 0.98L;
            last = f;
        }
        EXPECT_GE(levels, 11) << "a penumbra, not a step";
    }
}

TEST(AreaLight, ShadowRaysGoToEveryStratumOnce)
{
    // the recorded shadow rays of one hit end on the light: each of the n x n
    // strata of the rectangle once, inside the rectangle
    UnderALight s(false);
    const int n = 5;
    fxrt_light l = light(vec(1, 10, -2), FXRT_LIGHT_RECT, n);
    l.edge_u = vec(3, 0, 0);
    l.edge_v = vec(0, 0.5L, 2);
    s.lights.push_back(l);
    ASSERT_EQ(s.prepare(), FXRT_OK);
    for (uint32_t seed : {1u, 2u, 77u}) {
        std::vector<fxrt_ray_record> records(64);
        fxrt_ray_tree tree;
        fxrt_ray_tree_init(&tree, records.data(), 64);
        fxrt_ray down = ray(vec(0.4L, 1, 0.3L), vec(0, -1, 0));
        fxrt_trace_options o = options(1, seed);
        fxrt_stats stats{};
        fxrt_trace(&s.scene, &down, &o, nullptr, &stats, &tree);
        EXPECT_EQ(stats.shadow_rays, (uint64_t)(n * n));
        std::set<int> strata;
        for (uint32_t i = 0; i < tree.count; i++) {
            const fxrt_ray_record &r = records[i];
            if (r.kind != FXRT_RAY_SHADOW) continue;
            long double t = to_ld(r.t);
            long double p[3] = {to_ld(r.ray.origin.x) + to_ld(r.ray.direction.x) * t,
                                to_ld(r.ray.origin.y) + to_ld(r.ray.direction.y) * t,
                                to_ld(r.ray.origin.z) + to_ld(r.ray.direction.z) * t};
            // p = centre + u' edge_u + v' edge_v, u', v' in [-1/2, 1/2]: solve from x and z
            long double v = (p[2] + 2) / 2, u = (p[0] - 1) / 3;
            EXPECT_NEAR(p[1], 10 + 0.5L * v, 2e-3L) << "on the rectangle's plane";
            ASSERT_GE(u, -0.5L - 1e-3L);
            ASSERT_LE(u, 0.5L + 1e-3L);
            ASSERT_GE(v, -0.5L - 1e-3L);
            ASSERT_LE(v, 0.5L + 1e-3L);
            int i_u = std::min(n - 1, std::max(0, (int)std::floor((u + 0.5L) * n)));
            int i_v = std::min(n - 1, std::max(0, (int)std::floor((v + 0.5L) * n)));
            strata.insert(i_v * n + i_u);
        }
        EXPECT_EQ(strata.size(), (size_t)(n * n)) << "seed " << seed;
    }
}

// ---- glossy reflection ----

TEST(Gloss, LobeHasTheMeanAngleOfCosToTheGloss)
{
    // directions of the lobe cos^g around m: E[cos] = (g + 1) / (g + 2), all of
    // them unit and above the surface
    fx_vec3 n = vec(0, 1, 0);
    for (long double g : {1.0L, 10.0L, 100.0L}) {
        fx_vec3 mirror = fx_vec3_normalize(vec(0.3L, 1, 0.2L));
        long double sum = 0;
        const int count = 20000;
        for (int k = 0; k < count; k++) {
            fx_vec3 d = fxrt__glossy(mirror, n, from_ld(g), fxrt__random(99u, (uint32_t)k));
            ASSERT_NEAR(length(d), 1, 1e-3L);
            ASSERT_GE(dot(d, n), 0);
            sum += dot(d, mirror);
        }
        long double expected = (g + 1) / (g + 2);
        if (g >= 10) { // with a wide lobe some directions are mirrored above the surface
            EXPECT_NEAR(sum / count, expected, 0.004L) << "gloss " << g;
        } else {
            EXPECT_NEAR(sum / count, expected, 0.05L) << "gloss " << g;
        }
    }
    fx_vec3 mirror = fx_vec3_normalize(vec(-0.5L, 1, 0.1L));
    for (int k = 0; k < 1000; k++) {
        fx_vec3 d = fxrt__glossy(mirror, n, from_ld(30000), fxrt__random(5u, (uint32_t)k));
        EXPECT_GT(dot(d, mirror), 0.999L) << "a very high exponent is a mirror";
    }
}

TEST(Gloss, ZeroIsThePerfectMirror)
{
    // a mirror floor: gloss 0 reflects every eye ray the same way whatever its
    // seed; gloss 20 scatters them, and they stay above the floor
    VectorScene s;
    uint16_t floor = add_material(s, vec(0.5L, 0.5L, 0.5L), 0.5L);
    s.materials[floor].reflect = FX_HALF;
    add_square(s, 0, 20, floor);
    s.lights.push_back(light(vec(0, 10, 0), FXRT_LIGHT_POINT, 1));
    ASSERT_EQ(s.prepare(), FXRT_OK);
    fxrt_ray eye = ray(vec(0, 2, -4), vec(0.1L, -0.5L, 1));
    for (long double gloss : {0.0L, 20.0L}) {
        s.materials[floor].gloss = from_ld(gloss);
        std::set<std::vector<int32_t>> directions;
        for (uint32_t seed = 0; seed < 50; seed++) {
            std::vector<fxrt_ray_record> records(16);
            fxrt_ray_tree tree;
            fxrt_ray_tree_init(&tree, records.data(), 16);
            fxrt_trace_options o = options(2, seed);
            fxrt_trace(&s.scene, &eye, &o, nullptr, nullptr, &tree);
            for (uint32_t i = 0; i < tree.count; i++)
                if (records[i].kind == FXRT_RAY_REFLECTED) {
                    fx_vec3 d = records[i].ray.direction;
                    EXPECT_GT(to_ld(d.y), 0) << "above the floor";
                    directions.insert({fx_round_int(fx_mul_int(d.x, 10000)), fx_round_int(fx_mul_int(d.y, 10000)),
                                       fx_round_int(fx_mul_int(d.z, 10000))});
                }
        }
        if (gloss == 0) {
            EXPECT_EQ(directions.size(), 1u);
        } else {
            EXPECT_GT(directions.size(), 40u);
        }
    }
}

// ---- the thin lens ----

TEST(Lens, RaysMeetInThePlaneOfFocus)
{
    fxrt_camera camera{};
    camera.from = vec(1, 2, -5);
    camera.at = vec(0, 1, 0);
    camera.up = vec(0, 1, 0);
    camera.fov = from_ld(50);
    camera.kind = FXRT_CAMERA_PINHOLE;
    camera.lens_radius = from_ld(0.25L);
    for (long double focus : {0.0L, 3.0L}) {
        camera.focus = from_ld(focus);
        fxrt_view view;
        ASSERT_EQ(fxrt_view_setup(&camera, 64, 48, &view), FXRT_OK);
        long double f = focus > 0 ? focus : length(fx_vec3_sub(camera.at, camera.from));
        EXPECT_NEAR(to_ld(view.focus), f, 1e-4L);
        for (long double px : {3.5L, 32.0L, 60.25L}) {
            fxrt_ray pin, lens;
            ASSERT_TRUE(fxrt_view_ray(&view, from_ld(px), from_ld(20.5L), &pin));
            // the pin-hole ray's point in the plane of focus
            long double tp = f / dot(pin.direction, view.forward);
            long double target[3] = {to_ld(pin.origin.x) + to_ld(pin.direction.x) * tp,
                                     to_ld(pin.origin.y) + to_ld(pin.direction.y) * tp,
                                     to_ld(pin.origin.z) + to_ld(pin.direction.z) * tp};
            long double widest = 0;
            for (uint32_t k = 0; k < 200; k++) {
                uint32_t bits = fxrt__random(k, FXRT__RANDOM_LENS);
                ASSERT_TRUE(fxrt_view_lens_ray(&view, from_ld(px), from_ld(20.5L), fxrt__unit(bits),
                                               fxrt__unit(bits >> 16), &lens));
                fx_vec3 off = fx_vec3_sub(lens.origin, camera.from);
                EXPECT_NEAR(dot(off, view.forward), 0, 1e-3L) << "on the lens";
                EXPECT_LE(length(off), 0.25L + 1e-3L) << "within its radius";
                widest = std::max(widest, length(off));
                long double t = (f - dot(off, view.forward)) / dot(lens.direction, view.forward);
                for (int a = 0; a < 3; a++) {
                    long double o[3] = {to_ld(lens.origin.x), to_ld(lens.origin.y), to_ld(lens.origin.z)};
                    long double d[3] = {to_ld(lens.direction.x), to_ld(lens.direction.y), to_ld(lens.direction.z)};
                    EXPECT_NEAR(o[a] + d[a] * t, target[a], 3e-3L) << "axis " << a << " pixel " << px;
                }
            }
            EXPECT_GT(widest, 0.2L) << "the whole lens is used";
        }
    }
    camera.lens_radius = 0; // the pin-hole, exactly
    fxrt_view view;
    ASSERT_EQ(fxrt_view_setup(&camera, 64, 48, &view), FXRT_OK);
    fxrt_ray a, b;
    fxrt_view_ray(&view, from_ld(10.5L), from_ld(3.5L), &a);
    fxrt_view_lens_ray(&view, from_ld(10.5L), from_ld(3.5L), from_ld(0.7L), from_ld(0.2L), &b);
    EXPECT_EQ(0, std::memcmp(&a.direction, &b.direction, sizeof a.direction));
    EXPECT_EQ(0, std::memcmp(&a.origin, &b.origin, sizeof a.origin));
}

// ---- dispersion ----

TEST(Dispersion, BandsAddUpToWhiteAndTheIndexFallsWithWavelength)
{
    long double sum[3] = {0, 0, 0};
    for (uint32_t b = 1; b <= FXRT_BANDS; b++) {
        fx_vec3 share = fxrt__band_share(b);
        sum[0] += to_ld(share.x), sum[1] += to_ld(share.y), sum[2] += to_ld(share.z);
    }
    for (long double s : sum) EXPECT_EQ(s, 1) << "exactly";
    // Cauchy through n_d and V: n = n_d + (n_d - 1)/V (1/l^2 - 1/l_d^2)/(1/l_F^2 - 1/l_C^2)
    for (long double v : {4.0L, 30.0L, 60.0L}) {
        long double last = 100;
        for (uint32_t b = 1; b <= FXRT_BANDS; b++) {
            long double l = 0.400L + 0.050L * (b - 0.5L);
            auto inv2 = [](long double x) { return 1 / (x * x); };
            long double expected =
                1.52L + 0.52L / v * (inv2(l) - inv2(0.5876L)) / (inv2(0.4861L) - inv2(0.6563L));
            long double n = to_ld(fxrt__band_ior(from_ld(1.52L), from_ld(v), b));
            EXPECT_NEAR(n, expected, 3 * kUlp) << "V " << v << " band " << b;
            EXPECT_LT(n, last) << "violet bends most";
            last = n;
        }
    }
}

namespace {
// A glass ball of `abbe` in a white world with no other light: whatever the
// glass does to the rays, they all end in the white background.
struct GlassInWhite : VectorScene { // its background is white
    explicit GlassInWhite(long double abbe, uint8_t fresnel)
    {
        uint16_t glass = add_material(*this, vec(1, 1, 1), 0);
        materials[glass].transmit = FX_ONE;
        materials[glass].ior = from_ld(1.5L);
        materials[glass].abbe = from_ld(abbe);
        materials[glass].fresnel = fresnel;
        materials[glass].two_sided = 1;
        spheres.push_back({vec(0, 1, 0), FX_ONE, glass});
    }
};
} // namespace

TEST(Dispersion, WhiteLightSplitAndJoinedIsWhite)
{
    for (uint8_t fresnel : {FXRT_FRESNEL_OFF, FXRT_FRESNEL_EXACT}) {
        GlassInWhite s(8, fresnel);
        ASSERT_EQ(s.prepare(), FXRT_OK);
        int split = 0;
        for (int k = 0; k < 200; k++) {
            long double x = -0.95L + 1.9L * k / 199;
            fxrt_ray eye = ray(vec(x, 1.1L, -5), vec(0, 0, 1));
            std::vector<fxrt_ray_record> records(256);
            fxrt_ray_tree tree;
            fxrt_ray_tree_init(&tree, records.data(), 256);
            fxrt_trace_options o = options(FXRT_MAX_DEPTH);
            fx_vec3 c = fxrt_trace(&s.scene, &eye, &o, nullptr, nullptr, &tree);
            std::set<int> bands;
            for (uint32_t i = 0; i < tree.count; i++) bands.insert(records[i].band);
            split += bands.size() == FXRT_BANDS + 1;
            if (fresnel == FXRT_FRESNEL_OFF) {
                // every band passes through: its share of white, exactly in the fixed build
                long double tolerance = kFixed ? 0 : 1e-6L;
                EXPECT_NEAR(to_ld(c.x), 1, tolerance) << "x " << x;
                EXPECT_NEAR(to_ld(c.y), 1, tolerance) << "x " << x;
                EXPECT_NEAR(to_ld(c.z), 1, tolerance) << "x " << x;
            } else {
                // reflected and transmitted add up to all of it, but for what
                // is still inside at depth 5
                for (fx_real ch : {c.x, c.y, c.z}) {
                    EXPECT_LE(to_ld(ch), 1 + 8 * kUlp) << "x " << x;
                    EXPECT_GE(to_ld(ch), 0.97L) << "x " << x;
                }
            }
        }
        EXPECT_EQ(split, 200) << "every eye ray split into all bands";
    }
}

TEST(Dispersion, VioletBendsMoreThanRed)
{
    GlassInWhite s(10, FXRT_FRESNEL_OFF);
    ASSERT_EQ(s.prepare(), FXRT_OK);
    fxrt_ray eye = ray(vec(0.6L, 1, -5), vec(0, 0, 1));
    std::vector<fxrt_ray_record> records(64);
    fxrt_ray_tree tree;
    fxrt_ray_tree_init(&tree, records.data(), 64);
    fxrt_trace_options o = options(2);
    fxrt_trace(&s.scene, &eye, &o, nullptr, nullptr, &tree);
    long double cos_of_band[FXRT_BANDS + 1] = {};
    int seen = 0;
    for (uint32_t i = 0; i < tree.count; i++)
        if (records[i].kind == FXRT_RAY_REFRACTED && records[i].depth == 2) {
            ASSERT_GE(records[i].band, 1);
            ASSERT_LE(records[i].band, FXRT_BANDS);
            cos_of_band[records[i].band] = dot(records[i].ray.direction, eye.direction);
            seen++;
            char line[FXRT_RAY_TREE_LINE];
            ASSERT_GT(fxrt_ray_tree_line(&tree, i, line, sizeof line), 0u);
            EXPECT_NE(std::string(line).find("refracted band " + std::to_string(records[i].band)), std::string::npos)
                << line;
        }
    ASSERT_EQ(seen, FXRT_BANDS) << "one refracted ray per band";
    for (int b = 1; b < FXRT_BANDS; b++)
        EXPECT_LT(cos_of_band[b], cos_of_band[b + 1]) << "band " << b << " turns further from the eye ray";
}

TEST(Dispersion, StackStaysWithinItsBound)
{
    // full trees (no cut-off) of the built-in scenes, and the SPD's trees (every
    // child, a mirror ray at every transmitter): the deepest stack is within
    // FXRT_TRACE_STACK - 1, and with dispersion it needs more than Whitted's
    for (const fxrt_builtin *b : {&fxrt_builtin_prism, &fxrt_builtin_soft, &fxrt_builtin_gallery})
        for (uint8_t spd = 0; spd <= 1; spd++) {
            BuiltinScene l(b);
            l.options.width = 48;
            l.options.height = 36;
            l.options.sampling = FXRT_SAMPLING_CENTER;
            l.options.trace.min_weight = 0;
            l.options.trace.spd = spd;
            fxrt_stats stats{};
            Image image;
            ASSERT_EQ(render(l.scene, l.options, &image, &stats), FXRT_OK);
            EXPECT_LE(stats.deepest_stack, (uint32_t)FXRT_TRACE_STACK - 1) << b->name;
            if (b == &fxrt_builtin_prism && FXRT_DISPERSION) {
                EXPECT_GT(stats.deepest_stack, (uint32_t)FXRT_MAX_DEPTH) << "the bands' room is used";
            }
            std::printf("%s 48x36, %s: deepest trace stack %u of %d\n", b->name,
                        spd ? "the SPD's trees" : "full trees", stats.deepest_stack, FXRT_TRACE_STACK);
        }
}

TEST(Distribution, RowBandsAndRepeatsGiveTheSameBytes)
{
    // every pixel's random numbers come from the pixel: rendering in row bands,
    // in any order, gives the image rendered whole
    for (const fxrt_builtin *b : {&fxrt_builtin_soft, &fxrt_builtin_prism}) {
        BuiltinScene l(b);
        l.options.width = 32;
        l.options.height = 24;
        l.options.grid = 2;
        Image whole, again, bands;
        ASSERT_EQ(render(l.scene, l.options, &whole), FXRT_OK);
        ASSERT_EQ(render(l.scene, l.options, &again), FXRT_OK);
        EXPECT_EQ(whole.rgb, again.rgb) << b->name;
        for (uint32_t begin : {17u, 5u, 0u}) { // the bands out of order, then joined
            fxrt_render_options o = l.options;
            o.row_begin = begin;
            o.row_end = begin == 17 ? 24 : begin == 5 ? 17 : 5;
            Image part;
            ASSERT_EQ(render(l.scene, o, &part), FXRT_OK);
            bands.rgb.insert(bands.rgb.begin(), part.rgb.begin(), part.rgb.end());
        }
        EXPECT_EQ(whole.rgb, bands.rgb) << b->name;
    }
}
