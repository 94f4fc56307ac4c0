/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* film.c - fxrt's animations: frame cameras, numbered files, YUV4MPEG2. */
#include "film.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fxrt_path.h"
#include "image_out.h"

int film_is_y4m(const char *path)
{
    size_t n = strlen(path);
    return n >= 4 && strcmp(path + n - 4, ".y4m") == 0;
}

/* The pattern with each %d (a 0 and a width may come between) as `number`,
 * and %% as %, into path[size] (path NULL: nothing written, only counted): the
 * number of %d conversions, or -1 for another conversion or a path that does
 * not fit. */
static int frame_path(const char *pattern, uint32_t number, char *path, size_t size)
{
    size_t n = 0;
    int conversions = 0;
    const char *p;
    for (p = pattern; *p; p++) {
        char digits[16];
        int zero = 0, width = 0, k = 0;
        uint32_t v = number;
        if (*p != '%' || p[1] == '%') {
            if (path && n + 1 >= size)
                return -1;
            if (path)
                path[n] = *p;
            n++;
            p += *p == '%';
            continue;
        }
        p++;
        if (*p == '0')
            zero = 1, p++;
        for (; *p >= '0' && *p <= '9'; p++)
            width = width * 10 + (*p - '0') > 64 ? 64 : width * 10 + (*p - '0');
        if (*p != 'd')
            return -1;
        conversions++;
        do
            digits[k++] = (char)('0' + v % 10);
        while ((v /= 10) != 0);
        for (; width > k; width--, n++) {
            if (path && n + 1 >= size)
                return -1;
            if (path)
                path[n] = zero ? '0' : ' ';
        }
        while (k > 0) {
            if (path && n + 1 >= size)
                return -1;
            k--;
            if (path)
                path[n] = digits[k];
            n++;
        }
    }
    if (path)
        path[n] = '\0';
    return conversions;
}

int film_pattern_ok(const char *pattern) { return frame_path(pattern, 1, NULL, 0) == 1; }

void film_take_frames(fxrt_args *a, const char *value, const char *name)
{
    a->frames = fxrt_args_whole(value, name, 1, 1000000);
}

void film_take_frame(fxrt_args *a, const char *value, const char *name)
{
    a->frame = fxrt_args_whole(value, name, 1, 1000000);
}

void film_take_orbit(fxrt_args *a, const char *value, const char *name)
{
    a->orbit = fxrt_args_real(value, name);
    a->have_orbit = 1;
}

void film_take_chroma(fxrt_args *a, const char *value, const char *name)
{
    a->chroma = fxrt_args_whole(value, name, 420, 444);
    if (a->chroma != 420 && a->chroma != 444)
        fxrt_usage_error("%s is 420 or 444, not '%s'", name, value);
}

void film_check_args(fxrt_args *a)
{
    if (!a->frames) {
        if (a->frame || a->have_orbit || a->chroma || a->keyframes)
            fxrt_usage_error("--frame, --orbit, --keyframes and --chroma are for a film: --frames N");
        return;
    }
    if (a->keyframes && a->have_orbit)
        fxrt_usage_error("--orbit and --keyframes both move the camera: give one of them");
    if (a->frame > a->frames)
        fxrt_usage_error("--frame %ld is not one of the %ld frames of --frames (1 to %ld)", a->frame, a->frames,
                         a->frames);
    if (a->bands || a->row_a >= 0 || a->tree_x >= 0)
        fxrt_usage_error("--frames renders whole frames: not with --bands, --rows or --ray-tree");
    if (!a->have_orbit)
        a->orbit = fx_from_int(360);
    if (a->orbit > fx_from_int(32767) || a->orbit < fx_from_int(-32767))
        fxrt_usage_error("--orbit is at most 32767 degrees either way");
    if (film_is_y4m(a->output)) {
        if (a->format.container != IMAGE_OUT_PPM || a->format.text)
            fxrt_usage_error("--format is for a film's files, not a .y4m film");
        if (!a->chroma)
            a->chroma = 420;
    } else if (a->chroma) {
        fxrt_usage_error("--chroma is for a .y4m film (-o FILE.y4m)");
    } else if (!film_pattern_ok(a->output)) {
        fxrt_usage_error("-o %s: a film's files need a pattern with one %%d for the frame's number "
                         "(e.g. out_%%04d.ppm), or a .y4m file", a->output);
    }
}

