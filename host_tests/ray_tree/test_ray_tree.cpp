// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 the fxrt authors
// test_ray_tree.cpp - the recorded ray tree of a pixel (fxrt_trace_pixel):
// its colour is the rendered pixel's in every scene, camera and sampling mode;
// the colours of an eye ray's records add up to what the tracer returned; the
// tree has the shape Whitted's model gives (a glass sphere spawns a reflected and
// a refracted ray, total internal reflection exactly where Snell's law has no
// solution, a shadow ray toward every light the surface faces); a full array is
// reported, not overrun; each record prints as one aligned line.
#include "test_support.h"

#include <cmath>
#include <cstring>
#include <map>
#include <vector>

#include "fxrt_builtin.h"
#include "fxrt_render.h"

namespace {

struct Tree {
    std::vector<fxrt_ray_record> records;
    fxrt_ray_tree tree;
    fx_vec3 color;
    explicit Tree(uint32_t capacity = 1u << 16) : records(capacity) { fxrt_ray_tree_init(&tree, records.data(), capacity); }
    fxrt_status trace(const fxrt_scene &scene, const fxrt_render_options &o, uint32_t x, uint32_t y)
    {
        fxrt_ray_tree_init(&tree, records.data(), (uint32_t)records.size());
        return fxrt_trace_pixel(&scene, &o, x, y, &tree, &color);
    }
    const fxrt_ray_record &operator[](uint32_t i) const { return records[i]; }
};

// The shape every tree must have, whatever the scene.
void check_shape(const fxrt_scene &scene, const Tree &t, const std::string &where)
{
    for (uint32_t i = 0; i < t.tree.count; i++) {
        const fxrt_ray_record &r = t[i];
        if (r.kind == FXRT_RAY_PRIMARY) {
            ASSERT_EQ(r.parent, FXRT_RECORD_NONE) << where << " record " << i;
            ASSERT_EQ(r.depth, 1) << where;
            ASSERT_TRUE(i == 0 || t[i - 1].sample + 1 == r.sample) << where << ": a new eye ray, a new sample";
            continue;
        }
        ASSERT_LT(r.parent, i) << where << " record " << i << ": after its parent";
        const fxrt_ray_record &p = t[r.parent];
        ASSERT_EQ(r.sample, p.sample) << where;
        ASSERT_TRUE(p.hit) << where << ": only a ray that hits has children";
        ASSERT_NE(p.kind, FXRT_RAY_SHADOW) << where;
        if (r.kind == FXRT_RAY_SHADOW) {
            ASSERT_EQ(r.depth, p.depth) << where;
            ASSERT_LT(r.light, scene.light_count) << where;
            ASSERT_EQ(r.weight.x, p.weight.x) << where;
            if (r.hit) {
                EXPECT_EQ(r.color.x, 0) << where << ": a blocked light adds nothing";
            }
        } else {
            ASSERT_EQ(r.depth, p.depth + 1) << where;
            ASSERT_EQ(r.light, FXRT_RECORD_NONE) << where;
        }
    }
}

// Adds each eye ray's record colours (not shadow rays', which are part of their
// parent's) in the tracer's order: the same bits as the colour it returned.
std::vector<fx_vec3> sample_sums(const Tree &t)
{
    std::vector<fx_vec3> sums;
    for (uint32_t i = 0; i < t.tree.count; i++) {
        const fxrt_ray_record &r = t[i];
        if (r.sample >= sums.size()) sums.resize(r.sample + 1u, fx_vec3_make(0, 0, 0));
        if (r.kind != FXRT_RAY_SHADOW) sums[r.sample] = fx_vec3_add(sums[r.sample], r.color);
    }
    return sums;
}

// Field by field: the padding between them is not written.
bool same_record(const fxrt_ray_record &a, const fxrt_ray_record &b)
{
    return same(a.ray.origin, b.ray.origin) && same(a.ray.direction, b.ray.direction) &&
           a.ray.t_min == b.ray.t_min && a.t == b.t && same(a.weight, b.weight) && same(a.color, b.color) &&
           a.parent == b.parent && a.primitive == b.primitive && a.light == b.light && a.material == b.material &&
           a.sample == b.sample && a.kind == b.kind && a.depth == b.depth && a.hit_kind == b.hit_kind &&
           a.hit == b.hit;
}

} // namespace

