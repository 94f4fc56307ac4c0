/* card.c - the scene of Paul Heckbert's 1987 business-card ray tracer.
 *
 * Five spheres, three of them luminous (the orange one faintly, kl 0.05), lit
 * only by those; ambient 0.02 grey, which is also what a ray that hits nothing
 * returns; 32x32 pixels, depth 3, the eye at the origin looking along +y with z
 * up, column x and row y seen along (x - 16, 16 / tan(12.5 deg), 16 - y): a
 * pin-hole of 25 degrees with the rays through pixel corners (sample offset 0).
 * The card's own mapping of its coefficients: kd weights the ambient and the
 * light from luminous spheres (both filtered by the colour), ks the mirror ray,
 * kt the refracted ray, kl the sphere's own glow.  Its normal at a hit points
 * into the sphere, so -D.N is negative when a ray enters; it then turns the
 * normal to face the ray and refracts with eta = 1/ir, and with eta = ir when
 * the ray leaves: in the physical convention (eta = n1/n2) an index of
 * refraction of ir.
 */
#include "fxrt_builtin.h"

#define GREY(v) {FX_CONST(v), FX_CONST(v), FX_CONST(v)}
#define RGB(r, g, b) {FX_CONST(r), FX_CONST(g), FX_CONST(b)}
#define ZERO {0, 0, 0}

/* colour, kd, ks, kt, kl, ir -> an fxrt material */
#define CARD(r, g, b, kd, ks, kt, kl, ir)                                                          \
    {RGB(r, g, b), ZERO, 0, FX_CONST(kd), FX_CONST(kd), 0, 0, FX_CONST(ks), FX_CONST(kt),           \
     FX_CONST(ir), ZERO, RGB((kl) * (r), (kl) * (g), (kl) * (b)), 0, FXRT_FRESNEL_OFF,      \
     FXRT_PATTERN_NONE, 0, 0}

static const fxrt_material materials[] = {
    CARD(1, 1, 1, 0.05, 0.2, 0.85, 0, 1.7),
    CARD(1, 0.5, 0.2, 0.7, 0.3, 0, 0.05, 1.2),
    CARD(0.1, 0.8, 0.8, 0.3, 0.7, 0, 0, 1.2),
    CARD(1, 0.8, 1, 0, 0, 0, 0.6, 1.5),
    CARD(0.8, 1, 1, 0, 0, 0, 0.5, 1.5),
};

static const fxrt_sphere spheres[] = {
    {RGB(0, 6, 0.5), FX_CONST(0.9), 0},
    {RGB(-1, 8, -0.5), FX_CONST(1), 1},
    {RGB(1, 8, -0.5), FX_CONST(1), 2},
    {RGB(3, -6, 15), FX_CONST(7), 3},
    {RGB(-3, -3, 12), FX_CONST(5), 4},
};

/* every sphere with kl > 0 is a light of colour kl * colour at its centre */
static const fxrt_light lights[] = {
    {RGB(-1, 8, -0.5), RGB(0.05 * 1, 0.05 * 0.5, 0.05 * 0.2), 1, ZERO, ZERO, 0, FXRT_LIGHT_POINT, 1},
    {RGB(3, -6, 15), RGB(0.6 * 1, 0.6 * 0.8, 0.6 * 1), 3, ZERO, ZERO, 0, FXRT_LIGHT_POINT, 1},
    {RGB(-3, -3, 12), RGB(0.5 * 0.8, 0.5 * 1, 0.5 * 1), 4, ZERO, ZERO, 0, FXRT_LIGHT_POINT, 1},
};

static const fxrt_scene card = {
    materials, spheres, NULL, NULL, NULL, NULL, NULL, lights, NULL, NULL, NULL,
    5, 5, 0, 0, 0, 0, 0, 3,
    GREY(0.02), GREY(0.02),
    {ZERO, RGB(0, 1, 0), RGB(0, 0, 1), FX_CONST(25), FX_EPSILON, FXRT_CAMERA_PINHOLE, 0, 0},
    NULL,
};

const fxrt_builtin fxrt_builtin_card = {
    "card", "Heckbert's 1987 business-card scene: five spheres, three of them luminous",
    &card, 32, 32, 3, FXRT_SAMPLING_CENTER, 0, 0, 0, 2, 0,
};
