/* prism.c - dispersion: a triangular glass prism stands on a checkered floor in
 * front of a wall of black and white stripes, with a glass ball beside it.  The
 * glass's index of refraction depends on the wavelength (Abbe numbers of 6 and
 * 5, five times a dense flint's dispersion, so that it shows at this size): seen
 * through them the stripes' edges split into rainbows. */
#include "fxrt_builtin.h"

#define RGB(r, g, b) {FX_CONST(r), FX_CONST(g), FX_CONST(b)}
#define ZERO {0, 0, 0}

static const fxrt_material materials[] = {
    /* 0: the floor: grey and white squares of half a unit */
    {RGB(0.25, 0.25, 0.28), RGB(0.85, 0.85, 0.82), FX_CONST(0.5), FX_CONST(0.3), FX_CONST(0.75), 0, 0, 0, 0,
     FX_ONE, ZERO, ZERO, 0, FXRT_FRESNEL_OFF, FXRT_PATTERN_CHECKER, 0, 0},
    /* 1: the wall: stripes of a quarter unit (the checker on a plane of constant z) */
    {RGB(0.04, 0.04, 0.05), RGB(0.95, 0.95, 0.95), FX_CONST(0.25), FX_CONST(0.35), FX_CONST(0.7), 0, 0, 0, 0,
     FX_ONE, ZERO, ZERO, 0, FXRT_FRESNEL_OFF, FXRT_PATTERN_CHECKER, 0, 0},
    /* 2: the prism: clear dispersive glass, n_d 1.55, V 6, exact Fresnel terms */
    {RGB(1, 1, 1), ZERO, 0, 0, 0, FX_CONST(0.5), FX_CONST(80), 0, FX_CONST(1), FX_CONST(1.55), ZERO, ZERO, 1,
     FXRT_FRESNEL_EXACT, FXRT_PATTERN_NONE, 0, FX_CONST(14)},
    /* 3: the ball: n_d 1.5, V 5 */
    {RGB(1, 1, 1), ZERO, 0, 0, 0, FX_CONST(0.5), FX_CONST(80), 0, FX_CONST(1), FX_CONST(1.5), ZERO, ZERO, 1,
     FXRT_FRESNEL_EXACT, FXRT_PATTERN_NONE, 0, FX_CONST(10)},
};

static const fxrt_sphere spheres[] = {
    {RGB(-1.75, 0.62, -0.2), FX_CONST(0.62), 3},
};

/* the prism: an equilateral triangle of circumradius 0.75 around (0, 0.2) in x-z,
 * its edge toward the camera, from y = 0.01 to 1.7; every face counter-clockwise
 * seen from outside; then the floor and the wall */
static const fx_vec3 vertices[] = {
    RGB(0, 0.01, -0.55),        RGB(0.6495, 0.01, 0.575),   RGB(-0.6495, 0.01, 0.575),
    RGB(-0.6495, 1.7, 0.575),   RGB(0.6495, 1.7, 0.575),    RGB(0, 1.7, -0.55),
    RGB(0, 1.7, -0.55),         RGB(0.6495, 1.7, 0.575),    RGB(0.6495, 0.01, 0.575),
    RGB(0, 0.01, -0.55),        RGB(0.6495, 1.7, 0.575),    RGB(-0.6495, 1.7, 0.575),
    RGB(-0.6495, 0.01, 0.575),  RGB(0.6495, 0.01, 0.575),   RGB(-0.6495, 1.7, 0.575),
    RGB(0, 1.7, -0.55),         RGB(0, 0.01, -0.55),        RGB(-0.6495, 0.01, 0.575),
    RGB(-6, 0, -7),             RGB(-6, 0, 3.125),          RGB(6, 0, 3.125),
    RGB(6, 0, -7),              RGB(-6, 0, 3.125),          RGB(-6, 5, 3.125),
    RGB(6, 5, 3.125),           RGB(6, 0, 3.125),
};
static const fxrt_polygon polygons[] = {
    {0, 3, 2}, {3, 3, 2}, {6, 4, 2}, {10, 4, 2}, {14, 4, 2}, {18, 4, 0}, {22, 4, 1},
};

static const fxrt_light lights[] = {
    {RGB(3, 6, -7), RGB(0.85, 0.85, 0.85), -1, ZERO, ZERO, 0, FXRT_LIGHT_POINT, 1},
    {RGB(-4, 4, -2), RGB(0.3, 0.3, 0.3), -1, ZERO, ZERO, 0, FXRT_LIGHT_POINT, 1},
};

static const fxrt_scene prism = {
    materials, spheres, NULL, polygons, vertices, NULL, NULL, lights, NULL, NULL, NULL,
    4, 1, 0, 7, 26, 0, 0, 2,
    RGB(0.1, 0.1, 0.12), RGB(0.25, 0.25, 0.25),
    {RGB(-0.3, 1.3, -5), RGB(-0.45, 0.8, 1), RGB(0, 1, 0), FX_CONST(40), FX_EPSILON, FXRT_CAMERA_PINHOLE, 0, 0},
    NULL,
};

const fxrt_builtin fxrt_builtin_prism = {
    "prism", "dispersion: a glass prism and ball split a striped wall's edges into rainbows",
    &prism, 320, 240, 5, FXRT_SAMPLING_GRID, FX_HALF, FX_CONST(0.5 / 255.0), 0, 2, 0,
};
