/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* display_flush.c - a display driver in a few lines: the built-in card scene
 * rendered into RGB565 (little-endian) strips of 10 rows, each handed to the
 * driver's flush(x, y, w, h, pixels, user) as LVGL's flush_cb or TFT_eSPI's
 * pushImage takes it.  The driver is mocked: it prints each rectangle and a
 * checksum of the bytes.  No frame buffer, nothing allocated.  Exits 0 when
 * the rectangles cover the image, top to bottom, each row once. */
#include <stdio.h>

#include "fxrt.h"
#include "fxrt_builtin.h"

#define WIDTH 64
#define HEIGHT 48
#define STRIP_ROWS 10

typedef struct lcd {
    uint32_t next_y;   /* the row the next rectangle must start at */
    uint32_t checksum; /* FNV-1a of every byte sent */
} lcd;

static int lcd_flush(uint32_t x, uint32_t y, uint32_t w, uint32_t h, const uint8_t *pixels, void *user)
{
    lcd *d = user;
    uint32_t i;
    printf("flush x %u y %u w %u h %u\n", (unsigned)x, (unsigned)y, (unsigned)w, (unsigned)h);
    if (x != 0 || y != d->next_y || w != WIDTH)
        return 1; /* stops the render */
    for (i = 0; i < 2u * w * h; i++) /* here: set the window, send the bytes over SPI */
        d->checksum = (d->checksum ^ pixels[i]) * 16777619u;
    d->next_y = y + h;
    return 0;
}

int main(void)
{
    fxrt_scene scene;
    fxrt_plane_fit polygon_fits[FXRT_BUILTIN_MAX_FITS], patch_fits[FXRT_BUILTIN_MAX_FITS];
    fxrt_cone_fit cone_fits[FXRT_BUILTIN_MAX_FITS];
    fxrt_scene_fits fits = {polygon_fits, patch_fits, cone_fits};
    fxrt_render_options options;
    static uint8_t workspace[FXRT_RENDER_WORKSPACE(WIDTH)];
    static uint8_t strip[STRIP_ROWS * WIDTH * 2]; /* RGB565: 2 bytes a pixel */
    lcd display = {0, 2166136261u};
    fxrt_pixels rgb565;
    fxrt_flush flush;
    fxrt_row_output output = {fxrt_flush_row, &flush};

    if (fxrt_builtin_load(&fxrt_builtin_card, &scene, &fits, &options) != FXRT_OK)
        return 1;
    options.width = WIDTH;
    options.height = HEIGHT;
    fxrt_pixels_init(&rgb565, FXRT_PIXEL_RGB565LE, NULL, 0);
    fxrt_flush_init(&flush, &rgb565, strip, sizeof strip, STRIP_ROWS, HEIGHT, lcd_flush, &display);
    if (fxrt_render(&scene, &options, workspace, sizeof workspace, &output, NULL) != FXRT_OK ||
        fxrt_flush_finish(&flush) != FXRT_OK)
        return 1;
    printf("rgb565le checksum %08lx\n", (unsigned long)display.checksum);
    return display.next_y == HEIGHT ? 0 : 1;
}
