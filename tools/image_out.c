/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* image_out.c - fxrt's --format (see image_out.h). */
#include "image_out.h"

#include <string.h>

#include "fxrt_camera.h"
#include "fxrt_pixels.h"
#include "fxrt_ppm.h"

const char image_out_names[] =
    "p6, p3, pgm, pbm-bayer, pbm-fs, rgb565le, rgb565be, bgr565, grey, mono-bayer or mono-fs";

int image_out_from_name(const char *name, image_out_format *format)
{
    static const struct {
        const char *name;
        image_out_format format;
    } table[] = {
        {"p6", {FXRT_PIXEL_RGB888, IMAGE_OUT_PPM, 0}},
        {"P6", {FXRT_PIXEL_RGB888, IMAGE_OUT_PPM, 0}},
        {"p3", {FXRT_PIXEL_RGB888, IMAGE_OUT_PPM, 1}},
        {"P3", {FXRT_PIXEL_RGB888, IMAGE_OUT_PPM, 1}},
        {"pgm", {FXRT_PIXEL_GREY, IMAGE_OUT_NETPBM, 0}},
        {"pbm-bayer", {FXRT_PIXEL_MONO_BAYER, IMAGE_OUT_NETPBM, 0}},
        {"pbm-fs", {FXRT_PIXEL_MONO_FS, IMAGE_OUT_NETPBM, 0}},
    };
    size_t i;
    uint8_t pixels;
    for (i = 0; i < sizeof table / sizeof table[0]; i++)
        if (strcmp(name, table[i].name) == 0) {
            *format = table[i].format;
            return 0;
        }
    /* the raw rows: the library's names but rgb888 (p6 without its header) */
    if (fxrt_pixel_format_from_name(name, &pixels) != FXRT_OK || pixels == FXRT_PIXEL_RGB888)
        return 1;
    format->pixels = pixels;
    format->container = IMAGE_OUT_RAW;
    format->text = 0;
    return 0;
}

const char *image_out_extension(const image_out_format *format)
{
    if (format->container == IMAGE_OUT_PPM)
        return ".ppm";
    if (format->container == IMAGE_OUT_RAW)
        return ".raw";
    return format->pixels == FXRT_PIXEL_GREY ? ".pgm" : ".pbm";
}

static int file_sink(void *context, const uint8_t *bytes, size_t count)
{
    return fwrite(bytes, 1, count, (FILE *)context) == count ? 0 : 1;
}

static int write_ppm(FILE *f, const uint8_t *pixels, uint32_t width, uint32_t height, int text)
{
    fxrt_ppm ppm;
    uint32_t y;
    if (fxrt_ppm_begin(&ppm, file_sink, f, width, height, text) != FXRT_OK)
        return 1;
    for (y = 0; y < height; y++)
        if (fxrt_ppm_row(&ppm, y, pixels + (size_t)y * 3u * width, width) != 0)
            return 1;
    return 0;
}

/* The header of P5 or P4 (none for raw rows), then each row converted. */
static int write_converted(FILE *f, const image_out_format *format, const uint8_t *rgb, uint32_t width,
                           uint32_t height, uint32_t first)
{
    static int16_t error[FXRT_PIXEL_ERROR_COUNT(FXRT_MAX_IMAGE_SIZE)];
    static uint8_t row[3u * FXRT_MAX_IMAGE_SIZE];
    size_t bytes = fxrt_pixel_row_bytes(format->pixels, width);
    fxrt_pixels pixels;
    uint32_t y;
    if (fxrt_pixels_init(&pixels, format->pixels, error, FXRT_PIXEL_ERROR_COUNT(FXRT_MAX_IMAGE_SIZE)) != FXRT_OK)
        return 1;
    if (format->container == IMAGE_OUT_NETPBM &&
        fprintf(f, "P%c\n%u %u\n%s", format->pixels == FXRT_PIXEL_GREY ? '5' : '4', (unsigned)width,
                (unsigned)height, format->pixels == FXRT_PIXEL_GREY ? "255\n" : "") < 0)
        return 1;
    for (y = 0; y < height; y++)
        if (fxrt_pixels_convert(&pixels, first + y, rgb + (size_t)y * 3u * width, width, row, sizeof row) !=
                FXRT_OK ||
            fwrite(row, 1, bytes, f) != bytes)
            return 1;
    return 0;
}

int image_out_write(FILE *f, const image_out_format *format, const uint8_t *rgb, uint32_t width,
                    uint32_t height, uint32_t first)
{
    int failed = format->container == IMAGE_OUT_PPM ? write_ppm(f, rgb, width, height, format->text)
                                                    : write_converted(f, format, rgb, width, height, first);
    return failed || fflush(f) != 0 || ferror(f);
}
