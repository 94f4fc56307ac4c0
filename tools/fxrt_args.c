/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* fxrt_args.c - fxrt's command line (see fxrt_args.h). */
#include "fxrt_args.h"

#include <errno.h>
#include <stddef.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fxrt.h"
#include "cli.h"
#include "film.h"
#include "output_file.h"

#if FXRT_NUMBER == FXRT_NUMBER_FIXED
#define NUMBER_NAME "fixed Q16.16"
#elif FXRT_NUMBER == FXRT_NUMBER_FLOAT
#define NUMBER_NAME "float"
#else
#define NUMBER_NAME "double"
#endif

#define MAX_SIZE ((long)FXRT_MAX_IMAGE_SIZE) /* pixels a side, for --size and an NFF file alike */

void fxrt_usage_error(const char *format, ...)
{
    va_list args;
    va_start(args, format);
    cli_usage_exit(FXRT_PROGRAM, format, args);
    va_end(args); /* not reached: cli_usage_exit exits */
}

/* ---- values ---- */

long fxrt_args_whole(const char *text, const char *option, long lo, long hi)
{
    char *end;
    long v;
    errno = 0;
    v = strtol(text, &end, 10);
    if (errno || end == text || *end || v < lo || v > hi)
        fxrt_usage_error("%s needs a whole number from %ld to %ld, not '%s'", option, lo, hi, text);
    return v;
}

fx_real fxrt_args_real(const char *text, const char *option)
{
    fx_real v;
    size_t used;
    if (fx_parse(text, strlen(text), &v, &used) != FXRT_OK || used != strlen(text))
        fxrt_usage_error("%s needs a number, not '%s'", option, text);
    return v;
}

/* Two whole numbers separated by `sep` ("320x240", "0:120", "160,120"): the
 * first, named name_a, in [lo_a, hi_a], the second, name_b, in [lo_b, hi_b]; or
 * a usage error that shows the form. */
static void parse_pair(const char *text, char sep, const char *option, const char *form, const char *name_a,
                       long lo_a, long hi_a, const char *name_b, long lo_b, long hi_b, long *a, long *b)
{
    char part[32], name[48];
    const char *at = strchr(text, sep);
    size_t n = at ? (size_t)(at - text) : 0;
    if (!at || n >= sizeof part)
        fxrt_usage_error("%s needs %s, not '%s'", option, form, text);
    memcpy(part, text, n);
    part[n] = '\0';
    snprintf(name, sizeof name, "%s %s", option, name_a);
    *a = fxrt_args_whole(part, name, lo_a, hi_a);
    snprintf(name, sizeof name, "%s %s", option, name_b);
    *b = fxrt_args_whole(at + 1, name, lo_b, hi_b);
}

/* --sampling's choices: the library's modes, grid with its size */
static const char *sampling_choice(uint8_t mode)
{
    return mode == FXRT_SAMPLING_GRID ? "grid:N" : fxrt_sampling_name(mode);
}

const char *fxrt_args_sampling_name(const fxrt_render_options *options, char *text, size_t size)
{
    if (options->sampling == FXRT_SAMPLING_GRID) {
        snprintf(text, size, "grid:%u", (unsigned)options->grid);
        return text;
    }
    return fxrt_sampling_name(options->sampling);
}

/* ---- the options: what each one does, and what --help says of it ---- */

static void help(void);

static void take_help(fxrt_args *a, const char *value, const char *name)
{
    (void)a, (void)value, (void)name;
    help();
}

static void take_version(fxrt_args *a, const char *value, const char *name)
{
    (void)a, (void)value, (void)name;
    printf("%s %s (%s)\n", FXRT_PROGRAM, fxrt_version(), NUMBER_NAME);
    exit(0);
}

static void take_builtin(fxrt_args *a, const char *value, const char *name)
{
    (void)name;
    a->builtin = fxrt_builtin_find(value);
    if (!a->builtin)
        fxrt_usage_error("no built-in scene '%s' (see --help)", value);
    a->have_builtin = 1;
}

