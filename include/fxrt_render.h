/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* fxrt_render.h - rendering an image a row at a time.
 *
 * fxrt_render traces every pixel of the rows asked for and hands each finished
 * row of RGB888 bytes to a callback with a context pointer: the library never
 * holds a frame buffer.  It needs a small workspace of the caller's (a row of
 * bytes, the shadow cache, and two rows of corner colours for corner sampling),
 * of any alignment, sized by fxrt_render_workspace_size, or for a static array
 * FXRT_RENDER_WORKSPACE(width), enough for every sampling mode the build has.
 */
#ifndef FXRT_RENDER_H
#define FXRT_RENDER_H

#include "fxrt_camera.h"
#include "fxrt_scene.h"
#include "fxrt_trace.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The workspace may have any alignment: the shadow cache and the corners start
 * at the next address that is a multiple of this. */
#define FXRT_RENDER_WORKSPACE_ALIGN 8u

/* 1 when the build has a sampling mode that keeps two rows of corners (corners,
 * adaptive: FXRT_SAMPLING_MASK), else 0. */
#define FXRT_RENDER_CORNER_ROWS                                                                    \
    ((FXRT_SAMPLING_MASK & (FXRT_SAMPLING_BIT_CORNERS | FXRT_SAMPLING_BIT_ADAPTIVE)) != 0)

/* The largest workspace fxrt_render_workspace_size gives for an image `width`
 * pixels wide (a constant expression for a constant width): the corner rows
 * only in a build that has a mode that needs them.  With a 16-bit size_t it
 * holds for widths whose workspace fits size_t only (about 2,400 pixels with
 * the corner rows). */
#define FXRT_RENDER_WORKSPACE(width)                                                               \
    (3u * (size_t)(width) + (FXRT_RENDER_WORKSPACE_ALIGN - 1u) + sizeof(fxrt_shadow_cache) +       \
     (size_t)FXRT_RENDER_CORNER_ROWS * 2u * ((size_t)(width) + 1u) * sizeof(fx_vec3))

enum fxrt_sampling {
    FXRT_SAMPLING_CENTER = 0,  /* one ray through each pixel (at sample_offset) */
    FXRT_SAMPLING_CORNERS = 1, /* the four corners averaged; (W+1) x (H+1) rays, shared */
    FXRT_SAMPLING_GRID = 2,    /* grid x grid stratified rays per pixel */
    FXRT_SAMPLING_ADAPTIVE = 3 /* Whitted: corners, then subdivide where they differ */
};
#define FXRT_SAMPLINGS 4 /* the modes above: 0 to FXRT_SAMPLINGS - 1 */

/* The order in which fxrt_render hands the rows over.  The bytes of every row
 * are the same in either order. */
enum fxrt_row_order {
    FXRT_ORDER_TOP_DOWN = 0,   /* row_begin, row_begin + 1, ... */
    FXRT_ORDER_PROGRESSIVE = 1 /* interlaced in four passes, counted from row_begin
                                * (r = row - row_begin): r = 0, 8, 16, ...; then
                                * 4, 12, ...; then 2, 6, 10, ...; then the odd r:
                                * the whole picture coarse at once, then sharper */
};
#define FXRT_ORDERS 2 /* the orders above: 0 to FXRT_ORDERS - 1 */
/* "top-down", "progressive": the name of an enum fxrt_row_order; "unknown" for
 * a value beyond it. */
const char *fxrt_row_order_name(uint8_t order);
/* The order of that name in *order: FXRT_OK; FXRT_ERR_SYNTAX for a name of none
 * (*order untouched), FXRT_ERR_ARGUMENT for a null pointer. */
fxrt_status fxrt_row_order_from_name(const char *name, uint8_t *order);

/* "center", "corners", "grid", "adaptive": the name of an enum fxrt_sampling
 * (the grid's size is not part of it); "unknown" for a value beyond it. */
const char *fxrt_sampling_name(uint8_t sampling);
/* The mode of that name in *sampling: FXRT_OK; FXRT_ERR_SYNTAX for a name of
 * none (*sampling untouched), FXRT_ERR_ARGUMENT for a null pointer. */
fxrt_status fxrt_sampling_from_name(const char *name, uint8_t *sampling);

