/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* probe.c - what a build with feature switches at 0 (fxrt_options.h) does with
 * the scenes that need them, for scripts/check_features.sh, which builds it
 * with the library sources under the same -D flags.
 *   probe check              every kind of primitive, the BVH and the material
 *                            and light features: a scene (by hand and as NFF
 *                            text) with a part the build leaves out is refused
 *                            with FXRT_ERR_FEATURE, naming it; one with a part
 *                            it has is accepted; so are the camera kinds and
 *                            sampling modes of FXRT_CAMERA_MASK and FXRT_SAMPLING_MASK,
 *                            and text is read into values unless FXRT_TEXT 0
 *                            (FXRT_ERR_FEATURE).
 *                            Exit 0 if so.
 *   probe render KINDS OUT   renders the hand-made scene with only the parts in
 *                            KINDS (letters s sphere, l plane, p polygon, t
 *                            patch, c cone; k the checker pattern of material 0,
 *                            a absorption, d dispersion, g gloss and x exact
 *                            Fresnel terms in the sphere's glass, material 1; h
 *                            Schlick's in the polygon's, material 2; r the
 *                            second light a sphere light, q a rect light, o a
 *                            light on the sphere; e a thin lens),
 *                            through a BVH when the build has one, into the PPM
 *                            file OUT. */
#include <stdio.h>
#include <string.h>

#include "fxrt.h"

#define WIDTH 40
#define HEIGHT 30

static int failures;

static void expect(int ok, const char *what)
{
    if (!ok) {
        printf("FAIL: %s\n", what);
        failures++;
    }
}

static int to_nothing(void *context, const uint8_t *bytes, size_t count)
{
    (void)context;
    (void)bytes;
    (void)count;
    return 0;
}

/* ---- the scene by hand: a primitive of every kind ---- */

static const fxrt_material base_materials[] = {
    FXRT_MATERIAL_DIFFUSE(FXRT_RGB(0.8, 0.3, 0.2)),
    /* glass: a mirror and a refracted ray */
    {FXRT_RGB(0.6, 0.6, 0.6), {0, 0, 0}, 0, FX_CONST(0.2), FX_CONST(0.2), FX_CONST(0.3), FX_CONST(20),
     FX_CONST(0.2), FX_CONST(0.7), FX_CONST(1.5), {0, 0, 0}, {0, 0, 0}, 1, FXRT_FRESNEL_OFF, FXRT_PATTERN_NONE,
     0, 0},
    {FXRT_RGB(0.6, 0.6, 0.6), {0, 0, 0}, 0, FX_CONST(0.2), FX_CONST(0.2), FX_CONST(0.3), FX_CONST(20),
     FX_CONST(0.2), FX_CONST(0.7), FX_CONST(1.5), {0, 0, 0}, {0, 0, 0}, 1, FXRT_FRESNEL_OFF, FXRT_PATTERN_NONE,
     0, 0},
};
static fxrt_material materials[FXRT_COUNT(base_materials)];
static const fxrt_sphere spheres[] = {{FXRT_VEC3(-1.5, 1, 0), FX_CONST(1), 1}};
static const fxrt_plane planes[] = {{FXRT_VEC3(0, 1, 0), 0, 0}};
static const fx_vec3 vertices[] = {FXRT_VEC3(-3, 0, 4), FXRT_VEC3(3, 0, 4), FXRT_VEC3(3, 3, 4),
                                   FXRT_VEC3(-3, 3, 4)};
static const fxrt_polygon polygons[] = {{0, 4, 2}};
static const fxrt_patch patches[] = {{{FXRT_VEC3(0.2, 0, -1), FXRT_VEC3(1.6, 0, -1), FXRT_VEC3(0.9, 1.5, -1)},
                                      {FXRT_VEC3(-0.3, 0, -1), FXRT_VEC3(0.3, 0, -1), FXRT_VEC3(0, 0.3, -1)},
                                      0}};
static const fxrt_cone cones[] = {{FXRT_VEC3(2, 0, 1), FXRT_VEC3(2, 2, 1), FX_CONST(0.6), FX_CONST(0.2), 0}};
static const fxrt_light base_lights[] = {FXRT_POINT_LIGHT(FXRT_VEC3(4, 8, -6), FXRT_RGB(1, 1, 1)),
                                         FXRT_POINT_LIGHT(FXRT_VEC3(-4, 6, -3), FXRT_RGB(0.5, 0.5, 0.5))};