// The tree's pixel is the image's pixel, for every built-in scene, camera and
// sampling mode, and its shape holds.
TEST(RayTree, PixelIsTheRenderedPixel)
{
    long pixels = 0, rays = 0;
    for_each_builtin_view(20, 15, [&](BuiltinScene &l, const std::string &what) {
        l.options.grid = 3;
        std::vector<uint8_t> image = render_rgb(l.scene, l.options);
        Tree t;
        for (uint32_t y = 0; y < 15; y += 2)
            for (uint32_t x = 0; x < 20; x += 3) {
                std::string where = what + " pixel " + std::to_string(x) + "," + std::to_string(y);
                ASSERT_EQ(t.trace(l.scene, l.options, x, y), FXRT_OK) << where;
                uint8_t rgb[3];
                fxrt_encode_rgb(t.color, l.options.srgb, rgb);
                ASSERT_EQ(0, std::memcmp(rgb, &image[3 * (y * 20 + x)], 3)) << where;
                check_shape(l.scene, t, where);
                if (l.options.sampling == FXRT_SAMPLING_CENTER) {
                    // one eye ray: its records' colours are the pixel's, bit for bit
                    std::vector<fx_vec3> sums = sample_sums(t);
                    fx_vec3 sum = sums.empty() ? fx_vec3_make(0, 0, 0) : sums[0];
                    ASSERT_EQ(sum.x, t.color.x) << where;
                    ASSERT_EQ(sum.y, t.color.y) << where;
                    ASSERT_EQ(sum.z, t.color.z) << where;
                }
                pixels++;
                rays += t.tree.count;
            }
    });
    EXPECT_GT(rays, 3 * pixels) << "trees with more than an eye ray each";
}

// Every eye ray's records add up to what fxrt_trace returns for it.
TEST(RayTree, ColoursAddUpToEachEyeRay)
{
    BuiltinScene l(&fxrt_builtin_gallery);
    fxrt_view view;
    ASSERT_EQ(fxrt_view_setup(&l.scene.camera, l.options.width, l.options.height, &view), FXRT_OK);
    Tree t;
    int checked = 0;
    for (uint32_t y = 0; y < l.options.height; y += 7)
        for (uint32_t x = 0; x < l.options.width; x += 11) {
            fxrt_ray eye;
            ASSERT_TRUE(fxrt_view_ray(&view, fx_from_int((int32_t)x) + FX_HALF, fx_from_int((int32_t)y) + FX_HALF, &eye));
            fxrt_ray_tree_init(&t.tree, t.records.data(), (uint32_t)t.records.size());
            fx_vec3 with = fxrt_trace(&l.scene, &eye, &l.options.trace, nullptr, nullptr, &t.tree);
            fx_vec3 without = fxrt_trace(&l.scene, &eye, &l.options.trace, nullptr, nullptr, nullptr);
            ASSERT_EQ(with.x, without.x) << "recording changes nothing";
            ASSERT_EQ(with.z, without.z);
            fx_vec3 sum = sample_sums(t)[0];
            ASSERT_EQ(sum.x, with.x) << x << "," << y;
            ASSERT_EQ(sum.y, with.y) << x << "," << y;
            ASSERT_EQ(sum.z, with.z) << x << "," << y;
            checked++;
        }
    EXPECT_GT(checked, 100);
}

