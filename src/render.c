/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* render.c - the pixel loop: sampling, a row at a time, to RGB888. */
#include "fxrt_render.h"
#include "fx_internal.h"
#include "random.h"

void fxrt_render_defaults(fxrt_render_options *o)
{
    o->width = 160;
    o->height = 120;
    o->row_begin = 0;
    o->row_end = 0;
    o->trace.depth = FXRT_MAX_DEPTH;
    o->trace.min_weight = FX_CONST(0.5 / 255.0); /* below half an 8-bit step */
    o->trace.seed = 0;
    o->trace.spd = 0;
    o->sampling = FXRT_SAMPLING_CENTER;
    o->grid = 2;
    o->adaptive_levels = 2;
    o->srgb = 0;
    o->adaptive_threshold = FX_CONST(0.1);
    o->sample_offset = FX_HALF;
    o->order = FXRT_ORDER_TOP_DOWN;
}

static fx_real encode_channel(fx_real v, int srgb)
{
    v = fx_clamp(v, 0, FX_ONE);
    if (srgb) /* IEC 61966-2-1 */
        v = v <= FX_CONST(0.0031308) ? fx_mul(v, FX_CONST(12.92))
                                     : fx_sub(fx_mul(FX_CONST(1.055), fx_pow(v, FX_CONST(1.0 / 2.4))),
                                              FX_CONST(0.055));
    return fx_mul(v, fx_from_int(255));
}

void fxrt_encode_rgb(fx_vec3 color, int srgb, uint8_t rgb[3])
{
    rgb[0] = (uint8_t)fx_round_int(encode_channel(color.x, srgb));
    rgb[1] = (uint8_t)fx_round_int(encode_channel(color.y, srgb));
    rgb[2] = (uint8_t)fx_round_int(encode_channel(color.z, srgb));
}

/* The workspace: a row of bytes, then, aligned for any of the types below by the
 * address (a caller's byte array need not be), the shadow cache and (corner
 * sampling) two rows of corners.  fxrt_render_workspace_size adds up exactly
 * these: 3 x width bytes, at most ALIGN - 1 of padding, the cache, and
 * 2 x (width + 1) corners (corner_row writes x = 0..width). */
FXRT__STATIC_ASSERT(sizeof(fxrt_shadow_cache) % FXRT_RENDER_WORKSPACE_ALIGN == 0, cache_keeps_the_alignment);

/* At FXRT_MAX_IMAGE_SIZE the largest workspace (double build: 24-byte vectors)
 * is about 0.84 MB, so the sizes below cannot wrap in 32 bits.  A 16-bit size_t
 * (AVR) holds the workspace of narrower images only (about 2,400 pixels with
 * the corner rows): there fxrt_render_workspace_size adds up in 32 bits and
 * gives 0 for a workspace beyond SIZE_MAX, which fxrt_render refuses. */
#if SIZE_MAX >= UINT32_MAX
FXRT__STATIC_ASSERT(FXRT_RENDER_WORKSPACE(FXRT_MAX_IMAGE_SIZE) < 0x7FFFFFFFu, workspace_size_fits_32_bits);
#endif

/* Whether these options sample the corners of pixels (corner and adaptive
 * sampling), which the rows of corners serve; 0 for a mode the build leaves out
 * (FXRT_SAMPLING_MASK), so that its code goes. */
#define USES_CORNERS(o)                                                                            \
    ((FXRT_HAS_SAMPLING(FXRT_SAMPLING_CORNERS) && (o)->sampling == FXRT_SAMPLING_CORNERS) ||       \
     (FXRT_HAS_SAMPLING(FXRT_SAMPLING_ADAPTIVE) && (o)->sampling == FXRT_SAMPLING_ADAPTIVE))
/* Whether a pixel of corners is their mean (else adaptive sampling's). */
#define CORNERS_ONLY(o) (!FXRT_HAS_SAMPLING(FXRT_SAMPLING_ADAPTIVE) || (o)->sampling == FXRT_SAMPLING_CORNERS)

size_t fxrt_render_workspace_size(const fxrt_render_options *o)
{
    uint32_t size; /* below 2^31 (above), whatever the width of size_t */
    if (o->width == 0 || o->width > FXRT_MAX_IMAGE_SIZE)
        return 0; /* fxrt_render refuses it; and 3 x width could wrap a 32-bit size_t */
    size = 3u * o->width + (FXRT_RENDER_WORKSPACE_ALIGN - 1u) + (uint32_t)sizeof(fxrt_shadow_cache);
    if (USES_CORNERS(o))
        size += 2u * (o->width + 1u) * (uint32_t)sizeof(fx_vec3);
#if SIZE_MAX < UINT32_MAX
    if (size > SIZE_MAX)
        return 0; /* fxrt_render refuses it */
#endif
    return (size_t)size;
}

