/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* static_scene.c - a scene written by hand in static arrays: a mirror ball and
 * a glass ball on a floor plane under one light, rendered a row at a time into
 * an RGB565 line buffer, as an LCD driver takes it.  Nothing is allocated and
 * there is no frame buffer.  Exits 0 when every row came, in order, and the
 * picture is not all one colour. */
#include "fxrt.h"

#define WIDTH 96
#define HEIGHT 64

static const fxrt_material materials[] = {
    FXRT_MATERIAL_DIFFUSE(FXRT_RGB(0.8, 0.7, 0.5)), /* 0: the floor */
    /* 1: a mirror with a highlight */
    {.color = FXRT_RGB(0.9, 0.9, 0.9), .diffuse = FX_CONST(0.1), .reflect = FX_CONST(0.85),
     .specular = FX_CONST(0.5), .shine = FX_CONST(40)},
    /* 2: glass, seen from inside too, its reflection by Schlick's Fresnel term */
    {.color = FXRT_RGB(1, 1, 1), .transmit = FX_ONE, .ior = FX_CONST(1.5), .two_sided = 1,
     .fresnel = FXRT_FRESNEL_SCHLICK},
};

static const fxrt_sphere spheres[] = {
    {.center = FXRT_VEC3(-1.2, 1, 0.5), .radius = FX_ONE, .material = 1},
    {.center = FXRT_VEC3(1.1, 0.8, -0.6), .radius = FX_CONST(0.8), .material = 2},
};
static const fxrt_plane planes[] = {{.normal = FXRT_VEC3(0, 1, 0), .offset = 0, .material = 0}};
static const fxrt_light lights[] = {FXRT_POINT_LIGHT(FXRT_VEC3(-3, 6, -4), FXRT_RGB(1, 1, 1))};

static const fxrt_scene scene = {
    .materials = materials, .material_count = FXRT_COUNT(materials),
    .spheres = spheres, .sphere_count = FXRT_COUNT(spheres),
    .planes = planes, .plane_count = FXRT_COUNT(planes),
    .lights = lights, .light_count = FXRT_COUNT(lights),
    .background = FXRT_RGB(0.3, 0.5, 0.9),
    .ambient = FXRT_RGB(0.2, 0.2, 0.2),
    .camera = {.from = FXRT_VEC3(0, 2, -6), .at = FXRT_VEC3(0, 0.8, 0), .up = FXRT_VEC3(0, 1, 0),
               .fov = FX_CONST(50), .hither = FX_EPSILON, .kind = FXRT_CAMERA_PINHOLE},
};

typedef struct display {
    uint16_t line[WIDTH]; /* one row in RGB565 */
    uint32_t rows;        /* rows received */
    int varied;           /* a pixel differs from the first one */
} display;

static int to_display(void *context, uint32_t row, const uint8_t *rgb, uint32_t width)
{
    display *d = context;
    uint32_t x;
    if (row != d->rows++ || width != WIDTH)
        return 1; /* stops the render */
    for (x = 0; x < width; x++, rgb += 3) {
        d->line[x] = (uint16_t)((rgb[0] >> 3) << 11 | (rgb[1] >> 2) << 5 | rgb[2] >> 3);
        d->varied |= d->line[x] != d->line[0];
    }
    /* here the line goes to the display, e.g. over SPI */
    return 0;
}

int main(void)
{
    static uint8_t workspace[FXRT_RENDER_WORKSPACE(WIDTH)];
    static display lcd;
    fxrt_scene s = scene;                        /* prepared in RAM; the tables stay const */
    fxrt_scene_fits fits = {NULL, NULL, NULL};   /* no polygons, patches or cones */
    fxrt_row_output output = {to_display, &lcd};
    fxrt_render_options options;

    if (fxrt_scene_prepare(&s, &fits, NULL) != FXRT_OK)
        return 1;
    fxrt_render_defaults(&options);
    options.width = WIDTH;
    options.height = HEIGHT;
    if (fxrt_render(&s, &options, workspace, sizeof workspace, &output, NULL) != FXRT_OK)
        return 1;
    return lcd.rows == HEIGHT && lcd.varied ? 0 : 1;
}