// The glass sphere of `whitted`: a primary ray that hits it spawns a reflected
// and a refracted ray; inside, a ray meeting the surface beyond the critical
// angle has only a reflected child (total internal reflection), below it also a
// refracted one; every hit sends a shadow ray to the light when it faces it.
TEST(RayTree, WhittedGlassSphere)
{
    BuiltinScene l(&fxrt_builtin_whitted);
    l.options.trace.min_weight = 0; // the whole tree, however faint
    const uint16_t glass = l.scene.spheres[0].material;
    ASSERT_GT(l.scene.materials[glass].transmit, 0) << "whitted's sphere 0 is the glass one";
    const double ior = (double)to_ld(l.scene.materials[glass].ior);
    Tree t;
    int primaries = 0, total_internal = 0, leaving_refracted = 0, shadow_checks = 0;
    for (uint32_t y = 0; y < l.options.height; y += 4)
        for (uint32_t x = 0; x < l.options.width; x += 4) {
            ASSERT_EQ(t.trace(l.scene, l.options, x, y), FXRT_OK);
            check_shape(l.scene, t, "whitted " + std::to_string(x) + "," + std::to_string(y));
            std::map<uint32_t, std::vector<uint32_t>> children;
            for (uint32_t i = 1; i < t.tree.count; i++) children[t[i].parent].push_back(i);
            for (uint32_t i = 0; i < t.tree.count; i++) {
                const fxrt_ray_record &r = t[i];
                if (r.kind == FXRT_RAY_SHADOW || !r.hit) continue;
                int reflected = 0, refracted = 0, shadows = 0;
                for (uint32_t c : children[i]) {
                    reflected += t[c].kind == FXRT_RAY_REFLECTED;
                    refracted += t[c].kind == FXRT_RAY_REFRACTED;
                    shadows += t[c].kind == FXRT_RAY_SHADOW;
                }
                // the light: a shadow ray exactly when the surface faces it (from the ray's side)
                fx_vec3 p = fxrt_ray_at(&r.ray, r.t);
                auto d = [](fx_real v) { return (double)to_ld(v); };
                double lx = d(l.scene.lights[0].position.x) - d(p.x), ly = d(l.scene.lights[0].position.y) - d(p.y),
                       lz = d(l.scene.lights[0].position.z) - d(p.z);
                if (r.hit_kind == FXRT_KIND_SPHERE) {
                    const fxrt_sphere &s = l.scene.spheres[r.primitive];
                    double nx = d(p.x) - d(s.center.x), ny = d(p.y) - d(s.center.y), nz = d(p.z) - d(s.center.z);
                    double side = nx * d(r.ray.direction.x) + ny * d(r.ray.direction.y) +
                                  nz * d(r.ray.direction.z); // > 0: leaving
                    double facing = (nx * lx + ny * ly + nz * lz) * (side > 0 ? -1 : 1);
                    double nl = std::sqrt(nx * nx + ny * ny + nz * nz) * std::sqrt(lx * lx + ly * ly + lz * lz);
                    if (std::fabs(facing) > 1e-3 * nl) { // not grazing the terminator
                        EXPECT_EQ(shadows, facing > 0 ? 1 : 0) << "record " << i << " at " << x << "," << y;
                        shadow_checks++;
                    }
                    if (r.primitive == 0 && r.depth < l.options.trace.depth && to_ld(r.weight.x) > 0.01) {
                        if (r.kind == FXRT_RAY_PRIMARY) {
                            EXPECT_EQ(reflected, 1) << x << "," << y;
                            EXPECT_EQ(refracted, 1) << x << "," << y;
                            primaries++;
                        }
                        if (side > 0) { // from inside: Snell says whether it can leave
                            double cos_i = side / std::sqrt(nx * nx + ny * ny + nz * nz);
                            double sin2_t = ior * ior * (1 - cos_i * cos_i);
                            if (std::fabs(sin2_t - 1) < 1e-3) continue; // at the critical angle
                            if (sin2_t > 1) {
                                EXPECT_EQ(refracted, 0) << "total internal reflection, record " << i;
                                EXPECT_EQ(reflected, 1) << "total internal reflection, record " << i;
                                total_internal++;
                            } else {
                                EXPECT_EQ(refracted, 1) << "record " << i << " at " << x << "," << y;
                                leaving_refracted++;
                            }
                        }
                    }
                }
            }
        }
    std::printf("whitted glass sphere: %d primary hits, %d internal rays leaving, %d totally reflected, "
                "%d shadow-ray checks\n",
                primaries, leaving_refracted, total_internal, shadow_checks);
    EXPECT_GT(primaries, 50);
    // a ray that enters a sphere meets its inside at the angle it refracted to,
    // below the critical angle: no eye ray totally reflects inside a sphere
    EXPECT_EQ(total_internal, 0);
    EXPECT_GT(leaving_refracted, 50);
    EXPECT_GT(shadow_checks, 1000);

    // From inside, at the distance k r from the centre, square to the radius: the
    // surface is met at sin i = k.  Beyond 1 / ior every bounce is total internal
    // reflection, a chain of reflected rays and no refracted one; below, each hit
    // also lets a refracted ray out.
    const fxrt_sphere &s = l.scene.spheres[0];
    for (double k : {0.3, 0.9}) {
        fxrt_ray eye;
        eye.origin = fx_vec3_add(s.center, fx_vec3_make(0, fx_mul(s.radius, from_ld(k)), 0));
        eye.direction = fx_vec3_make(FX_ONE, 0, 0);
        eye.t_min = 0;
        fxrt_ray_tree_init(&t.tree, t.records.data(), (uint32_t)t.records.size());
        fxrt_trace(&l.scene, &eye, &l.options.trace, nullptr, nullptr, &t.tree);
        check_shape(l.scene, t, "from inside");
        const bool total = k * ior > 1;
        int refracted = 0, reflected = 0, lit = 0;
        for (uint32_t i = 0; i < t.tree.count; i++) {
            refracted += t[i].kind == FXRT_RAY_REFRACTED;
            reflected += t[i].kind == FXRT_RAY_REFLECTED;
            lit += t[i].kind == FXRT_RAY_SHADOW && !t[i].hit;
        }
        EXPECT_EQ(t[0].primitive, 0u);
        EXPECT_EQ(reflected, (int)l.options.trace.depth - 1) << "k " << k << ": one mirror ray per level";
        if (total) {
            EXPECT_EQ(refracted, 0) << "k " << k << ": total internal reflection all the way";
            EXPECT_EQ(lit, 0) << "inside, the glass itself is in the way of the light";
        } else {
            EXPECT_EQ(refracted, (int)l.options.trace.depth - 1) << "k " << k << ": each hit lets one out";
        }
    }
}

