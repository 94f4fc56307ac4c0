/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* ray_tree_out.h - a recorded ray tree (fxrt_ray_tree.h) as text, as an SVG
 * drawing over the rendered image, and as an OBJ polyline file (desktop only:
 * stdio, floating point for the drawing). */
#ifndef RAY_TREE_OUT_H
#define RAY_TREE_OUT_H

#include <stdio.h>

#include "fxrt_render.h"

/* The pixel, its colour and every record as an indented tree with aligned
 * columns, one ray a line. */
void ray_tree_print(FILE *out, const fxrt_ray_tree *tree, uint32_t x, uint32_t y, fx_vec3 color,
                    const char *sampling);

/* The image of `rows` rows from row `first`, width x height in all, and over it
 * every ray of the tree projected by the camera of `view`, coloured by kind,
 * misses drawn out of the image, pixel (x, y) marked.  0, or 1 with a message. */
typedef struct ray_tree_picture {
    const fxrt_view *view;
    const uint8_t *pixels; /* RGB888, rows x width */
    uint32_t width, height, first, rows;
    uint32_t x, y;
} ray_tree_picture;
int ray_tree_svg(const char *program, const char *path, const fxrt_ray_tree *tree, const ray_tree_picture *p);

/* Every ray as a two-point line of an OBJ file (misses as far as `reach`),
 * grouped by kind.  0, or 1 with a message. */
int ray_tree_obj(const char *program, const char *path, const fxrt_ray_tree *tree, double reach);

#endif
