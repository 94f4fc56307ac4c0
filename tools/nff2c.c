/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* nff2c.c - turns an NFF file into C source: the scene as const tables, with its
 * derived data (the supporting planes and cone frames) already computed, as a
 * built-in scene (fxrt_builtin).  A board then renders the scene from flash: no
 * parser, and no RAM for the scene.
 *
 *     nff2c [--name NAME] [--spd] [--two-sided] [--lighting spd|notes|raw]
 *           [--scale K] [--strict] [--no-bvh] [-o FILE.c] SCENE.nff
 *
 * The tables hold the values the fixed build's reader produces (every number
 * is written as the exact decimal of its Q16.16 value, so FX_CONST gives the
 * same bits back), so a board renders exactly what `fxrt SCENE.nff` renders with
 * the same options.  The render settings are the desktop's for an NFF file:
 * the file's resolution (or 512x512) and the library's defaults, or with --spd
 * the SPD procedure's.  Exit status 0, 1 on an error of the file, 2 on a usage
 * error; the output is written under a temporary name and renamed when complete
 * (output_file.h: links, signals).
 *
 * The tables also hold the BVH that fxrt_bvh_build makes of the scene (unless
 * --no-bvh), so a board traverses the tree from flash instead of testing every
 * primitive.  It is compiled in for the fixed number type only: its boxes are
 * the fixed build's, padded to be conservative for the fixed geometry and the
 * fixed slab test.  The same tables compiled for float or double give each
 * value as the nearest float of the fixed decimal, in which no such bound has
 * been shown to hold, so there the scene has no tree (brute force, the same
 * answers) rather than one that might cull a primitive it should not.
 */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fxrt.h"
#include "fxrt_builtin.h"
#include "heap_bvh.h"
#include "fxrt_nff.h"
#include "fxrt_render.h"
#include "nff_file.h"
#include "output_file.h"

#if FXRT_NUMBER != FXRT_NUMBER_FIXED
#error "nff2c writes the fixed build's values: build it with the fixed library"
#endif

static const char *program = "nff2c";

static void usage_error(const char *format, ...)
{
    va_list args;
    va_start(args, format);
    cli_usage_exit(program, format, args);
    va_end(args); /* not reached: cli_usage_exit exits */
}

static void help(void)
{
    printf("usage: %s [options] SCENE.nff\n"
           "Writes the NFF scene as C source: const tables of the scene and its derived\n"
           "data, and `const fxrt_builtin fxrt_builtin_NAME`, for a board to render from\n"
           "flash with no parser (see README: NFF scenes on a board).\n"
           "\n"
           "  --name NAME         the scene's name, a C identifier (default: the file's\n"
           "                      name without folder and .nff, e.g. balls_2)\n"
           "  -o FILE             the C file to write, '-' for standard output (the default);\n"
           "                      a symbolic link stays a link, the file it leads to is\n"
           "                      written; never the scene file\n"
           "  --spd               the SPD procedure: 512x512, one-sided opaque surfaces,\n"
           "                      corner sampling, depth 5, no adaptive cut-off, a reflection\n"
           "                      ray at every reflective or transmitting hit (as fxrt --spd)\n"
           "  --two-sided         opaque surfaces seen from both sides also with --spd\n"
           "  --lighting KIND     spd (default), notes or raw (as fxrt --lighting)\n"
           "  --scale K           coordinates times 2^K (%d..%d) instead of the reader's choice\n"
           "  --strict            polygons without area and primitives under 64 ulps across are\n"
           "                      errors, not left out or kept with a warning\n"
           "  --no-bvh            no BVH in the tables: the board tests every primitive\n"
           "                      for every ray (by default the tables hold the tree that\n"
           "                      fxrt builds at run time, for the fixed build only: with\n"
           "                      FXRT_NUMBER float or double the same file compiles\n"
           "                      without it, as its fixed boxes are not shown to bound\n"
           "                      the float geometry)\n"
           "  --help, -h          this text\n"
           "  --version           the version of fxrt that writes the tables\n"
           "An option's value may also follow it after '=', e.g. --name=balls.\n"
           "\n"
           "Exit status: 0 done, 1 the file has an error or the output cannot be written\n"
           "(nothing is left half-written), 2 usage error.\n",
           program, FXRT_NFF_SCALE_MIN, FXRT_NFF_SCALE_MAX);
}

/* The exact decimal of a Q16.16 value (at most 16 decimals), so FX_CONST of it
 * gives the same bits in the fixed build. */
