/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* fuzz_nff.c - libFuzzer target for the NFF reader (make fuzz).
 *
 * Every input is read twice: from a buffer in memory and through the chunked
 * byte source, whose chunk sizes come from the input's own first byte (1 to 64
 * bytes a call, so tokens and lines split at every place).  Both must give the
 * same status, error code, line and column, the same scale and the token that
 * set it, the same warnings and the same counts, spheres and what the #fxrt
 * directives set (gloss, Abbe numbers, area lights, the lens); a crash,
 * sanitizer report or disagreement is a finding (abort).
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "fxrt_nff.h"

#define CAPACITY 64 /* of every array: fuzzed files are small */

typedef struct arrays_storage {
    fxrt_material materials[CAPACITY];
    fxrt_sphere spheres[CAPACITY];
    fxrt_polygon polygons[CAPACITY];
    fx_vec3 vertices[CAPACITY];
    fxrt_patch patches[CAPACITY];
    fxrt_cone cones[CAPACITY];
    fxrt_light lights[CAPACITY];
    fxrt_plane_fit polygon_fits[CAPACITY], patch_fits[CAPACITY];
    fxrt_cone_fit cone_fits[CAPACITY];
} arrays_storage;

static fxrt_nff_arrays arrays_of(arrays_storage *s)
{
    fxrt_nff_arrays a;
    fxrt_nff_counts c = {CAPACITY, CAPACITY, CAPACITY, CAPACITY, CAPACITY, CAPACITY, CAPACITY};
    a.materials = s->materials;
    a.spheres = s->spheres;
    a.polygons = s->polygons;
    a.vertices = s->vertices;
    a.patches = s->patches;
    a.cones = s->cones;
    a.lights = s->lights;
    a.polygon_fits = s->polygon_fits;
    a.patch_fits = s->patch_fits;
    a.cone_fits = s->cone_fits;
    a.capacity = c;
    return a;
}

typedef struct chunked {
    const char *text;
    size_t length, at, chunk;
} chunked;

static long read_chunk(void *context, char *buffer, size_t capacity)
{
    chunked *c = (chunked *)context;
    size_t n = c->length - c->at;
    if (n > c->chunk)
        n = c->chunk;
    if (n > capacity)
        n = capacity;
    memcpy(buffer, c->text + c->at, n);
    c->at += n;
    return (long)n;
}

static int rewind_chunks(void *context)
{
    ((chunked *)context)->at = 0;
    return 0;
}

static int same_spheres(const fxrt_sphere *a, const fxrt_sphere *b, uint32_t n)
{
    uint32_t i;
    for (i = 0; i < n; i++)
        if (a[i].center.x != b[i].center.x || a[i].center.y != b[i].center.y ||
            a[i].center.z != b[i].center.z || a[i].radius != b[i].radius || a[i].material != b[i].material)
            return 0;
    return 1;
}

static int same_vec(fx_vec3 a, fx_vec3 b)
{
    return a.x == b.x && a.y == b.y && a.z == b.z;
}

/* the fields of the #fxrt directives */
static int same_distribution(const fxrt_scene *a, const fxrt_scene *b)
{
    uint32_t i;
    for (i = 0; i < a->material_count; i++)
        if (a->materials[i].gloss != b->materials[i].gloss || a->materials[i].abbe != b->materials[i].abbe)
            return 0;
    for (i = 0; i < a->light_count; i++) {
        const fxrt_light *l = &a->lights[i], *m = &b->lights[i];
        if (l->shape != m->shape || l->samples != m->samples || l->radius != m->radius ||
            !same_vec(l->edge_u, m->edge_u) || !same_vec(l->edge_v, m->edge_v) || !same_vec(l->color, m->color))
            return 0;
    }
    return a->camera.lens_radius == b->camera.lens_radius && a->camera.focus == b->camera.focus;
}

static int same_warnings(const fxrt_nff_info *a, const fxrt_nff_info *b)
{
    uint32_t i;
    if (a->warning_count != b->warning_count || a->dropped != b->dropped)
        return 0;
    for (i = 0; i < FXRT_NFF_WARNINGS; i++) {
        const fxrt_nff_warning *v = &a->warnings[i], *w = &b->warnings[i];
        if (v->code != w->code || v->kind != w->kind || v->line != w->line || v->column != w->column ||
            v->value != w->value)
            return 0;
    }
    return 1;
}

static int same_counts(const fxrt_nff_counts *a, const fxrt_nff_counts *b)
{
    return a->materials == b->materials && a->spheres == b->spheres && a->polygons == b->polygons &&
           a->vertices == b->vertices && a->patches == b->patches && a->cones == b->cones &&
           a->lights == b->lights;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static arrays_storage one, two;
    fxrt_nff_arrays a = arrays_of(&one), b = arrays_of(&two);
    fxrt_nff_options options;
    fxrt_nff_info info_a, info_b;
    fxrt_scene scene_a, scene_b;
    fxrt_nff_source source;
    chunked c;
    fxrt_status sa, sb;
    const char *text = (const char *)data;

    fxrt_nff_defaults(&options);
    if (size > 0) { /* the first byte picks the options and the chunk size */
        options.two_sided = (uint8_t)(data[0] & 1);
        options.drop_degenerate = (uint8_t)((data[0] >> 1) & 1);
        options.lighting = (uint8_t)((data[0] >> 2) % 3);
        options.small_is_error = (uint8_t)(data[0] >> 7);
    }
    c.text = text;
    c.length = size;
    c.at = 0;
    c.chunk = size > 0 ? 1 + (data[0] >> 2) : 1;
    source.read = read_chunk;
    source.rewind = rewind_chunks;
    source.context = &c;

    sa = fxrt_nff_load_buffer(text, size, &options, &a, &scene_a, &info_a);
    sb = fxrt_nff_load(&source, &options, &b, &scene_b, &info_b);
    if (sa != sb || info_a.error.status != info_b.error.status || info_a.error.problem != info_b.error.problem ||
        info_a.error.line != info_b.error.line || info_a.error.column != info_b.error.column ||
        !same_counts(&info_a.needed, &info_b.needed) ||
        info_a.scale_log2 != info_b.scale_log2 || info_a.scale_line != info_b.scale_line ||
        info_a.scale_column != info_b.scale_column || !same_warnings(&info_a, &info_b))
        abort(); /* the two ways of reading disagree */
    if (sa == FXRT_OK && (scene_a.sphere_count != scene_b.sphere_count ||
                          scene_a.polygon_count != scene_b.polygon_count ||
                          scene_a.material_count != scene_b.material_count ||
                          scene_a.light_count != scene_b.light_count ||
                          !same_spheres(one.spheres, two.spheres, scene_a.sphere_count) ||
                          !same_distribution(&scene_a, &scene_b)))
        abort();
    if (info_a.error.status != sa || (sa != FXRT_OK && info_a.error.message[0] == 0))
        abort(); /* an error without its status or message */
    /* fxrt_nff.h: the problems up to END_OF_FILE are of FXRT_ERR_SYNTAX, the
     * rest of FXRT_ERR_SCENE; the other statuses have none */
    if (info_a.error.problem != FXRT_NFF_PROBLEM_NONE &&
        (info_a.error.problem >= FXRT_NFF_PROBLEMS ||
         sa != (info_a.error.problem > FXRT_NFF_PROBLEM_END_OF_FILE ? FXRT_ERR_SCENE : FXRT_ERR_SYNTAX)))
        abort(); /* a problem outside its status */
    return 0;
}
