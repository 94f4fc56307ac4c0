/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* gallery.c - every primitive and every effect fxrt has, in one picture: a
 * checkered plane, a concave polygon, a smooth-shaded patch surface, a cone and a
 * cylinder, a mirror sphere, clear glass with Fresnel, tinted glass (Lambert-Beer),
 * coloured lights casting hard shadows. */
#include "fxrt_builtin.h"

/* colour, ambient, diffuse, specular, shine, reflect */
#define OPAQUE(r, g, b, ka, kd, ks, kshine, kr)                                                    \
    {.color = FXRT_RGB(r, g, b), .ambient = FX_CONST(ka), .diffuse = FX_CONST(kd), .specular = FX_CONST(ks),  \
     .shine = FX_CONST(kshine), .reflect = FX_CONST(kr)}

static const fxrt_material gallery_materials[] = {
    /* 0: floor, grey and white squares */
    {.color = FXRT_RGB(0.35, 0.35, 0.4), .color2 = FXRT_RGB(0.9, 0.9, 0.88), .pattern = FXRT_PATTERN_CHECKER,
     .pattern_scale = FX_CONST(1.5), .ambient = FX_CONST(0.3), .diffuse = FX_CONST(0.7), .reflect = FX_CONST(0.1)},
    /* 1: mirror */
    OPAQUE(0.8, 0.8, 0.8, 0.05, 0.1, 0.6, 80, 0.85),
    /* 2: clear glass, Schlick */
    {.color = FXRT_RGB(1, 1, 1), .specular = FX_CONST(0.7), .shine = FX_CONST(90), .transmit = FX_CONST(1),
     .ior = FX_CONST(1.52), .two_sided = 1, .fresnel = FXRT_FRESNEL_SCHLICK},
    /* 3: green-tinted glass, exact Fresnel, Lambert-Beer */
    {.color = FXRT_RGB(1, 1, 1), .specular = FX_CONST(0.5), .shine = FX_CONST(60), .transmit = FX_CONST(1),
     .ior = FX_CONST(1.45), .absorption = FXRT_RGB(1.4, 0.15, 0.9), .two_sided = 1, .fresnel = FXRT_FRESNEL_EXACT},
    /* 4: matte orange (the cone) */
    OPAQUE(0.95, 0.45, 0.1, 0.25, 0.75, 0.3, 20, 0),
    /* 5: blue plastic (the cylinder) */
    OPAQUE(0.15, 0.3, 0.9, 0.25, 0.7, 0.5, 4.81884, 0.05),
    /* 6: the concave star, two-sided crimson */
    {.color = FXRT_RGB(0.85, 0.1, 0.3), .ambient = FX_CONST(0.3), .diffuse = FX_CONST(0.7),
     .specular = FX_CONST(0.2), .shine = FX_CONST(10), .two_sided = 1},
    /* 7: the smooth patch surface, gold */
    OPAQUE(0.9, 0.7, 0.25, 0.2, 0.6, 0.8, 30, 0.25),
};

static const fxrt_sphere gallery_spheres[] = {
    {.center = FXRT_VEC3(-2.2, 1.1, 2.2), .radius = FX_CONST(1.1), .material = 1},
    {.center = FXRT_VEC3(0.2, 0.8, 0.0), .radius = FX_CONST(0.8), .material = 2},
    {.center = FXRT_VEC3(2.2, 0.75, 0.9), .radius = FX_CONST(0.75), .material = 3},
};

static const fxrt_plane gallery_planes[] = {{.normal = FXRT_VEC3(0, 1, 0), .offset = 0, .material = 0}};

/* a five-pointed star standing upright behind the spheres, in the plane z = 4.5 */
static const fx_vec3 gallery_vertices[] = {
    FXRT_VEC3(0.0, 3.9, 4.5),    FXRT_VEC3(0.47, 2.85, 4.5),  FXRT_VEC3(1.62, 2.75, 4.5),
    FXRT_VEC3(0.76, 1.98, 4.5),  FXRT_VEC3(1.0, 0.85, 4.5),   FXRT_VEC3(0.0, 1.42, 4.5),
    FXRT_VEC3(-1.0, 0.85, 4.5),  FXRT_VEC3(-0.76, 1.98, 4.5), FXRT_VEC3(-1.62, 2.75, 4.5),
    FXRT_VEC3(-0.47, 2.85, 4.5),
};
static const fxrt_polygon gallery_polygons[] = {{.first = 0, .count = FXRT_COUNT(gallery_vertices), .material = 6}};