static void take_size(fxrt_args *a, const char *value, const char *name)
{
    /* the limit of an NFF file's resolution, too */
    parse_pair(value, 'x', name, "WxH, e.g. 320x240", "width", 1, MAX_SIZE, "height", 1, MAX_SIZE, &a->width,
               &a->height);
}

static void take_depth(fxrt_args *a, const char *value, const char *name)
{
    a->depth = fxrt_args_whole(value, name, 1, FXRT_MAX_DEPTH);
}

static void take_fov(fxrt_args *a, const char *value, const char *name)
{
    a->fov = fxrt_args_real(value, name);
    a->fov_text = value;
    a->have_fov = 1;
}

static void take_format(fxrt_args *a, const char *value, const char *name)
{
    if (image_out_from_name(value, &a->format))
        fxrt_usage_error("%s is %s, not '%s'", name, image_out_names, value);
}

static void take_threads(fxrt_args *a, const char *value, const char *name)
{
    a->threads = fxrt_args_whole(value, name, 1, 256);
}

static void take_rows(fxrt_args *a, const char *value, const char *name)
{
    parse_pair(value, ':', name, "A:B, e.g. 0:120", "start", 0, MAX_SIZE - 1, "end", 1, MAX_SIZE, &a->row_a,
               &a->row_b);
}

static void take_bands(fxrt_args *a, const char *value, const char *name)
{
    a->bands = fxrt_args_whole(value, name, 1, MAX_SIZE);
}

static void take_band(fxrt_args *a, const char *value, const char *name)
{
    a->band = fxrt_args_whole(value, name, 1, MAX_SIZE);
}

static void take_ray_tree(fxrt_args *a, const char *value, const char *name)
{
    parse_pair(value, ',', name, "X,Y, e.g. 160,120", "X", 0, MAX_SIZE - 1, "Y", 0, MAX_SIZE - 1, &a->tree_x,
               &a->tree_y);
}

/* What --help prints where an option's help says "%s": lists and limits the
 * library knows. */
static void help_builtins(void)
{
    uint32_t i;
    for (i = 0; fxrt_builtin_at(i); i++)
        printf("\n                        %-8s %s", fxrt_builtin_at(i)->name, fxrt_builtin_at(i)->description);
}

static void help_size(void) { printf("%u", (unsigned)FXRT_MAX_IMAGE_SIZE); }
static void help_depth(void) { printf("%d", FXRT_MAX_DEPTH); }
static void help_scale(void) { printf("%d..%d", FXRT_NFF_SCALE_MIN, FXRT_NFF_SCALE_MAX); }

/* The names of the values 0..count-1 of an enum, "a, b or c". */
static void help_names(const char *(*name_of)(uint8_t), uint8_t count)
{
    char names[80];
    cli_names(names, sizeof names, name_of, count);
    fputs(names, stdout);
}

static void help_samplings(void) { help_names(sampling_choice, FXRT_SAMPLINGS); }
static void help_cameras(void) { help_names(fxrt_camera_kind_name, FXRT_CAMERA_KINDS); }
static void help_lightings(void) { help_names(fxrt_nff_lighting_name, FXRT_NFF_LIGHTINGS); }
static void help_orders(void) { help_names(fxrt_row_order_name, FXRT_ORDERS); }

enum option_kind {
    TAKE, /* take() checks the value and keeps it in the arguments */
    TEXT, /* the value, as given, into the field (a const char *) */
    SET,  /* a flag: the field (an int) set to `set` */
    NFF   /* an option of NFF files, which nff_file_flag reads (nff_file.h) */
};