typedef struct fxrt_render_options {
    uint32_t width, height;
    uint32_t row_begin, row_end; /* render rows [row_begin, row_end); row_end 0: all */
    fxrt_trace_options trace;
    uint8_t sampling;        /* enum fxrt_sampling */
    uint8_t grid;            /* rays per side for FXRT_SAMPLING_GRID, 1..16 */
    uint8_t adaptive_levels; /* deepest subdivision for FXRT_SAMPLING_ADAPTIVE, 0..4
                              * (FXRT_ADAPTIVE_MAX_LEVELS; 0: the corners only) */
    uint8_t srgb;            /* 1: encode output with the sRGB curve; 0: linear */
    fx_real adaptive_threshold; /* corner difference that triggers subdivision */
    fx_real sample_offset;   /* where the centre ray crosses its pixel, 0 to 1 from its
                              * top-left corner along both sides; 0.5: centre */
    uint8_t order;           /* enum fxrt_row_order */
} fxrt_render_options;

/* The deepest adaptive subdivision: the sampler's stack holds 3 x levels + 1
 * squares. */
#define FXRT_ADAPTIVE_MAX_LEVELS 4

/* Defaults: 160x120, all rows, depth 5, cut-off below what 8-bit output shows
 * (not the SPD's tree), centre sampling, linear output, top to bottom. */
void fxrt_render_defaults(fxrt_render_options *options);

/* Receives row `row` of the image: width RGB triples.  Returns 0 to go on,
 * anything else to stop the render (fxrt_render then returns FXRT_ERR_OUTPUT).
 * In progressive order the rows come out of order; fxrt_render_row_span says
 * how many display rows, from this one down, the row may stand for until the
 * rows between arrive. */
typedef int (*fxrt_row_sink)(void *context, uint32_t row, const uint8_t *rgb, uint32_t width);

/* Where finished rows go. */
typedef struct fxrt_row_output {
    fxrt_row_sink sink;
    void *context;
} fxrt_row_output;

/* Bytes of workspace fxrt_render needs for these options; 0 for a width it
 * refuses (0 or above FXRT_MAX_IMAGE_SIZE, or, where size_t has 16 bits, a
 * width whose workspace it cannot count). */
size_t fxrt_render_workspace_size(const fxrt_render_options *options);

/* The rows of the image a row handed over in the options' order may fill on a
 * display, from `row` down, before the next pass brings the rows below it: 1 in
 * top-down order; in progressive order 8 in the first pass, then 4, 2 and 1,
 * cut at the end of the rows asked for.  0 for a row outside them or bad
 * options (as fxrt_render refuses them). */
uint32_t fxrt_render_row_span(const fxrt_render_options *options, uint32_t row);

/* Renders the rows asked for, in the options' order.  FXRT_ERR_ARGUMENT for bad
 * options (image sides 1..FXRT_MAX_IMAGE_SIZE, depth 1..FXRT_MAX_DEPTH, a sampling
 * mode of enum fxrt_sampling, grid 1..16, adaptive_levels
 * 0..FXRT_ADAPTIVE_MAX_LEVELS, sample_offset 0..1, an order of enum
 * fxrt_row_order, rows within the image);
 * FXRT_ERR_FEATURE for a sampling mode the build leaves out (FXRT_SAMPLING_MASK in
 * fxrt_options.h; fxrt_render_workspace_size sizes it all the same);
 * FXRT_ERR_CAPACITY when workspace_size is below fxrt_render_workspace_size
 * (the workspace is its only array: nothing is written then);
 * FXRT_ERR_OUTPUT when the sink asked to stop. */
fxrt_status fxrt_render(const fxrt_scene *scene, const fxrt_render_options *options,
                        void *workspace, size_t workspace_size, const fxrt_row_output *output,
                        fxrt_stats *stats);

/* The colour of pixel (x, y) as fxrt_render computes it for these options (the
 * same rays in the same sampling mode, the same bytes once encoded), with every
 * ray of every eye ray of the pixel recorded in `tree`, eye ray k of the pixel
 * with sample = k (in the order the sampler takes them: for corner and adaptive
 * sampling the four corners first).  FXRT_ERR_ARGUMENT for bad options or a
 * pixel outside the image, FXRT_ERR_FEATURE for a sampling mode left out (as
 * fxrt_render); FXRT_ERR_CAPACITY when the tree had
 * more records than room (the colour is right all the same). */
fxrt_status fxrt_trace_pixel(const fxrt_scene *scene, const fxrt_render_options *options, uint32_t x,
                             uint32_t y, fxrt_ray_tree *tree, fx_vec3 *color);

/* A linear colour to RGB888: clamped to [0, 1], sRGB-encoded if asked, rounded. */
void fxrt_encode_rgb(fx_vec3 color, int srgb, uint8_t rgb[3]);

#ifdef __cplusplus
}
#endif

#endif /* FXRT_RENDER_H */