/* a bent strip, four triangles with the normals of a cylinder of radius 1 */
#define P(x, y, z) FXRT_VEC3(x, y, z)
#define N(x, z) FXRT_VEC3(x, 0, z)
static const fxrt_patch gallery_patches[] = {
    {.vertex = {P(3.2, 0.0, 3.0), P(4.0, 0.0, 2.4), P(3.2, 1.6, 3.0)},
     .normal = {N(-0.8, -0.6), N(0.0, -1.0), N(-0.8, -0.6)}, .material = 7},
    {.vertex = {P(4.0, 0.0, 2.4), P(4.0, 1.6, 2.4), P(3.2, 1.6, 3.0)},
     .normal = {N(0.0, -1.0), N(0.0, -1.0), N(-0.8, -0.6)}, .material = 7},
    {.vertex = {P(4.0, 0.0, 2.4), P(4.8, 0.0, 3.0), P(4.0, 1.6, 2.4)},
     .normal = {N(0.0, -1.0), N(0.8, -0.6), N(0.0, -1.0)}, .material = 7},
    {.vertex = {P(4.8, 0.0, 3.0), P(4.8, 1.6, 3.0), P(4.0, 1.6, 2.4)},
     .normal = {N(0.8, -0.6), N(0.8, -0.6), N(0.0, -1.0)}, .material = 7},
};
#undef P
#undef N

static const fxrt_cone gallery_cones[] = {
    {.base = FXRT_VEC3(-0.9, 0, -1.6), .apex = FXRT_VEC3(-0.9, 1.5, -1.6), .base_radius = FX_CONST(0.55),
     .apex_radius = FX_CONST(0.05), .material = 4},
    {.base = FXRT_VEC3(-1.7, 0, -1.6), .apex = FXRT_VEC3(-1.7, 1.2, -1.6), .base_radius = FX_CONST(0.35),
     .apex_radius = FX_CONST(0.35), .material = 5},
};

static const fxrt_light gallery_lights[] = {
    FXRT_POINT_LIGHT(FXRT_VEC3(-5, 8, -4), FXRT_RGB(0.75, 0.7, 0.6)),
    FXRT_POINT_LIGHT(FXRT_VEC3(6, 5, -3), FXRT_RGB(0.35, 0.45, 0.8)),
};

static const fxrt_scene gallery = {
    .materials = gallery_materials, .material_count = FXRT_COUNT(gallery_materials),
    .spheres = gallery_spheres, .sphere_count = FXRT_COUNT(gallery_spheres),
    .planes = gallery_planes, .plane_count = FXRT_COUNT(gallery_planes),
    .polygons = gallery_polygons, .polygon_count = FXRT_COUNT(gallery_polygons),
    .vertices = gallery_vertices, .vertex_count = FXRT_COUNT(gallery_vertices),
    .patches = gallery_patches, .patch_count = FXRT_COUNT(gallery_patches),
    .cones = gallery_cones, .cone_count = FXRT_COUNT(gallery_cones),
    .lights = gallery_lights, .light_count = FXRT_COUNT(gallery_lights),
    .background = FXRT_RGB(0.05, 0.07, 0.12),
    .ambient = FXRT_RGB(0.25, 0.25, 0.28),
    .camera = {.from = FXRT_VEC3(0.6, 4.4, -7.0), .at = FXRT_VEC3(0.3, 0.7, 1.2), .up = FXRT_VEC3(0, 1, 0),
               .fov = FX_CONST(52), .hither = FX_EPSILON, .kind = FXRT_CAMERA_PINHOLE},
};

const fxrt_builtin fxrt_builtin_gallery = {
    "gallery", "every primitive and effect: plane, concave polygon, patches, cones, mirror, glass",
    &gallery, 320, 240, 5, FXRT_SAMPLING_CENTER, FX_HALF, FX_CONST(0.5 / 255.0), 0, 2, 0,
};

/* this file's alone: dist/fxrt_scenes.c puts every scene in one translation unit */
#undef OPAQUE
