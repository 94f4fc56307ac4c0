/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* nff_scene.c - the room in the caller's arrays, the defaults of the camera
 * and of materials, and the scene made of what the second pass stored. */
#include "nff_internal.h"

/* (an array of a part the build leaves out never overflows: no name) */
static const char *const array_names[] = {"materials", "spheres",
#if FXRT_POLYGONS
                                          "polygons", "polygon vertices",
#else
                                          "", "",
#endif
#if FXRT_PATCHES
                                          "patches",
#else
                                          "",
#endif
#if FXRT_CONES
                                          "cones",
#else
                                          "",
#endif
                                          "lights"};

/* where each array's count is in an fxrt_nff_counts, in the order of enum array */
static const uint8_t count_offset[] = {
    offsetof(fxrt_nff_counts, materials), offsetof(fxrt_nff_counts, spheres),
    offsetof(fxrt_nff_counts, polygons),  offsetof(fxrt_nff_counts, vertices),
    offsetof(fxrt_nff_counts, patches),   offsetof(fxrt_nff_counts, cones),
    offsetof(fxrt_nff_counts, lights)};
FXRT__STATIC_ASSERT(sizeof count_offset == A_LIGHTS + 1, an_offset_for_every_array);

static uint32_t *count_of(fxrt_nff_counts *c, int which)
{
    return (uint32_t *)(void *)((unsigned char *)c + count_offset[which]);
}

static uint32_t capacity_of(const fxrt_nff_counts *c, int which)
{
    return *(const uint32_t *)(const void *)((const unsigned char *)c + count_offset[which]);
}

/* Counts `add` more entries of an array: 1 when they fit, and then they may be
 * stored (in the second pass): every store goes to an index below the count,
 * so below the capacity.  A count that would pass UINT32_MAX stays there and
 * fits no array (its entries would have no uint32_t index). */
int fxrt__nff_room(reader *r, int which, uint32_t add)
{
    uint32_t *needed = count_of(&r->needed, which), before = *needed;
    *needed = add >= UINT32_MAX - before ? UINT32_MAX : before + add;
    if (*needed < UINT32_MAX && *needed <= capacity_of(&r->arrays->capacity, which))
        return !r->measuring;
    if (!r->overflow) {
        r->overflow = (uint8_t)(1 + which);
        r->overflow_line = r->entity_line;
        r->overflow_column = r->entity_column;
    }
    return 0;
}

void fxrt__nff_default_camera(fxrt_camera *c)
{
    c->from = fx_vec3_make(0, 0, 0);
    c->at = fx_vec3_make(0, 0, fx_neg(FX_ONE));
    c->up = fx_vec3_make(0, FX_ONE, 0);
    c->fov = fx_from_int(45);
    c->hither = 0;
    c->kind = FXRT_CAMERA_PINHOLE;
    c->lens_radius = 0; /* a pin-hole */
    c->focus = 0;
}

/* Whether fxrt_scene_check can set the camera up (fxrt_view_setup at 1 x 1
 * pixels).  A call of its own: the view stays off the stack of the reader's
 * other calls. */
int fxrt__nff_view_sets_up(const fxrt_camera *c)
{
    fxrt_view view;
    return fxrt_view_setup(c, 1, 1, &view) == FXRT_OK;
}

/* Whether a pin-hole of angle `fov` (0 < fov < 180) can be set up at all: in
 * Q16.16 the tangent of half an angle below about 0.0002 degrees is 0. */
int fxrt__nff_angle_resolves(fx_real fov)
{
    fxrt_camera c;
    fxrt__nff_default_camera(&c);
    c.fov = fov;
    return fxrt__nff_view_sets_up(&c);
}

