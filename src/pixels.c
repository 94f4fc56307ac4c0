/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* pixels.c - RGB888 rows converted to the display formats of fxrt_pixels.h. */
#include "fxrt_pixels.h"

#include "fxrt_camera.h"

size_t fxrt_pixel_row_bytes(uint8_t format, uint32_t width)
{
    /* width <= 16384: 3 * width fits a 16-bit size_t */
    if (width == 0 || width > FXRT_MAX_IMAGE_SIZE)
        return 0;
    switch (format) {
    case FXRT_PIXEL_RGB888:
        return 3u * (size_t)width;
    case FXRT_PIXEL_RGB565LE:
    case FXRT_PIXEL_RGB565BE:
    case FXRT_PIXEL_BGR565:
        return 2u * (size_t)width;
    case FXRT_PIXEL_GREY:
        return (size_t)width;
    case FXRT_PIXEL_MONO_BAYER:
    case FXRT_PIXEL_MONO_FS:
        return (size_t)((width + 7u) / 8u);
    default:
        return 0;
    }
}

fxrt_status fxrt_pixels_init(fxrt_pixels *pixels, uint8_t format, int16_t *error, size_t error_count)
{
    if (!pixels || format >= FXRT_PIXEL_FORMATS || (format == FXRT_PIXEL_MONO_FS && !error))
        return FXRT_ERR_ARGUMENT;
    pixels->format = format;
    pixels->error = error;
    pixels->error_count = error_count;
    pixels->next_row = 0;
    return FXRT_OK;
}

/* Rec. 601 luma: the weights sum to 256, the sum stays below 65536 (unsigned
 * has 16 bits at least) */
static unsigned grey(const uint8_t *rgb)
{
    return (77u * rgb[0] + 150u * rgb[1] + 29u * rgb[2] + 128u) >> 8;
}

/* The 8x8 Bayer matrix's entry at (x, y), 0..63: the bits of x ^ y and y
 * interleaved, lowest first from the top. */
static unsigned bayer(uint32_t x, uint32_t y)
{
    unsigned v = (unsigned)((x ^ y) & 7u), w = (unsigned)(y & 7u);
    return (v & 1u) << 5 | (w & 1u) << 4 | (v & 2u) << 2 | (w & 2u) << 1 | (v & 4u) >> 1 | (w & 4u) >> 2;
}

/* A pixel's bit (1: black) into a packed row cleared beforehand */
static void put_bit(uint8_t *out, uint32_t x, int black)
{
    if (black)
        out[x >> 3] = (uint8_t)(out[x >> 3] | (0x80u >> (x & 7u)));
}

static void to_565(const uint8_t *rgb, uint32_t width, uint8_t format, uint8_t *out)
{
    uint32_t x;
    for (x = 0; x < width; x++, rgb += 3, out += 2) {
        unsigned hi = format == FXRT_PIXEL_BGR565 ? rgb[2] : rgb[0], lo = format == FXRT_PIXEL_BGR565 ? rgb[0] : rgb[2];
        uint16_t v = (uint16_t)((hi >> 3) << 11 | ((unsigned)rgb[1] >> 2) << 5 | lo >> 3);
        uint8_t first = (uint8_t)(v & 0xFFu), second = (uint8_t)(v >> 8);
        if (format == FXRT_PIXEL_RGB565BE) {
            out[0] = second;
            out[1] = first;
        } else {
            out[0] = first;
            out[1] = second;
        }
    }
}

static void to_bayer(const uint8_t *rgb, uint32_t row, uint32_t width, uint8_t *out)
{
    uint32_t x;
    for (x = 0; x < width; x++, rgb += 3)
        put_bit(out, x, grey(rgb) < 4u * bayer(x, row) + 2u);
}

/* error[x + 1] carries the error into pixel x of this row from the row above
 * and, once pixel x is done, into pixel x of the row below; error[0] (cleared
 * for each row) and error[width + 1] take what falls off the edges.  |error| stays below 1024:
 * the products fit an int of 16 bits. */
static void to_fs(const uint8_t *rgb, uint32_t width, int16_t *error, uint8_t *out)
{
    uint32_t x;
    int right = 0, below_right = 0;
    error[0] = 0; /* what falls off the left edge is dropped, row by row */
    for (x = 0; x < width; x++, rgb += 3) {
        int v = (int)grey(rgb) + error[x + 1] + right;
        int e = v >= 128 ? v - 255 : v;
        int e1 = e / 16, e3 = e * 3 / 16, e5 = e * 5 / 16;
        put_bit(out, x, v < 128);
        error[x] = (int16_t)(error[x] + e3);
        error[x + 1] = (int16_t)(below_right + e5);
        below_right = e1;
        right = e - e1 - e3 - e5;
    }
    error[width + 1] = (int16_t)below_right;
}

fxrt_status fxrt_pixels_convert(fxrt_pixels *pixels, uint32_t row, const uint8_t *rgb, uint32_t width,
                                uint8_t *out, size_t out_size)
{
    size_t bytes, i;
    if (!pixels || !rgb || !out)
        return FXRT_ERR_ARGUMENT;
    bytes = fxrt_pixel_row_bytes(pixels->format, width);
    if (bytes == 0)
        return FXRT_ERR_ARGUMENT;
    if (out_size < bytes)
        return FXRT_ERR_CAPACITY;
    if (pixels->format == FXRT_PIXEL_MONO_FS) {
        if (row != 0 && row != pixels->next_row)
            return FXRT_ERR_ARGUMENT;
        if (pixels->error_count < FXRT_PIXEL_ERROR_COUNT((size_t)width))
            return FXRT_ERR_CAPACITY;
        if (row == 0)
            for (i = 0; i < FXRT_PIXEL_ERROR_COUNT((size_t)width); i++)
                pixels->error[i] = 0;
        pixels->next_row = row + 1u;
    }
    switch (pixels->format) {
    case FXRT_PIXEL_RGB888:
        for (i = 0; i < bytes; i++)
            out[i] = rgb[i];
        break;
    case FXRT_PIXEL_GREY:
        for (i = 0; i < bytes; i++)
            out[i] = (uint8_t)grey(rgb + 3u * i);
        break;
    case FXRT_PIXEL_MONO_BAYER:
    case FXRT_PIXEL_MONO_FS:
        for (i = 0; i < bytes; i++)
            out[i] = 0;
        if (pixels->format == FXRT_PIXEL_MONO_BAYER)
            to_bayer(rgb, row, width, out);
        else
            to_fs(rgb, width, pixels->error, out);
        break;
    default:
        to_565(rgb, width, pixels->format, out);
    }
    return FXRT_OK;
}
