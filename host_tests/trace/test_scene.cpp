// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 the fxrt authors
// test_scene.cpp - fxrt_scene_check and fxrt_scene_prepare on scenes built by
// hand: a scene with one of everything passes; each broken promise (an index
// beyond its array, a point at the coordinate limit, a negative radius, a plane
// normal that is not unit, an enum value beyond its enum, ...) gives its status
// and says which part and which entry, and prepare refuses the scene with the
// same status; the edge values the check accepts pass.
#include "test_support.h"

#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <tuple>
#include <vector>

#include "fxrt_builtin.h"
#include "fxrt_intersect.h"

namespace {

// One of every part, well within range.
struct Small {
    fxrt_material materials[2]{};
    fxrt_sphere spheres[2]{};
    fxrt_plane planes[1]{};
    fx_vec3 vertices[3];
    fxrt_polygon polygons[1]{};
    fxrt_patch patches[1]{};
    fxrt_cone cones[1]{};
    fxrt_light lights[1]{};
    fxrt_plane_fit polygon_fits[1]{}, patch_fits[1]{};
    fxrt_cone_fit cone_fits[1]{};
    fxrt_scene scene{};

    Small()
    {
        for (auto &m : materials) {
            m.color = fx_vec3_make(FX_HALF, FX_HALF, FX_HALF);
            m.diffuse = FX_ONE;
            m.ior = FX_ONE;
        }
        materials[1].transmit = FX_HALF;
        materials[1].ior = FX_CONST(1.5);
        spheres[0] = {fx_vec3_make(0, FX_ONE, 0), FX_ONE, 0};
        spheres[1] = {fx_vec3_make(FX_CONST(3.0), FX_ONE, 0), FX_HALF, 1};
        planes[0] = {fx_vec3_make(0, FX_ONE, 0), 0, 0};
        vertices[0] = fx_vec3_make(0, 0, 0);
        vertices[1] = fx_vec3_make(FX_ONE, 0, 0);
        vertices[2] = fx_vec3_make(0, FX_ONE, 0);
        polygons[0].first = 0;
        polygons[0].count = 3;
        for (int i = 0; i < 3; i++) {
            patches[0].vertex[i] = fx_vec3_add(vertices[i], fx_vec3_make(0, 0, FX_ONE));
            patches[0].normal[i] = fx_vec3_make(0, 0, FX_ONE);
        }
        cones[0].base = fx_vec3_make(-FX_CONST(3.0), 0, 0);
        cones[0].apex = fx_vec3_make(-FX_CONST(3.0), FX_ONE, 0);
        cones[0].base_radius = FX_HALF;
        cones[0].apex_radius = 0;
        lights[0].position = fx_vec3_make(FX_CONST(10.0), FX_CONST(10.0), FX_CONST(10.0));
        lights[0].color = fx_vec3_make(FX_ONE, FX_ONE, FX_ONE);
        scene.materials = materials;
        scene.material_count = 2;
        scene.spheres = spheres;
        scene.sphere_count = 2;
        scene.planes = planes;
        scene.plane_count = 1;
        scene.vertices = vertices;
        scene.vertex_count = 3;
        scene.polygons = polygons;
        scene.polygon_count = 1;
        scene.patches = patches;
        scene.patch_count = 1;
        scene.cones = cones;
        scene.cone_count = 1;
        scene.lights = lights;
        scene.light_count = 1;
        scene.camera.from = fx_vec3_make(0, FX_CONST(2.0), FX_CONST(-8.0));
        scene.camera.at = fx_vec3_make(0, FX_ONE, 0);
        scene.camera.up = fx_vec3_make(0, FX_ONE, 0);
        scene.camera.fov = FX_CONST(45.0);
    }

    fxrt_status prepare()
    {
        fxrt_scene_fits fits = {polygon_fits, patch_fits, cone_fits};
        return fxrt_scene_prepare(&scene, &fits, nullptr);
    }
};

struct Case {
    const char *what;
    std::function<void(Small &)> spoil;
    fxrt_status status;
    uint8_t part;
    uint32_t index;
};

fx_real not_a_number() { return std::numeric_limits<fx_real>::quiet_NaN(); }
fx_real infinity() { return std::numeric_limits<fx_real>::infinity(); }

// Just inside and at the limit of the fixed build's coordinates.
const fx_real kInside = FXRT_COORD_LIMIT - 1;

} // namespace

TEST(SceneCheck, OneOfEverythingPasses)
{
    Small s;
    fxrt_scene_fault fault = {99, 99};
    EXPECT_EQ(fxrt_scene_check(&s.scene, &fault), FXRT_OK);
    EXPECT_EQ(fault.part, 99) << "the fault is left alone when there is none";
    EXPECT_EQ(s.prepare(), FXRT_OK);
    EXPECT_EQ(fxrt_scene_check(&s.scene, nullptr), FXRT_OK);
}

TEST(SceneCheck, EveryBuiltInSceneAndItsCopyPass)
{
    for (uint32_t i = 0; const fxrt_builtin *b = fxrt_builtin_at(i); i++) {
        fxrt_scene_fault fault{};
        EXPECT_EQ(fxrt_scene_check(b->scene, &fault), FXRT_OK)
            << b->name << ": " << fxrt_scene_part_name(fault.part) << " " << fault.index;
    }
}