typedef struct render_state {
    const fxrt_scene *scene;
    const fxrt_render_options *options;
    fxrt_view view;
    fxrt_shadow_cache *cache;
    fxrt_stats *stats;
    fxrt_ray_tree *tree; /* fxrt_trace_pixel's, or NULL */
} render_state;

/* Whether anything reads an eye ray's seed: gloss, area lights and the lens; a
 * build without all three draws no random number, and mixes no seed. */
#define SEEDS (FXRT_GLOSS || FXRT_AREA_LIGHTS || FXRT_LENS)

/* The colour seen through the image point (x, y), in pixels, by the eye ray
 * whose random numbers are those of `seed`. */
static fx_vec3 sample(const render_state *s, fx_real x, fx_real y, uint32_t seed)
{
    fxrt_ray ray;
    fxrt_trace_options trace;
    const fxrt_trace_options *options = &s->options->trace;
    int seen;
    if (SEEDS) { /* the options with this ray's seed */
        trace = *options;
        trace.seed = seed;
        options = &trace;
    }
    if (FXRT_LENS && s->view.lens_radius > 0) {
        uint32_t lens = fxrt__random(seed, FXRT__RANDOM_LENS);
        seen = fxrt_view_lens_ray(&s->view, x, y, fxrt__unit(lens), fxrt__unit(lens >> 16), &ray);
    } else {
        seen = fxrt_view_ray(&s->view, x, y, &ray);
    }
    if (!seen)
        return fx_vec3_make(0, 0, 0); /* outside the fish-eye's circle */
    return fxrt_trace(s->scene, &ray, options, s->cache, s->stats, s->tree);
}

/* The seed of the eye ray through a point of an image grid of 1/16 pixel (where
 * the corners and adaptive samples lie) in pixel (x, y): sample 0 at the pixel's
 * corner (x, y), shared with its neighbours by corner sampling, 1 + the point's
 * place among the 17 x 17 of the square otherwise. */
static uint32_t grid_point_seed(fx_real x, fx_real y, fx_real px, fx_real py)
{
    int32_t ix = fx_floor_int(x), iy = fx_floor_int(y);
    int32_t sx = fx_round_int(fx_mul_int(fx_sub(px, x), 16));
    int32_t sy = fx_round_int(fx_mul_int(fx_sub(py, y), 16));
    return fxrt_sample_seed((uint32_t)ix, (uint32_t)iy, (uint32_t)(1 + sx + 17 * sy));
}

/* the seed of eye ray `j` of pixel (x, y) */
#define SAMPLE_SEED(x, y, j) (SEEDS ? fxrt_sample_seed(x, y, j) : 0u)
#define CORNER_SEED(x, y) SAMPLE_SEED(x, y, 0)

/* The mean of four colours.  A macro: as a function it takes twelve numbers,
 * more than fit in argument registers, and its callers' frames become dynamic. */
#define AVERAGE4(a, b, c, d) \
    fx_vec3_scale(fx_vec3_add(fx_vec3_add(a, b), fx_vec3_add(c, d)), FX_CONST(0.25))

static fx_real difference(fx_vec3 a, fx_vec3 b)
{
    return fx_max(fx_abs(fx_sub(a.x, b.x)), fx_max(fx_abs(fx_sub(a.y, b.y)), fx_abs(fx_sub(a.z, b.z))));
}

/* Whitted's adaptive supersampling of the square (x, y, size) with its corner
 * colours: where the corners differ by more than the threshold, split it in four
 * and do the same to each, down to `levels` splits; the pixel is the area-weighted
 * mean.  An explicit stack instead of recursion, depth first: splitting a square
 * of level l < levels leaves at most 3 pending squares of each level 1..l and
 * pushes 4 of level l + 1, so it never holds more than 3 levels + 1.  levels is
 * clamped here (fxrt_render also refuses more), which is what bounds the stack. */
