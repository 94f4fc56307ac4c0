/* fxrt_render.h - cameras, the ray tree, and rendering an image a row at a time.
 *
 * fxrt_render traces every pixel of the rows asked for and hands each finished
 * row of RGB888 bytes to a callback with a context pointer: the library never
 * holds a frame buffer.  It needs a small workspace of the caller's (a row of
 * bytes, the shadow cache, and two rows of corner colours for corner sampling),
 * of any alignment, sized by fxrt_render_workspace_size, or for a static array
 * FXRT_RENDER_WORKSPACE(width), enough for every sampling mode.
 */
#ifndef FXRT_RENDER_H
#define FXRT_RENDER_H

#include "fxrt_intersect.h"
#include "fxrt_ray_tree.h"
#include "fxrt_scene.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The distance a secondary ray starts off its surface, along the normal.  The
 * geometry tests bound the distance of a fixed-point hit point from the true
 * surface (a few ulps, in every direction of approach); this is a safe multiple
 * of that bound, and the same in every number type so their images compare. */
#define FXRT_SURFACE_OFFSET FX_CONST(16.0 / 65536.0)

/* Room for pending rays in fxrt_trace's explicit stack: one more than it can
 * hold at most (the bound is proved in trace.c), FXRT_MAX_DEPTH without
 * dispersion, FXRT_BANDS - 1 more with it. */
#if FXRT_DISPERSION
#define FXRT_TRACE_STACK (FXRT_MAX_DEPTH + FXRT_BANDS)
#else
#define FXRT_TRACE_STACK (FXRT_MAX_DEPTH + 1)
#endif

typedef struct fxrt_stats {
    uint64_t primary_rays, primary_hits;
    uint64_t shadow_rays, shadow_hits; /* hits: feelers stopped by an occluder */
    uint64_t reflected_rays, refracted_rays, secondary_hits;
    uint64_t tests[5]; /* intersection tests, per enum fxrt_kind */
    uint64_t box_tests, node_visits; /* of the BVH (fxrt_counts) */
    uint32_t deepest_stack; /* the most rays the trace stack held at once (at most
                             * FXRT_TRACE_STACK) */
} fxrt_stats;

typedef struct fxrt_trace_options {
    uint32_t depth;     /* the deepest level of the tree, the eye ray being 1 */
    fx_real min_weight; /* rays that would carry less are not traced; 0: all that
                         * carry any light */
    uint32_t seed;      /* the eye ray's random numbers (area lights, gloss): any
                         * value; fxrt_render sets it for each eye ray from its pixel
                         * and sample (fxrt_random.h) */
    uint8_t spd;        /* 0: a ray is traced when it carries light (min_weight).
                         * 1: the tree of the SPD's test procedure, whose rays its
                         * statistics count: below the depth limit, every hit on a
                         * reflective or transmitting surface spawns a mirror ray,
                         * also on total internal reflection, and on a transmitting
                         * one a refracted ray unless the light is totally
                         * reflected, whatever their weights (min_weight is not
                         * looked at).  With min_weight 0 the colour is the same,
                         * as the rays added carry nothing (in the float and double
                         * builds up to rounding: the bands of a dispersive split
                         * may be added in another order). */
} fxrt_trace_options;

/* The shadow cache (fxrt_scene_blocked) the tracer keeps from one eye ray to the
 * next: the last occluder of each of the first FXRT_SHADOW_CACHE_LIGHTS lights at
 * each of the first FXRT_SHADOW_CACHE_LEVELS levels of the ray tree (a mirror's
 * feelers start elsewhere than the eye ray's).  Fixed sizes, not options, so
 * that library and program agree on the type.  Lights and levels beyond them
 * are traced without a cache entry (tested in full each time), which is why
 * they need none.  It changes no result, only the time: zero it (all
 * FXRT_NO_OCCLUDER) before the first ray. */
#define FXRT_SHADOW_CACHE_LIGHTS 8
#define FXRT_SHADOW_CACHE_LEVELS 4
typedef struct fxrt_shadow_cache {
    fxrt_occluder last[FXRT_SHADOW_CACHE_LEVELS][FXRT_SHADOW_CACHE_LIGHTS];
} fxrt_shadow_cache;

/* The largest image side fxrt_view_setup and fxrt_render take, and the one
 * limit of the whole project: an NFF `resolution` beyond it is a range error,
 * `fxrt --size` beyond it a usage error.  16384, so that the desktop program's
 * whole image at that size, 16384 x 16384 RGB pixels (768 MiB), fits a 32-bit
 * address space (32767 a side would be 3 GiB, asked for by a 70-byte file);
 * pixel coordinates up to it (corners included) are fx_real in Q16.16, and a
 * workspace for it fits a 32-bit size_t. */
#define FXRT_MAX_IMAGE_SIZE 16384u

/* The largest workspace fxrt_render_workspace_size gives for an image `width`
 * pixels wide (a constant expression for a constant width). */
#define FXRT_RENDER_WORKSPACE(width)                                                               \
    (3u * (size_t)(width) + (FXRT__WORKSPACE_ALIGN - 1u) + sizeof(fxrt_shadow_cache) +             \
     2u * ((size_t)(width) + 1u) * sizeof(fx_vec3))
#define FXRT__WORKSPACE_ALIGN 8u /* the address the cache and corners start at is a multiple */