TEST(SceneCheck, EachFaultNamesItsPartAndEntry)
{
    const bool fixed = FXRT_NUMBER == FXRT_NUMBER_FIXED;
    std::vector<Case> cases = {
        {"no scene", [](Small &) {}, FXRT_ERR_ARGUMENT, FXRT_PART_SCENE, 0},
        {"no material", [](Small &s) { s.scene.material_count = 0; }, FXRT_ERR_ARGUMENT, FXRT_PART_SCENE, 0},
        {"spheres missing", [](Small &s) { s.scene.spheres = nullptr; }, FXRT_ERR_ARGUMENT, FXRT_PART_SCENE, 0},
        {"lights missing", [](Small &s) { s.scene.lights = nullptr; }, FXRT_ERR_ARGUMENT, FXRT_PART_SCENE, 0},
        {"glass without an ior", [](Small &s) { s.materials[1].ior = 0; }, FXRT_ERR_SCENE, FXRT_PART_MATERIAL, 1},
        {"sphere material", [](Small &s) { s.spheres[1].material = 2; }, FXRT_ERR_ARGUMENT, FXRT_PART_SPHERE, 1},
        {"negative radius", [](Small &s) { s.spheres[1].radius = -1; }, FXRT_ERR_SCENE, FXRT_PART_SPHERE, 1},
        {"plane material", [](Small &s) { s.planes[0].material = 7; }, FXRT_ERR_ARGUMENT, FXRT_PART_PLANE, 0},
        {"plane normal too long",
         [](Small &s) { s.planes[0].normal = fx_vec3_make(0, FX_ONE + FX_ONE / 512, 0); }, FXRT_ERR_SCENE,
         FXRT_PART_PLANE, 0},
        {"plane normal zero", [](Small &s) { s.planes[0].normal = fx_vec3_make(0, 0, 0); }, FXRT_ERR_SCENE,
         FXRT_PART_PLANE, 0},
        {"polygon beyond its vertices", [](Small &s) { s.polygons[0].first = 1; }, FXRT_ERR_ARGUMENT,
         FXRT_PART_POLYGON, 0},
        {"polygon material", [](Small &s) { s.polygons[0].material = 2; }, FXRT_ERR_ARGUMENT, FXRT_PART_POLYGON, 0},
        {"patch material", [](Small &s) { s.patches[0].material = 2; }, FXRT_ERR_ARGUMENT, FXRT_PART_PATCH, 0},
        {"cone material", [](Small &s) { s.cones[0].material = 2; }, FXRT_ERR_ARGUMENT, FXRT_PART_CONE, 0},
        {"cone radius", [](Small &s) { s.cones[0].apex_radius = -FX_HALF; }, FXRT_ERR_SCENE, FXRT_PART_CONE, 0},
        {"light's sphere",
         [](Small &s) { s.lights[0].shape = FXRT_LIGHT_ON_SPHERE; s.lights[0].sphere = 2; }, FXRT_ERR_ARGUMENT,
         FXRT_PART_LIGHT, 0},
        {"light's sphere beyond int32_t",
         [](Small &s) { s.lights[0].shape = FXRT_LIGHT_ON_SPHERE; s.lights[0].sphere = UINT32_C(0x80000000); },
         FXRT_ERR_ARGUMENT, FXRT_PART_LIGHT, 0},
        // distribution effects
        {"negative gloss", [](Small &s) { s.materials[1].gloss = -FX_ONE; }, FXRT_ERR_SCENE, FXRT_PART_MATERIAL, 1},
        {"negative Abbe number", [](Small &s) { s.materials[0].abbe = -FX_ONE; }, FXRT_ERR_SCENE, FXRT_PART_MATERIAL, 0},
        {"Abbe number below the least", [](Small &s) { s.materials[1].abbe = FXRT_MIN_ABBE - FX_ONE / 64; },
         FXRT_ERR_SCENE, FXRT_PART_MATERIAL, 1},
        {"unknown light shape", [](Small &s) { s.lights[0].shape = FXRT_LIGHT_ON_SPHERE + 1; }, FXRT_ERR_SCENE,
         FXRT_PART_LIGHT, 0},
        {"area light without samples",
         [](Small &s) { s.lights[0].shape = FXRT_LIGHT_SPHERE; s.lights[0].samples = 0; }, FXRT_ERR_SCENE,
         FXRT_PART_LIGHT, 0},
        {"area light with too many samples",
         [](Small &s) { s.lights[0].shape = FXRT_LIGHT_RECT; s.lights[0].samples = FXRT_MAX_LIGHT_SAMPLES + 1; },
         FXRT_ERR_SCENE, FXRT_PART_LIGHT, 0},
        {"area light of negative radius",
         [](Small &s) { s.lights[0].shape = FXRT_LIGHT_SPHERE; s.lights[0].samples = 2; s.lights[0].radius = -FX_HALF; },
         FXRT_ERR_SCENE, FXRT_PART_LIGHT, 0},
        {"negative lens radius", [](Small &s) { s.scene.camera.lens_radius = -FX_HALF; }, FXRT_ERR_SCENE,
         FXRT_PART_CAMERA, 0},
        {"negative focus", [](Small &s) { s.scene.camera.focus = -FX_ONE; }, FXRT_ERR_SCENE, FXRT_PART_CAMERA, 0},
        // what a render would get wrong, or cannot render at all
        {"unknown camera kind", [](Small &s) { s.scene.camera.kind = FXRT_CAMERA_CYLINDER + 1; }, FXRT_ERR_SCENE,
         FXRT_PART_CAMERA, 0},
        {"camera kind 200", [](Small &s) { s.scene.camera.kind = 200; }, FXRT_ERR_SCENE, FXRT_PART_CAMERA, 0},
        {"negative hither", [](Small &s) { s.scene.camera.hither = -FX_EPSILON; }, FXRT_ERR_SCENE,
         FXRT_PART_CAMERA, 0},
        {"unknown Fresnel mode", [](Small &s) { s.materials[1].fresnel = FXRT_FRESNEL_EXACT + 1; }, FXRT_ERR_SCENE,
         FXRT_PART_MATERIAL, 1},
        {"Fresnel mode 200", [](Small &s) { s.materials[0].fresnel = 200; }, FXRT_ERR_SCENE, FXRT_PART_MATERIAL, 0},
        {"unknown pattern", [](Small &s) { s.materials[1].pattern = FXRT_PATTERN_CHECKER + 1; }, FXRT_ERR_SCENE,
         FXRT_PART_MATERIAL, 1},
        {"pattern 200", [](Small &s) { s.materials[0].pattern = 200; }, FXRT_ERR_SCENE, FXRT_PART_MATERIAL, 0},
        {"checker of size 0", [](Small &s) { s.materials[0].pattern = FXRT_PATTERN_CHECKER; }, FXRT_ERR_SCENE,
         FXRT_PART_MATERIAL, 0},
        {"checker of negative size",
         [](Small &s) {
             s.materials[1].pattern = FXRT_PATTERN_CHECKER;
             s.materials[1].pattern_scale = -FX_ONE;
         },
         FXRT_ERR_SCENE, FXRT_PART_MATERIAL, 1},
        {"negative shine", [](Small &s) { s.materials[1].shine = -FX_EPSILON; }, FXRT_ERR_SCENE, FXRT_PART_MATERIAL, 1},
        {"negative absorption, red", [](Small &s) { s.materials[1].absorption.x = -FX_EPSILON; }, FXRT_ERR_SCENE,
         FXRT_PART_MATERIAL, 1},
        {"negative absorption, green", [](Small &s) { s.materials[0].absorption.y = -FX_ONE; }, FXRT_ERR_SCENE,
         FXRT_PART_MATERIAL, 0},
        {"negative absorption, blue", [](Small &s) { s.materials[1].absorption.z = -FX_HALF; }, FXRT_ERR_SCENE,
         FXRT_PART_MATERIAL, 1},
    };
    if (fixed) {
        std::vector<Case> range = {
            {"sphere grows past the limit", [](Small &s) { s.spheres[1].center.x = kInside; }, FXRT_ERR_RANGE,
             FXRT_PART_SPHERE, 1},
            {"huge radius", [](Small &s) { s.spheres[0].radius = FXRT_COORD_LIMIT; }, FXRT_ERR_RANGE,
             FXRT_PART_SPHERE, 0},
            {"plane offset", [](Small &s) { s.planes[0].offset = -FXRT_COORD_LIMIT; }, FXRT_ERR_RANGE,
             FXRT_PART_PLANE, 0},
            {"plane normal huge", [](Small &s) { s.planes[0].normal = fx_vec3_make(FX_MAX, FX_MAX, FX_MAX); },
             FXRT_ERR_RANGE, FXRT_PART_PLANE, 0},
            {"vertex", [](Small &s) { s.vertices[2].z = FX_MIN; }, FXRT_ERR_RANGE, FXRT_PART_VERTEX, 2},
            {"patch vertex", [](Small &s) { s.patches[0].vertex[1].y = FXRT_COORD_LIMIT; }, FXRT_ERR_RANGE,
             FXRT_PART_PATCH, 0},
            {"cone end grown by its radius", [](Small &s) { s.cones[0].apex.z = kInside; }, FXRT_ERR_RANGE,
             FXRT_PART_CONE, 0},
            {"light", [](Small &s) { s.lights[0].position.x = FXRT_COORD_LIMIT; }, FXRT_ERR_RANGE,
             FXRT_PART_LIGHT, 0},
            {"camera", [](Small &s) { s.scene.camera.from.y = -FXRT_COORD_LIMIT; }, FXRT_ERR_RANGE,
             FXRT_PART_CAMERA, 0},
            {"sphere light grows past the limit",
             [](Small &s) {
                 s.lights[0].shape = FXRT_LIGHT_SPHERE;
                 s.lights[0].samples = 2;
                 s.lights[0].position.x = kInside;
                 s.lights[0].radius = FX_ONE;
             },
             FXRT_ERR_RANGE, FXRT_PART_LIGHT, 0},
            {"rectangle light's corner past the limit",
             [](Small &s) {
                 s.lights[0].shape = FXRT_LIGHT_RECT;
                 s.lights[0].samples = 2;
                 s.lights[0].position.z = -kInside;
                 s.lights[0].edge_v = fx_vec3_make(0, 0, FX_ONE);
             },
             FXRT_ERR_RANGE, FXRT_PART_LIGHT, 0},
            {"lens past the limit",
             [](Small &s) {
                 s.scene.camera.from.x = kInside;
                 s.scene.camera.lens_radius = FX_ONE;
             },
             FXRT_ERR_RANGE, FXRT_PART_CAMERA, 0},
        };
        cases.insert(cases.end(), range.begin(), range.end());
    } else {
        std::vector<Case> range = {
            {"NaN colour", [](Small &s) { s.materials[0].color.y = not_a_number(); }, FXRT_ERR_RANGE, FXRT_PART_MATERIAL, 0},
            {"infinite ior", [](Small &s) { s.materials[1].ior = infinity(); }, FXRT_ERR_RANGE, FXRT_PART_MATERIAL, 1},
            {"NaN centre", [](Small &s) { s.spheres[1].center.z = not_a_number(); }, FXRT_ERR_RANGE, FXRT_PART_SPHERE, 1},
            {"infinite vertex", [](Small &s) { s.vertices[0].x = -infinity(); }, FXRT_ERR_RANGE, FXRT_PART_VERTEX, 0},
            {"NaN camera", [](Small &s) { s.scene.camera.at.x = not_a_number(); }, FXRT_ERR_RANGE, FXRT_PART_CAMERA, 0},
            {"NaN hither", [](Small &s) { s.scene.camera.hither = not_a_number(); }, FXRT_ERR_RANGE,
             FXRT_PART_CAMERA, 0},
            {"infinite fov", [](Small &s) { s.scene.camera.fov = infinity(); }, FXRT_ERR_RANGE, FXRT_PART_CAMERA, 0},
            {"NaN shine", [](Small &s) { s.materials[1].shine = not_a_number(); }, FXRT_ERR_RANGE,
             FXRT_PART_MATERIAL, 1},
            {"NaN checker size",
             [](Small &s) {
                 s.materials[0].pattern = FXRT_PATTERN_CHECKER;
                 s.materials[0].pattern_scale = not_a_number();
             },
             FXRT_ERR_RANGE, FXRT_PART_MATERIAL, 0},
        };
        cases.insert(cases.end(), range.begin(), range.end());
    }
    for (const Case &c : cases) {
        Small s;
        c.spoil(s);
        fxrt_scene_fault fault = {99, 99};
        const fxrt_scene *scene = std::string(c.what) == "no scene" ? nullptr : &s.scene;
        EXPECT_EQ(fxrt_scene_check(scene, &fault), c.status) << c.what;
        EXPECT_STREQ(fxrt_scene_part_name(fault.part), fxrt_scene_part_name(c.part)) << c.what;
        EXPECT_EQ(fault.index, c.index) << c.what;
        if (scene) {
            EXPECT_EQ(s.prepare(), c.status) << c.what << ": prepare checks first";
        }
    }
}

