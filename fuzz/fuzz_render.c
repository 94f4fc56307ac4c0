/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* fuzz_render.c - libFuzzer target for the tracer (make fuzz): a fuzzed NFF
 * scene, read in the fixed build, rendered at 8x6 with its BVH and without.
 *
 * So intersection, BVH build and traversal, shading and the cameras see
 * arbitrary geometry and materials under the sanitizers, and the two renders
 * must be the same bytes (the BVH never changes an answer); the ray tree of one
 * pixel, recorded into a small array, must give that pixel (and with centre
 * sampling, its records' colours must add up to it).  A crash, a sanitizer
 * report, an error status from a loaded scene or a broken promise is a finding
 * (abort).  The first byte picks the sampling, depth and sides, the second the
 * pixel whose tree is recorded, the third and fourth the distribution effects
 * laid over the scene (a lens, gloss, dispersion, area lights: see
 * distribution_effects), so that they are fuzzed whether or not the input
 * spells them out in #fxrt directives; the fifth's lowest bit the SPD's ray
 * tree (fxrt_trace_options.spd).
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "fxrt_render.h"
#include "fxrt_bvh.h"
#include "fxrt_nff.h"

#define CAPACITY 256
#define WIDTH 8
#define HEIGHT 6

typedef struct image {
    uint8_t rgb[WIDTH * HEIGHT * 3];
    uint32_t rows;
} image;

static int keep_row(void *context, uint32_t row, const uint8_t *rgb, uint32_t width)
{
    image *im = (image *)context;
    if (row >= HEIGHT || width != WIDTH)
        abort();
    memcpy(im->rgb + row * WIDTH * 3, rgb, WIDTH * 3);
    im->rows++;
    return 0;
}

static fxrt_status render(const fxrt_scene *scene, const fxrt_render_options *options, image *im)
{
    static uint8_t workspace[FXRT_RENDER_WORKSPACE(WIDTH)];
    fxrt_row_output out;
    out.sink = keep_row;
    out.context = im;
    im->rows = 0;
    return fxrt_render(scene, options, workspace, sizeof workspace, &out, NULL);
}

/* One pixel's ray tree, recorded into a small array: the pixel is the image's,
 * the records fit or are counted, and with one eye ray (centre sampling) their
 * colours add up to the pixel's exactly. */
static void check_ray_tree(const fxrt_scene *scene, const fxrt_render_options *options, uint8_t pick,
                           const image *rendered)
{
    static fxrt_ray_record records[48];
    fxrt_ray_tree tree;
    fx_vec3 color, sum = fx_vec3_make(0, 0, 0);
    uint32_t x = pick % WIDTH, y = (uint32_t)(pick / WIDTH) % HEIGHT, i;
    uint8_t rgb[3];
    fxrt_status status;
    fxrt_ray_tree_init(&tree, records, sizeof records / sizeof records[0]);
    status = fxrt_trace_pixel(scene, options, x, y, &tree, &color);
    if (status != FXRT_OK && !(status == FXRT_ERR_CAPACITY && tree.needed > tree.capacity))
        abort();
    if (tree.count != (tree.needed < tree.capacity ? tree.needed : tree.capacity))
        abort();
    fxrt_encode_rgb(color, options->srgb, rgb);
    if (memcmp(rgb, rendered->rgb + 3 * (y * WIDTH + x), 3) != 0)
        abort(); /* not the rendered pixel */
    if (options->sampling != FXRT_SAMPLING_CENTER || status != FXRT_OK)
        return;
    for (i = 0; i < tree.count; i++) {
        if (records[i].kind != FXRT_RAY_SHADOW)
            sum = fx_vec3_add(sum, records[i].color);
        if (i > 0 && records[i].parent >= i)
            abort(); /* a record before its parent */
    }
    if (tree.count > 0 && (sum.x != color.x || sum.y != color.y || sum.z != color.z))
        abort();
}

/* Byte a: 1 a thin lens (radius a fraction of the camera's distance to `at`,
 * from bits 1-3), 0x10 gloss on every material, 0x20 dispersion in every
 * material, 0x40 every point light an area light (0x80: a rectangle, else a
 * ball); byte b their sizes and samples.  The arrays are the reader's own. */
static void distribution_effects(fxrt_scene *scene, fxrt_material *materials, fxrt_light *lights, uint8_t a,
                                 uint8_t b)
{
    fx_real reach = fx_vec3_length(fx_vec3_sub(scene->camera.at, scene->camera.from));
    uint32_t i;
    if (a & 1)
        scene->camera.lens_radius = fx_mul(reach, fx_ratio((a >> 1) & 7, 16));
    for (i = 0; i < scene->material_count; i++) {
        if (a & 0x10)
            materials[i].gloss = fx_from_int(b % 64);
        if (a & 0x20)
            materials[i].abbe = fx_add(FXRT_MIN_ABBE, fx_from_int(b % 60));
    }
    for (i = 0; i < scene->light_count && (a & 0x40); i++) {
        fxrt_light *l = &lights[i];
        if (l->shape == FXRT_LIGHT_ON_SPHERE)
            continue;
        l->shape = (a & 0x80) ? FXRT_LIGHT_RECT : FXRT_LIGHT_SPHERE;
        l->samples = (uint8_t)(1 + b % 3);
        l->radius = fx_mul(reach, fx_ratio(1 + b % 5, 8));
        l->edge_u = fx_vec3_make(l->radius, 0, 0);
        l->edge_v = fx_vec3_make(0, fx_mul(l->radius, FX_HALF), l->radius);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static fxrt_material materials[CAPACITY];
    static fxrt_sphere spheres[CAPACITY];
    static fxrt_polygon polygons[CAPACITY];
    static fx_vec3 vertices[CAPACITY];
    static fxrt_patch patches[CAPACITY];
    static fxrt_cone cones[CAPACITY];
    static fxrt_light lights[CAPACITY];
    static fxrt_plane_fit polygon_fits[CAPACITY], patch_fits[CAPACITY];
    static fxrt_cone_fit cone_fits[CAPACITY];
    /* up to 4 CAPACITY bounded primitives (spheres, polygons, patches, cones) */
    static fxrt_bvh_node nodes[FXRT_BVH_NODE_CAPACITY(4 * CAPACITY)];
    static fxrt_bvh_ref refs[4 * CAPACITY];
    static image with, without;
    fxrt_nff_counts capacity = {CAPACITY, CAPACITY, CAPACITY, CAPACITY, CAPACITY, CAPACITY, CAPACITY};
    fxrt_nff_arrays arrays;
    fxrt_nff_options nff;
    fxrt_nff_info info;
    fxrt_scene scene;
    fxrt_bvh bvh;
    fxrt_render_options options;
    fxrt_status s1, s2;
    uint32_t n;

    arrays.materials = materials;
    arrays.spheres = spheres;
    arrays.polygons = polygons;
    arrays.vertices = vertices;
    arrays.patches = patches;
    arrays.cones = cones;
    arrays.lights = lights;
    arrays.polygon_fits = polygon_fits;
    arrays.patch_fits = patch_fits;
    arrays.cone_fits = cone_fits;
    arrays.capacity = capacity;
    fxrt_nff_defaults(&nff);
    nff.drop_degenerate = 1;
    fxrt_render_defaults(&options);
    options.width = WIDTH;
    options.height = HEIGHT;
    options.trace.depth = 5;
    options.trace.min_weight = 0; /* every ray of the tree, however faint */
    if (size > 0) {
        nff.two_sided = (uint8_t)(data[0] & 1);
        options.sampling = (uint8_t)((data[0] >> 1) % 4);
        options.trace.depth = 1u + (uint32_t)((data[0] >> 3) % 5);
    }
    if (size > 4)
        options.trace.spd = (uint8_t)(data[4] & 1);
    if (fxrt_nff_load_buffer((const char *)data, size, &nff, &arrays, &scene, &info) != FXRT_OK)
        return 0; /* bad input: the reader's target checks its errors */
    if (size > 3) {
        distribution_effects(&scene, materials, lights, data[2], data[3]);
        if (fxrt_scene_check(&scene, NULL) != FXRT_OK)
            return 0; /* grown out of range: what a caller checks before a render */
    }

    /* the arrays' real sizes (2n - 1 nodes would claim more than there is once
     * the scene has over 512 bounded primitives); room for 2n - 1 nodes always
     * suffices, so any error is a finding */
    n = fxrt_bvh_primitive_count(&scene);
    if (n > sizeof refs / sizeof refs[0] ||
        fxrt_bvh_build(&bvh, &scene, nodes, sizeof nodes / sizeof nodes[0], refs, sizeof refs / sizeof refs[0]) !=
            FXRT_OK)
        abort();
    scene.bvh = NULL;
    s1 = render(&scene, &options, &without);
    scene.bvh = &bvh;
    s2 = render(&scene, &options, &with);
    if (s1 != s2)
        abort();
    if (s1 == FXRT_OK && (with.rows != HEIGHT || memcmp(with.rgb, without.rgb, sizeof with.rgb)))
        abort(); /* the tree changed a pixel */
    if (s1 == FXRT_OK)
        check_ray_tree(&scene, &options, size > 1 ? data[1] : 0, &with);
    return 0;
}
