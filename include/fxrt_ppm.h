/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* fxrt_ppm.h - a PPM writer (P6 binary, P3 text) through a byte sink.
 *
 * The library includes no stdio: bytes go to a callback with a context pointer,
 * a file on the desktop, a UART or semihosting on a board.  fxrt_ppm_row has the
 * signature of fxrt_row_sink, so a writer can be handed straight to fxrt_render.
 */
#ifndef FXRT_PPM_H
#define FXRT_PPM_H

#include <stddef.h>
#include <stdint.h>

#include "fxrt_status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Takes `count` bytes; returns 0 when they were all written, else nonzero. */
typedef int (*fxrt_byte_sink)(void *context, const uint8_t *bytes, size_t count);

typedef struct fxrt_ppm {
    fxrt_byte_sink sink;
    void *context;
    uint32_t width, height;
    uint32_t rows; /* written so far */
    uint8_t text;  /* 1: P3 */
} fxrt_ppm;

/* Writes the header.  FXRT_ERR_ARGUMENT for a zero size, FXRT_ERR_OUTPUT when the
 * sink fails. */
fxrt_status fxrt_ppm_begin(fxrt_ppm *ppm, fxrt_byte_sink sink, void *context, uint32_t width,
                           uint32_t height, int text);
/* Writes the next row of the image, width RGB triples; `ppm` is an fxrt_ppm.
 * Rows go top to bottom: `row` must be the number of rows written so far (0,
 * then 1, ... up to height - 1), as fxrt_render hands out the rows of a whole
 * image.  Returns 0 on success; nonzero, writing nothing, for a row out of
 * turn or beyond the height, a width other than the image's, or when the sink
 * fails. */
int fxrt_ppm_row(void *ppm, uint32_t row, const uint8_t *rgb, uint32_t width);

#ifdef __cplusplus
}
#endif

#endif /* FXRT_PPM_H */