/* The colour seen along an eye ray: the whole Whitted ray tree, traced as a loop
 * over an explicit stack of pending rays.  cache, stats and tree may be NULL;
 * with a tree, every ray of it is recorded there (fxrt_ray_record).  The stack
 * has room for FXRT_MAX_DEPTH levels: a deeper options->depth is traced as
 * FXRT_MAX_DEPTH (fxrt_render refuses it), and depth 0 as 1, the eye ray. */
fx_vec3 fxrt_trace(const fxrt_scene *scene, const fxrt_ray *eye, const fxrt_trace_options *options,
                   fxrt_shadow_cache *cache, fxrt_stats *stats, fxrt_ray_tree *tree);

/* ---- cameras ---- */

typedef struct fxrt_view {
    fx_vec3 from, forward, right, up; /* an orthonormal frame */
    fx_real scale;   /* per kind: image-plane units or radians per pixel */
    fx_real pixel;   /* the pin-hole's and cylinder's pixel in the units of scale: 1,
                      * or 2^-k for a narrow view of a wide image, whose distance
                      * of the image plane in pixels the number type cannot hold */
    fx_real center_x, center_y; /* the image centre, in pixels */
    fx_real hither;
    fx_real lens_radius, focus; /* the thin lens (pin-hole only; radius 0: none) */
    uint8_t kind;
} fxrt_view;

/* The camera's frame for an image of width x height pixels.  FXRT_ERR_ARGUMENT
 * when from == at, the up vector is parallel to the view, the size is 0 or above
 * FXRT_MAX_IMAGE_SIZE, the field of view is outside its kind's range, or a
 * pin-hole's or cylinder's view is too narrow for the image's width to be
 * resolved (below about 0.001 degrees at 16384 pixels). */
fxrt_status fxrt_view_setup(const fxrt_camera *camera, uint32_t width, uint32_t height,
                            fxrt_view *view);
/* The eye ray through the image point (x, y), in pixels from the top-left corner.
 * Returns 0 for points outside the image circle of the fish-eye and dome. */
int fxrt_view_ray(const fxrt_view *view, fx_real x, fx_real y, fxrt_ray *ray);
/* The same through the point of the thin lens that (u, v) in [0, 1)^2 picks
 * (radius R sqrt(u), angle 2 pi v; fxrt_render draws them from the eye ray's
 * seed): from there toward where the pin-hole ray meets the plane of focus.
 * Without a lens, fxrt_view_ray. */
int fxrt_view_lens_ray(const fxrt_view *view, fx_real x, fx_real y, fx_real u, fx_real v, fxrt_ray *ray);

/* ---- rendering ---- */

enum fxrt_sampling {
    FXRT_SAMPLING_CENTER = 0,  /* one ray through each pixel (at sample_offset) */
    FXRT_SAMPLING_CORNERS = 1, /* the four corners averaged; (W+1) x (H+1) rays, shared */
    FXRT_SAMPLING_GRID = 2,    /* grid x grid stratified rays per pixel */
    FXRT_SAMPLING_ADAPTIVE = 3 /* Whitted: corners, then subdivide where they differ */
};
#define FXRT_SAMPLINGS 4 /* the modes above: 0 to FXRT_SAMPLINGS - 1 */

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
} fxrt_render_options;

/* The deepest adaptive subdivision: the sampler's stack holds 3 x levels + 1
 * squares. */
#define FXRT_ADAPTIVE_MAX_LEVELS 4

/* Defaults: 160x120, all rows, depth 5, cut-off below what 8-bit output shows
 * (not the SPD's tree), centre sampling, linear output. */
void fxrt_render_defaults(fxrt_render_options *options);

/* Receives row `row` of the image: width RGB triples.  Returns 0 to go on,
 * anything else to stop the render (fxrt_render then returns FXRT_ERR_OUTPUT). */
typedef int (*fxrt_row_sink)(void *context, uint32_t row, const uint8_t *rgb, uint32_t width);

/* Where finished rows go. */
typedef struct fxrt_row_output {
    fxrt_row_sink sink;
    void *context;
} fxrt_row_output;

/* Bytes of workspace fxrt_render needs for these options; 0 for a width it
 * refuses (0 or above FXRT_MAX_IMAGE_SIZE). */
size_t fxrt_render_workspace_size(const fxrt_render_options *options);

/* Renders the rows asked for, top to bottom.  FXRT_ERR_ARGUMENT for bad options
 * (image sides 1..FXRT_MAX_IMAGE_SIZE, depth 1..FXRT_MAX_DEPTH, a sampling mode
 * of enum fxrt_sampling, grid 1..16, adaptive_levels 0..FXRT_ADAPTIVE_MAX_LEVELS,
 * sample_offset 0..1, rows within the image);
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
 * pixel outside the image (as fxrt_render); FXRT_ERR_CAPACITY when the tree had
 * more records than room (the colour is right all the same). */
fxrt_status fxrt_trace_pixel(const fxrt_scene *scene, const fxrt_render_options *options, uint32_t x,
                             uint32_t y, fxrt_ray_tree *tree, fx_vec3 *color);

/* A linear colour to RGB888: clamped to [0, 1], sRGB-encoded if asked, rounded. */
void fxrt_encode_rgb(fx_vec3 color, int srgb, uint8_t rgb[3]);

#ifdef __cplusplus
}
#endif

#endif /* FXRT_RENDER_H */