static fxrt_light lights[FXRT_COUNT(base_lights)];

static fxrt_plane_fit polygon_fits[1], patch_fits[1];
static fxrt_cone_fit cone_fits[1];

static uint32_t has(const char *kinds, char kind)
{
    return strchr(kinds, kind) ? 1u : 0u;
}

/* the scene with the kinds named in `kinds` (see the usage above) */
static void make_scene(fxrt_scene *s, const char *kinds)
{
    memset(s, 0, sizeof *s);
    memcpy(materials, base_materials, sizeof materials);
    memcpy(lights, base_lights, sizeof lights);
    if (has(kinds, 'k')) {
        materials[0].pattern = FXRT_PATTERN_CHECKER;
        materials[0].pattern_scale = FX_ONE;
        materials[0].color2 = fx_vec3_make(FX_CONST(0.9), FX_CONST(0.9), FX_CONST(0.2));
    }
    if (has(kinds, 'a'))
        materials[1].absorption = fx_vec3_make(FX_CONST(0.2), FX_CONST(0.6), FX_CONST(1.2));
    if (has(kinds, 'd'))
        materials[1].abbe = FX_CONST(20);
    if (has(kinds, 'g'))
        materials[1].gloss = FX_CONST(30);
    if (has(kinds, 'x'))
        materials[1].fresnel = FXRT_FRESNEL_EXACT;
    if (has(kinds, 'h'))
        materials[2].fresnel = FXRT_FRESNEL_SCHLICK;
    if (has(kinds, 'o')) {
        lights[1].shape = FXRT_LIGHT_ON_SPHERE;
        lights[1].sphere = 0;
    }
    if (has(kinds, 'r')) {
        lights[1].shape = FXRT_LIGHT_SPHERE;
        lights[1].radius = FX_CONST(1.5);
        lights[1].samples = 2;
    }
    if (has(kinds, 'q')) {
        lights[1].shape = FXRT_LIGHT_RECT;
        lights[1].edge_u = fx_vec3_make(FX_CONST(2), 0, 0);
        lights[1].edge_v = fx_vec3_make(0, 0, FX_CONST(2));
        lights[1].samples = 2;
    }
    s->materials = materials;
    s->spheres = spheres;
    s->planes = planes;
    s->polygons = polygons;
    s->vertices = vertices;
    s->patches = patches;
    s->cones = cones;
    s->lights = lights;
    s->material_count = FXRT_COUNT(materials);
    s->vertex_count = FXRT_COUNT(vertices);
    s->light_count = FXRT_COUNT(lights);
    s->sphere_count = has(kinds, 's');
    s->plane_count = has(kinds, 'l');
    s->polygon_count = has(kinds, 'p');
    s->patch_count = has(kinds, 't');
    s->cone_count = has(kinds, 'c');
    s->ambient = fx_vec3_make(FX_CONST(0.1), FX_CONST(0.1), FX_CONST(0.1));
    s->background = fx_vec3_make(FX_CONST(0.1), FX_CONST(0.2), FX_CONST(0.4));
    s->camera.from = fx_vec3_make(0, FX_CONST(2), FX_CONST(-8));
    s->camera.at = fx_vec3_make(0, FX_CONST(1), 0);
    s->camera.up = fx_vec3_make(0, FX_ONE, 0);
    s->camera.fov = FX_CONST(50);
    s->camera.kind = FXRT_CAMERA_PINHOLE;
    if (has(kinds, 'e')) {
        s->camera.lens_radius = FX_CONST(0.2);
        s->camera.focus = FX_CONST(8);
    }
}

static fxrt_status prepare(fxrt_scene *s)
{
    fxrt_scene_fits fits = {polygon_fits, patch_fits, cone_fits};
    return fxrt_scene_prepare(s, &fits, NULL);
}

/* ---- the NFF text of one part: NFF_VIEW's 8 lines, then NFF_HEAD's f and a
 * primitive's keyword at line 10, column 3, or a directive at line 9 ---- */

#define NFF_VIEW "v\nfrom 0 0 -5\nat 0 0 0\nup 0 1 0\nangle 40\nhither 1\nresolution 8 8\nl 1 1 -1\n"
#define NFF_HEAD NFF_VIEW "f 1 0 0 1 0 0 0 0\n  "
/* the geometry of the scenes of material and light features: a kind the build has */
#if FXRT_SPHERES
#define GEOMETRY "s"
#define NFF_GEOMETRY "s 0 0 0 1\n"
#else
#define GEOMETRY "l"
#define NFF_GEOMETRY "p 3\n0 0 0\n1 0 0\n0 1 0\n"
#endif