void fxrt__nff_default_material(fxrt_material *m, const fxrt_nff_options *options)
{
    m->color = fx_vec3_make(FX_ONE, FX_ONE, FX_ONE);
    m->color2 = fx_vec3_make(0, 0, 0);
    m->pattern_scale = 0;
    m->ambient = options->lighting == FXRT_NFF_LIGHTING_SPD ? 0 : FX_ONE; /* 1 - Kd */
    m->diffuse = FX_ONE;
    m->specular = 0;
    m->shine = 0;
    m->reflect = 0;
    m->transmit = 0;
    m->ior = FX_ONE;
    m->absorption = fx_vec3_make(0, 0, 0);
    m->emission = fx_vec3_make(0, 0, 0);
    m->two_sided = options->two_sided ? 1 : 0;
    m->fresnel = FXRT_FRESNEL_OFF;
    m->pattern = FXRT_PATTERN_NONE;
    m->gloss = 0; /* a perfect mirror */
    m->abbe = 0;  /* no dispersion */
}

/* The material of the next object: the last f, or a default one before any. */
uint16_t fxrt__nff_object_material(reader *r)
{
    if (!r->has_material) {
        if (fxrt__nff_room(r, A_MATERIALS, 1))
            fxrt__nff_default_material(&r->arrays->materials[r->needed.materials - 1], r->options);
        r->material = (uint16_t)(r->needed.materials - 1);
        r->has_material = 1;
    }
    return r->material;
}

/* After both passes: every array that overflowed makes the error. */
void fxrt__nff_check_capacity(reader *r)
{
    int which, more = 0;
    if (!r->overflow)
        return;
    for (which = A_MATERIALS; which <= A_LIGHTS; which++)
        if (which != r->overflow - 1 &&
            *count_of(&r->needed, which) > capacity_of(&r->arrays->capacity, which))
            more++;
    which = r->overflow - 1;
    fxrt__nff_fail_at(r, FAILURE(FXRT_ERR_CAPACITY, FXRT_NFF_PROBLEM_NONE), r->overflow_line, r->overflow_column);
    fxrt__nff_say(r, "too many ");
    fxrt__nff_say(r, array_names[which]);
    fxrt__nff_say(r, ": room for ");
    fxrt__nff_say_u64(r, capacity_of(&r->arrays->capacity, which));
    fxrt__nff_say(r, ", the file needs ");
    fxrt__nff_say_u64(r, *count_of(&r->needed, which));
    if (*count_of(&r->needed, which) == UINT32_MAX)
        fxrt__nff_say(r, " or more");
    if (more) {
        fxrt__nff_say(r, " (and ");
        fxrt__nff_say_u64(r, (uint64_t)more);
        fxrt__nff_say(r, more == 1 ? " more array is too small)" : " more arrays are too small)");
    }
}

/* After the second pass: a scene with no primitive is an error (a file with
 * nothing to render is more likely a wrong file than a wanted black image). */
void fxrt__nff_check_geometry(reader *r)
{
    if (r->needed.spheres || r->needed.cones || r->polygons_stored || r->patches_stored)
        return;
    fxrt__nff_fail_at(r, FAILURE(FXRT_ERR_SCENE, FXRT_NFF_PROBLEM_EMPTY_SCENE), 0, 0);
    if (NFF_POLYGONS && r->dropped) { /* (p and pp only are left out) */
        fxrt__nff_say(r, "the file has no geometry left: ");
        fxrt__nff_say_u64(r, r->dropped);
        fxrt__nff_say(r, r->dropped == 1 ? " polygon without area was left out"
                                         : " polygons without area were left out");
    } else {
        fxrt__nff_say(r, "the file has no geometry: no s, c, p or pp");
    }
}

void fxrt__nff_empty_scene(fxrt_scene *scene, const fxrt_nff_arrays *arrays)
{
    scene->materials = arrays ? arrays->materials : NULL;
    scene->spheres = arrays ? arrays->spheres : NULL;
    scene->planes = NULL;
    scene->polygons = arrays ? arrays->polygons : NULL;
    scene->vertices = arrays ? arrays->vertices : NULL;
    scene->patches = arrays ? arrays->patches : NULL;
    scene->cones = arrays ? arrays->cones : NULL;
    scene->lights = arrays ? arrays->lights : NULL;
    scene->polygon_fits = arrays ? arrays->polygon_fits : NULL;
    scene->patch_fits = arrays ? arrays->patch_fits : NULL;
    scene->cone_fits = arrays ? arrays->cone_fits : NULL;
    scene->material_count = scene->sphere_count = scene->plane_count = scene->polygon_count = 0;
    scene->vertex_count = scene->patch_count = scene->cone_count = scene->light_count = 0;
    scene->background = fx_vec3_make(0, 0, 0);
    scene->ambient = fx_vec3_make(0, 0, 0);
    fxrt__nff_default_camera(&scene->camera);
    scene->bvh = NULL;
}

