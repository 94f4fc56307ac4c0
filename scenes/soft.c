/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* soft.c - distribution ray tracing: three balls on a checkered floor under a
 * square area light and a small round one, so every shadow has a soft edge; the
 * middle ball is glossy gold, the far one glossy blue (their reflections blur
 * with the angle); a thin lens focused on the gold ball blurs the near and far
 * ones: depth of field.  Meant for 4 x 4 rays per pixel. */
#include "fxrt_builtin.h"

static const fxrt_material soft_materials[] = {
    /* 0: the floor: grey and white squares of 1 unit */
    {.color = FXRT_RGB(0.45, 0.45, 0.48), .color2 = FXRT_RGB(0.9, 0.9, 0.88), .pattern = FXRT_PATTERN_CHECKER,
     .pattern_scale = FX_ONE, .ambient = FX_CONST(0.25), .diffuse = FX_CONST(0.75)},
    /* 1: matte red, in front of the plane of focus */
    {.color = FXRT_RGB(0.9, 0.15, 0.12), .ambient = FX_CONST(0.4), .diffuse = FX_CONST(0.8),
     .specular = FX_CONST(0.3), .shine = FX_CONST(20)},
    /* 2: glossy gold, in focus: a mirror blurred by a lobe cos^60 */
    {.color = FXRT_RGB(0.95, 0.65, 0.2), .ambient = FX_CONST(0.15), .diffuse = FX_CONST(0.55),
     .specular = FX_CONST(0.6), .shine = FX_CONST(60), .reflect = FX_CONST(0.45), .gloss = FX_CONST(60)},
    /* 3: glossy blue plastic, behind it */
    {.color = FXRT_RGB(0.15, 0.3, 0.9), .ambient = FX_CONST(0.2), .diffuse = FX_CONST(0.7),
     .specular = FX_CONST(0.4), .shine = FX_CONST(30), .reflect = FX_CONST(0.3), .gloss = FX_CONST(15)},
};

static const fxrt_sphere soft_spheres[] = {
    {.center = FXRT_VEC3(-1.3, 0.55, -2.0), .radius = FX_CONST(0.55), .material = 1},
    {.center = FXRT_VEC3(0, 0.8, 0), .radius = FX_CONST(0.8), .material = 2},
    {.center = FXRT_VEC3(1.7, 0.7, 2.8), .radius = FX_CONST(0.7), .material = 3},
};

static const fx_vec3 soft_floor_corners[] = {
    FXRT_VEC3(-8, 0, -8), FXRT_VEC3(-8, 0, 12), FXRT_VEC3(8, 0, 12), FXRT_VEC3(8, 0, -8),
};
static const fxrt_polygon soft_polygons[] = {{.first = 0, .count = FXRT_COUNT(soft_floor_corners), .material = 0}};

static const fxrt_light soft_lights[] = {
    /* a 2.5 x 2.5 square above, 4 x 4 shadow rays */
    {.shape = FXRT_LIGHT_RECT, .samples = 4, .position = FXRT_VEC3(0.5, 5, -0.5),
     .color = FXRT_RGB(0.8, 0.78, 0.72), .edge_u = FXRT_VEC3(2.5, 0, 0), .edge_v = FXRT_VEC3(0, 0, 2.5)},
    /* a ball of radius 0.6 to the left, 3 x 3 */
    {.shape = FXRT_LIGHT_SPHERE, .samples = 3, .position = FXRT_VEC3(-5, 3, -4),
     .color = FXRT_RGB(0.35, 0.37, 0.45), .radius = FX_CONST(0.6)},
};

static const fxrt_scene soft = {
    .materials = soft_materials, .material_count = FXRT_COUNT(soft_materials),
    .spheres = soft_spheres, .sphere_count = FXRT_COUNT(soft_spheres),
    .polygons = soft_polygons, .polygon_count = FXRT_COUNT(soft_polygons),
    .vertices = soft_floor_corners, .vertex_count = FXRT_COUNT(soft_floor_corners),
    .lights = soft_lights, .light_count = FXRT_COUNT(soft_lights),
    .background = FXRT_RGB(0.55, 0.65, 0.8),
    .ambient = FXRT_RGB(0.25, 0.25, 0.25),
    /* the lens: radius 0.1, focused on the gold ball (6.03 from the eye) */
    .camera = {.from = FXRT_VEC3(0, 1.4, -6), .at = FXRT_VEC3(0, 0.8, 0), .up = FXRT_VEC3(0, 1, 0),
               .fov = FX_CONST(45), .hither = FX_EPSILON, .kind = FXRT_CAMERA_PINHOLE,
               .lens_radius = FX_CONST(0.1), .focus = 0},
};

const fxrt_builtin fxrt_builtin_soft = {
    "soft", "distribution effects: soft shadows of area lights, glossy balls, depth of field",
    &soft, 320, 240, 5, FXRT_SAMPLING_GRID, FX_HALF, FX_CONST(0.5 / 255.0), 0, 4, 0,
};