#define ADAPTIVE_MAX_LEVELS FXRT_ADAPTIVE_MAX_LEVELS
static fx_vec3 adaptive_pixel(const render_state *s, fx_real x, fx_real y, const fx_vec3 corner[4])
{
    struct square {
        fx_real x, y, size;
        fx_vec3 c[4]; /* top-left, top-right, bottom-left, bottom-right */
        uint8_t level;
    } stack[3 * ADAPTIVE_MAX_LEVELS + 1];
    unsigned n = 1, levels = s->options->adaptive_levels;
    fx_vec3 total = fx_vec3_make(0, 0, 0);
    if (levels > ADAPTIVE_MAX_LEVELS)
        levels = ADAPTIVE_MAX_LEVELS;
    stack[0].x = x;
    stack[0].y = y;
    stack[0].size = FX_ONE;
    stack[0].level = 0;
    stack[0].c[0] = corner[0];
    stack[0].c[1] = corner[1];
    stack[0].c[2] = corner[2];
    stack[0].c[3] = corner[3];
    while (n > 0) {
        struct square q = stack[--n];
        fx_vec3 mean = AVERAGE4(q.c[0], q.c[1], q.c[2], q.c[3]);
        fx_real spread = fx_max(fx_max(difference(q.c[0], mean), difference(q.c[1], mean)),
                                fx_max(difference(q.c[2], mean), difference(q.c[3], mean)));
        if (q.level >= levels || spread <= s->options->adaptive_threshold) {
            fx_real area = fx_mul(q.size, q.size);
            total = fx_vec3_add(total, fx_vec3_scale(mean, area));
            continue;
        }
        {
            fx_real h = fx_mul(q.size, FX_HALF);
            fx_real cx = fx_add(q.x, h), cy = fx_add(q.y, h);
            fx_real ex = fx_add(q.x, q.size), ey = fx_add(q.y, q.size);
            fx_vec3 top = sample(s, cx, q.y, grid_point_seed(x, y, cx, q.y));
            fx_vec3 left = sample(s, q.x, cy, grid_point_seed(x, y, q.x, cy));
            fx_vec3 mid = sample(s, cx, cy, grid_point_seed(x, y, cx, cy));
            fx_vec3 right = sample(s, ex, cy, grid_point_seed(x, y, ex, cy));
            fx_vec3 bottom = sample(s, cx, ey, grid_point_seed(x, y, cx, ey));
            const fx_vec3 quads[4][4] = {{q.c[0], top, left, mid},
                                         {top, q.c[1], mid, right},
                                         {left, mid, q.c[2], bottom},
                                         {mid, right, bottom, q.c[3]}};
            int i, k;
            for (i = 0; i < 4; i++) {
                struct square *c = &stack[n++];
                c->x = (i & 1) ? fx_add(q.x, h) : q.x;
                c->y = (i & 2) ? fx_add(q.y, h) : q.y;
                c->size = h;
                c->level = (uint8_t)(q.level + 1);
                for (k = 0; k < 4; k++)
                    c->c[k] = quads[i][k];
            }
        }
    }
    return total;
}

/* A pixel of centre or grid sampling, whose rays are its own.  (Inline: in
 * fxrt_render's loop a call per pixel would cost as much as a ray's setup.) */
FX_INLINE fx_vec3 own_rays_pixel(const render_state *s, uint32_t x, uint32_t y)
{
    fx_vec3 c;
    if (FXRT_HAS_SAMPLING(FXRT_SAMPLING_GRID) && s->options->sampling == FXRT_SAMPLING_GRID &&
        s->options->grid > 1) {
        /* grid x grid rays at the centres of equal sub-squares */
        uint32_t i, j, g = s->options->grid;
        fx_real step = fx_ratio(1, (int32_t)g), weight = fx_mul(step, step);
        c = fx_vec3_make(0, 0, 0);
        for (j = 0; j < g; j++)
            for (i = 0; i < g; i++) {
                fx_real sx = fx_add(fx_from_int((int32_t)x), fx_mul(step, fx_add(fx_from_int((int32_t)i), FX_HALF)));
                fx_real sy = fx_add(fx_from_int((int32_t)y), fx_mul(step, fx_add(fx_from_int((int32_t)j), FX_HALF)));
                c = fx_vec3_add(c, fx_vec3_scale(sample(s, sx, sy, SAMPLE_SEED(x, y, j * g + i)), weight));
            }
        return c;
    }
    return sample(s, fx_add(fx_from_int((int32_t)x), s->options->sample_offset),
                  fx_add(fx_from_int((int32_t)y), s->options->sample_offset), SAMPLE_SEED(x, y, 0));
}

/* One row of corner colours: the image points (x, y) for x = 0..width. */
static void corner_row(const render_state *s, uint32_t y, fx_vec3 *corners)
{
    uint32_t x;
    for (x = 0; x <= s->options->width; x++)
        corners[x] = sample(s, fx_from_int((int32_t)x), fx_from_int((int32_t)y), CORNER_SEED(x, y));
}

