/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* prism.c - dispersion: a triangular glass prism stands on a checkered floor in
 * front of a wall of black and white stripes, with a glass ball beside it.  The
 * glass's index of refraction depends on the wavelength (Abbe numbers of 14 and
 * 10, 1.4 and 2 times the dispersion of the densest flint glass, V about 20, so
 * that it shows at this size): seen through them the stripes' edges split into
 * rainbows. */
#include "fxrt_builtin.h"

static const fxrt_material prism_materials[] = {
    /* 0: the floor: grey and white squares of half a unit */
    {.color = FXRT_RGB(0.25, 0.25, 0.28), .color2 = FXRT_RGB(0.85, 0.85, 0.82), .pattern = FXRT_PATTERN_CHECKER,
     .pattern_scale = FX_CONST(0.5), .ambient = FX_CONST(0.3), .diffuse = FX_CONST(0.75)},
    /* 1: the wall: stripes of a quarter unit (the checker on a plane of constant z) */
    {.color = FXRT_RGB(0.04, 0.04, 0.05), .color2 = FXRT_RGB(0.95, 0.95, 0.95), .pattern = FXRT_PATTERN_CHECKER,
     .pattern_scale = FX_CONST(0.25), .ambient = FX_CONST(0.35), .diffuse = FX_CONST(0.7)},
    /* 2: the prism: clear dispersive glass, n_d 1.55, V 14, exact Fresnel terms */
    {.color = FXRT_RGB(1, 1, 1), .specular = FX_CONST(0.5), .shine = FX_CONST(80), .transmit = FX_CONST(1),
     .ior = FX_CONST(1.55), .two_sided = 1, .fresnel = FXRT_FRESNEL_EXACT, .abbe = FX_CONST(14)},
    /* 3: the ball: n_d 1.5, V 10 */
    {.color = FXRT_RGB(1, 1, 1), .specular = FX_CONST(0.5), .shine = FX_CONST(80), .transmit = FX_CONST(1),
     .ior = FX_CONST(1.5), .two_sided = 1, .fresnel = FXRT_FRESNEL_EXACT, .abbe = FX_CONST(10)},
};

static const fxrt_sphere prism_spheres[] = {
    {.center = FXRT_VEC3(-1.75, 0.62, -0.2), .radius = FX_CONST(0.62), .material = 3},
};

/* the prism: an equilateral triangle of circumradius 0.75 around (0, 0.2) in x-z,
 * its edge toward the camera, from y = 0.01 to 1.7; every face counter-clockwise
 * seen from outside; then the floor and the wall */
static const fx_vec3 prism_vertices[] = {
    FXRT_VEC3(0, 0.01, -0.55),        FXRT_VEC3(0.6495, 0.01, 0.575),   FXRT_VEC3(-0.6495, 0.01, 0.575),
    FXRT_VEC3(-0.6495, 1.7, 0.575),   FXRT_VEC3(0.6495, 1.7, 0.575),    FXRT_VEC3(0, 1.7, -0.55),
    FXRT_VEC3(0, 1.7, -0.55),         FXRT_VEC3(0.6495, 1.7, 0.575),    FXRT_VEC3(0.6495, 0.01, 0.575),
    FXRT_VEC3(0, 0.01, -0.55),        FXRT_VEC3(0.6495, 1.7, 0.575),    FXRT_VEC3(-0.6495, 1.7, 0.575),
    FXRT_VEC3(-0.6495, 0.01, 0.575),  FXRT_VEC3(0.6495, 0.01, 0.575),   FXRT_VEC3(-0.6495, 1.7, 0.575),
    FXRT_VEC3(0, 1.7, -0.55),         FXRT_VEC3(0, 0.01, -0.55),        FXRT_VEC3(-0.6495, 0.01, 0.575),
    FXRT_VEC3(-6, 0, -7),             FXRT_VEC3(-6, 0, 3.125),          FXRT_VEC3(6, 0, 3.125),
    FXRT_VEC3(6, 0, -7),              FXRT_VEC3(-6, 0, 3.125),          FXRT_VEC3(-6, 5, 3.125),
    FXRT_VEC3(6, 5, 3.125),           FXRT_VEC3(6, 0, 3.125),
};
static const fxrt_polygon prism_polygons[] = {
    {.first = 0, .count = 3, .material = 2},  {.first = 3, .count = 3, .material = 2},
    {.first = 6, .count = 4, .material = 2},  {.first = 10, .count = 4, .material = 2},
    {.first = 14, .count = 4, .material = 2}, {.first = 18, .count = 4, .material = 0},
    {.first = 22, .count = 4, .material = 1},
};

static const fxrt_light prism_lights[] = {
    FXRT_POINT_LIGHT(FXRT_VEC3(3, 6, -7), FXRT_RGB(0.85, 0.85, 0.85)),
    FXRT_POINT_LIGHT(FXRT_VEC3(-4, 4, -2), FXRT_RGB(0.3, 0.3, 0.3)),
};

static const fxrt_scene prism = {
    .materials = prism_materials, .material_count = FXRT_COUNT(prism_materials),
    .spheres = prism_spheres, .sphere_count = FXRT_COUNT(prism_spheres),
    .polygons = prism_polygons, .polygon_count = FXRT_COUNT(prism_polygons),
    .vertices = prism_vertices, .vertex_count = FXRT_COUNT(prism_vertices),
    .lights = prism_lights, .light_count = FXRT_COUNT(prism_lights),
    .background = FXRT_RGB(0.1, 0.1, 0.12),
    .ambient = FXRT_RGB(0.25, 0.25, 0.25),
    .camera = {.from = FXRT_VEC3(-0.3, 1.3, -5), .at = FXRT_VEC3(-0.45, 0.8, 1), .up = FXRT_VEC3(0, 1, 0),
               .fov = FX_CONST(40), .hither = FX_EPSILON, .kind = FXRT_CAMERA_PINHOLE},
};

const fxrt_builtin fxrt_builtin_prism = {
    "prism", "dispersion: a glass prism and ball split a striped wall's edges into rainbows",
    &prism, 320, 240, 5, FXRT_SAMPLING_GRID, FX_HALF, FX_CONST(0.5 / 255.0), 0, 2, 0,
};
