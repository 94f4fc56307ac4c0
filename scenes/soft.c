/* soft.c - distribution ray tracing: three balls on a checkered floor under a
 * square area light and a small round one, so every shadow has a soft edge; the
 * middle ball is glossy gold, the far one glossy blue (their reflections blur
 * with the angle); a thin lens focused on the gold ball blurs the near and far
 * ones: depth of field.  Meant for 4 x 4 rays per pixel. */
#include "fxrt_builtin.h"

#define RGB(r, g, b) {FX_CONST(r), FX_CONST(g), FX_CONST(b)}
#define ZERO {0, 0, 0}

static const fxrt_material materials[] = {
    /* 0: the floor: grey and white squares of 1 unit */
    {RGB(0.45, 0.45, 0.48), RGB(0.9, 0.9, 0.88), FX_ONE, FX_CONST(0.25), FX_CONST(0.75), 0, 0, 0, 0,
     FX_ONE, ZERO, ZERO, 0, FXRT_FRESNEL_OFF, FXRT_PATTERN_CHECKER, 0, 0},
    /* 1: matte red, in front of the plane of focus */
    {RGB(0.9, 0.15, 0.12), ZERO, 0, FX_CONST(0.4), FX_CONST(0.8), FX_CONST(0.3), FX_CONST(20), 0, 0, FX_ONE,
     ZERO, ZERO, 0, FXRT_FRESNEL_OFF, FXRT_PATTERN_NONE, 0, 0},
    /* 2: glossy gold, in focus: a mirror blurred by a lobe cos^60 */
    {RGB(0.95, 0.65, 0.2), ZERO, 0, FX_CONST(0.15), FX_CONST(0.55), FX_CONST(0.6), FX_CONST(60), FX_CONST(0.45), 0,
     FX_ONE, ZERO, ZERO, 0, FXRT_FRESNEL_OFF, FXRT_PATTERN_NONE, FX_CONST(60), 0},
    /* 3: glossy blue plastic, behind it */
    {RGB(0.15, 0.3, 0.9), ZERO, 0, FX_CONST(0.2), FX_CONST(0.7), FX_CONST(0.4), FX_CONST(30), FX_CONST(0.3), 0,
     FX_ONE, ZERO, ZERO, 0, FXRT_FRESNEL_OFF, FXRT_PATTERN_NONE, FX_CONST(15), 0},
};

static const fxrt_sphere spheres[] = {
    {RGB(-1.3, 0.55, -2.0), FX_CONST(0.55), 1},
    {RGB(0, 0.8, 0), FX_CONST(0.8), 2},
    {RGB(1.7, 0.7, 2.8), FX_CONST(0.7), 3},
};

static const fx_vec3 floor_corners[] = {
    RGB(-8, 0, -8), RGB(-8, 0, 12), RGB(8, 0, 12), RGB(8, 0, -8),
};
static const fxrt_polygon polygons[] = {{0, 4, 0}};

static const fxrt_light lights[] = {
    /* a 2.5 x 2.5 square above, 4 x 4 shadow rays */
    {RGB(0.5, 5, -0.5), RGB(0.8, 0.78, 0.72), -1, RGB(2.5, 0, 0), RGB(0, 0, 2.5), 0, FXRT_LIGHT_RECT, 4},
    /* a ball of radius 0.6 to the left, 3 x 3 */
    {RGB(-5, 3, -4), RGB(0.35, 0.37, 0.45), -1, ZERO, ZERO, FX_CONST(0.6), FXRT_LIGHT_SPHERE, 3},
};

static const fxrt_scene soft = {
    materials, spheres, NULL, polygons, floor_corners, NULL, NULL, lights, NULL, NULL, NULL,
    4, 3, 0, 1, 4, 0, 0, 2,
    RGB(0.55, 0.65, 0.8), RGB(0.25, 0.25, 0.25),
    /* the lens: radius 0.1, focused on the gold ball (6.03 from the eye) */
    {RGB(0, 1.4, -6), RGB(0, 0.8, 0), RGB(0, 1, 0), FX_CONST(45), FX_EPSILON, FXRT_CAMERA_PINHOLE,
     FX_CONST(0.1), 0},
    NULL,
};

const fxrt_builtin fxrt_builtin_soft = {
    "soft", "distribution effects: soft shadows of area lights, glossy balls, depth of field",
    &soft, 320, 240, 5, FXRT_SAMPLING_GRID, FX_HALF, FX_CONST(0.5 / 255.0), 0, 4, 0,
};
