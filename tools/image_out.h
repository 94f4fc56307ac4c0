/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* image_out.h - fxrt's --format: the rendered rows written as PPM (P6, P3),
 * PGM (P5, grey), PBM (P4, 1-bit), or as raw rows of a display format of
 * fxrt_pixels.h (no header), each row converted by the library. */
#ifndef IMAGE_OUT_H
#define IMAGE_OUT_H

#include <stdint.h>
#include <stdio.h>

enum image_out_container {
    IMAGE_OUT_PPM,   /* P6, or P3 when text */
    IMAGE_OUT_NETPBM, /* P5 for grey, P4 for the 1-bit formats */
    IMAGE_OUT_RAW    /* the rows, nothing else */
};

typedef struct image_out_format {
    uint8_t pixels;    /* enum fxrt_pixel_format */
    uint8_t container; /* enum image_out_container */
    uint8_t text;      /* P3 */
} image_out_format;

/* The --format names, "p6, p3, ... or pbm-fs", for --help and its errors. */
extern const char image_out_names[];

/* The format named `name` into *format: 0, or 1 for a name of none. */
int image_out_from_name(const char *name, image_out_format *format);

/* What the default output file ends with: ".ppm", ".pgm", ".pbm" or ".raw". */
const char *image_out_extension(const image_out_format *format);

/* Rows first..first+height-1 of a width-wide image, RGB888 in rgb, written to
 * f in the format (the row numbers choose the Bayer pattern's rows, so bands
 * stack into the whole; Floyd-Steinberg starts at row 0).  0, or 1 when a
 * write fails. */
int image_out_write(FILE *f, const image_out_format *format, const uint8_t *rgb, uint32_t width,
                    uint32_t height, uint32_t first);

#endif