static fxrt_status load_nff(const char *text, fxrt_nff_info *info)
{
    static fxrt_material m[8];
    static fxrt_sphere s[8];
    static fxrt_polygon p[8];
    static fx_vec3 v[16];
    static fxrt_patch t[8];
    static fxrt_cone c[8];
    static fxrt_light l[8];
    static fxrt_plane_fit pf[8], tf[8];
    static fxrt_cone_fit cf[8];
    fxrt_nff_arrays arrays = {m, s, p, v, t, c, l, pf, tf, cf, {8, 8, 8, 16, 8, 8, 8}};
    fxrt_nff_options options;
    fxrt_scene scene;
    fxrt_nff_defaults(&options);
    return fxrt_nff_load_buffer(text, strlen(text), &options, &arrays, &scene, info);
}

/* Where the NFF reader must stop for a part left out */
typedef struct nff_case {
    const char *text; /* NULL for the parts NFF has no words for */
    uint32_t line, column;
} nff_case;

/* The NFF text of a part is refused when `in` is 0, at its place, the switch
 * named; accepted when 1. */
static void check_nff(const char *name, int in, nff_case nff, const char *switch_name)
{
    static fxrt_nff_info info;
    char what[320];
    fxrt_status status = load_nff(nff.text, &info);
    snprintf(what, sizeof what, "%s (%s %d): the NFF reader says '%s' at %u:%u: %.90s", name, switch_name, in,
            fxrt_status_text(status), (unsigned)info.error.line, (unsigned)info.error.column, info.error.message);
    if (in) {
        expect(status == FXRT_OK, what);
    } else {
        char says[64];
        snprintf(says, sizeof says, "(%s 0)", switch_name);
        expect(status == FXRT_ERR_FEATURE && info.error.status == status &&
                   info.error.problem == FXRT_NFF_PROBLEM_NONE && info.error.line == nff.line &&
                   info.error.column == nff.column && strstr(info.error.message, says) &&
                   strstr(info.error.message, " left out of this build "),
               what);
    }
}

/* One part: the hand-made scene with it (`kinds`) and its NFF text are refused
 * when `in` is 0, at `part` `index`, accepted when 1. */
static void check_kind(const char *name, int in, const char *kinds, uint8_t part, uint32_t index,
                       nff_case nff, const char *switch_name)
{
    char what[320];
    fxrt_scene s;
    fxrt_scene_fault fault = {99, 99};
    fxrt_status status;
    make_scene(&s, kinds);
    status = fxrt_scene_check(&s, &fault);
    snprintf(what, sizeof what, "%s (%s %d): fxrt_scene_check says '%s', part %s %u", name, switch_name, in,
            fxrt_status_text(status), fxrt_scene_part_name(fault.part), (unsigned)fault.index);
    expect(in ? status == FXRT_OK : status == FXRT_ERR_FEATURE && fault.part == part && fault.index == index,
           what);
    status = prepare(&s);
    snprintf(what, sizeof what, "%s (%s %d): fxrt_scene_prepare says '%s'", name, switch_name, in, fxrt_status_text(status));
    expect(status == (in ? FXRT_OK : FXRT_ERR_FEATURE), what);
    /* (the directives' texts, at line 9, a build without them refuses at the '#') */
    if (nff.text && (FXRT_NFF_DIRECTIVES || nff.line != 9))
        check_nff(name, in, nff, switch_name);
}

static void check_bvh(void)
{
    static fxrt_bvh_node nodes[FXRT_BVH_NODE_CAPACITY(8)];
    static fxrt_bvh_ref refs[8];
    fxrt_bvh bvh;
    fxrt_scene s;
    fxrt_scene_fault fault = {99, 99};
    fxrt_status status;
    char what[320], kinds[8] = "";
    /* every bounded kind the build has */
    strcat(kinds, FXRT_SPHERES ? "s" : "");
    strcat(kinds, FXRT_POLYGONS ? "p" : "");
    strcat(kinds, FXRT_PATCHES ? "t" : "");
    strcat(kinds, FXRT_CONES ? "c" : "");
    make_scene(&s, kinds);
    expect(prepare(&s) == FXRT_OK, "the scene of the kinds the build has is prepared");
    status = fxrt_bvh_build(&bvh, &s, nodes, FXRT_COUNT(nodes), refs, FXRT_COUNT(refs));
    snprintf(what, sizeof what, "fxrt_bvh_build (FXRT_BVH %d) says '%s'", FXRT_BVH, fxrt_status_text(status));
    expect(status == (FXRT_BVH ? FXRT_OK : FXRT_ERR_FEATURE), what);
    s.bvh = &bvh;
    status = fxrt_scene_check(&s, &fault);
    snprintf(what, sizeof what, "a scene with a BVH (FXRT_BVH %d): fxrt_scene_check says '%s', part %s", FXRT_BVH,
            fxrt_status_text(status), fxrt_scene_part_name(fault.part));
    expect(FXRT_BVH ? status == FXRT_OK : status == FXRT_ERR_FEATURE && fault.part == FXRT_PART_SCENE, what);
}