static void real(FILE *out, fx_real v)
{
    char text[48];
    size_t n = (size_t)snprintf(text, sizeof text, "%.16f", (double)v / 65536.0);
    while (n > 1 && text[n - 1] == '0')
        n--;
    if (text[n - 1] == '.')
        n--;
    text[n] = '\0';
    fprintf(out, "FX_CONST(%s)", text);
}

/* The file name as it may appear in a C comment and string: letters, digits and
 * ._- kept, anything else as '_'. */
static void printable(const char *name, char *shown, size_t size)
{
    size_t i;
    for (i = 0; name[i] && i + 1 < size; i++) {
        char c = name[i];
        int keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                   c == '.' || c == '_' || c == '-';
        shown[i] = keep ? c : '_';
    }
    shown[i] = '\0';
}

static void vec(FILE *out, fx_vec3 v)
{
    fputc('{', out);
    real(out, v.x);
    fputs(", ", out);
    real(out, v.y);
    fputs(", ", out);
    real(out, v.z);
    fputc('}', out);
}

/* Writes entry i of one of the scene's arrays as a line of its table. */
typedef void table_entry(FILE *out, const fxrt_scene *s, uint32_t i);

/* "static const TYPE FXRT_FLASH NAME[count] = {", the count entries, "};": a
 * table in program memory where the target puts FXRT_FLASH tables there
 * (fxrt_flash.h; the fxrt_scene and fxrt_builtin stay ordinary const data).
 * With no entries, a table of the one line `empty` when given (ISO C has no
 * empty initialiser, and the scene points at the table: one unused entry),
 * else none. */
static void write_table(FILE *out, const char *type, const char *name, uint32_t count, table_entry *entry,
                        const fxrt_scene *s, const char *empty)
{
    uint32_t i;
    if (!count && !empty)
        return;
    fprintf(out, "static const %s FXRT_FLASH %s[%u] = {\n", type, name, count ? count : 1);
    if (!count)
        fputs(empty, out);
    for (i = 0; i < count; i++)
        entry(out, s, i);
    fputs("};\n\n", out);
}

static void material_entry(FILE *out, const fxrt_scene *s, uint32_t i)
{
    const fxrt_material *m = &s->materials[i];
    /* one statement for each line of the entry */
    fputs("    {.color = ", out), vec(out, m->color), fputs(", .color2 = ", out), vec(out, m->color2),
        fputs(", .pattern_scale = ", out), real(out, m->pattern_scale);
    fputs(",\n     .ambient = ", out), real(out, m->ambient), fputs(", .diffuse = ", out), real(out, m->diffuse),
        fputs(", .specular = ", out), real(out, m->specular), fputs(", .shine = ", out), real(out, m->shine);
    fputs(",\n     .reflect = ", out), real(out, m->reflect), fputs(", .transmit = ", out), real(out, m->transmit),
        fputs(", .ior = ", out), real(out, m->ior);
    fputs(",\n     .absorption = ", out), vec(out, m->absorption), fputs(", .emission = ", out),
        vec(out, m->emission);
    fprintf(out, ",\n     .two_sided = %u, .fresnel = %u, .pattern = %u", m->two_sided, m->fresnel, m->pattern),
        fputs(", .gloss = ", out), real(out, m->gloss), fputs(", .abbe = ", out), real(out, m->abbe),
        fputs("},\n", out);
}

/* {v, r, material}: a sphere (centre, radius) and a plane (normal, offset) alike */
static void point_size_entry(FILE *out, fx_vec3 v, fx_real r, unsigned material)
{
    fputs("    {", out), vec(out, v), fputs(", ", out);
    real(out, r), fprintf(out, ", %u},\n", material);
}

static void sphere_entry(FILE *out, const fxrt_scene *s, uint32_t i)
{
    point_size_entry(out, s->spheres[i].center, s->spheres[i].radius, s->spheres[i].material);
}

static void plane_entry(FILE *out, const fxrt_scene *s, uint32_t i)
{
    point_size_entry(out, s->planes[i].normal, s->planes[i].offset, s->planes[i].material);
}

static void polygon_entry(FILE *out, const fxrt_scene *s, uint32_t i)
{
    const fxrt_polygon *p = &s->polygons[i];
    fprintf(out, "    {%u, %u, %u},\n", p->first, p->count, p->material);
}

static void vertex_entry(FILE *out, const fxrt_scene *s, uint32_t i)
{
    fputs("    ", out), vec(out, s->vertices[i]), fputs(",\n", out);
}