// The edges of what the check accepts: every camera kind and every value of the
// enums, a hither, shine and absorption of 0, the smallest checker, a pattern
// size of any value where there is no pattern.
TEST(SceneCheck, EdgeValuesPass)
{
    std::vector<std::pair<const char *, std::function<void(Small &)>>> cases = {
        {"hither 0, shine 0, absorption 0", [](Small &) {}},
        {"the smallest hither, shine and absorption",
         [](Small &s) {
             s.scene.camera.hither = FX_EPSILON;
             s.materials[0].shine = FX_EPSILON;
             s.materials[1].absorption = fx_vec3_make(FX_EPSILON, FX_EPSILON, FX_EPSILON);
         }},
        {"the smallest checker",
         [](Small &s) {
             s.materials[0].pattern = FXRT_PATTERN_CHECKER;
             s.materials[0].pattern_scale = FX_EPSILON;
         }},
        {"a pattern size without a pattern", [](Small &s) { s.materials[1].pattern_scale = -FX_ONE; }},
        {"exact Fresnel", [](Small &s) { s.materials[1].fresnel = FXRT_FRESNEL_EXACT; }},
        {"Schlick", [](Small &s) { s.materials[1].fresnel = FXRT_FRESNEL_SCHLICK; }},
        {"a large hither", [](Small &s) { s.scene.camera.hither = fx_from_int(1000); }},
    };
    for (uint8_t kind = FXRT_CAMERA_PINHOLE; kind <= FXRT_CAMERA_CYLINDER; kind++)
        cases.push_back({"camera kind", [kind](Small &s) { s.scene.camera.kind = kind; }});
    for (auto &c : cases) {
        Small s;
        c.second(s);
        fxrt_scene_fault fault{};
        EXPECT_EQ(fxrt_scene_check(&s.scene, &fault), FXRT_OK)
            << c.first << ": " << fxrt_scene_part_name(fault.part) << " " << fault.index;
        EXPECT_EQ(s.prepare(), FXRT_OK) << c.first;
    }
}

