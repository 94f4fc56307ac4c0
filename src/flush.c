/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* flush.c - the row sinks of fxrt_pixels.h: rows converted and handed on one
 * at a time, or gathered into strips for a display driver's flush. */
#include "fxrt_pixels.h"

fxrt_status fxrt_pixel_sink_init(fxrt_pixel_sink *sink, const fxrt_pixels *pixels, uint8_t *row,
                                 size_t row_size, fxrt_pixel_row_sink next, void *context)
{
    if (!sink || !pixels || !row || !next)
        return FXRT_ERR_ARGUMENT;
    *sink = (fxrt_pixel_sink){*pixels, row, row_size, next, context, FXRT_OK};
    return FXRT_OK;
}

int fxrt_pixel_sink_row(void *context, uint32_t row, const uint8_t *rgb, uint32_t width)
{
    fxrt_pixel_sink *sink = (fxrt_pixel_sink *)context;
    sink->status = fxrt_pixels_convert(&sink->pixels, row, rgb, width, sink->row, sink->row_size);
    if (sink->status == FXRT_OK &&
        sink->next(sink->context, row, sink->row, fxrt_pixel_row_bytes(sink->pixels.format, width), width) != 0)
        sink->status = FXRT_ERR_OUTPUT;
    return sink->status != FXRT_OK;
}

fxrt_status fxrt_flush_init(fxrt_flush *flush, const fxrt_pixels *pixels, uint8_t *strip, size_t strip_size,
                            uint32_t strip_rows, uint32_t end_row, fxrt_flush_fn fn, void *user)
{
    if (!flush || !pixels || !strip || strip_rows == 0 || !fn)
        return FXRT_ERR_ARGUMENT;
    /* no rows gathered yet: first, rows and width 0 */
    *flush = (fxrt_flush){*pixels, strip, strip_size, strip_rows, end_row, fn, user, 0, 0, 0, FXRT_OK};
    return FXRT_OK;
}

fxrt_status fxrt_flush_finish(fxrt_flush *flush)
{
    uint32_t rows = flush->rows;
    if (rows == 0)
        return FXRT_OK;
    flush->rows = 0;
    if (flush->flush(0, flush->first, flush->width, rows, flush->strip, flush->user) != 0)
        return FXRT_ERR_OUTPUT;
    return FXRT_OK;
}

int fxrt_flush_row(void *context, uint32_t row, const uint8_t *rgb, uint32_t width)
{
    fxrt_flush *flush = (fxrt_flush *)context;
    size_t bytes = fxrt_pixel_row_bytes(flush->pixels.format, width);
    flush->status = FXRT_OK;
    if (bytes == 0)
        flush->status = FXRT_ERR_ARGUMENT;
    else if (flush->strip_size / bytes < flush->strip_rows)
        flush->status = FXRT_ERR_CAPACITY;
    else if (flush->rows && (row != flush->first + flush->rows || width != flush->width))
        flush->status = fxrt_flush_finish(flush); /* a rectangle ends where the rows stop following */
    if (flush->status != FXRT_OK)
        return 1;
    if (flush->rows == 0) {
        flush->first = row;
        flush->width = width;
    }
    flush->status = fxrt_pixels_convert(&flush->pixels, row, rgb, width, flush->strip + flush->rows * bytes, bytes);
    if (flush->status != FXRT_OK)
        return 1;
    flush->rows++;
    if (flush->rows == flush->strip_rows || row + 1u == flush->end_row)
        flush->status = fxrt_flush_finish(flush);
    return flush->status != FXRT_OK;
}
