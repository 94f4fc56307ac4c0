// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 the fxrt authors
// hello_sphere - a scene of your own: a mirror ball over a checkered floor
// under one light, 40x30 pixels, each row as it is done sent over Serial as
// the RGB values in text ("row N: r,g,b r,g,b ..."), then "fxrt-board: end".
// The tiny profile draws it (spheres, planes, the checker pattern, a mirror,
// a point light, the pin-hole camera).  No millis() or delay().
#include <fxrt.h>

#define WIDTH 40
#define HEIGHT 30

// the floor and the ball: plain diffuse surfaces, the rest set by name in setup()
static fxrt_material materials[] = {
    FXRT_MATERIAL_DIFFUSE(FXRT_RGB(0.9, 0.9, 0.8)),
    FXRT_MATERIAL_DIFFUSE(FXRT_RGB(0.9, 0.9, 0.9)),
};
static const fxrt_sphere spheres[] = {{FXRT_VEC3(0, 1, 0), FX_ONE, 1}};
static const fxrt_plane planes[] = {{FXRT_VEC3(0, 1, 0), 0, 0}};
static const fxrt_light lights[] = {FXRT_POINT_LIGHT(FXRT_VEC3(-3, 6, -4), FXRT_RGB(1, 1, 1))};

static uint8_t workspace[FXRT_RENDER_WORKSPACE(WIDTH)];

// Each finished row, as text.
static int print_row(void *, uint32_t row, const uint8_t *rgb, uint32_t width)
{
    Serial.print("row ");
    Serial.print(row);
    Serial.print(':');
    for (uint32_t x = 0; x < width; x++, rgb += 3) {
        Serial.print(' ');
        Serial.print(rgb[0]);
        Serial.print(',');
        Serial.print(rgb[1]);
        Serial.print(',');
        Serial.print(rgb[2]);
    }
    Serial.print('\n');
    return 0;
}

void setup()
{
    fxrt_scene scene = {};
    fxrt_render_options options;
    fxrt_row_output rows = {print_row, NULL};
    fxrt_status status;

    Serial.begin(115200);
    materials[0].pattern = FXRT_PATTERN_CHECKER; // squares of 1 unit, in two colours
    materials[0].color2 = {FX_CONST(0.2), FX_CONST(0.3), FX_CONST(0.6)};
    materials[0].pattern_scale = FX_ONE;
    materials[0].ambient = FX_CONST(0.2);
    materials[0].diffuse = FX_CONST(0.8);
    materials[1].ambient = FX_CONST(0.05); // a mirror
    materials[1].diffuse = FX_CONST(0.1);
    materials[1].reflect = FX_CONST(0.85);
    scene.materials = materials;
    scene.material_count = FXRT_COUNT(materials);
    scene.spheres = spheres;
    scene.sphere_count = FXRT_COUNT(spheres);
    scene.planes = planes;
    scene.plane_count = FXRT_COUNT(planes);
    scene.lights = lights;
    scene.light_count = FXRT_COUNT(lights);
    scene.background = {FX_CONST(0.3), FX_CONST(0.5), FX_CONST(0.9)};
    scene.ambient = {FX_CONST(0.2), FX_CONST(0.2), FX_CONST(0.2)};
    scene.camera.from = {0, FX_CONST(2), FX_CONST(-5)};
    scene.camera.at = {0, FX_CONST(0.8), 0};
    scene.camera.up = {0, FX_ONE, 0};
    scene.camera.fov = FX_CONST(50);
    scene.camera.hither = FX_EPSILON;
    scene.camera.kind = FXRT_CAMERA_PINHOLE;

    fxrt_render_defaults(&options); // centre sampling
    options.width = WIDTH;
    options.height = HEIGHT;
    options.trace.depth = 3; // the eye ray, its mirror ray and that one's

    status = fxrt_render(&scene, &options, workspace, sizeof workspace, &rows, NULL);
    if (status != FXRT_OK) {
        Serial.print("fxrt-board: ");
        Serial.print(fxrt_status_text(status));
        Serial.print('\n');
    }
    Serial.print("fxrt-board: end\n");
}

void loop()
{
}