#if FXRT_NUMBER == FXRT_NUMBER_FIXED // the coordinate limit is the fixed build's
TEST(SceneCheck, LimitIsExclusive)
{
    Small s;
    s.vertices[1].x = kInside;
    s.spheres[0].center.x = kInside - s.spheres[0].radius;
    s.lights[0].position = fx_vec3_make(-kInside, -kInside, kInside);
    EXPECT_EQ(fxrt_scene_check(&s.scene, nullptr), FXRT_OK);
    s.vertices[1].x = kInside + 1;
    EXPECT_EQ(fxrt_scene_check(&s.scene, nullptr), FXRT_ERR_RANGE);
}
#endif

TEST(SceneCheck, PartNames)
{
    EXPECT_STREQ(fxrt_scene_part_name(FXRT_PART_SCENE), "scene");
    EXPECT_STREQ(fxrt_scene_part_name(FXRT_PART_VERTEX), "vertex");
    EXPECT_STREQ(fxrt_scene_part_name(FXRT_PART_CAMERA), "camera");
    EXPECT_STREQ(fxrt_scene_part_name((uint8_t)(FXRT_PART_CAMERA + 1)), "unknown");
    EXPECT_STREQ(fxrt_scene_part_name(200), "unknown");
}

// ---- zeroed parts, the initialisers, and the features a scene needs ----