typedef struct option {
    const char *name;  /* NULL: a heading of --help, the help text */
    const char *alias; /* a second name, or NULL */
    const char *value; /* what --help calls the value; NULL: a flag */
    enum option_kind kind;
    void (*take)(fxrt_args *a, const char *value, const char *name);
    size_t field; /* of TEXT and SET: offsetof(fxrt_args, ...) */
    int set;
    /* --help's text: its lines after the first are indented to the column of
     * the first; where it says "%s", help_more prints. */
    const char *help;
    void (*help_more)(void);
} option;

#define BY(function) TAKE, function, 0, 0
#define TEXT_IN(member) TEXT, NULL, offsetof(fxrt_args, member), 0
#define SET_TO(member, v) SET, NULL, offsetof(fxrt_args, member), v
#define READ_BY_NFF NFF, NULL, 0, 0

/* In the order of --help. */
static const option option_table[] = {
    {"--builtin", NULL, "NAME", BY(take_builtin), "a built-in scene (default: whitted); one of:%s", help_builtins},
    {"-o", NULL, "FILE", TEXT_IN(output),
     "output file, '-' for standard output (default: NAME.ppm, NAME the\n"
     "scene's or the NFF file's name, .pgm, .pbm or .raw by --format);\n"
     "a symbolic link stays a link, the file it leads to is written;\n"
     "never the scene file",
     NULL},
    {"--size", NULL, "WxH", BY(take_size),
     "image size, 1 to %s pixels a side, as for an NFF file's\n"
     "resolution (default: the scene's own, e.g. 320x240)",
     help_size},
    {"--depth", NULL, "N", BY(take_depth), "deepest level of the ray tree, the eye ray being 1 (1..%s)", help_depth},
    {"--sampling", NULL, "MODE", TEXT_IN(sampling),
     "%s (default: the scene's;\n"
     "grid:N is N x N rays a pixel, N 1..16)",
     help_samplings},
    {"--camera", NULL, "KIND", TEXT_IN(camera), "%s", help_cameras},
    {"--fov", NULL, "F", BY(take_fov),
     "the camera's field of view: pinhole and cylinder above 0 and\n"
     "below 180 degrees, fisheye above 0 and at most 360 degrees,\n"
     "ortho the view's width in scene units (above 0); dome and\n"
     "panorama have none (an error)",
     NULL},
    {"--format", NULL, "F", BY(take_format),
     "the output: p6 or p3, binary or text PPM (default: p6); pgm,\n"
     "grey PGM; pbm-bayer or pbm-fs, 1-bit PBM dithered by Bayer's\n"
     "matrix or by Floyd-Steinberg; or the raw rows of a display\n"
     "format, no header: rgb565le, rgb565be, bgr565, grey, mono-bayer\n"
     "or mono-fs (docs/DISPLAYS.md); the -fs ones need every row",
     NULL},
    {"--gamma", NULL, NULL, SET_TO(srgb, 1), "encode the output with the sRGB curve (default: linear)", NULL},
    {"--stats", NULL, NULL, SET_TO(stats, 1),
     "ray counts, intersection tests per kind, setup and trace\n"
     "seconds on standard error",
     NULL},
    {"--progress", NULL, NULL, SET_TO(show_progress, 1),
     "a progress bar on standard error: the rows done, the time\n"
     "left at the rate so far, at the end the whole time (default:\n"
     "when standard error is a terminal)",
     NULL},
    {"--no-progress", NULL, NULL, SET_TO(show_progress, 0), "no progress bar", NULL},
    {"--threads", NULL, "N", BY(take_threads),
     "render bands of rows on N threads, 1..256 (default: 1; the\n"
     "same bytes for any N)",
     NULL},
    {"--rows", NULL, "A:B", BY(take_rows), "render only rows A to B-1 (an image B-A rows high)", NULL},
    {"--order", NULL, "ORDER", TEXT_IN(order),
     "the order the rows are rendered in: %s (default:\n"
     "top-down; progressive: every 8th row first, then the rows\n"
     "between, in four passes; the same bytes either way)",
     help_orders},
    {"--bands", NULL, "N", BY(take_bands),
     "cut the image into N bands of rows of about equal cost (a\n"
     "pre-pass at a small size estimates each row's) and render\n"
     "band --band K of them as --rows would, for GNU parallel or an\n"
     "array job; scripts/farm.sh joins the bands",
     NULL},
    {"--band", NULL, "K", BY(take_band), "the band of --bands N to render, 1 to N", NULL},
    {"--frames", NULL, "N", BY(film_take_frames),
     "render a film of N frames (1..1000000) along --orbit; -o is a\n"
     "pattern with one %d (the frame's number, 1 to N; default\n"
     "NAME_%04d.ppm) or a .y4m file (YUV4MPEG2, one stream)",
     NULL},
    {"--frame", NULL, "K", BY(film_take_frame), "of --frames N, render frame K only (1..N), e.g. in a job runner", NULL},
    {"--orbit", NULL, "DEG", BY(film_take_orbit),
     "the film's camera turns about the view's centre, around its up\n"
     "vector, by DEG degrees over the N frames (default 360)",
     NULL},
    {"--keyframes", NULL, "FILE", TEXT_IN(keyframes),
     "the film's camera from keyframes instead: lines \"FRAME FROM_X\n"
     "FROM_Y FROM_Z AT_X AT_Y AT_Z FOV\", linear between them",
     NULL},
    {"--chroma", NULL, "420|444", BY(film_take_chroma), "the .y4m film's chroma subsampling (default 420)", NULL},
    {"--print-bands", NULL, NULL, SET_TO(print_bands, 1),
     "print the bands of --bands N as lines \"K A B\" (band K is\n"
     "rows A to B-1) on standard output; no image",
     NULL},
    {"--no-bvh", NULL, NULL, SET_TO(use_bvh, 0),
     "test every primitive for every ray (default: a BVH, built\n"
     "in the setup time)",
     NULL},
    {"--ray-tree", NULL, "X,Y", BY(take_ray_tree),
     "print every ray of pixel (X, Y)'s ray tree on standard output:\n"
     "kind, t, what it hit, weight, colour, origin, direction",
     NULL},
    {"--ray-tree-svg", NULL, "FILE", TEXT_IN(tree_svg), "draw that tree over the image, projected by the camera",
     NULL},
    {"--ray-tree-obj", NULL, "FILE", TEXT_IN(tree_obj), "write that tree's rays as OBJ lines (for a 3D viewer)",
     NULL},
    {"--help", "-h", NULL, BY(take_help), "this text", NULL},
    {"--version", NULL, NULL, BY(take_version), "the version and the number type of this build", NULL},
    {NULL, NULL, NULL, BY(NULL), "For NFF files:", NULL},
    {"--spd", NULL, NULL, READ_BY_NFF,
     "the SPD test procedure: 512x512 (unless --size), rays through\n"
     "pixel corners, depth 5, no adaptive cut-off, a reflection ray\n"
     "at every reflective or transmitting hit (also on total\n"
     "internal reflection), opaque surfaces seen from the front only",
     NULL},
    {"--two-sided", NULL, NULL, READ_BY_NFF, "opaque surfaces seen from both sides also with --spd (teapot)", NULL},
    {"--lighting", NULL, "KIND", READ_BY_NFF,
     "%s: spd (the default) as the SPD's reference renders,\n"
     "each light 1/sqrt(n), ambient max(0, 1-Kd-Ks-T); notes:\n"
     "lights and ambient sqrt(n)/2n; raw: as given, no ambient",
     help_lightings},
    {"--strict", NULL, NULL, READ_BY_NFF,
     "polygons without area and primitives under 64 ulps across are\n"
     "errors (default: left out, or kept, with a warning)",
     NULL},
    {"--scale", NULL, "K", READ_BY_NFF, "coordinates times 2^K (%s) instead of the reader's choice", help_scale},
};