static void patch_entry(FILE *out, const fxrt_scene *s, uint32_t i)
{
    const fxrt_patch *p = &s->patches[i];
    int k;
    fputs("    {{", out);
    for (k = 0; k < 3; k++)
        vec(out, p->vertex[k]), fputs(k < 2 ? ", " : "}, {", out);
    for (k = 0; k < 3; k++)
        vec(out, p->normal[k]), fputs(k < 2 ? ", " : "}, ", out);
    fprintf(out, "%u},\n", p->material);
}

static void cone_entry(FILE *out, const fxrt_scene *s, uint32_t i)
{
    const fxrt_cone *c = &s->cones[i];
    fputs("    {", out), vec(out, c->base), fputs(", ", out), vec(out, c->apex);
    fputs(", ", out), real(out, c->base_radius), fputs(", ", out), real(out, c->apex_radius);
    fprintf(out, ", %u},\n", c->material);
}

static void light_entry(FILE *out, const fxrt_scene *s, uint32_t i)
{
    const fxrt_light *l = &s->lights[i];
    fputs("    {.position = ", out), vec(out, l->position);
    fputs(", .color = ", out), vec(out, l->color);
    fprintf(out, ", .sphere = %lu,\n     .edge_u = ", (unsigned long)l->sphere), vec(out, l->edge_u);
    fputs(", .edge_v = ", out), vec(out, l->edge_v);
    fputs(", .radius = ", out), real(out, l->radius);
    fprintf(out, ", .shape = %u, .samples = %u},\n", l->shape, l->samples);
}

static void plane_fit_entry(FILE *out, const fxrt_plane_fit *f)
{
    fputs("    {", out), vec(out, f->normal), fputs(", ", out), real(out, f->offset);
    fprintf(out, ", %u, %u},\n", f->axis, f->valid);
}

static void polygon_fit_entry(FILE *out, const fxrt_scene *s, uint32_t i)
{
    plane_fit_entry(out, &s->polygon_fits[i]);
}

static void patch_fit_entry(FILE *out, const fxrt_scene *s, uint32_t i)
{
    plane_fit_entry(out, &s->patch_fits[i]);
}

static void cone_fit_entry(FILE *out, const fxrt_scene *s, uint32_t i)
{
    const fxrt_cone_fit *f = &s->cone_fits[i];
    fputs("    {", out), vec(out, f->axis), fputs(", ", out), real(out, f->length);
    fputs(", ", out), real(out, f->slope), fprintf(out, ", %u},\n", f->valid);
}

/* The scene's arrays, each as the table that write_scene points at; the
 * vertices only for polygons (patches hold their own corners). */
static void write_arrays(FILE *out, const fxrt_scene *s)
{
    write_table(out, "fxrt_material", "materials", s->material_count, material_entry, s, "    {.diffuse = 0},\n");
    write_table(out, "fxrt_sphere", "spheres", s->sphere_count, sphere_entry, s, NULL);
    write_table(out, "fxrt_plane", "planes", s->plane_count, plane_entry, s, NULL);
    write_table(out, "fxrt_polygon", "polygons", s->polygon_count, polygon_entry, s, NULL);
    write_table(out, "fx_vec3", "vertices", s->polygon_count ? s->vertex_count : 0, vertex_entry, s, NULL);
    write_table(out, "fxrt_patch", "patches", s->patch_count, patch_entry, s, NULL);
    write_table(out, "fxrt_cone", "cones", s->cone_count, cone_entry, s, NULL);
    write_table(out, "fxrt_light", "lights", s->light_count, light_entry, s, "    {.shape = FXRT_LIGHT_POINT},\n");
    write_table(out, "fxrt_plane_fit", "polygon_fits", s->polygon_count, polygon_fit_entry, s, NULL);
    write_table(out, "fxrt_plane_fit", "patch_fits", s->patch_count, patch_fit_entry, s, NULL);
    write_table(out, "fxrt_cone_fit", "cone_fits", s->cone_count, cone_fit_entry, s, NULL);
}

/* The tree fxrt_bvh_build made of the scene, inside #if FXRT_NUMBER ==
 * FXRT_NUMBER_FIXED (see the head of this file for why).  There fx_real is
 * int32_t, so the boxes are written as raw Q16.16 integers: exactly the bits the
 * build computed, with no decimal to round.  Designated initialisers, so that a
 * renamed field of fxrt_bvh_node is a compile error rather than a wrong tree. */