namespace {

extern "C" {
#include "hand_scene.h"
}

// The RGB bytes of a render of `scene` at 48 x 32, centre sampling.
std::vector<uint8_t> render_rgb(const fxrt_scene &scene) { return ::render_rgb(scene, 48, 32); }

// hand_scene lit by `light` instead of its own.
std::vector<uint8_t> render_with(const fxrt_light &light)
{
    fxrt_scene scene = hand_scene;
    scene.lights = &light;
    fxrt_scene_fault fault{};
    EXPECT_EQ(fxrt_scene_check(&scene, &fault), FXRT_OK)
        << fxrt_scene_part_name(fault.part) << " " << fault.index;
    return render_rgb(scene);
}

// The initialisers in C++ too, as constant expressions at namespace scope.
const fx_vec3 kCorners[] = {FXRT_VEC3(0, 0, 0), FXRT_VEC3(1, 0, 0), FXRT_VEC3(0, 1, 0)};
static_assert(FXRT_COUNT(kCorners) == 3, "FXRT_COUNT is a constant expression in C++");
const fxrt_light kLight = FXRT_POINT_LIGHT(FXRT_VEC3(1, 2, 3), FXRT_RGB(0.5, 0.25, 1));
const fxrt_material kDiffuse = FXRT_MATERIAL_DIFFUSE(FXRT_RGB(0.8, 0.2, 0.1));

} // namespace

// A light zeroed with = {0} (in C), memset or {} is a point light at the origin
// (shape 0, sphere 0, samples 0): with a colour it renders exactly as
// FXRT_POINT_LIGHT at the origin, not as the luminous-sphere light of sphere 0,
// whose image differs (the floor in the ball's shadow is lit).
TEST(SceneDefaults, ZeroedLightIsAPointLight)
{
    const fx_vec3 white = fx_vec3_make(FX_ONE, FX_ONE, FX_ONE);
    fxrt_light braces = hand_zero_light(), cleared, value{};
    std::memset(static_cast<void *>(&cleared), 0, sizeof cleared);
    EXPECT_EQ(braces.shape, FXRT_LIGHT_POINT);
    EXPECT_EQ(braces.sphere, 0u);
    EXPECT_EQ(braces.samples, 0);
    braces.color = cleared.color = value.color = white;

    fxrt_light on_sphere = hand_point_light;
    on_sphere.shape = FXRT_LIGHT_ON_SPHERE;
    on_sphere.sphere = 0;
    const std::vector<uint8_t> point = render_with(hand_point_light), luminous = render_with(on_sphere);
    EXPECT_NE(point, luminous) << "the scene tells a point light from a luminous sphere";
    EXPECT_EQ(render_with(braces), point) << "= {0}";
    EXPECT_EQ(render_with(cleared), point) << "memset";
    EXPECT_EQ(render_with(value), point) << "{}";
    EXPECT_EQ(fxrt_scene_features(&hand_scene) & FXRT_FEATURE_LIGHT_ON_SPHERE, 0u);
}