// Every hit on a sphere sends one shadow ray toward each light its surface faces
// (from the side the ray comes from) and none toward the others: in the scenes
// with one light (whitted), two (gallery) and three luminous spheres (card).
TEST(RayTree, ShadowRayTowardEachLightFaced)
{
    for (const fxrt_builtin *b : {&fxrt_builtin_whitted, &fxrt_builtin_gallery, &fxrt_builtin_card}) {
        BuiltinScene l(b);
        l.options.trace.min_weight = 0;
        auto d = [](fx_real v) { return (double)to_ld(v); };
        Tree t;
        int checked = 0, several = 0;
        for (uint32_t y = 0; y < l.options.height; y += 5)
            for (uint32_t x = 0; x < l.options.width; x += 5) {
                ASSERT_EQ(t.trace(l.scene, l.options, x, y), FXRT_OK);
                for (uint32_t i = 0; i < t.tree.count; i++) {
                    const fxrt_ray_record &r = t[i];
                    if (r.kind == FXRT_RAY_SHADOW || !r.hit || r.hit_kind != FXRT_KIND_SPHERE) continue;
                    std::vector<int> toward(l.scene.light_count, 0);
                    for (uint32_t c = i + 1; c < t.tree.count; c++)
                        if (t[c].parent == i && t[c].kind == FXRT_RAY_SHADOW) toward[t[c].light]++;
                    const fxrt_sphere &s = l.scene.spheres[r.primitive];
                    fx_vec3 p = fxrt_ray_at(&r.ray, r.t);
                    double nx = d(p.x) - d(s.center.x), ny = d(p.y) - d(s.center.y), nz = d(p.z) - d(s.center.z);
                    double side = nx * d(r.ray.direction.x) + ny * d(r.ray.direction.y) + nz * d(r.ray.direction.z);
                    int faced = 0;
                    for (uint32_t k = 0; k < l.scene.light_count; k++) {
                        const fx_vec3 &q = l.scene.lights[k].position;
                        double lx = d(q.x) - d(p.x), ly = d(q.y) - d(p.y), lz = d(q.z) - d(p.z);
                        double facing = (nx * lx + ny * ly + nz * lz) * (side > 0 ? -1 : 1);
                        double scale = std::sqrt((nx * nx + ny * ny + nz * nz) * (lx * lx + ly * ly + lz * lz));
                        if (std::fabs(facing) < 1e-3 * scale) continue; // grazing the terminator
                        EXPECT_EQ(toward[k], facing > 0 ? 1 : 0)
                            << b->name << " pixel " << x << "," << y << " record " << i << " light " << k;
                        faced += facing > 0;
                        checked++;
                    }
                    several += faced > 1;
                }
            }
        std::printf("%s: %d sphere hit x light pairs checked, %d hits facing more than one light\n", b->name,
                    checked, several);
        EXPECT_GT(checked, 100) << b->name;
        if (l.scene.light_count > 1) {
            EXPECT_GT(several, 20) << b->name;
        }
    }
}