/* The options fxrt_render and fxrt_trace_pixel take (a sample_offset outside
 * [0, 1] would put the centre ray in another pixel, or beyond the image). */
static int options_valid(const fxrt_render_options *o)
{
    return o && o->width > 0 && o->height > 0 && o->width <= FXRT_MAX_IMAGE_SIZE &&
           o->height <= FXRT_MAX_IMAGE_SIZE && o->trace.depth >= 1 && o->trace.depth <= FXRT_MAX_DEPTH &&
           o->sampling <= FXRT_SAMPLING_ADAPTIVE && o->sample_offset >= 0 && o->sample_offset <= FX_ONE &&
           o->order < FXRT_ORDERS &&
           !(o->sampling == FXRT_SAMPLING_GRID && (o->grid < 1 || o->grid > 16)) &&
           !(o->sampling == FXRT_SAMPLING_ADAPTIVE && o->adaptive_levels > FXRT_ADAPTIVE_MAX_LEVELS);
}

/* The state of a render or a traced pixel: the camera's frame for the image, and
 * no shadow cache (the caller may give one: it changes no colour, only the time). */
static fxrt_status state_setup(render_state *s, const fxrt_scene *scene, const fxrt_render_options *options,
                               fxrt_stats *stats, fxrt_ray_tree *tree)
{
    s->scene = scene;
    s->options = options;
    s->cache = 0;
    s->stats = stats;
    s->tree = tree;
    return fxrt_view_setup(&scene->camera, options->width, options->height, &s->view);
}

/* The end of the rows asked for; 0 when they are not within the image. */
static uint32_t rows_end(const fxrt_render_options *o)
{
    uint32_t end = o->row_end ? o->row_end : o->height;
    return o->row_begin < end && end <= o->height ? end : 0;
}

/* Progressive order's passes, in rows r counted from row_begin: pass 0 takes r =
 * 0, 8, 16, ...; pass p > 0 every (16 >> p)-th row from (8 >> p): 4, 12, ...;
 * 2, 6, ...; 1, 3, ... (PNG's Adam7 has the same rows). */
#define PASSES 4u
#define PASS_FIRST(p) ((p) == 0 ? 0u : 8u >> (p))
#define PASS_STEP(p) ((p) == 0 ? 8u : 16u >> (p))

uint32_t fxrt_render_row_span(const fxrt_render_options *options, uint32_t row)
{
    uint32_t end, r, span;
    if (!options_valid(options) || (end = rows_end(options)) == 0 || row < options->row_begin || row >= end)
        return 0;
    r = row - options->row_begin;
    span = options->order == FXRT_ORDER_TOP_DOWN ? 1u : r % 8u == 0 ? 8u : r % 4u == 0 ? 4u : r % 2u == 0 ? 2u : 1u;
    return span < end - row ? span : end - row;
}

/* Row y into rgb.  Corner sampling shares a row of corners with the row above:
 * *above holds the corners of row y already when `shared` (the row before was
 * y - 1), and holds those of row y + 1 on return. */
static void render_row(render_state *s, uint32_t y, uint8_t *rgb, fx_vec3 **above, fx_vec3 **below,
                       int shared)
{
    const fxrt_render_options *options = s->options;
    uint32_t x;
    if (*above) {
        fx_vec3 *swap;
        if (!shared)
            corner_row(s, y, *above);
        corner_row(s, y + 1, *below);
        for (x = 0; x < options->width; x++) {
            fx_vec3 c, *a = *above, *b = *below;
            if (CORNERS_ONLY(options)) {
                c = AVERAGE4(a[x], a[x + 1], b[x], b[x + 1]);
            } else {
                fx_vec3 corners[4];
                corners[0] = a[x];
                corners[1] = a[x + 1];
                corners[2] = b[x];
                corners[3] = b[x + 1];
                c = adaptive_pixel(s, fx_from_int((int32_t)x), fx_from_int((int32_t)y), corners);
            }
            fxrt_encode_rgb(c, options->srgb, rgb + 3 * x);
        }
        swap = *above;
        *above = *below;
        *below = swap;
    } else {
        for (x = 0; x < options->width; x++)
            fxrt_encode_rgb(own_rays_pixel(s, x, y), options->srgb, rgb + 3 * x);
    }
}