// FXRT_POINT_LIGHT and FXRT_MATERIAL_DIFFUSE set what they say and zero the rest.
TEST(SceneDefaults, Initialisers)
{
    EXPECT_TRUE(same(kLight.position, fx_vec3_make(FX_ONE, FX_CONST(2.0), FX_CONST(3.0))));
    EXPECT_TRUE(same(kLight.color, fx_vec3_make(FX_HALF, FX_CONST(0.25), FX_ONE)));
    EXPECT_EQ(kLight.shape, FXRT_LIGHT_POINT);
    EXPECT_EQ(kLight.radius, 0);
    EXPECT_TRUE(same(hand_point_light.position, fx_vec3_make(0, 0, 0)));
    EXPECT_TRUE(same(kCorners[1], fx_vec3_make(FX_ONE, 0, 0)));

    // a zeroed material but colour, ambient and diffuse
    const fxrt_material &m = kDiffuse;
    EXPECT_TRUE(same(m.color, fx_vec3_make(FX_CONST(0.8), FX_CONST(0.2), FX_CONST(0.1))));
    EXPECT_EQ(m.ambient, FX_ONE);
    EXPECT_EQ(m.diffuse, FX_ONE);
    const fx_vec3 zero = fx_vec3_make(0, 0, 0);
    EXPECT_TRUE(same(m.color2, zero) && same(m.absorption, zero) && same(m.emission, zero));
    EXPECT_TRUE(m.pattern_scale == 0 && m.specular == 0 && m.shine == 0 && m.reflect == 0 && m.transmit == 0 &&
                m.ior == 0 && m.gloss == 0 && m.abbe == 0);
    EXPECT_TRUE(m.two_sided == 0 && m.fresnel == FXRT_FRESNEL_OFF && m.pattern == FXRT_PATTERN_NONE);
    EXPECT_TRUE(same(hand_diffuse.color, fx_vec3_make(FX_CONST(0.8), FX_CONST(0.8), FX_CONST(0.8))));
    EXPECT_EQ(hand_diffuse.diffuse, FX_ONE);
    EXPECT_EQ(hand_material_count, 2u);
    EXPECT_EQ(hand_scene.material_count, 2u);
}

// A zeroed material passes the check and is black: opaque, no mirror, no
// pattern, no Fresnel; the ball it covers shows as black against the sky.
TEST(SceneDefaults, ZeroedMaterialIsValidAndBlack)
{
    fxrt_material materials[2] = {hand_diffuse, hand_zero_material()};
    fxrt_scene scene = hand_scene;
    scene.materials = materials;
    fxrt_scene_fault fault{};
    EXPECT_EQ(fxrt_scene_check(&scene, &fault), FXRT_OK) << fxrt_scene_part_name(fault.part);
    EXPECT_EQ(fxrt_scene_features(&scene) & ~(FXRT_FEATURE_SPHERE | FXRT_FEATURE_PLANE |
                                              FXRT_FEATURE_CAMERA(FXRT_CAMERA_PINHOLE)), 0u)
        << "a zeroed material asks for nothing";
    // the ball (material 1) fills the middle of the image: black there
    std::vector<uint8_t> rgb = render_rgb(scene);
    size_t middle = 3 * (16 * 48 + 24);
    EXPECT_EQ(rgb[middle] + rgb[middle + 1] + rgb[middle + 2], 0);
    materials[1] = kDiffuse;
    rgb = render_rgb(scene);
    EXPECT_GT(rgb[middle], 0) << "with FXRT_MATERIAL_DIFFUSE, the ambient light at least";
}

// A zeroed camera, and every view a render would refuse, is refused by the
// check as a fault of the camera; the NFF reader's and built-in cameras pass
// (SceneCheck.EveryBuiltInSceneAndItsCopyPass).
TEST(SceneCheck, ViewsARenderRefuses)
{
    std::vector<std::pair<const char *, std::function<void(fxrt_camera &)>>> cases = {
        {"zeroed camera", [](fxrt_camera &c) { c = hand_zero_camera(); }},
        {"from = at", [](fxrt_camera &c) { c.at = c.from; }},
        {"up 0", [](fxrt_camera &c) { c.up = fx_vec3_make(0, 0, 0); }},
        // (parallel as the render sees it: the cross product of the unit view and up is 0)
        {"up along the view",
         [](fxrt_camera &c) {
             c.from = fx_vec3_make(0, FX_ONE, -FX_CONST(8.0)), c.at = fx_vec3_make(0, FX_ONE, 0);
             c.up = fx_vec3_make(0, 0, FX_CONST(3.0));
         }},
        {"up against the view",
         [](fxrt_camera &c) {
             c.from = fx_vec3_make(FX_CONST(5.0), 0, 0), c.at = fx_vec3_make(-FX_ONE, 0, 0);
             c.up = fx_vec3_make(FX_EPSILON, 0, 0);
         }},
        {"pin-hole fov 0", [](fxrt_camera &c) { c.fov = 0; }},
        {"pin-hole fov 180", [](fxrt_camera &c) { c.fov = fx_from_int(180); }},
        {"pin-hole fov negative", [](fxrt_camera &c) { c.fov = -FX_ONE; }},
        {"cylinder fov 180", [](fxrt_camera &c) { c.kind = FXRT_CAMERA_CYLINDER, c.fov = fx_from_int(180); }},
        {"ortho width 0", [](fxrt_camera &c) { c.kind = FXRT_CAMERA_ORTHO, c.fov = 0; }},
        {"fish-eye beyond 360", [](fxrt_camera &c) { c.kind = FXRT_CAMERA_FISHEYE, c.fov = fx_from_int(361); }},
    };
    for (auto &c : cases) {
        Small s;
        c.second(s.scene.camera);
        fxrt_scene_fault fault = {99, 99};
        EXPECT_EQ(fxrt_scene_check(&s.scene, &fault), FXRT_ERR_SCENE) << c.first;
        EXPECT_EQ(fault.part, FXRT_PART_CAMERA) << c.first;
        EXPECT_EQ(fault.index, 0u) << c.first;
        EXPECT_EQ(s.prepare(), FXRT_ERR_SCENE) << c.first;
        fxrt_view view;
        EXPECT_EQ(fxrt_view_setup(&s.scene.camera, 16, 16, &view), FXRT_ERR_ARGUMENT)
            << c.first << ": what the render would say";
    }
    // and the edges the kinds take
    std::vector<std::pair<const char *, std::function<void(fxrt_camera &)>>> edges = {
        {"fish-eye 360", [](fxrt_camera &c) { c.kind = FXRT_CAMERA_FISHEYE, c.fov = fx_from_int(360); }},
        {"dome of any fov", [](fxrt_camera &c) { c.kind = FXRT_CAMERA_DOME, c.fov = 0; }},
        {"panorama of any fov", [](fxrt_camera &c) { c.kind = FXRT_CAMERA_PANORAMA, c.fov = -FX_ONE; }},
        {"pin-hole just below 180", [](fxrt_camera &c) { c.fov = fx_from_int(179); }},
        {"ortho of a small width", [](fxrt_camera &c) { c.kind = FXRT_CAMERA_ORTHO, c.fov = FX_CONST(0.01); }},
    };
    for (auto &c : edges) {
        Small s;
        c.second(s.scene.camera);
        EXPECT_EQ(fxrt_scene_check(&s.scene, nullptr), FXRT_OK) << c.first;
    }
}