#define OPTIONS (sizeof option_table / sizeof option_table[0])

/* An option's help: its names and value in a column of 20, then its text. */
static void help_option(const option *o)
{
    char names[40];
    const char *c;
    if (!o->name) {
        printf("%s\n", o->help);
        return;
    }
    snprintf(names, sizeof names, "%s%s%s%s%s", o->name, o->alias ? ", " : "", o->alias ? o->alias : "",
             o->value ? " " : "", o->value ? o->value : "");
    printf("  %-19s ", names);
    for (c = o->help; *c; c++) {
        if (*c == '\n')
            fputs("\n                      ", stdout);
        else if (c[0] == '%' && c[1] == 's' && o->help_more) {
            o->help_more();
            c++;
        } else
            putchar(*c);
    }
    putchar('\n');
}

static void help(void)
{
    size_t i;
    printf("usage: %s [options] [SCENE.nff]\n"
           "Renders an NFF scene file or a built-in scene with the Whitted ray tracer fxrt\n"
           "(%s build) to a PPM image.  An NFF file brings its view, background and\n"
           "resolution; the options below override them.  An option's value follows it\n"
           "as the next argument or after '=': --size 64x48 or --size=64x48.\n"
           "\n"
           "  SCENE.nff           an NFF file (Eric Haines' Standard Procedural Databases)\n",
           FXRT_PROGRAM, NUMBER_NAME);
    for (i = 0; i < OPTIONS; i++)
        help_option(&option_table[i]);
    printf("\n"
           "Exit status: 0 done, 1 runtime error (e.g. the scene file has an error, the image\n"
           "cannot be written), 2 usage error.\n");
    exit(0);
}

