/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* ppm.c - PPM through a byte sink, with no stdio. */
#include "fxrt_ppm.h"

/* decimal digits of v at out; returns how many */
static size_t put_decimal(uint8_t *out, uint32_t v)
{
    uint8_t digits[10];
    size_t n = 0, i;
    do {
        digits[n++] = (uint8_t)('0' + v % 10u);
        v /= 10u;
    } while (v);
    for (i = 0; i < n; i++)
        out[i] = digits[n - 1 - i];
    return n;
}

fxrt_status fxrt_ppm_begin(fxrt_ppm *ppm, fxrt_byte_sink sink, void *context, uint32_t width,
                           uint32_t height, int text)
{
    uint8_t header[32]; /* "P6\n" + 10 digits + ' ' + 10 digits + "\n255\n": 29 bytes at most */
    size_t n = 0;
    if (!ppm || !sink || width == 0 || height == 0)
        return FXRT_ERR_ARGUMENT;
    ppm->sink = sink;
    ppm->context = context;
    ppm->width = width;
    ppm->height = height;
    ppm->rows = 0;
    ppm->text = (uint8_t)(text != 0);
    header[n++] = 'P';
    header[n++] = text ? '3' : '6';
    header[n++] = '\n';
    n += put_decimal(header + n, width);
    header[n++] = ' ';
    n += put_decimal(header + n, height);
    header[n++] = '\n';
    header[n++] = '2';
    header[n++] = '5';
    header[n++] = '5';
    header[n++] = '\n';
    return sink(context, header, n) == 0 ? FXRT_OK : FXRT_ERR_OUTPUT;
}

/* The row's bytes through the sink: 0 when they were all written. */
static int put_row(const fxrt_ppm *ppm, const uint8_t *rgb, uint32_t width)
{
    uint8_t line[72]; /* P3 lines stay within the format's 70 characters */
    size_t n = 0, i;
    if (!ppm->text)
        return ppm->sink(ppm->context, rgb, 3u * (size_t)width);
    for (i = 0; i < 3u * (size_t)width; i++) {
        if (n + 4 > 70) { /* a value takes at most 4 bytes, "255 ": n stays within 70 */
            line[n - 1] = '\n'; /* the last separator ends the line */
            if (ppm->sink(ppm->context, line, n) != 0)
                return 1;
            n = 0;
        }
        n += put_decimal(line + n, rgb[i]);
        line[n++] = ' ';
    }
    line[n - 1] = '\n';
    return ppm->sink(ppm->context, line, n);
}

int fxrt_ppm_row(void *writer, uint32_t row, const uint8_t *rgb, uint32_t width)
{
    fxrt_ppm *ppm = (fxrt_ppm *)writer;
    /* a row out of turn would land in another row's place, a row beyond the
     * height after the image's end; width 0 (a writer not set up by
     * fxrt_ppm_begin) would end an empty line at line[-1] */
    if (row != ppm->rows || row >= ppm->height || width != ppm->width || width == 0)
        return 1;
    if (put_row(ppm, rgb, width) != 0)
        return 1;
    ppm->rows++;
    return 0;
}
