/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* fxrt_pixels.h - the rows of fxrt_render in display formats: RGB565 in both
 * byte orders, BGR565, 8-bit grey, 1-bit with ordered or error-diffusion
 * dithering; a row sink that hands the converted rows on; and a flush adapter
 * that gathers them into strips of rows for a display driver's
 * flush(x, y, w, h, pixels, user).  Nothing is allocated: every buffer is the
 * caller's.
 *
 * The formats (a row of width pixels, its bytes from left to right):
 *   FXRT_PIXEL_RGB888      3 bytes a pixel, R, G, B (fxrt_render's own rows)
 *   FXRT_PIXEL_RGB565LE    2 bytes a pixel: the 16-bit value R5 G6 B5 (red in
 *                          bits 15..11), its low byte first: what an SPI LCD
 *                          driver with a uint16_t buffer on a little-endian
 *                          MCU takes (LVGL's RGB565, TFT_eSPI's pushImage)
 *   FXRT_PIXEL_RGB565BE    the same value, its high byte first: the order the
 *                          bytes go over the wire to an ST7735/ST7789/ILI9341
 *                          (LVGL's RGB565 with its byte swap, pushImage with
 *                          setSwapBytes(true))
 *   FXRT_PIXEL_BGR565      the value B5 G6 R5 (blue in bits 15..11), its low
 *                          byte first, for panels wired BGR
 *   FXRT_PIXEL_GREY        1 byte a pixel: the Rec. 601 luma in integers,
 *                          (77 R + 150 G + 29 B + 128) >> 8 (the weights sum to
 *                          256, so white stays 255 and black 0)
 *   FXRT_PIXEL_MONO_BAYER  1 bit a pixel, packed 8 to a byte, the leftmost pixel
 *                          in the most significant bit; a bit 1 is black, 0
 *                          white (PBM's sense: for an OLED whose 1 lights the
 *                          pixel, invert the bytes); the bits after the last
 *                          pixel of a row are 0.  A pixel is white when its
 *                          grey value g has g >= 4 M + 2, M the 8x8 Bayer
 *                          matrix's entry (0..63) at (x mod 8, row mod 8): the
 *                          result depends on the row number only, so rows may
 *                          come in any order
 *   FXRT_PIXEL_MONO_FS     the same bits, dithered by Floyd-Steinberg error
 *                          diffusion (left to right on every row; 7/16 of a
 *                          pixel's error to the right, 3/16, 5/16 and 1/16 to
 *                          the row below, computed as e * 1 / 16, e * 3 / 16,
 *                          e * 5 / 16 truncated and the rest to the right, so
 *                          no error is lost); white when grey plus the error
 *                          carried in is at least 128.  The error of the row
 *                          below is kept in the caller's int16_t array of
 *                          FXRT_PIXEL_ERROR_COUNT(width) values; rows must come
 *                          in order, 0 first.
 */
#ifndef FXRT_PIXELS_H
#define FXRT_PIXELS_H

#include <stddef.h>
#include <stdint.h>

#include "fxrt_status.h"

#ifdef __cplusplus
extern "C" {
#endif

enum fxrt_pixel_format {
    FXRT_PIXEL_RGB888 = 0,
    FXRT_PIXEL_RGB565LE = 1,
    FXRT_PIXEL_RGB565BE = 2,
    FXRT_PIXEL_BGR565 = 3,
    FXRT_PIXEL_GREY = 4,
    FXRT_PIXEL_MONO_BAYER = 5,
    FXRT_PIXEL_MONO_FS = 6,
    FXRT_PIXEL_FORMATS = 7 /* how many */
};

/* The int16_t values of FXRT_PIXEL_MONO_FS's error row for an image `width`
 * pixels wide: one a pixel and one at each end. */
#define FXRT_PIXEL_ERROR_COUNT(width) ((width) + 2u)

/* "rgb888", "rgb565le", "rgb565be", "bgr565", "grey", "mono-bayer", "mono-fs";
 * "unknown" for a value of no format. */
const char *fxrt_pixel_format_name(uint8_t format);
/* The format whose name is `name` in *format: FXRT_OK; FXRT_ERR_SYNTAX for a
 * name of none (*format untouched), FXRT_ERR_ARGUMENT for a null pointer,
 * FXRT_ERR_FEATURE when the build reads no text (FXRT_TEXT 0). */
fxrt_status fxrt_pixel_format_from_name(const char *name, uint8_t *format);

/* Bytes of a row `width` pixels wide in the format; 0 for a format of none or
 * a width of 0 or above FXRT_MAX_IMAGE_SIZE. */
size_t fxrt_pixel_row_bytes(uint8_t format, uint32_t width);

/* A conversion: the format and, for FXRT_PIXEL_MONO_FS, the error row and the
 * row it takes next.  Set up by fxrt_pixels_init. */
typedef struct fxrt_pixels {
    uint8_t format;
    int16_t *error;     /* FXRT_PIXEL_MONO_FS: error_count values; else unused */
    size_t error_count;
    uint32_t next_row;  /* FXRT_PIXEL_MONO_FS: the row after the last one converted */
} fxrt_pixels;

/* FXRT_ERR_ARGUMENT for a null pointer, a format of none, or
 * FXRT_PIXEL_MONO_FS without an error row (error may be NULL for the others). */
fxrt_status fxrt_pixels_init(fxrt_pixels *pixels, uint8_t format, int16_t *error, size_t error_count);

/* Row `row` of width RGB888 pixels, converted into out[0..
 * fxrt_pixel_row_bytes(format, width) - 1].  FXRT_ERR_ARGUMENT (nothing
 * written) for a null pointer, a width of 0 or above FXRT_MAX_IMAGE_SIZE, and
 * for FXRT_PIXEL_MONO_FS a row out of order: row 0 starts an image (the error
 * row cleared), any other row must be the one after the row converted last;
 * FXRT_ERR_CAPACITY when out_size or error_count is too small. */
fxrt_status fxrt_pixels_convert(fxrt_pixels *pixels, uint32_t row, const uint8_t *rgb, uint32_t width,
                                uint8_t *out, size_t out_size);

/* Receives row `row` converted: `count` bytes for `width` pixels.  Returns 0
 * to go on, anything else to stop. */
typedef int (*fxrt_pixel_row_sink)(void *context, uint32_t row, const uint8_t *pixels, size_t count,
                                   uint32_t width);

/* A row sink (fxrt_row_sink) that converts each row into `row` and hands it
 * to `next`.  After a row it refused, `status` says why: FXRT_ERR_ARGUMENT or
 * FXRT_ERR_CAPACITY as fxrt_pixels_convert, FXRT_ERR_OUTPUT when next said
 * stop. */
typedef struct fxrt_pixel_sink {
    fxrt_pixels pixels;
    uint8_t *row;
    size_t row_size;
    fxrt_pixel_row_sink next;
    void *context;
    fxrt_status status;
} fxrt_pixel_sink;

/* FXRT_ERR_ARGUMENT for a null pointer. */
fxrt_status fxrt_pixel_sink_init(fxrt_pixel_sink *sink, const fxrt_pixels *pixels, uint8_t *row,
                                 size_t row_size, fxrt_pixel_row_sink next, void *context);
/* The fxrt_row_sink: `sink` is an fxrt_pixel_sink.  0, or nonzero with its
 * status set. */
int fxrt_pixel_sink_row(void *sink, uint32_t row, const uint8_t *rgb, uint32_t width);

/* A display driver's flush: the rectangle of w x h pixels with its top-left
 * corner at (x, y); its rows one after the other in `pixels`, each
 * fxrt_pixel_row_bytes(format, w) bytes.  Returns 0 to go on, anything else
 * to stop. */
typedef int (*fxrt_flush_fn)(uint32_t x, uint32_t y, uint32_t w, uint32_t h, const uint8_t *pixels,
                             void *user);

/* The flush adapter, a row sink (fxrt_row_sink) that converts each row
 * straight into its place in the caller's strip of strip_rows rows and calls
 * flush with the rows gathered (x 0, w the image's width): when the strip is
 * full, when the next row is not the one after the strip's last (so rows may
 * come in any order, in smaller rectangles), after row end_row - 1 (the last
 * row rendered: end_row is options.row_end, or the height when that is 0),
 * and from fxrt_flush_finish.  Call fxrt_flush_finish after the render: in
 * top-down order the last rectangle went with row end_row - 1 and it has
 * nothing left to do, but in progressive order the last row handed over is
 * not end_row - 1 (it waits in the strip), nor is it after a render that
 * stopped early or with end_row 0 (not known).  `status` as fxrt_pixel_sink's. */
typedef struct fxrt_flush {
    fxrt_pixels pixels;
    uint8_t *strip;
    size_t strip_size;  /* at least strip_rows rows of the format */
    uint32_t strip_rows;
    uint32_t end_row;
    fxrt_flush_fn flush;
    void *user;
    uint32_t first, rows, width; /* the strip's rows so far: rows from row first */
    fxrt_status status;
} fxrt_flush;

/* FXRT_ERR_ARGUMENT for a null pointer or strip_rows 0. */
fxrt_status fxrt_flush_init(fxrt_flush *flush, const fxrt_pixels *pixels, uint8_t *strip, size_t strip_size,
                            uint32_t strip_rows, uint32_t end_row, fxrt_flush_fn fn, void *user);
/* The fxrt_row_sink: `flush` is an fxrt_flush.  0, or nonzero with its status
 * set (FXRT_ERR_CAPACITY also when the strip holds fewer than strip_rows rows
 * of this width). */
int fxrt_flush_row(void *flush, uint32_t row, const uint8_t *rgb, uint32_t width);
/* Flushes the rows gathered, if any: FXRT_OK, or FXRT_ERR_OUTPUT when flush
 * said stop. */
fxrt_status fxrt_flush_finish(fxrt_flush *flush);

#ifdef __cplusplus
}
#endif

#endif /* FXRT_PIXELS_H */