namespace {

// The SPD's test procedure on a small scene: a glass ball with no mirror weight
// and no Fresnel terms (as the SPD's transmitting gears: Ks 0, T 0.8), a faint
// mirror ball, a dispersive glass ball (when compiled in), a diffuse floor, one
// light.
struct SpdScene : VectorScene {
    enum { DIFFUSE, GLASS, FAINT, PRISM };
    static constexpr long double kIor = 1.5L;
    SpdScene()
    {
        fxrt_material glass = plain_material();
        glass.diffuse = from_ld(0.2L);
        glass.transmit = from_ld(0.8L);
        glass.ior = from_ld(kIor);
        fxrt_material faint = plain_material();
        faint.reflect = from_ld(0.001L);
        fxrt_material prism = glass;
        prism.abbe = fx_from_int(20);
        materials = {plain_material(), glass, faint, prism};
        spheres = {{vec(0, 0, -4), FX_ONE, GLASS}, {vec(1.6L, 0.6L, -5), FX_HALF, FAINT},
                   {vec(-1.7L, 0.2L, -5), from_ld(0.7L), PRISM}};
        planes = {{fx_vec3_make(0, FX_ONE, 0), from_ld(-1.2L), DIFFUSE}};
        lights = {point_light(vec(2, 6, 1), vec(1, 1, 1))};
    }
};

struct Children {
    int reflected = 0, refracted = 0, shadows = 0;
    bool reflected_carries_nothing = true;
};

// The children of every record of a tree.
std::vector<Children> children_of(const Tree &t)
{
    std::vector<Children> c(t.tree.count);
    for (uint32_t i = 1; i < t.tree.count; i++) {
        const fxrt_ray_record &r = t[i];
        Children &p = c[r.parent];
        if (r.kind == FXRT_RAY_REFLECTED) {
            p.reflected++;
            p.reflected_carries_nothing = p.reflected_carries_nothing && r.weight.x == 0 && r.weight.y == 0 &&
                                          r.weight.z == 0;
        }
        p.refracted += r.kind == FXRT_RAY_REFRACTED;
        p.shadows += r.kind == FXRT_RAY_SHADOW;
    }
    return c;
}

double dbl(fx_real v) { return (double)to_ld(v); }

} // namespace