/* Every camera kind: a scene with it is refused (the camera part) when the
 * build leaves it out (FXRT_CAMERA_MASK), accepted when it has it; every sampling
 * mode likewise by fxrt_render and fxrt_trace_pixel (FXRT_SAMPLING_MASK). */
static void check_masks(void)
{
    static uint8_t workspace[FXRT_RENDER_WORKSPACE(4)];
    static fxrt_ppm ppm;
    fxrt_row_output rows = {fxrt_ppm_row, &ppm};
    fxrt_scene s;
    fxrt_scene_fault fault;
    fxrt_render_options options;
    fxrt_status status, want;
    fx_vec3 color;
    char what[320];
    uint8_t k;
    make_scene(&s, GEOMETRY);
    for (k = 0; k < FXRT_CAMERA_KINDS; k++) {
        s.camera.kind = k;
        fault.part = 99;
        status = fxrt_scene_check(&s, &fault);
        snprintf(what, sizeof what, "a %s camera (FXRT_CAMERA_MASK 0x%02X): fxrt_scene_check says '%s', part %s",
                fxrt_camera_kind_name(k), (unsigned)FXRT_CAMERA_MASK, fxrt_status_text(status),
                fxrt_scene_part_name(fault.part));
        expect(FXRT_HAS_CAMERA(k) ? status == FXRT_OK
                                  : status == FXRT_ERR_FEATURE && fault.part == FXRT_PART_CAMERA,
               what);
        expect(prepare(&s) == (FXRT_HAS_CAMERA(k) ? FXRT_OK : FXRT_ERR_FEATURE), what);
    }
    s.camera.kind = FXRT_CAMERA_KINDS;
    expect(fxrt_scene_check(&s, NULL) == FXRT_ERR_SCENE, "a camera kind beyond the enum is a fault of the scene");
    make_scene(&s, GEOMETRY);
    s.camera.kind = FXRT_HAS_CAMERA(FXRT_CAMERA_PINHOLE) ? FXRT_CAMERA_PINHOLE : FXRT_CAMERA_CYLINDER;
    expect(prepare(&s) == FXRT_OK || !FXRT_HAS_CAMERA(s.camera.kind), "the scene of the masks is prepared");
    for (k = 0; k < FXRT_SAMPLINGS; k++) {
        fxrt_render_defaults(&options);
        options.width = options.height = 4;
        options.sampling = k;
        want = FXRT_HAS_SAMPLING(k) ? FXRT_OK : FXRT_ERR_FEATURE;
        status = fxrt_ppm_begin(&ppm, to_nothing, NULL, 4, 4, 0);
        if (status == FXRT_OK)
            status = fxrt_render(&s, &options, workspace, sizeof workspace, &rows, NULL);
        snprintf(what, sizeof what, "%s sampling (FXRT_SAMPLING_MASK 0x%02X): fxrt_render says '%s'", fxrt_sampling_name(k),
                (unsigned)FXRT_SAMPLING_MASK, fxrt_status_text(status));
        expect(status == want, what);
        status = fxrt_trace_pixel(&s, &options, 1, 1, NULL, &color);
        snprintf(what, sizeof what, "%s sampling (FXRT_SAMPLING_MASK 0x%02X): fxrt_trace_pixel says '%s'", fxrt_sampling_name(k),
                (unsigned)FXRT_SAMPLING_MASK, fxrt_status_text(status));
        expect(status == want, what);
    }
}

/* FXRT_TEXT: text read into values, or FXRT_ERR_FEATURE from each reader of it
 * (fx_parse with nothing consumed); the names of values in every build */