fxrt_status fxrt_render(const fxrt_scene *scene, const fxrt_render_options *options,
                        void *workspace, size_t workspace_size, const fxrt_row_output *output,
                        fxrt_stats *stats)
{
    render_state s;
    uint8_t *rgb = (uint8_t *)workspace, *aligned;
    fx_vec3 *above = 0, *below = 0;
    uint32_t x, y, end, pass, passes, first, step;
    size_t needed;
    fxrt_status status;

    if (!scene || !output || !output->sink || !workspace || !options_valid(options))
        return FXRT_ERR_ARGUMENT;
    if (!FXRT_HAS_SAMPLING(options->sampling))
        return FXRT_ERR_FEATURE;
    end = rows_end(options);
    if (end == 0)
        return FXRT_ERR_ARGUMENT;
    /* the one array of the caller's: its size, checked before anything is
     * written, bounds every write below (the row, the cache, the corners) */
    needed = fxrt_render_workspace_size(options);
    if (workspace_size < needed || (SIZE_MAX < UINT32_MAX && needed == 0)) /* 0: beyond a 16-bit size_t */
        return FXRT_ERR_CAPACITY;
    status = state_setup(&s, scene, options, stats, 0);
    if (status != FXRT_OK)
        return status;
    aligned = rgb + 3u * (size_t)options->width;
    aligned += (FXRT_RENDER_WORKSPACE_ALIGN - (uintptr_t)aligned % FXRT_RENDER_WORKSPACE_ALIGN) %
               FXRT_RENDER_WORKSPACE_ALIGN;
    s.cache = (fxrt_shadow_cache *)(void *)aligned;
    for (x = 0; x < FXRT_SHADOW_CACHE_LEVELS * FXRT_SHADOW_CACHE_LIGHTS; x++)
        s.cache->last[x / FXRT_SHADOW_CACHE_LIGHTS][x % FXRT_SHADOW_CACHE_LIGHTS] = FXRT_NO_OCCLUDER;
    if (USES_CORNERS(options)) {
        above = (fx_vec3 *)(void *)(aligned + sizeof(fxrt_shadow_cache));
        below = above + options->width + 1;
    }
    /* top-down order is one pass of every row; progressive order four */
    passes = options->order == FXRT_ORDER_TOP_DOWN ? 1u : PASSES;
    for (pass = 0; pass < passes; pass++) {
        first = passes == 1 ? 0u : PASS_FIRST(pass);
        step = passes == 1 ? 1u : PASS_STEP(pass);
        /* end <= FXRT_MAX_IMAGE_SIZE: y + step cannot wrap */
        for (y = options->row_begin + first; y < end; y += step) {
            render_row(&s, y, rgb, &above, &below, step == 1 && y > options->row_begin);
            if (output->sink(output->context, y, rgb, options->width) != 0)
                return FXRT_ERR_OUTPUT;
        }
    }
    return FXRT_OK;
}

fxrt_status fxrt_trace_pixel(const fxrt_scene *scene, const fxrt_render_options *options, uint32_t x,
                             uint32_t y, fxrt_ray_tree *tree, fx_vec3 *color)
{
    render_state s;
    fxrt_status status;
    if (!scene || !color || !options_valid(options) || x >= options->width || y >= options->height)
        return FXRT_ERR_ARGUMENT;
    if (!FXRT_HAS_SAMPLING(options->sampling))
        return FXRT_ERR_FEATURE;
    status = state_setup(&s, scene, options, 0, tree);
    if (status != FXRT_OK)
        return status;
    if (tree)
        tree->sample = 0;
    if (USES_CORNERS(options)) {
        /* the corners fxrt_render shares between pixels, in its order */
        fx_vec3 c[4];
        fx_real x0 = fx_from_int((int32_t)x), y0 = fx_from_int((int32_t)y);
        fx_real x1 = fx_from_int((int32_t)x + 1), y1 = fx_from_int((int32_t)y + 1);
        c[0] = sample(&s, x0, y0, CORNER_SEED(x, y));
        c[1] = sample(&s, x1, y0, CORNER_SEED(x + 1, y));
        c[2] = sample(&s, x0, y1, CORNER_SEED(x, y + 1));
        c[3] = sample(&s, x1, y1, CORNER_SEED(x + 1, y + 1));
        *color = CORNERS_ONLY(options) ? AVERAGE4(c[0], c[1], c[2], c[3])
                                                             : adaptive_pixel(&s, x0, y0, c);
    } else {
        *color = own_rays_pixel(&s, x, y);
    }
    return tree && tree->needed > tree->capacity ? FXRT_ERR_CAPACITY : FXRT_OK;
}
