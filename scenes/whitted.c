/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* whitted.c - after the famous image of Turner Whitted's 1980 paper: a red and
 * yellow checkered floor seen slightly from above, a glass sphere in front, a
 * mirror sphere behind it to one side, a blue sky, one point light casting hard
 * shadows.  The glass has exact Fresnel terms and a faint Lambert-Beer tint. */
#include "fxrt_builtin.h"

#define RGB FXRT_RGB
#define XYZ FXRT_VEC3

static const fxrt_material whitted_materials[] = {
    /* 0: the floor: red and yellow squares of 1 unit */
    {.color = RGB(0.95, 0.12, 0.08), .color2 = RGB(0.98, 0.86, 0.12), .pattern = FXRT_PATTERN_CHECKER,
     .pattern_scale = FX_ONE, .ambient = FX_CONST(0.25), .diffuse = FX_CONST(0.8)},
    /* 1: glass, mostly clear, tinted by absorption, with a highlight */
    {.color = RGB(1, 1, 1), .specular = FX_CONST(0.6), .shine = FX_CONST(60), .reflect = FX_CONST(0.02),
     .transmit = FX_CONST(0.98), .ior = FX_CONST(1.5), .absorption = RGB(0.25, 0.06, 0.12), .two_sided = 1,
     .fresnel = FXRT_FRESNEL_EXACT},
    /* 2: the mirror */
    {.color = RGB(0.7, 0.7, 0.75), .ambient = FX_CONST(0.1), .diffuse = FX_CONST(0.15), .specular = FX_CONST(0.5),
     .shine = FX_CONST(40), .reflect = FX_CONST(0.75)},
};

static const fxrt_sphere whitted_spheres[] = {
    {.center = XYZ(-0.35, 1.05, -1.1), .radius = FX_CONST(0.78), .material = 1},
    {.center = XYZ(1.25, 1.25, 1.6), .radius = FX_CONST(0.95), .material = 2},
};

static const fx_vec3 whitted_floor_corners[] = {
    XYZ(-6, 0, -5), XYZ(-6, 0, 14), XYZ(6, 0, 14), XYZ(6, 0, -5),
};
static const fxrt_polygon whitted_polygons[] = {{.first = 0, .count = FXRT_COUNT(whitted_floor_corners), .material = 0}};

static const fxrt_light whitted_lights[] = {FXRT_POINT_LIGHT(XYZ(4, 9, -6), RGB(1, 1, 1))};

static const fxrt_scene whitted = {
    .materials = whitted_materials, .material_count = FXRT_COUNT(whitted_materials),
    .spheres = whitted_spheres, .sphere_count = FXRT_COUNT(whitted_spheres),
    .polygons = whitted_polygons, .polygon_count = FXRT_COUNT(whitted_polygons),
    .vertices = whitted_floor_corners, .vertex_count = FXRT_COUNT(whitted_floor_corners),
    .lights = whitted_lights, .light_count = FXRT_COUNT(whitted_lights),
    .background = RGB(0.3, 0.52, 0.92),
    .ambient = RGB(0.3, 0.3, 0.3),
    .camera = {.from = XYZ(0.4, 2.3, -6.2), .at = XYZ(0.35, 0.95, 0.5), .up = XYZ(0, 1, 0), .fov = FX_CONST(42),
               .hither = FX_EPSILON, .kind = FXRT_CAMERA_PINHOLE},
};

const fxrt_builtin fxrt_builtin_whitted = {
    "whitted", "after Whitted's 1980 image: checkered floor, glass and mirror spheres, blue sky",
    &whitted, 320, 240, 5, FXRT_SAMPLING_CENTER, FX_HALF, FX_CONST(0.5 / 255.0), 0, 2, 0,
};

/* this file's alone: dist/fxrt_scenes.c puts every scene in one translation unit */
#undef RGB
#undef XYZ
