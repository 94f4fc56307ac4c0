/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* tiny.c - what the tiny profile (include/fxrt/profiles/tiny.h) can draw:
 * a green and a blue ball on an infinite checkered plane, a mirror ball and a
 * glass ball with Schlick's Fresnel term between them, one point light, a grey
 * sky, the pin-hole camera with one ray through each pixel's centre, a ray tree
 * 4 deep.  The same scene renders the same bytes in the tiny and the full build
 * (scripts/board_test.sh compares them on every board). */
#include "fxrt_builtin.h"

#define RGB FXRT_RGB
#define XYZ FXRT_VEC3

static const fxrt_material tiny_materials[] = {
    /* 0: the floor: white and dark grey squares of 1 unit */
    {.color = RGB(0.9, 0.9, 0.85), .color2 = RGB(0.15, 0.15, 0.2), .pattern = FXRT_PATTERN_CHECKER,
     .pattern_scale = FX_ONE, .ambient = FX_CONST(0.2), .diffuse = FX_CONST(0.8)},
    /* 1: the mirror */
    {.color = RGB(0.8, 0.8, 0.8), .ambient = FX_CONST(0.05), .diffuse = FX_CONST(0.1), .specular = FX_CONST(0.5),
     .shine = FX_CONST(50), .reflect = FX_CONST(0.8)},
    /* 2: clear glass; Schlick's term weighs its reflection and refraction */
    {.color = RGB(1, 1, 1), .specular = FX_CONST(0.6), .shine = FX_CONST(60), .reflect = FX_CONST(0.1),
     .transmit = FX_CONST(0.9), .ior = FX_CONST(1.5), .two_sided = 1, .fresnel = FXRT_FRESNEL_SCHLICK},
    /* 3, 4: plain green and blue plastic */
    {.color = RGB(0.2, 0.75, 0.3), .ambient = FX_CONST(0.2), .diffuse = FX_CONST(0.8), .specular = FX_CONST(0.4),
     .shine = FX_CONST(20)},
    {.color = RGB(0.25, 0.35, 0.9), .ambient = FX_CONST(0.2), .diffuse = FX_CONST(0.8), .specular = FX_CONST(0.4),
     .shine = FX_CONST(20)},
};

static const fxrt_sphere tiny_spheres[] = {
    {.center = XYZ(1.2, 1, 2), .radius = FX_ONE, .material = 1},
    {.center = XYZ(-0.6, 0.8, -0.2), .radius = FX_CONST(0.8), .material = 2},
    {.center = XYZ(-2.2, 0.5, 1.8), .radius = FX_CONST(0.5), .material = 3},
    {.center = XYZ(1.6, 0.4, -0.6), .radius = FX_CONST(0.4), .material = 4},
};

/* the floor y = 0, seen from above */
static const fxrt_plane tiny_planes[] = {{.normal = XYZ(0, 1, 0), .offset = 0, .material = 0}};

static const fxrt_light tiny_lights[] = {FXRT_POINT_LIGHT(XYZ(-3, 7, -4), RGB(1, 1, 1))};

static const fxrt_scene tiny = {
    .materials = tiny_materials, .material_count = FXRT_COUNT(tiny_materials),
    .spheres = tiny_spheres, .sphere_count = FXRT_COUNT(tiny_spheres),
    .planes = tiny_planes, .plane_count = FXRT_COUNT(tiny_planes),
    .lights = tiny_lights, .light_count = FXRT_COUNT(tiny_lights),
    .background = RGB(0.55, 0.6, 0.7),
    .ambient = RGB(0.3, 0.3, 0.3),
    .camera = {.from = XYZ(0, 2.2, -6), .at = XYZ(0, 0.7, 0.6), .up = XYZ(0, 1, 0), .fov = FX_CONST(45),
               .hither = FX_EPSILON, .kind = FXRT_CAMERA_PINHOLE},
};

const fxrt_builtin fxrt_builtin_tiny = {
    "tiny", "what the tiny profile draws: balls on a checkered plane, a mirror and a glass ball",
    &tiny, 160, 120, 4, FXRT_SAMPLING_CENTER, FX_HALF, FX_CONST(0.5 / 255.0), 0, 2, 0,
};

/* this file's alone: dist/fxrt_scenes.c puts every scene in one translation unit */
#undef RGB
#undef XYZ
