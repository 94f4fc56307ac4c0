/* whitted.c - after the famous image of Turner Whitted's 1980 paper: a red and
 * yellow checkered floor seen slightly from above, a glass sphere in front, a
 * mirror sphere behind it to one side, a blue sky, one point light casting hard
 * shadows.  The glass has exact Fresnel terms and a faint Lambert-Beer tint. */
#include "fxrt_builtin.h"

#define RGB(r, g, b) {FX_CONST(r), FX_CONST(g), FX_CONST(b)}
#define ZERO {0, 0, 0}

static const fxrt_material materials[] = {
    /* 0: the floor: red and yellow squares of 1 unit */
    {RGB(0.95, 0.12, 0.08), RGB(0.98, 0.86, 0.12), FX_CONST(1), FX_CONST(0.25), FX_CONST(0.8), 0,
     0, 0, 0, FX_ONE, ZERO, ZERO, 0, FXRT_FRESNEL_OFF, FXRT_PATTERN_CHECKER, 0, 0},
    /* 1: glass, mostly clear, tinted by absorption, with a highlight */
    {RGB(1, 1, 1), ZERO, 0, 0, 0, FX_CONST(0.6), FX_CONST(60), FX_CONST(0.02), FX_CONST(0.98),
     FX_CONST(1.5), RGB(0.25, 0.06, 0.12), ZERO, 1, FXRT_FRESNEL_EXACT, FXRT_PATTERN_NONE, 0, 0},
    /* 2: the mirror */
    {RGB(0.7, 0.7, 0.75), ZERO, 0, FX_CONST(0.1), FX_CONST(0.15), FX_CONST(0.5), FX_CONST(40),
     FX_CONST(0.75), 0, FX_ONE, ZERO, ZERO, 0, FXRT_FRESNEL_OFF, FXRT_PATTERN_NONE, 0, 0},
};

static const fxrt_sphere spheres[] = {
    {RGB(-0.35, 1.05, -1.1), FX_CONST(0.78), 1},
    {RGB(1.25, 1.25, 1.6), FX_CONST(0.95), 2},
};

static const fx_vec3 floor_corners[] = {
    RGB(-6, 0, -5), RGB(-6, 0, 14), RGB(6, 0, 14), RGB(6, 0, -5),
};
static const fxrt_polygon polygons[] = {{0, 4, 0}};

static const fxrt_light lights[] = {{RGB(4, 9, -6), RGB(1, 1, 1), -1, ZERO, ZERO, 0, FXRT_LIGHT_POINT, 1}};

static const fxrt_scene whitted = {
    materials, spheres, NULL, polygons, floor_corners, NULL, NULL, lights, NULL, NULL, NULL,
    3, 2, 0, 1, 4, 0, 0, 1,
    RGB(0.3, 0.52, 0.92), RGB(0.3, 0.3, 0.3),
    {RGB(0.4, 2.3, -6.2), RGB(0.35, 0.95, 0.5), RGB(0, 1, 0), FX_CONST(42), FX_EPSILON,
     FXRT_CAMERA_PINHOLE, 0, 0},
    NULL,
};

const fxrt_builtin fxrt_builtin_whitted = {
    "whitted", "after Whitted's 1980 image: checkered floor, glass and mirror spheres, blue sky",
    &whitted, 320, 240, 5, FXRT_SAMPLING_CENTER, FX_HALF, FX_CONST(0.5 / 255.0), 0, 2, 0,
};