// The features of the built-in scenes, as their tables say.
TEST(SceneFeatures, BuiltIns)
{
    const uint32_t pinhole = FXRT_FEATURE_CAMERA(FXRT_CAMERA_PINHOLE);
    struct Expect {
        const fxrt_builtin *b;
        uint32_t features;
    } expect[] = {
        {&fxrt_builtin_whitted, FXRT_FEATURE_SPHERE | FXRT_FEATURE_POLYGON | FXRT_FEATURE_CHECKER |
                                    FXRT_FEATURE_FRESNEL_EXACT | FXRT_FEATURE_ABSORPTION | FXRT_FEATURE_REFLECT |
                                    FXRT_FEATURE_TRANSMIT | FXRT_FEATURE_HIGHLIGHT | pinhole},
        {&fxrt_builtin_card, FXRT_FEATURE_SPHERE | FXRT_FEATURE_LIGHT_ON_SPHERE | FXRT_FEATURE_REFLECT |
                                 FXRT_FEATURE_TRANSMIT | FXRT_FEATURE_EMISSION | pinhole},
        {&fxrt_builtin_gallery, FXRT_FEATURE_SPHERE | FXRT_FEATURE_PLANE | FXRT_FEATURE_POLYGON |
                                    FXRT_FEATURE_PATCH | FXRT_FEATURE_CONE | FXRT_FEATURE_REFLECT |
                                    FXRT_FEATURE_TRANSMIT | FXRT_FEATURE_FRESNEL_SCHLICK |
                                    FXRT_FEATURE_FRESNEL_EXACT | FXRT_FEATURE_ABSORPTION | FXRT_FEATURE_CHECKER |
                                    FXRT_FEATURE_HIGHLIGHT | pinhole},
        {&fxrt_builtin_soft, FXRT_FEATURE_SPHERE | FXRT_FEATURE_POLYGON | FXRT_FEATURE_LIGHT_RECT |
                                 FXRT_FEATURE_LIGHT_SPHERE | FXRT_FEATURE_GLOSS | FXRT_FEATURE_REFLECT |
                                 FXRT_FEATURE_CHECKER | FXRT_FEATURE_HIGHLIGHT | FXRT_FEATURE_LENS | pinhole},
        {&fxrt_builtin_prism, FXRT_FEATURE_SPHERE | FXRT_FEATURE_POLYGON | FXRT_FEATURE_TRANSMIT |
                                  FXRT_FEATURE_DISPERSION | FXRT_FEATURE_FRESNEL_EXACT | FXRT_FEATURE_CHECKER |
                                  FXRT_FEATURE_HIGHLIGHT | pinhole},
        {&fxrt_builtin_tiny, FXRT_FEATURE_SPHERE | FXRT_FEATURE_PLANE | FXRT_FEATURE_CHECKER |
                                 FXRT_FEATURE_FRESNEL_SCHLICK | FXRT_FEATURE_REFLECT | FXRT_FEATURE_TRANSMIT |
                                 FXRT_FEATURE_HIGHLIGHT | pinhole},
    };
    uint32_t i = 0;
    for (const Expect &e : expect) {
        EXPECT_EQ(fxrt_builtin_at(i++), e.b) << "every built-in, in order";
        EXPECT_EQ(fxrt_scene_features(e.b->scene), e.features) << e.b->name << std::hex << ": 0x"
                                                               << fxrt_scene_features(e.b->scene);
    }
    EXPECT_EQ(fxrt_builtin_at(i), nullptr);
    EXPECT_EQ(fxrt_scene_features(fxrt_builtin_whitted.scene) & FXRT_FEATURE_CONE, 0u);
}

