/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* hand_scene.c - a scene written by hand in static const arrays with designated
 * initialisers and fxrt_scene.h's initialisers, which must be constant
 * expressions in C99 for this to compile; and zeroed parts made with = {0}
 * (what a C user writes; C++ has no such initialiser for these structs). */
#include "hand_scene.h"

static const fxrt_material materials[] = {
    FXRT_MATERIAL_DIFFUSE(FXRT_RGB(0.8, 0.8, 0.8)),
    {.color = FXRT_RGB(0.9, 0.3, 0.2), .diffuse = FX_ONE, .ambient = FX_ONE},
};
static const fxrt_sphere spheres[] = {{.center = FXRT_VEC3(0, 0, 0), .radius = FX_ONE, .material = 1}};
static const fxrt_plane planes[] = {{.normal = FXRT_VEC3(0, 1, 0), .offset = FX_CONST(-3), .material = 0}};

/* FXRT_COUNT is an integer constant expression: an array size */
typedef char count_is_a_constant_expression[FXRT_COUNT(materials) == 2 ? 1 : -1];

const fxrt_light hand_point_light = FXRT_POINT_LIGHT(FXRT_VEC3(0, 0, 0), FXRT_RGB(1, 1, 1));
const fxrt_material hand_diffuse = FXRT_MATERIAL_DIFFUSE(FXRT_RGB(0.8, 0.8, 0.8));
const uint32_t hand_material_count = FXRT_COUNT(materials);

const fxrt_scene hand_scene = {
    .materials = materials, .material_count = FXRT_COUNT(materials),
    .spheres = spheres, .sphere_count = FXRT_COUNT(spheres),
    .planes = planes, .plane_count = FXRT_COUNT(planes),
    .lights = &hand_point_light, .light_count = 1,
    .background = FXRT_RGB(0.2, 0.3, 0.6),
    .ambient = FXRT_RGB(0.1, 0.1, 0.1),
    .camera = {.from = FXRT_VEC3(0, 4, 8), .at = FXRT_VEC3(0, 0, 0), .up = FXRT_VEC3(0, 1, 0),
               .fov = FX_CONST(60)},
};

fxrt_light hand_zero_light(void)
{
    fxrt_light l = {0};
    return l;
}

fxrt_material hand_zero_material(void)
{
    fxrt_material m = {0};
    return m;
}

fxrt_camera hand_zero_camera(void)
{
    fxrt_camera c = {0};
    return c;
}