static void write_bvh(FILE *out, const fxrt_bvh *bvh)
{
    static const char *const kinds[] = {"FXRT_KIND_SPHERE", "FXRT_KIND_PLANE", "FXRT_KIND_POLYGON",
                                        "FXRT_KIND_PATCH", "FXRT_KIND_CONE"};
    uint32_t i;
    int a;
    fprintf(out, "/* The BVH over the %u bounded primitives, as fxrt builds it at run time: %u nodes,\n"
                 " * depth %u.  Fixed build only; boxes in raw Q16.16 (the value times 65536). */\n",
            bvh->ref_count, bvh->node_count, bvh->depth);
    fputs("#if FXRT_NUMBER == FXRT_NUMBER_FIXED\n", out);
    /* The traversal's stack holds FXRT_BVH_MAX_DEPTH + 1 entries: a library
     * built with a lower bound than this tree's depth must not traverse it. */
    fprintf(out, "#if FXRT_BVH_MAX_DEPTH < %u\n"
                 "#error \"the tree is deeper than this library traverses: write the tables again\"\n"
                 "#endif\n",
            bvh->depth);
    fprintf(out, "static const fxrt_bvh_node FXRT_FLASH bvh_nodes[%u] = {\n", bvh->node_count);
    for (i = 0; i < bvh->node_count; i++) {
        const fxrt_bvh_node *n = &bvh->nodes[i];
        fputs("    {.lo = {", out);
        for (a = 0; a < 3; a++)
            fprintf(out, "%ld%s", (long)n->lo[a], a < 2 ? ", " : "}, .hi = {");
        for (a = 0; a < 3; a++)
            fprintf(out, "%ld%s", (long)n->hi[a], a < 2 ? ", " : "}, ");
        fprintf(out, ".index = %lu, .count = %lu},\n", (unsigned long)n->index, (unsigned long)n->count);
    }
    fputs("};\n\n", out);
    fprintf(out, "static const fxrt_bvh_ref FXRT_FLASH bvh_refs[%u] = {\n", bvh->ref_count);
    for (i = 0; i < bvh->ref_count; i++) {
        const fxrt_bvh_ref *r = &bvh->refs[i];
        if (r->kind < sizeof kinds / sizeof kinds[0])
            fprintf(out, "    {.index = %lu, .kind = %s},\n", (unsigned long)r->index, kinds[r->kind]);
        else /* never made by the build; written as it is */
            fprintf(out, "    {.index = %lu, .kind = %u},\n", (unsigned long)r->index, r->kind);
    }
    fputs("};\n\n", out);
    fprintf(out, "static const fxrt_bvh bvh = {.nodes = bvh_nodes, .refs = bvh_refs,\n"
                 "    .node_count = %u, .ref_count = %u, .depth = %u};\n#endif\n\n",
            bvh->node_count, bvh->ref_count, bvh->depth);
}

static void write_scene(FILE *out, const fxrt_scene *s, const char *name, const char *source,
                        const fxrt_render_options *o, int has_bvh)
{
    const fxrt_camera *c = &s->camera;
#define ARRAY(count, array) ((count) ? (array) : "NULL")
    fprintf(out, "static const fxrt_scene scene = {\n");
    fprintf(out, "    materials, %s, %s, %s, %s, %s, %s, lights,\n", ARRAY(s->sphere_count, "spheres"),
            ARRAY(s->plane_count, "planes"), ARRAY(s->polygon_count, "polygons"),
            ARRAY(s->polygon_count, "vertices"), ARRAY(s->patch_count, "patches"),
            ARRAY(s->cone_count, "cones"));
    fprintf(out, "    %s, %s, %s,\n", ARRAY(s->polygon_count, "polygon_fits"),
            ARRAY(s->patch_count, "patch_fits"), ARRAY(s->cone_count, "cone_fits"));
#undef ARRAY
    fprintf(out, "    %u, %u, %u, %u, %u, %u, %u, %u,\n    ", s->material_count, s->sphere_count,
            s->plane_count, s->polygon_count, s->polygon_count ? s->vertex_count : 0, s->patch_count,
            s->cone_count, s->light_count);
    vec(out, s->background), fputs(",\n    ", out), vec(out, s->ambient);
    fputs(",\n    {", out), vec(out, c->from), fputs(", ", out), vec(out, c->at), fputs(", ", out);
    vec(out, c->up), fputs(",\n     ", out), real(out, c->fov), fputs(", ", out), real(out, c->hither);
    fprintf(out, ", %u, ", c->kind), real(out, c->lens_radius), fputs(", ", out), real(out, c->focus);
    fputs("},\n", out);
    if (has_bvh)
        fputs("#if FXRT_NUMBER == FXRT_NUMBER_FIXED\n    &bvh,\n#else\n    NULL,\n#endif\n};\n\n", out);
    else
        fputs("    NULL,\n};\n\n", out);
    fprintf(out, "const fxrt_builtin fxrt_builtin_%s = {\n", name);
    fprintf(out, "    \"%s\", \"from %s by nff2c\", &scene, %u, %u, %u, %u,\n    ", name, source,
            o->width, o->height, o->trace.depth, o->sampling);
    real(out, o->sample_offset), fputs(", ", out), real(out, o->trace.min_weight);
    fprintf(out, ", 1, %u, %u,\n};\n", o->grid, o->trace.spd);
}

