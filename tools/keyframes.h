/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* keyframes.h - fxrt --keyframes FILE: a film's camera path as a text file,
 * one keyframe a line,
 *
 *     FRAME  FROM_X FROM_Y FROM_Z  AT_X AT_Y AT_Z  FOV
 *
 * FRAME the film's frame number (1 to 1000000, strictly ascending), the eye,
 * the target and the field of view in degrees; '#' starts a comment that runs
 * to the end of the line; blank lines are skipped.  The camera between two
 * keyframes is linear (fxrt_camera_keyframes). */
#ifndef KEYFRAMES_H
#define KEYFRAMES_H

#include <stdint.h>

#include "fxrt_path.h"

#define KEYFRAMES_MAX 1024 /* keyframes a file may hold */

/* Reads the file into a malloc'ed array *keys of *count keyframes: 0, or 1 with
 * a message naming the file, line and column. */
int keyframes_read(const char *program, const char *path, fxrt_keyframe **keys, uint32_t *count);

#endif