// Each bit comes from its field, and from nothing else.
TEST(SceneFeatures, EachFromItsField)
{
    const uint32_t base = FXRT_FEATURE_SPHERE | FXRT_FEATURE_PLANE | FXRT_FEATURE_POLYGON | FXRT_FEATURE_PATCH |
                          FXRT_FEATURE_CONE | FXRT_FEATURE_TRANSMIT | FXRT_FEATURE_CAMERA(FXRT_CAMERA_PINHOLE);
    EXPECT_EQ(fxrt_scene_features(nullptr), 0u);
    {
        Small s;
        EXPECT_EQ(fxrt_scene_features(&s.scene), base) << "Small: one of every primitive, a glass";
    }
    std::vector<std::tuple<const char *, std::function<void(Small &)>, uint32_t>> cases = {
        {"no spheres", [](Small &s) { s.scene.sphere_count = 0; }, 0},
        {"no planes", [](Small &s) { s.scene.plane_count = 0; }, 0},
        {"no polygons", [](Small &s) { s.scene.polygon_count = 0; }, 0},
        {"no patches", [](Small &s) { s.scene.patch_count = 0; }, 0},
        {"no cones", [](Small &s) { s.scene.cone_count = 0; }, 0},
        {"opaque", [](Small &s) { s.materials[1].transmit = 0; }, 0},
        {"a BVH", [](Small &s) { s.scene.bvh = reinterpret_cast<const fxrt_bvh *>(&s); }, FXRT_FEATURE_BVH},
        {"a ball light", [](Small &s) { s.lights[0].shape = FXRT_LIGHT_SPHERE; }, FXRT_FEATURE_LIGHT_SPHERE},
        {"a rectangle light", [](Small &s) { s.lights[0].shape = FXRT_LIGHT_RECT; }, FXRT_FEATURE_LIGHT_RECT},
        {"a luminous sphere", [](Small &s) { s.lights[0].shape = FXRT_LIGHT_ON_SPHERE; },
         FXRT_FEATURE_LIGHT_ON_SPHERE},
        {"a mirror", [](Small &s) { s.materials[0].reflect = FX_HALF; }, FXRT_FEATURE_REFLECT},
        {"a negative mirror weight", [](Small &s) { s.materials[0].reflect = -FX_HALF; }, 0},
        {"gloss", [](Small &s) { s.materials[0].gloss = FX_ONE; }, FXRT_FEATURE_GLOSS},
        {"dispersion", [](Small &s) { s.materials[1].abbe = FXRT_MIN_ABBE; }, FXRT_FEATURE_DISPERSION},
        {"Schlick", [](Small &s) { s.materials[1].fresnel = FXRT_FRESNEL_SCHLICK; }, FXRT_FEATURE_FRESNEL_SCHLICK},
        {"exact Fresnel", [](Small &s) { s.materials[0].fresnel = FXRT_FRESNEL_EXACT; }, FXRT_FEATURE_FRESNEL_EXACT},
        {"absorption, blue", [](Small &s) { s.materials[1].absorption.z = FX_EPSILON; }, FXRT_FEATURE_ABSORPTION},
        {"a checker", [](Small &s) { s.materials[0].pattern = FXRT_PATTERN_CHECKER; }, FXRT_FEATURE_CHECKER},
        {"negative emission, green", [](Small &s) { s.materials[0].emission.y = -FX_EPSILON; },
         FXRT_FEATURE_EMISSION},
        {"a highlight", [](Small &s) { s.materials[1].specular = FX_HALF; }, FXRT_FEATURE_HIGHLIGHT},
        {"a lens", [](Small &s) { s.scene.camera.lens_radius = FX_EPSILON; }, FXRT_FEATURE_LENS},
        {"a lens on an ortho camera",
         [](Small &s) { s.scene.camera.kind = FXRT_CAMERA_ORTHO, s.scene.camera.lens_radius = FX_ONE; }, 0},
        {"no materials there", [](Small &s) { s.scene.materials = nullptr, s.materials[1].transmit = 0; }, 0},
    };
    const uint32_t removed[] = {FXRT_FEATURE_SPHERE, FXRT_FEATURE_PLANE, FXRT_FEATURE_POLYGON,
                                FXRT_FEATURE_PATCH, FXRT_FEATURE_CONE, FXRT_FEATURE_TRANSMIT};
    for (size_t i = 0; i < cases.size(); i++) {
        Small s;
        std::get<1>(cases[i])(s);
        uint32_t want = (base | std::get<2>(cases[i])) & ~(i < 6 ? removed[i] : 0u);
        if (s.scene.camera.kind != FXRT_CAMERA_PINHOLE)
            want = (want & ~FXRT_FEATURE_CAMERA(FXRT_CAMERA_PINHOLE)) | FXRT_FEATURE_CAMERA(s.scene.camera.kind);
        if (!s.scene.materials) want &= ~FXRT_FEATURE_TRANSMIT;
        EXPECT_EQ(fxrt_scene_features(&s.scene), want) << std::get<0>(cases[i]);
    }
    for (uint8_t kind = FXRT_CAMERA_PINHOLE; kind <= FXRT_CAMERA_CYLINDER + 1; kind++) {
        Small s;
        s.scene.camera.kind = kind;
        uint32_t camera = kind <= FXRT_CAMERA_CYLINDER ? FXRT_FEATURE_CAMERA(kind) : 0;
        EXPECT_EQ(fxrt_scene_features(&s.scene), (base & ~FXRT_FEATURE_CAMERA(FXRT_CAMERA_PINHOLE)) | camera)
            << "camera kind " << int(kind);
    }
}