/* 1 / sqrt(n) for n >= 1, the weight of each of n lights.  Beyond 32767 lights
 * n is no Q16.16 number: 1 / sqrt(n) = 2^-k / sqrt(n / 4^k) with n / 4^k below
 * 32768 (k <= 9 for n < 2^32; n / 4^k to 2^-16, rounded). */
static fx_real light_weight(uint32_t n)
{
#if FXRT_NUMBER == FXRT_NUMBER_FIXED
    int k = 1;
    fx_real x;
    if (n <= 32767)
        return fx_rsqrt(fx_from_int((int32_t)n));
    while ((n >> (2 * k)) > 32767)
        k++;
    /* n < 2^15 4^k, so n 2^(16 - 2k) < 2^31 */
    x = 2 * k <= 16 ? (fx_real)(n << (16 - 2 * k))
                    : (fx_real)((n >> (2 * k - 16)) + ((n >> (2 * k - 17)) & 1u));
    return fx_div(FX_ONE >> k, fx_sqrt(x));
#else
    return n <= 32767 ? fx_rsqrt(fx_from_int((int32_t)n)) : fx_rsqrt((fx_real)n);
#endif
}

/* The scene of a successful second pass: counts, lighting convention, fits. */
void fxrt__nff_build_scene(reader *r, fxrt_scene *scene)
{
    const fxrt_nff_arrays *a = r->arrays;
    uint32_t i, n = r->needed.lights;
    fx_real light = FX_ONE, ambient = 0;
    uint32_t degenerate = 0;
    fxrt__nff_empty_scene(scene, a);
    scene->material_count = r->needed.materials;
    scene->sphere_count = r->needed.spheres;
    scene->polygon_count = r->polygons_stored;
    scene->vertex_count = r->needed.vertices;
    scene->patch_count = r->patches_stored;
    scene->cone_count = r->needed.cones;
    scene->light_count = n;
    if (r->options->lighting != FXRT_NFF_LIGHTING_RAW) {
        light = light_weight(n == 0 ? 1 : n);
        if (r->options->lighting == FXRT_NFF_LIGHTING_NOTES)
            light = fx_mul(light, FX_HALF); /* sqrt(n) / 2n */
        ambient = r->options->lighting == FXRT_NFF_LIGHTING_NOTES ? light : FX_ONE;
    }
    for (i = 0; i < n; i++)
        a->lights[i].color = fx_vec3_scale(a->lights[i].color, light);
    scene->background = r->background;
    scene->ambient = fx_vec3_make(ambient, ambient, ambient);
    scene->camera = r->camera;
    if (scene->material_count > 0) {
        fxrt_scene_fits fits;
        fits.polygon_fits = a->polygon_fits;
        fits.patch_fits = a->patch_fits;
        fits.cone_fits = a->cone_fits;
        if (!FXRT_HAS_CAMERA(FXRT_CAMERA_PINHOLE)) { /* the camera of every NFF file, `v` or not */
            fxrt__nff_fail_at(r, F_FEATURE, 0, 0);
            fxrt__nff_say(r, NFF_NO_PINHOLE);
        } else if (fxrt_scene_prepare(scene, &fits, &degenerate) != FXRT_OK || degenerate != 0) {
            fxrt__nff_fail_at(r, F_DEGENERATE, 0, 0);
            fxrt__nff_say(r, "a primitive is degenerate once prepared");
        }
    }
}