static int valid_identifier(const char *s)
{
    const char *p;
    if (!*s || (*s >= '0' && *s <= '9'))
        return 0;
    for (p = s; *p; p++)
        if (!((*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z') || (*p >= '0' && *p <= '9') || *p == '_'))
            return 0;
    return p - s < 64;
}

int main(int argc, char **argv)
{
    const char *path = NULL, *output = NULL, *name = NULL, *base;
    char default_name[64], shown[64];
    int use_bvh = FXRT_BVH; /* a library without the tree (FXRT_BVH 0) writes none */
    nff_file_flags flags;
    cli args;
    fxrt_nff_options nff;
    fxrt_nff_info info;
    fxrt_render_options options;
    fxrt_scene scene;
    nff_file_arrays arrays;
    heap_bvh tree = {{0}, NULL, NULL};
    output_file file;
    FILE *out;

    nff_file_flags_init(&flags);
    cli_init(&args, argc, argv, usage_error);
    while (cli_next(&args)) {
        const char *a = args.option, *value;
        if (nff_file_flag(&args, &flags)) {
            continue;
        } else if (cli_flag(&args, "--help") || cli_flag(&args, "-h")) {
            help();
            return 0;
        } else if (cli_flag(&args, "--version")) {
            printf("%s %s (fixed Q16.16)\n", program, fxrt_version());
            return 0;
        } else if (cli_flag(&args, "--no-bvh")) {
            use_bvh = 0;
        } else if ((value = cli_value(&args, "-o")) != NULL) {
            output = value;
        } else if ((value = cli_value(&args, "--name")) != NULL) {
            name = value;
        } else if (a[0] == '-' && a[1]) {
            usage_error("unknown option '%s'", argv[args.i]);
        } else if (path) {
            usage_error("one scene file only ('%s' and '%s')", path, a);
        } else {
            path = a;
        }
    }
    if (!path)
        usage_error("no scene file");
    if (output && output_file_is(output, path)) /* before the file is read */
        usage_error("-o %s is the scene file %s: it would be overwritten", output, path);
    base = strrchr(path, '/') ? strrchr(path, '/') + 1 : path;
    if (!name) {
        nff_file_name(path, default_name, sizeof default_name);
        name = default_name;
    }
    if (!valid_identifier(name))
        usage_error("the scene's name must be a C identifier, not '%s' (use --name)", name);

    nff_file_options(&flags, &nff);
    if (nff_file_load(program, path, &nff, &arrays, &scene, &info))
        return 1;
    nff_file_render_options(&info, flags.spd, &options);
    /* on an error the arrays and the tree are freed too, so that LeakSanitizer
     * can check every exit */
    if ((use_bvh && heap_bvh_build(&tree, program, &scene)) || /* as fxrt builds it at run time */
        output_file_open(&file, program, output ? output : "-")) {
        nff_file_free(&arrays);
        heap_bvh_free(&tree);
        return 1;
    }
    out = file.stream;
    printable(base, shown, sizeof shown);
    fprintf(out, "/* %s.c - the NFF scene %s as const tables, written by tools/nff2c: do not edit.\n"
                 " * Coordinates are the file's times 2^%d; %u spheres, %u polygons, %u patches,\n"
                 " * %u cones, %u lights. */\n#include \"fxrt_builtin.h\"\n#include \"fxrt_bvh.h\"\n\n",
            name, shown, (int)info.scale_log2, scene.sphere_count, scene.polygon_count, scene.patch_count,
            scene.cone_count, scene.light_count);
    write_arrays(out, &scene);
    if (tree.bvh.node_count) /* none without bounded primitives: brute force over the planes */
        write_bvh(out, &tree.bvh);
    write_scene(out, &scene, name, shown, &options, tree.bvh.node_count > 0);
    nff_file_free(&arrays);
    heap_bvh_free(&tree);
    if (output_file_close(&file, program, 0))
        return 1;
    return 0;
}