// The SPD's rules 8 to 10 (fxrt_trace_options.spd): below the depth limit every
// hit on a reflective or transmitting surface has a mirror ray, also where it
// carries nothing (the glass ball without mirror weight) and where it carries
// less than min_weight (the faint mirror), and on total internal reflection; a
// transmitting one also a refracted ray exactly where Snell's law lets light
// through; a shadow ray only toward a light the surface faces from the ray's
// side, also on the glass.  Without spd, rays that carry nothing (or less than
// min_weight) are not traced.  With min_weight 0 both give the same colour.
TEST(RayTree, SpdTreeHasAMirrorRayAtEveryReflectiveOrTransmittingHit)
{
    SpdScene s;
    ASSERT_EQ(s.prepare(), FXRT_OK);
    const uint32_t depth = FXRT_MAX_DEPTH;
    int glass_hits[2] = {0, 0}, leaving = 0, totally_reflected = 0, inside_unlit = 0, faint_hits = 0, prism_hits = 0;
    Tree t;
    for (int y = -12; y <= 12; y++)
        for (int x = -16; x <= 16; x++) {
            fxrt_ray eye = {fx_vec3_make(0, 0, 0), fx_vec3_normalize(vec(x / 12.0L, y / 12.0L, -3)), 0};
            const std::string where = "eye ray " + std::to_string(x) + "," + std::to_string(y);
            fx_vec3 colour[2];
            bool split = false; // into wavelength bands
            for (uint8_t spd = 0; spd <= 1; spd++) {
                fxrt_trace_options o{depth, 0, 0, spd};
                fxrt_ray_tree_init(&t.tree, t.records.data(), (uint32_t)t.records.size());
                fxrt_stats st{};
                colour[spd] = fxrt_trace(&s.scene, &eye, &o, nullptr, &st, &t.tree);
                ASSERT_EQ(t.tree.count, t.tree.needed) << where;
                check_shape(s.scene, t, where);
                std::vector<Children> c = children_of(t);
                uint64_t reflected = 0, refracted = 0;
                for (uint32_t i = 0; i < t.tree.count; i++) {
                    const fxrt_ray_record &r = t[i];
                    reflected += r.kind == FXRT_RAY_REFLECTED;
                    refracted += r.kind == FXRT_RAY_REFRACTED;
                    split = split || r.band != 0;
                    if (r.kind == FXRT_RAY_SHADOW || !r.hit) continue;
                    const std::string rec = where + (spd ? " spd" : "") + " record " + std::to_string(i);
                    const bool below = r.depth < depth;
                    if (r.material == SpdScene::DIFFUSE) {
                        EXPECT_EQ(c[i].reflected + c[i].refracted, 0) << rec;
                        continue;
                    }
                    const fxrt_sphere &sp = s.scene.spheres[r.primitive];
                    fx_vec3 p = fxrt_ray_at(&r.ray, r.t);
                    double nx = dbl(p.x) - dbl(sp.center.x), ny = dbl(p.y) - dbl(sp.center.y),
                           nz = dbl(p.z) - dbl(sp.center.z);
                    double nl = std::sqrt(nx * nx + ny * ny + nz * nz);
                    double side = (nx * dbl(r.ray.direction.x) + ny * dbl(r.ray.direction.y) +
                                   nz * dbl(r.ray.direction.z)) / nl; // > 0: leaving
                    // rule 10: a shadow ray exactly when the surface faces the light from the ray's side
                    const fx_vec3 &q = s.scene.lights[0].position;
                    double lx = dbl(q.x) - dbl(p.x), ly = dbl(q.y) - dbl(p.y), lz = dbl(q.z) - dbl(p.z);
                    double facing = (nx * lx + ny * ly + nz * lz) * (side > 0 ? -1 : 1) /
                                    (nl * std::sqrt(lx * lx + ly * ly + lz * lz));
                    if (std::fabs(facing) > 1e-3) {
                        EXPECT_EQ(c[i].shadows, facing > 0 ? 1 : 0) << rec;
                        inside_unlit += spd && side > 0 && facing < 0;
                    }
                    if (r.material == SpdScene::FAINT) {
                        // min_weight 0: both modes trace it; the min_weight case is below
                        EXPECT_EQ(c[i].reflected, below ? 1 : 0) << rec;
                        faint_hits += spd;
                        continue;
                    }
                    // the glass balls
                    EXPECT_EQ(c[i].reflected, spd && below ? 1 : 0) << rec << ": the mirror ray at a transmitter";
                    if (c[i].reflected) {
                        EXPECT_TRUE(c[i].reflected_carries_nothing) << rec << ": no mirror weight, no Fresnel terms";
                    }
                    if (r.material == SpdScene::PRISM) {
                        prism_hits += spd && below;
                        if (below && side < 0) {
                            EXPECT_GE(c[i].refracted, 1) << rec << ": entering, light always gets in";
                        }
                        continue;
                    }
                    glass_hits[spd] += below;
                    const double n = (double)SpdScene::kIor;
                    const double sin2_t = (side > 0 ? n * n : 1 / (n * n)) * (1 - side * side);
                    if (!below || std::fabs(sin2_t - 1) < 1e-3) continue; // no children, or at the critical angle
                    EXPECT_EQ(c[i].refracted, sin2_t < 1 ? 1 : 0) << rec << ": Snell's law";
                    if (spd && side > 0) {
                        leaving++;
                        totally_reflected += sin2_t > 1;
                    }
                }
                EXPECT_EQ(st.reflected_rays, reflected) << where;
                EXPECT_EQ(st.refracted_rays, refracted) << where;
            }
            // the same bits, but where a split's bands are added in another order
            // (without a mirror ray the last band takes its slot): float and
            // double round their sums by the order, Q16.16 adds exactly
            if (kFixed || !split) {
                EXPECT_EQ(std::memcmp(&colour[0], &colour[1], sizeof colour[0]), 0)
                    << where << ": the rays spd adds carry nothing";
            } else {
                EXPECT_NEAR((double)to_ld(colour[0].x), (double)to_ld(colour[1].x), 1e-6) << where;
                EXPECT_NEAR((double)to_ld(colour[0].y), (double)to_ld(colour[1].y), 1e-6) << where;
                EXPECT_NEAR((double)to_ld(colour[0].z), (double)to_ld(colour[1].z), 1e-6) << where;
            }
        }
    std::printf("spd tree: %d glass hits below the depth limit, %d leaving it (%d totally reflected), %d hits on the"
                " inside facing away from the light, %d on the faint mirror, %d on the dispersive ball\n",
                glass_hits[1], leaving, totally_reflected, inside_unlit, faint_hits, prism_hits);
    EXPECT_GT(glass_hits[1], glass_hits[0]) << "the mirror rays inside the ball meet it again";
    EXPECT_GT(glass_hits[1], 300);
    EXPECT_GT(leaving, 100);
    EXPECT_EQ(totally_reflected, 0) << "light that got into a ball meets it below the critical angle";
    EXPECT_GT(inside_unlit, 10);
    EXPECT_GT(faint_hits, 10);
    if (FXRT_DISPERSION) {
        EXPECT_GT(prism_hits, 10);
    }

    // From inside the glass ball, square to the radius at 0.9 of it: every bounce
    // is beyond the critical angle (sin i = 0.9 > 1 / 1.5).  The SPD's tree is a
    // chain of mirror rays of weight 0; without spd there is no child at all.
    const fxrt_sphere &ball = s.scene.spheres[0];
    fxrt_ray inside = {fx_vec3_add(ball.center, fx_vec3_make(0, fx_mul(ball.radius, from_ld(0.9L)), 0)),
                       fx_vec3_make(FX_ONE, 0, 0), 0};
    for (uint8_t spd = 0; spd <= 1; spd++) {
        fxrt_trace_options o{depth, 0, 0, spd};
        fxrt_stats st{};
        fxrt_trace(&s.scene, &inside, &o, nullptr, &st, nullptr);
        EXPECT_EQ(st.reflected_rays, spd ? depth - 1 : 0u) << "spd " << (int)spd << ": one mirror ray per level";
        EXPECT_EQ(st.refracted_rays, 0u) << "spd " << (int)spd << ": total internal reflection all the way";
    }

    // min_weight: the faint mirror's rays carry 0.001, less than 0.01; spd traces
    // them all the same.
    fxrt_ray at_faint = {fx_vec3_make(0, 0, 0), fx_vec3_normalize(fx_vec3_sub(s.scene.spheres[1].center, vec(0, 0, 0))),
                         0};
    for (uint8_t spd = 0; spd <= 1; spd++) {
        fxrt_trace_options o{depth, from_ld(0.01L), 0, spd};
        fxrt_stats st{};
        fxrt_trace(&s.scene, &at_faint, &o, nullptr, &st, nullptr);
        EXPECT_EQ(st.primary_hits, 1u);
        EXPECT_EQ(st.reflected_rays, spd ? 1u : 0u) << "spd " << (int)spd;
    }
}

