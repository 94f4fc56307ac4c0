// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 the fxrt authors
// card - renders the built-in scene `card` (Paul Heckbert's business-card
// scene: five spheres, three of them luminous) at its own size, 32x32, and
// sends the PPM file over Serial as binary bytes, a row at a time as
// fxrt_render gives them, then a newline (the pixels' last byte may be any)
// and the line "fxrt-board: end", or "fxrt-board: MESSAGE" and that line when
// it fails.  The file's bytes are those of the desktop's
// `fxrt --builtin card -o card.ppm`.
//
// Read them with a program that saves the serial port's bytes (not the
// Serial Monitor, which shows text): for example
//   stty -F /dev/ttyACM0 115200 raw && cat /dev/ttyACM0 > card.ppm
// and cut off what follows the file (its header gives its length).
// No millis() or delay(): the sketch needs no timer, so it runs under
// qemu-system-avr as on the board.
#include <fxrt.h>
#include <fxrt_builtin.h>
#include <fxrt_ppm.h>

// The workspace holds rows this wide.
#define MAX_WIDTH 32
static uint8_t workspace[FXRT_RENDER_WORKSPACE(MAX_WIDTH)];
static fxrt_ppm ppm;

// The PPM writer's bytes go out over Serial.
static int serial_sink(void *, const uint8_t *bytes, size_t count)
{
    Serial.write(bytes, count);
    return 0;
}

static void finish(const char *message)
{
    Serial.print('\n');
    if (message) {
        Serial.print("fxrt-board: ");
        Serial.print(message);
        Serial.print('\n');
    }
    Serial.print("fxrt-board: end\n");
    Serial.flush();
}

void setup()
{
    fxrt_scene scene;
    fxrt_plane_fit polygon_fits[1], patch_fits[1];
    fxrt_cone_fit cone_fits[1];
    fxrt_scene_fits fits;
    fxrt_render_options options;
    fxrt_row_output rows;
    fxrt_status status;

    Serial.begin(115200);
    // card has no polygon, patch or cone: one fit of each is room enough
    fits.polygon_fits = polygon_fits;
    fits.patch_fits = patch_fits;
    fits.cone_fits = cone_fits;
    status = fxrt_builtin_load(&fxrt_builtin_card, &scene, &fits, &options);
    if (status == FXRT_OK && options.width > MAX_WIDTH)
        status = FXRT_ERR_CAPACITY;
    if (status == FXRT_OK)
        status = fxrt_ppm_begin(&ppm, serial_sink, NULL, options.width, options.height, 0);
    if (status == FXRT_OK) {
        rows.sink = fxrt_ppm_row; // each row as it is done, into the PPM writer
        rows.context = &ppm;
        status = fxrt_render(&scene, &options, workspace, sizeof workspace, &rows, NULL);
    }
    finish(status == FXRT_OK ? NULL : fxrt_status_text(status));
}

void loop()
{
}