static void check_text(void)
{
    fxrt_status want = FXRT_TEXT ? FXRT_OK : FXRT_ERR_FEATURE, status = FXRT_ERR_ARGUMENT;
    fx_real v = 0;
    size_t used = 99;
    uint8_t k = 0;
    expect(fx_parse("1.5", 3, &v, &used) == want && used == (FXRT_TEXT ? 3u : 0u) &&
               (!FXRT_TEXT || v == FX_CONST(1.5)),
           "fx_parse (FXRT_TEXT)");
    expect(fxrt_status_from_text("feature left out of this build", &status) == want &&
               (!FXRT_TEXT || status == FXRT_ERR_FEATURE),
           "fxrt_status_from_text (FXRT_TEXT)");
    expect(fxrt_sampling_from_name("corners", &k) == want && fxrt_camera_kind_from_name("ortho", &k) == want &&
               fxrt_kind_from_name("plane", &k) == want && fxrt_ray_kind_from_name("shadow", &k) == want &&
               fxrt_nff_lighting_from_name("raw", &k) == want,
           "the *_from_name functions (FXRT_TEXT)");
    expect(strcmp(fxrt_sampling_name(FXRT_SAMPLING_CORNERS), "corners") == 0, "a value's name");
}

static int check(void)
{
    static const nff_case none = {NULL, 0, 0};
    static const nff_case sphere = {NFF_HEAD "s 0 0 0 1\n", 10, 3};
    static const nff_case polygon = {NFF_HEAD "p 3\n0 0 0\n1 0 0\n0 1 0\n", 10, 3};
    static const nff_case patch = {NFF_HEAD "pp 3\n0 0 0 0 0 -1\n1 0 0 0 0 -1\n0 1 0 0 0 -1\n", 10, 3};
    static const nff_case cone = {NFF_HEAD "c\n0 0 0 1\n0 1 0 0.5\n", 10, 3};
    /* the directive's word: abbe at column 7, sphere and rect at 13 */
    static const nff_case abbe = {NFF_VIEW "#fxrt abbe 20\nf 1 1 1 0.5 0.2 10 0.8 1.5\n" NFF_GEOMETRY, 9, 7};
    static const nff_case ball = {NFF_VIEW "#fxrt light sphere 0.5 2\nl 2 2 -2\nf 1 0 0 1 0 0 0 0\n" NFF_GEOMETRY,
                                  9, 13};
    static const nff_case rect = {
        NFF_VIEW "#fxrt light rect 1 0 0 0 1 0 2\nl 2 2 -2\nf 1 0 0 1 0 0 0 0\n" NFF_GEOMETRY, 9, 13};
    /* gloss and lens at column 7; a directive at its '#' (line 9, column 1) */
    static const nff_case gloss = {NFF_VIEW "#fxrt gloss 20\nf 1 1 1 0.5 0.2 10 0.8 1.5\n" NFF_GEOMETRY, 9, 7};
    static const nff_case lens = {NFF_VIEW "#fxrt lens 0.1 5\nf 1 0 0 1 0 0 0 0\n" NFF_GEOMETRY, 9, 7};
    static const nff_case directive = {NFF_VIEW "#fxrt gloss 20\nf 1 1 1 0.5 0.2 10 0.8 1.5\n" NFF_GEOMETRY, 9, 1};
    static const nff_case comments = {NFF_VIEW "# fxrt gloss 20\n#fxrtx 1\nf 1 0 0 1 0 0 0 0\n" NFF_GEOMETRY, 0, 0};
    check_kind("a sphere", FXRT_SPHERES, "s", FXRT_PART_SPHERE, 0, sphere, "FXRT_SPHERES");
    check_kind("a plane", FXRT_PLANES, "l", FXRT_PART_PLANE, 0, none, "FXRT_PLANES");
    check_kind("a polygon", FXRT_POLYGONS, "p", FXRT_PART_POLYGON, 0, polygon, "FXRT_POLYGONS");
    check_kind("a patch", FXRT_PATCHES, "t", FXRT_PART_PATCH, 0, patch, "FXRT_PATCHES");
    check_kind("a cone", FXRT_CONES, "c", FXRT_PART_CONE, 0, cone, "FXRT_CONES");
    /* NFF has no words for patterns or absorption */
    check_kind("a checker pattern", FXRT_PATTERNS, GEOMETRY "k", FXRT_PART_MATERIAL, 0, none, "FXRT_PATTERNS");
    check_kind("an absorption", FXRT_BEER_LAMBERT, GEOMETRY "a", FXRT_PART_MATERIAL, 1, none, "FXRT_BEER_LAMBERT");
    check_kind("an Abbe number", FXRT_DISPERSION, GEOMETRY "d", FXRT_PART_MATERIAL, 1, abbe, "FXRT_DISPERSION");
    check_kind("a sphere light", FXRT_AREA_LIGHTS, GEOMETRY "r", FXRT_PART_LIGHT, 1, ball, "FXRT_AREA_LIGHTS");
    check_kind("a rect light", FXRT_AREA_LIGHTS, GEOMETRY "q", FXRT_PART_LIGHT, 1, rect, "FXRT_AREA_LIGHTS");
    /* (NFF has no words for a light on a sphere or the Fresnel modes) */
    check_kind("a light on a sphere", FXRT_SPHERES, GEOMETRY "o", FXRT_PART_LIGHT, 1, none, "FXRT_SPHERES");
    check_kind("a gloss", FXRT_GLOSS, GEOMETRY "g", FXRT_PART_MATERIAL, 1, gloss, "FXRT_GLOSS");
    check_kind("exact Fresnel terms", FXRT_EXACT_FRESNEL, GEOMETRY "x", FXRT_PART_MATERIAL, 1, none,
               "FXRT_EXACT_FRESNEL");
    check_kind("Schlick's Fresnel terms", FXRT_SCHLICK_FRESNEL, GEOMETRY "h", FXRT_PART_MATERIAL, 2, none,
               "FXRT_SCHLICK_FRESNEL");
    check_kind("a thin lens", FXRT_LENS, GEOMETRY "e", FXRT_PART_CAMERA, 0, lens, "FXRT_LENS");
    if (FXRT_GLOSS)
        check_nff("a directive", FXRT_NFF_DIRECTIVES, directive, "FXRT_NFF_DIRECTIVES");
    check_nff("comments like a directive", 1, comments, "FXRT_NFF_DIRECTIVES");
    check_bvh();
    check_masks();
    check_text();
    expect(strcmp(fxrt_status_text(FXRT_ERR_FEATURE), "feature left out of this build") == 0,
           "the status's text");
    if (failures == 0)
        printf("the build refuses what it leaves out and takes the rest\n");
    return failures ? 1 : 0;
}

