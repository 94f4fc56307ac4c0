/* gallery.c - every primitive and every effect fxrt has, in one picture: a
 * checkered plane, a concave polygon, a smooth-shaded patch surface, a cone and a
 * cylinder, a mirror sphere, clear glass with Fresnel, tinted glass (Lambert-Beer),
 * coloured lights casting hard shadows. */
#include "fxrt_builtin.h"

#define RGB(r, g, b) {FX_CONST(r), FX_CONST(g), FX_CONST(b)}
#define ZERO {0, 0, 0}
/* colour, ambient, diffuse, specular, shine, reflect */
#define OPAQUE(r, g, b, ka, kd, ks, shine, kr)                                                     \
    {RGB(r, g, b), ZERO, 0, FX_CONST(ka), FX_CONST(kd), FX_CONST(ks), FX_CONST(shine),              \
     FX_CONST(kr), 0, FX_ONE, ZERO, ZERO, 0, FXRT_FRESNEL_OFF, FXRT_PATTERN_NONE, 0, 0}

static const fxrt_material materials[] = {
    /* 0: floor, grey and white squares */
    {RGB(0.35, 0.35, 0.4), RGB(0.9, 0.9, 0.88), FX_CONST(1.5), FX_CONST(0.3), FX_CONST(0.7), 0, 0,
     FX_CONST(0.1), 0, FX_ONE, ZERO, ZERO, 0, FXRT_FRESNEL_OFF, FXRT_PATTERN_CHECKER, 0, 0},
    /* 1: mirror */
    OPAQUE(0.8, 0.8, 0.8, 0.05, 0.1, 0.6, 80, 0.85),
    /* 2: clear glass, Schlick */
    {RGB(1, 1, 1), ZERO, 0, 0, 0, FX_CONST(0.7), FX_CONST(90), 0, FX_CONST(1), FX_CONST(1.52),
     ZERO, ZERO, 1, FXRT_FRESNEL_SCHLICK, FXRT_PATTERN_NONE, 0, 0},
    /* 3: green-tinted glass, exact Fresnel, Lambert-Beer */
    {RGB(1, 1, 1), ZERO, 0, 0, 0, FX_CONST(0.5), FX_CONST(60), 0, FX_CONST(1), FX_CONST(1.45),
     RGB(1.4, 0.15, 0.9), ZERO, 1, FXRT_FRESNEL_EXACT, FXRT_PATTERN_NONE, 0, 0},
    /* 4: matte orange (the cone) */
    OPAQUE(0.95, 0.45, 0.1, 0.25, 0.75, 0.3, 20, 0),
    /* 5: blue plastic (the cylinder) */
    OPAQUE(0.15, 0.3, 0.9, 0.25, 0.7, 0.5, 4.81884, 0.05),
    /* 6: the concave star, two-sided crimson */
    {RGB(0.85, 0.1, 0.3), ZERO, 0, FX_CONST(0.3), FX_CONST(0.7), FX_CONST(0.2), FX_CONST(10), 0, 0,
     FX_ONE, ZERO, ZERO, 1, FXRT_FRESNEL_OFF, FXRT_PATTERN_NONE, 0, 0},
    /* 7: the smooth patch surface, gold */
    OPAQUE(0.9, 0.7, 0.25, 0.2, 0.6, 0.8, 30, 0.25),
};

static const fxrt_sphere spheres[] = {
    {RGB(-2.2, 1.1, 2.2), FX_CONST(1.1), 1},
    {RGB(0.2, 0.8, 0.0), FX_CONST(0.8), 2},
    {RGB(2.2, 0.75, 0.9), FX_CONST(0.75), 3},
};

static const fxrt_plane planes[] = {{RGB(0, 1, 0), 0, 0}};

/* a five-pointed star standing upright behind the spheres, in the plane z = 4.5 */
static const fx_vec3 vertices[] = {
    RGB(0.0, 3.9, 4.5),   RGB(0.47, 2.85, 4.5), RGB(1.62, 2.75, 4.5), RGB(0.76, 1.98, 4.5),
    RGB(1.0, 0.85, 4.5),  RGB(0.0, 1.42, 4.5),  RGB(-1.0, 0.85, 4.5), RGB(-0.76, 1.98, 4.5),
    RGB(-1.62, 2.75, 4.5), RGB(-0.47, 2.85, 4.5),
};
static const fxrt_polygon polygons[] = {{0, 10, 6}};

/* a bent strip, four triangles with the normals of a cylinder of radius 1 */
#define N(x, z) RGB(x, 0, z)
static const fxrt_patch patches[] = {
    {{RGB(3.2, 0.0, 3.0), RGB(4.0, 0.0, 2.4), RGB(3.2, 1.6, 3.0)},
     {N(-0.8, -0.6), N(0.0, -1.0), N(-0.8, -0.6)}, 7},
    {{RGB(4.0, 0.0, 2.4), RGB(4.0, 1.6, 2.4), RGB(3.2, 1.6, 3.0)},
     {N(0.0, -1.0), N(0.0, -1.0), N(-0.8, -0.6)}, 7},
    {{RGB(4.0, 0.0, 2.4), RGB(4.8, 0.0, 3.0), RGB(4.0, 1.6, 2.4)},
     {N(0.0, -1.0), N(0.8, -0.6), N(0.0, -1.0)}, 7},
    {{RGB(4.8, 0.0, 3.0), RGB(4.8, 1.6, 3.0), RGB(4.0, 1.6, 2.4)},
     {N(0.8, -0.6), N(0.8, -0.6), N(0.0, -1.0)}, 7},
};

static const fxrt_cone cones[] = {
    {RGB(-0.9, 0, -1.6), RGB(-0.9, 1.5, -1.6), FX_CONST(0.55), FX_CONST(0.05), 4},
    {RGB(-1.7, 0, -1.6), RGB(-1.7, 1.2, -1.6), FX_CONST(0.35), FX_CONST(0.35), 5},
};

static const fxrt_light lights[] = {
    {RGB(-5, 8, -4), RGB(0.75, 0.7, 0.6), -1, ZERO, ZERO, 0, FXRT_LIGHT_POINT, 1},
    {RGB(6, 5, -3), RGB(0.35, 0.45, 0.8), -1, ZERO, ZERO, 0, FXRT_LIGHT_POINT, 1},
};

static const fxrt_scene gallery = {
    materials, spheres, planes, polygons, vertices, patches, cones, lights, NULL, NULL, NULL,
    8, 3, 1, 1, 10, 4, 2, 2,
    RGB(0.05, 0.07, 0.12), RGB(0.25, 0.25, 0.28),
    {RGB(0.6, 4.4, -7.0), RGB(0.3, 0.7, 1.2), RGB(0, 1, 0), FX_CONST(52), FX_EPSILON,
     FXRT_CAMERA_PINHOLE, 0, 0},
    NULL,
};

const fxrt_builtin fxrt_builtin_gallery = {
    "gallery", "every primitive and effect: plane, concave polygon, patches, cones, mirror, glass",
    &gallery, 320, 240, 5, FXRT_SAMPLING_CENTER, FX_HALF, FX_CONST(0.5 / 255.0), 0, 2, 0,
};
