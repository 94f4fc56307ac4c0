/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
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

#define GREY(v) FXRT_RGB(v, v, v)

/* colour, kd, ks, kt, kl, ir -> an fxrt material */
#define CARD(r, g, b, kd, ks, kt, kl, ir)                                                          \
    {.color = FXRT_RGB(r, g, b), .ambient = FX_CONST(kd), .diffuse = FX_CONST(kd), .reflect = FX_CONST(ks),   \
     .transmit = FX_CONST(kt), .ior = FX_CONST(ir), .emission = FXRT_RGB((kl) * (r), (kl) * (g), (kl) * (b))}

static const fxrt_material card_materials[] = {
    CARD(1, 1, 1, 0.05, 0.2, 0.85, 0, 1.7),
    CARD(1, 0.5, 0.2, 0.7, 0.3, 0, 0.05, 1.2),
    CARD(0.1, 0.8, 0.8, 0.3, 0.7, 0, 0, 1.2),
    CARD(1, 0.8, 1, 0, 0, 0, 0.6, 1.5),
    CARD(0.8, 1, 1, 0, 0, 0, 0.5, 1.5),
};

static const fxrt_sphere card_spheres[] = {
    {.center = FXRT_VEC3(0, 6, 0.5), .radius = FX_CONST(0.9), .material = 0},
    {.center = FXRT_VEC3(-1, 8, -0.5), .radius = FX_CONST(1), .material = 1},
    {.center = FXRT_VEC3(1, 8, -0.5), .radius = FX_CONST(1), .material = 2},
    {.center = FXRT_VEC3(3, -6, 15), .radius = FX_CONST(7), .material = 3},
    {.center = FXRT_VEC3(-3, -3, 12), .radius = FX_CONST(5), .material = 4},
};

/* every sphere with kl > 0 is a light of colour kl * colour at its centre */
static const fxrt_light card_lights[] = {
    {.shape = FXRT_LIGHT_ON_SPHERE, .sphere = 1, .position = FXRT_VEC3(-1, 8, -0.5),
     .color = FXRT_RGB(0.05 * 1, 0.05 * 0.5, 0.05 * 0.2)},
    {.shape = FXRT_LIGHT_ON_SPHERE, .sphere = 3, .position = FXRT_VEC3(3, -6, 15),
     .color = FXRT_RGB(0.6 * 1, 0.6 * 0.8, 0.6 * 1)},
    {.shape = FXRT_LIGHT_ON_SPHERE, .sphere = 4, .position = FXRT_VEC3(-3, -3, 12),
     .color = FXRT_RGB(0.5 * 0.8, 0.5 * 1, 0.5 * 1)},
};

static const fxrt_scene card = {
    .materials = card_materials, .material_count = FXRT_COUNT(card_materials),
    .spheres = card_spheres, .sphere_count = FXRT_COUNT(card_spheres),
    .lights = card_lights, .light_count = FXRT_COUNT(card_lights),
    .background = GREY(0.02),
    .ambient = GREY(0.02),
    .camera = {.from = FXRT_VEC3(0, 0, 0), .at = FXRT_VEC3(0, 1, 0), .up = FXRT_VEC3(0, 0, 1),
               .fov = FX_CONST(25), .hither = FX_EPSILON, .kind = FXRT_CAMERA_PINHOLE},
};

const fxrt_builtin fxrt_builtin_card = {
    "card", "Heckbert's 1987 business-card scene: five spheres, three of them luminous",
    &card, 32, 32, 3, FXRT_SAMPLING_CENTER, 0, 0, 0, 2, 0,
};

/* this file's alone: dist/fxrt_scenes.c puts every scene in one translation unit */
#undef GREY
#undef CARD