static int to_file(void *context, const uint8_t *bytes, size_t count)
{
    return fwrite(bytes, 1, count, (FILE *)context) == count ? 0 : -1;
}

static int render(const char *kinds, const char *path)
{
    static uint8_t workspace[FXRT_RENDER_WORKSPACE(WIDTH)];
    static fxrt_bvh_node nodes[FXRT_BVH_NODE_CAPACITY(8)];
    static fxrt_bvh_ref refs[8];
    fxrt_bvh bvh;
    fxrt_scene s;
    fxrt_render_options options;
    fxrt_ppm ppm;
    fxrt_row_output rows = {fxrt_ppm_row, &ppm};
    fxrt_status status;
    FILE *out;
    make_scene(&s, kinds);
    status = prepare(&s);
    if (status == FXRT_OK && FXRT_BVH) {
        status = fxrt_bvh_build(&bvh, &s, nodes, FXRT_COUNT(nodes), refs, FXRT_COUNT(refs));
        s.bvh = &bvh;
    }
    fxrt_render_defaults(&options);
    options.width = WIDTH;
    options.height = HEIGHT;
    options.trace.depth = 4; /* the tiny profile's depth, so that every build draws the same tree */
    out = fopen(path, "wb");
    if (!out)
        return 1;
    if (status == FXRT_OK)
        status = fxrt_ppm_begin(&ppm, to_file, out, WIDTH, HEIGHT, 0);
    if (status == FXRT_OK)
        status = fxrt_render(&s, &options, workspace, sizeof workspace, &rows, NULL);
    if (fclose(out) != 0 && status == FXRT_OK)
        status = FXRT_ERR_OUTPUT;
    if (status != FXRT_OK) {
        printf("FAIL: the scene of '%s' does not render: %s\n", kinds, fxrt_status_text(status));
        return 1;
    }
    return 0;
}

int main(int argc, char **argv)
{
    if (argc == 2 && strcmp(argv[1], "check") == 0)
        return check();
    if (argc == 4 && strcmp(argv[1], "render") == 0)
        return render(argv[2], argv[3]);
    printf("usage: probe check | probe render KINDS OUT.ppm\n");
    return 2;
}