int film_open(film *f, const char *program, const char *pattern, uint32_t width, uint32_t height, int chroma)
{
    memset(f, 0, sizeof *f);
    f->program = program;
    f->pattern = pattern;
    f->width = width;
    f->height = height;
    f->chroma = chroma;
    f->y4m = film_is_y4m(pattern);
    if (!f->y4m)
        return 0;
    f->planes = malloc((size_t)width * height * 3u);
    if (!f->planes) {
        fprintf(stderr, "%s: out of memory for a %ux%u frame\n", program, width, height);
        return 1;
    }
    if (output_file_open(&f->stream, program, pattern)) {
        free(f->planes);
        f->planes = NULL;
        return 1;
    }
    /* progressive frames, square pixels, 25 a second; C420jpeg: the chroma
     * samples centred between the luma samples, as averaged below */
    if (fprintf(f->stream.stream, "YUV4MPEG2 W%u H%u F25:1 Ip A1:1 %s\n", width, height,
                chroma == 444 ? "C444" : "C420jpeg") < 0) {
        fprintf(stderr, "%s: cannot write %s: %s\n", program, pattern, strerror(errno));
        return film_close(f, 1);
    }
    return 0;
}

/* BT.601 studio range (Y 16..235, Cb and Cr 16..240) of 8-bit RGB, in integers */
static uint8_t luma(const uint8_t *p) { return (uint8_t)(((66 * p[0] + 129 * p[1] + 25 * p[2] + 128) >> 8) + 16); }
static int blue_difference(const uint8_t *p) { return -38 * p[0] - 74 * p[1] + 112 * p[2]; }
static int red_difference(const uint8_t *p) { return 112 * p[0] - 94 * p[1] - 18 * p[2]; }
/* a sum of n differences (n = 1, 2 or 4 pixels) to a chroma byte */
static uint8_t chroma_byte(int sum, int n) { return (uint8_t)(((sum / n + 128) >> 8) + 128); }

/* One frame into Y, Cb and Cr planes: 4:4:4, or 4:2:0 with each chroma sample
 * the mean of its 2x2 pixels (fewer at an odd edge). */
static size_t planes_of(const film *f, const uint8_t *rgb)
{
    uint32_t w = f->width, h = f->height, x, y;
    uint32_t cw = f->chroma == 444 ? w : (w + 1) / 2, ch = f->chroma == 444 ? h : (h + 1) / 2;
    uint8_t *yp = f->planes, *cb = yp + (size_t)w * h, *cr = cb + (size_t)cw * ch;
    for (y = 0; y < h; y++)
        for (x = 0; x < w; x++)
            yp[(size_t)y * w + x] = luma(rgb + ((size_t)y * w + x) * 3u);
    for (y = 0; y < ch; y++)
        for (x = 0; x < cw; x++) {
            int sum_b = 0, sum_r = 0, n = 0;
            uint32_t step = f->chroma == 444 ? 1 : 2, dx, dy;
            for (dy = 0; dy < step && y * step + dy < h; dy++)
                for (dx = 0; dx < step && x * step + dx < w; dx++) {
                    const uint8_t *p = rgb + ((size_t)(y * step + dy) * w + x * step + dx) * 3u;
                    sum_b += blue_difference(p);
                    sum_r += red_difference(p);
                    n++;
                }
            cb[(size_t)y * cw + x] = chroma_byte(sum_b, n);
            cr[(size_t)y * cw + x] = chroma_byte(sum_r, n);
        }
    return (size_t)w * h + 2u * cw * ch;
}

int film_frame(film *f, uint32_t number, const uint8_t *rgb, film_save save, void *context)
{
    if (f->y4m) {
        size_t n = planes_of(f, rgb);
        if (fputs("FRAME\n", f->stream.stream) < 0 || fwrite(f->planes, 1, n, f->stream.stream) != n) {
            fprintf(stderr, "%s: cannot write %s: %s\n", f->program, f->pattern, strerror(errno));
            return 1;
        }
        return 0;
    } else {
        char path[4096];
        if (frame_path(f->pattern, number, path, sizeof path) < 0) {
            fprintf(stderr, "%s: the file name of frame %u is too long\n", f->program, number);
            return 1;
        }
        return save(path, rgb, f->width, f->height, context);
    }
}

int film_close(film *f, int failed)
{
    int result = failed;
    if (f->y4m && f->planes) {
        result = output_file_close(&f->stream, f->program, failed);
        free(f->planes);
        f->planes = NULL;
    }
    return result;
}