/* ---- the parser ---- */

/* The option of the table the argument names, or NULL. */
static const option *find_option(const char *name)
{
    size_t i;
    for (i = 0; i < OPTIONS; i++)
        if (option_table[i].name && (strcmp(name, option_table[i].name) == 0 ||
                                (option_table[i].alias && strcmp(name, option_table[i].alias) == 0)))
            return &option_table[i];
    return NULL;
}

/* The checks of options that depend on each other, and the default output
 * file: NAME.ppm (.pgm, .pbm, .raw by --format), NAME the scene file's name without its folder and .nff, or
 * the built-in scene's. */
static void check_args(fxrt_args *a)
{
    if (a->scene_path && a->have_builtin)
        fxrt_usage_error("a scene file or --builtin, not both");
    if ((a->tree_svg || a->tree_obj) && a->tree_x < 0)
        fxrt_usage_error("--ray-tree-svg and --ray-tree-obj draw the tree of --ray-tree X,Y");
    if (a->bands && a->row_a >= 0)
        fxrt_usage_error("--bands and --rows both choose the rows: give one of them");
    if ((a->band || a->print_bands) && !a->bands)
        fxrt_usage_error("--band and --print-bands are for --bands N");
    if (a->bands && !a->band == !a->print_bands)
        fxrt_usage_error("--bands N needs --band K (the band to render) or --print-bands, one of them");
    if (a->band > a->bands)
        fxrt_usage_error("--band %ld is not one of the %ld bands of --bands (1 to %ld)", a->band, a->bands,
                         a->bands);
    if (!a->scene_path && nff_file_flags_given(&a->nff))
        fxrt_usage_error("--spd, --two-sided, --strict, --scale and --lighting are for NFF scene files");
    if (!a->output) {
        char name[51];
        if (a->scene_path)
            nff_file_name(a->scene_path, name, sizeof name);
        snprintf(a->default_output, sizeof a->default_output, a->frames ? "%s_%%04d%s" : "%s%s",
                 a->scene_path ? name : a->builtin->name, image_out_extension(&a->format));
        a->output = a->default_output;
    }
    film_check_args(a);
    if (a->tree_x >= 0 && strcmp(a->output, "-") == 0)
        fxrt_usage_error("--ray-tree prints the tree on standard output: give the image a file (-o FILE)");
    if (a->scene_path) { /* before the file is read: no output may replace it */
        const char *const names[] = {"-o", "--ray-tree-svg", "--ray-tree-obj"};
        const char *const paths[] = {a->output, a->tree_svg, a->tree_obj};
        int k;
        for (k = 0; k < 3; k++)
            if (paths[k] && output_file_is(paths[k], a->scene_path))
                fxrt_usage_error("%s %s is the scene file %s: it would be overwritten", names[k], paths[k],
                                 a->scene_path);
    }
}