// A full array: the records that fit are kept (the first ones, as in a tree
// with room), the rest are counted; the colour is the same.
TEST(RayTree, FullArrayIsReportedNotOverrun)
{
    BuiltinScene l(&fxrt_builtin_whitted);
    l.options.sampling = FXRT_SAMPLING_CORNERS;
    Tree whole;
    ASSERT_EQ(whole.trace(l.scene, l.options, 200, 110), FXRT_OK);
    ASSERT_GT(whole.tree.count, 8u);
    for (uint32_t capacity : {0u, 1u, 5u, whole.tree.count - 1}) {
        // guard records on both sides: nothing may be written there
        std::vector<fxrt_ray_record> room(capacity + 2);
        std::memset(room.data(), 0xA5, room.size() * sizeof room[0]);
        fxrt_ray_tree tree;
        fxrt_ray_tree_init(&tree, room.data() + 1, capacity);
        fx_vec3 color;
        EXPECT_EQ(fxrt_trace_pixel(&l.scene, &l.options, 200, 110, &tree, &color), FXRT_ERR_CAPACITY) << capacity;
        EXPECT_EQ(tree.count, capacity);
        EXPECT_EQ(tree.needed, whole.tree.count);
        EXPECT_EQ(color.x, whole.color.x);
        EXPECT_EQ(color.y, whole.color.y);
        for (uint32_t i = 0; i < capacity; i++)
            EXPECT_TRUE(same_record(room[i + 1], whole.records[i])) << "record " << i;
        const unsigned char *before = reinterpret_cast<const unsigned char *>(&room[0]);
        const unsigned char *after = reinterpret_cast<const unsigned char *>(&room[capacity + 1]);
        for (size_t k = 0; k < sizeof room[0]; k++) {
            ASSERT_EQ(before[k], 0xA5) << "written before the array";
            ASSERT_EQ(after[k], 0xA5) << "written past the capacity of " << capacity;
        }
    }
    fx_vec3 color;
    EXPECT_EQ(fxrt_trace_pixel(&l.scene, &l.options, 200, 110, nullptr, &color), FXRT_OK) << "no tree: just the colour";
    EXPECT_EQ(color.x, whole.color.x);
    EXPECT_EQ(fxrt_trace_pixel(&l.scene, &l.options, l.options.width, 0, nullptr, &color), FXRT_ERR_ARGUMENT);
    EXPECT_EQ(fxrt_trace_pixel(nullptr, &l.options, 0, 0, nullptr, &color), FXRT_ERR_ARGUMENT);
}

