/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* film.h - fxrt's animations (--frames N): each frame's camera from an orbit
 * (fxrt_path.h), and the frames written as numbered PPM files (an -o pattern
 * with one %d, e.g. out_%04d.ppm, the number from 1 to N) or as one
 * YUV4MPEG2 stream (-o film.y4m: 4:2:0 or 4:4:4, BT.601 studio range, 25
 * frames a second), which video tools read as it is.  A frame's bytes depend
 * on its number alone: --frame K renders frame K only, for a job runner. */
#ifndef FILM_H
#define FILM_H

#include <stdint.h>

#include "fxrt_args.h"
#include "fxrt_scene.h"
#include "output_file.h"

typedef struct film {
    const char *program, *pattern; /* -o: a pattern with one %d, or a .y4m file */
    int y4m, chroma;               /* chroma 420 or 444 */
    uint32_t width, height;
    output_file stream; /* the .y4m file, open from film_open to film_close */
    uint8_t *planes;    /* a frame's Y, Cb and Cr */
} film;

/* --frames, --frame, --orbit and --chroma into the arguments (usage errors
 * for values out of range). */
void film_take_frames(fxrt_args *a, const char *value, const char *name);
void film_take_frame(fxrt_args *a, const char *value, const char *name);
void film_take_orbit(fxrt_args *a, const char *value, const char *name);
void film_take_chroma(fxrt_args *a, const char *value, const char *name);
/* The film options' checks against each other and the output (a usage error
 * when they do not fit); the orbit's default, 360 degrees. */
void film_check_args(fxrt_args *a);
/* Whether `path` names a YUV4MPEG2 stream (it ends in .y4m). */
int film_is_y4m(const char *path);
/* Whether `pattern` holds exactly one conversion %d (with an optional 0 and
 * width, e.g. %04d) and otherwise only %% . */
int film_pattern_ok(const char *pattern);

/* 0 and the film ready, or 1 with a message. */
int film_open(film *f, const char *program, const char *pattern, uint32_t width, uint32_t height, int chroma);
/* How a frame goes to its own file: save(path, pixels, width, height), 0 or 1
 * with a message. */
typedef int (*film_save)(const char *path, const uint8_t *rgb, uint32_t width, uint32_t height, void *context);
/* Frame `number` (1-based) of width x height RGB888 pixels: into the stream, or
 * through save into the pattern's file for that number.  0, or 1 with a
 * message. */
int film_frame(film *f, uint32_t number, const uint8_t *rgb, film_save save, void *context);
/* Ends the film (renames the stream into place unless `failed`): 0 when it is
 * complete. */
int film_close(film *f, int failed);

#endif