/* Option o, which the argument names, with its value. */
static void take_option(const option *o, cli *c, fxrt_args *a)
{
    const char *name = c->option, *value = NULL;
    if (o->value)
        value = cli_value(c, name);
    else if (!cli_flag(c, name))
        return;
    if (o->kind == TAKE)
        o->take(a, value, name);
    else if (o->kind == TEXT)
        *(const char **)(void *)((char *)a + o->field) = value;
    else
        *(int *)(void *)((char *)a + o->field) = o->set;
}

void fxrt_args_parse(fxrt_args *a, int argc, char **argv)
{
    cli c;
    memset(a, 0, sizeof *a);
    a->builtin = fxrt_builtin_at(0);
    a->fov_text = "";
    a->threads = 1;
    a->row_a = a->row_b = a->tree_x = a->tree_y = -1;
    a->use_bvh = FXRT_BVH; /* a library without the tree (FXRT_BVH 0) runs as --no-bvh */
    a->show_progress = -1;
    nff_file_flags_init(&a->nff);
    cli_init(&c, argc, argv, fxrt_usage_error);
    while (cli_next(&c)) {
        const option *o = find_option(c.option);
        if (o && o->kind == NFF) {
            if (!nff_file_flag(&c, &a->nff))
                fxrt_usage_error("unknown option '%s'", argv[c.i]);
        } else if (o) {
            take_option(o, &c, a);
        } else if (c.option[0] == '-') {
            fxrt_usage_error("unknown option '%s'", argv[c.i]);
        } else if (a->scene_path) {
            fxrt_usage_error("one scene file at a time ('%s' and '%s')", a->scene_path, c.option);
        } else {
            a->scene_path = c.option;
        }
    }
    check_args(a);
}

/* ---- the options in the scene ---- */

/* --fov for a camera of this kind: a usage error when the kind has no field of
 * view to set (the dome and the panorama show fixed angles) or the value is
 * outside what fxrt_view_setup takes for it (fxrt_camera_fov_valid). */
static void check_fov(uint8_t kind, fx_real fov, const char *text)
{
    const char *name = fxrt_camera_kind_name(kind);
    if (kind == FXRT_CAMERA_DOME)
        fxrt_usage_error("--fov is not for the %s camera: it always shows the 180-degree hemisphere", name);
    if (kind == FXRT_CAMERA_PANORAMA)
        fxrt_usage_error("--fov is not for the %s camera: it always shows 360 x 180 degrees", name);
    if (fxrt_camera_fov_valid(kind, fov))
        return;
    switch (kind) {
    case FXRT_CAMERA_PINHOLE:
    case FXRT_CAMERA_CYLINDER:
        fxrt_usage_error("--fov for the %s camera is above 0 and below 180 degrees, not '%s'", name, text);
        break;
    case FXRT_CAMERA_FISHEYE:
        fxrt_usage_error("--fov for the %s camera is above 0 and at most 360 degrees, not '%s'", name, text);
        break;
    case FXRT_CAMERA_ORTHO:
        fxrt_usage_error("--fov for the %s camera is the view's width in scene units, above 0, not '%s'", name,
                         text);
        break;
    default:
        fxrt_usage_error("--fov: the scene's camera is of no kind fxrt knows (%u)", (unsigned)kind);
    }
}