// Every record is one line with its columns where the heading puts them.
TEST(RayTree, TextLinesLineUp)
{
    BuiltinScene l(&fxrt_builtin_gallery);
    l.options.sampling = FXRT_SAMPLING_ADAPTIVE;
    Tree t;
    char heading[FXRT_RAY_TREE_LINE];
    size_t n = fxrt_ray_tree_heading(heading, sizeof heading);
    ASSERT_GT(n, 100u);
    const std::string h(heading);
    const size_t hit_column = h.find("hit"), weight_column = h.find("weight"), origin_column = h.find("origin");
    int lines = 0;
    for (uint32_t y = 10; y < l.options.height; y += 37)
        for (uint32_t x = 10; x < l.options.width; x += 53) {
            ASSERT_EQ(t.trace(l.scene, l.options, x, y), FXRT_OK);
            for (uint32_t i = 0; i < t.tree.count; i++) {
                char text[FXRT_RAY_TREE_LINE];
                size_t len = fxrt_ray_tree_line(&t.tree, i, text, sizeof text);
                ASSERT_EQ(len, std::strlen(text));
                ASSERT_LT(len + 1, sizeof text) << "FXRT_RAY_TREE_LINE holds a whole line";
                const std::string s(text);
                ASSERT_EQ(s.find('\n'), std::string::npos);
                // the field before each column ends in a space, the column starts with text
                for (size_t c : {hit_column, weight_column, origin_column}) {
                    ASSERT_EQ(s[c - 1], ' ') << s;
                }
                EXPECT_NE(s[hit_column], ' ') << s;
                EXPECT_NE(s.find(fxrt_ray_kind_name(t[i].kind)), std::string::npos) << s;
                lines++;
            }
            char small[20];
            size_t cut = fxrt_ray_tree_line(&t.tree, 0, small, sizeof small);
            EXPECT_EQ(cut, std::strlen(small)) << "a short buffer gets what fits, terminated";
            EXPECT_LT(cut, sizeof small);
        }
    EXPECT_GT(lines, 20);
    char text[8];
    EXPECT_EQ(fxrt_ray_tree_line(&t.tree, t.tree.count, text, sizeof text), 0u) << "no such record";
}