static void apply_sampling(const char *sampling, fxrt_render_options *options)
{
    uint8_t mode;
    if (strncmp(sampling, "grid:", 5) == 0) {
        options->sampling = FXRT_SAMPLING_GRID;
        options->grid = (uint8_t)fxrt_args_whole(sampling + 5, "--sampling grid:N", 1, 16);
    } else if (fxrt_sampling_from_name(sampling, &mode) == FXRT_OK && mode != FXRT_SAMPLING_GRID) {
        options->sampling = mode;
    } else {
        char names[80];
        cli_names(names, sizeof names, sampling_choice, FXRT_SAMPLINGS);
        fxrt_usage_error("--sampling is %s, not '%s'", names, sampling);
    }
}

/* --camera KIND: without --fov, an orthographic view as wide as the pin-hole's
 * at the target, a fisheye of 180 degrees. */
static void apply_camera(const fxrt_args *a, fxrt_camera *camera)
{
    uint8_t k;
    if (fxrt_camera_kind_from_name(a->camera, &k) != FXRT_OK) {
        char names[80];
        cli_names(names, sizeof names, fxrt_camera_kind_name, FXRT_CAMERA_KINDS);
        fxrt_usage_error("--camera is %s, not '%s'", names, a->camera);
    }
    if (k == FXRT_CAMERA_ORTHO && !a->have_fov)
        camera->fov = fx_mul(fx_mul(fx_from_int(2), fx_vec3_length(fx_vec3_sub(camera->at, camera->from))),
                             fx_tan(fx_div(fx_mul(camera->fov, FX_CONST(3.14159265358979)), fx_from_int(360))));
    if (k == FXRT_CAMERA_FISHEYE && !a->have_fov)
        camera->fov = fx_from_int(180);
    camera->kind = k;
}

void fxrt_args_apply(const fxrt_args *a, fxrt_scene *scene, fxrt_render_options *options, fxrt_view *view)
{
    if (a->width) {
        options->width = (uint32_t)a->width;
        options->height = (uint32_t)a->height;
    }
    if (a->depth)
        options->trace.depth = (uint32_t)a->depth;
    options->srgb = (uint8_t)a->srgb;
    if (a->sampling)
        apply_sampling(a->sampling, options);
    if (a->camera)
        apply_camera(a, &scene->camera);
    if (a->order && fxrt_row_order_from_name(a->order, &options->order) != FXRT_OK) {
        char names[80];
        cli_names(names, sizeof names, fxrt_row_order_name, FXRT_ORDERS);
        fxrt_usage_error("--order is %s, not '%s'", names, a->order);
    }
    if (a->have_fov) { /* for the camera of --camera, or the scene's own */
        check_fov(scene->camera.kind, a->fov, a->fov_text);
        scene->camera.fov = a->fov;
    }
    if (a->row_a >= 0) {
        if (a->row_b <= a->row_a || a->row_b > (long)options->height)
            fxrt_usage_error("--rows %ld:%ld is not within the image's %u rows", a->row_a, a->row_b,
                             options->height);
        options->row_begin = (uint32_t)a->row_a;
        options->row_end = (uint32_t)a->row_b;
    } else {
        if (a->bands > (long)options->height)
            fxrt_usage_error("--bands %ld: more bands than the image's %u rows", a->bands, options->height);
        options->row_begin = 0;
        options->row_end = options->height;
    }
    if (a->format.pixels == FXRT_PIXEL_MONO_FS &&
        (options->row_begin != 0 || options->row_end != options->height || (a->bands > 1 && a->band)))
        fxrt_usage_error("--format mono-fs and pbm-fs diffuse each row's error into the next: they need every "
                         "row, not a band");
    if (fxrt_view_setup(&scene->camera, options->width, options->height, view) != FXRT_OK)
        fxrt_usage_error("the camera cannot be set up with these options (field of view?)");
    if (a->tree_x >= (long)options->width || a->tree_y >= (long)options->height)
        fxrt_usage_error("--ray-tree %ld,%ld is not within the %ux%u image", a->tree_x, a->tree_y, options->width,
                         options->height);
}
