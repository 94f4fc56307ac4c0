/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* fxrt.c - the desktop program: renders a built-in scene or an NFF file to a
 * PPM file.
 *
 * Worker threads take bands of rows from a shared queue, large ones first and
 * smaller ones toward the end so that they finish together (rows differ a lot
 * in cost); every pixel depends only on the scene and its position, so the
 * bytes are the same for any number of threads.  What the render needs is
 * checked against the memory there is, and allocated, before the first ray.
 * The image is written to a temporary file next to the file it replaces (a
 * link's target) and renamed into place only when every byte was written, so a
 * failed or interrupted run leaves nothing that looks valid (output_file.h).
 * Exit status: 0 done, 1 runtime error, 2 usage error.
 */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>
#include <unistd.h>

#include "fxrt.h"
#include "fxrt_builtin.h"
#include "cli.h"
#include "heap_bvh.h"
#include "fxrt_nff.h"
#include "fxrt_ppm.h"
#include "fxrt_render.h"
#include "nff_file.h"
#include "output_file.h"
#include "ray_tree_out.h"

#if FXRT_NUMBER == FXRT_NUMBER_FIXED
#define NUMBER_NAME "fixed Q16.16"
#elif FXRT_NUMBER == FXRT_NUMBER_FLOAT
#define NUMBER_NAME "float"
#else
#define NUMBER_NAME "double"
#endif

static const char *program = "fxrt";

#define MAX_SIZE ((long)FXRT_MAX_IMAGE_SIZE) /* pixels a side, for --size and an NFF file alike */

static void usage_error(const char *format, ...)
{
    va_list args;
    fprintf(stderr, "%s: ", program);
    va_start(args, format);
    vfprintf(stderr, format, args);
    va_end(args);
    fprintf(stderr, "\n(try '%s --help')\n", program);
    exit(2);
}

static const char *sampling_choice(uint8_t mode);

static void help(void)
{
    uint32_t i;
    char cameras[80], samplings[80], lightings[40];
    cli_names(cameras, sizeof cameras, fxrt_camera_kind_name, FXRT_CAMERA_KINDS);
    cli_names(samplings, sizeof samplings, sampling_choice, FXRT_SAMPLINGS);
    cli_names(lightings, sizeof lightings, fxrt_nff_lighting_name, FXRT_NFF_LIGHTINGS);
    printf("usage: %s [options] [SCENE.nff]\n"
           "Renders an NFF scene file or a built-in scene with the Whitted ray tracer fxrt\n"
           "(%s build) to a PPM image.  An NFF file brings its view, background and\n"
           "resolution; the options below override them.  An option's value follows it\n"
           "as the next argument or after '=': --size 64x48 or --size=64x48.\n"
           "\n"
           "  SCENE.nff           an NFF file (Eric Haines' Standard Procedural Databases)\n"
           "  --builtin NAME      a built-in scene (default: whitted); one of:\n",
           program, NUMBER_NAME);
    for (i = 0; fxrt_builtin_at(i); i++)
        printf("                        %-8s %s\n", fxrt_builtin_at(i)->name,
               fxrt_builtin_at(i)->description);
    printf("  -o FILE             output file, '-' for standard output (default: NAME.ppm, NAME the\n"
           "                      scene's or the NFF file's name); a symbolic link stays a link,\n"
           "                      the file it leads to is written; never the scene file\n"
           "  --size WxH          image size, 1 to %u pixels a side, as for an NFF file's\n"
           "                      resolution (default: the scene's own, e.g. 320x240)\n"
           "  --depth N           deepest level of the ray tree, the eye ray being 1 (1..%d)\n"
           "  --sampling MODE     %s (default: the scene's;\n"
           "                      grid:N is N x N rays a pixel, N 1..16)\n"
           "  --camera KIND       %s\n"
           "  --fov F             the camera's field of view: pinhole and cylinder above 0 and\n"
           "                      below 180 degrees, fisheye above 0 and at most 360 degrees,\n"
           "                      ortho the view's width in scene units (above 0); dome and\n"
           "                      panorama have none (an error)\n"
           "  --format p6|p3      binary or text PPM (default: p6)\n"
           "  --gamma             encode the output with the sRGB curve (default: linear)\n"
           "  --stats             ray counts, intersection tests per kind, setup and trace\n"
           "                      seconds on standard error\n"
           "  --progress          a progress bar on standard error: the rows done, the time\n"
           "                      left at the rate so far, at the end the whole time (default:\n"
           "                      when standard error is a terminal)\n"
           "  --no-progress       no progress bar\n"
           "  --threads N         render bands of rows on N threads, 1..256 (default: 1; the\n"
           "                      same bytes for any N)\n"
           "  --rows A:B          render only rows A to B-1 (an image B-A rows high)\n"
           "  --no-bvh            test every primitive for every ray (default: a BVH, built\n"
           "                      in the setup time)\n"
           "  --ray-tree X,Y      print every ray of pixel (X, Y)'s ray tree on standard output:\n"
           "                      kind, t, what it hit, weight, colour, origin, direction\n"
           "  --ray-tree-svg FILE draw that tree over the image, projected by the camera\n"
           "  --ray-tree-obj FILE write that tree's rays as OBJ lines (for a 3D viewer)\n"
           "  --help, -h          this text\n"
           "  --version           the version and the number type of this build\n"
           "For NFF files:\n"
           "  --spd               the SPD test procedure: 512x512 (unless --size), rays through\n"
           "                      pixel corners, depth 5, no adaptive cut-off, a reflection ray\n"
           "                      at every reflective or transmitting hit (also on total\n"
           "                      internal reflection), opaque surfaces seen from the front only\n"
           "  --two-sided         opaque surfaces seen from both sides also with --spd (teapot)\n"
           "  --lighting KIND     %s: spd (the default) as the SPD's reference renders,\n"
           "                      each light 1/sqrt(n), ambient max(0, 1-Kd-Ks-T); notes:\n"
           "                      lights and ambient sqrt(n)/2n; raw: as given, no ambient\n"
           "  --strict            polygons without area and primitives under 64 ulps across are\n"
           "                      errors (default: left out, or kept, with a warning)\n"
           "  --scale K           coordinates times 2^K (%d..%d) instead of the reader's choice\n"
           "\n"
           "Exit status: 0 done, 1 runtime error (e.g. the scene file has an error, the image\n"
           "cannot be written), 2 usage error.\n",
           (unsigned)FXRT_MAX_IMAGE_SIZE, FXRT_MAX_DEPTH, samplings, cameras, lightings, FXRT_NFF_SCALE_MIN,
           FXRT_NFF_SCALE_MAX);
    exit(0);
}

/* A whole number in [lo, hi] from text, or a usage error naming the option. */
static long parse_whole(const char *text, const char *option, long lo, long hi)
{
    char *end;
    long v;
    errno = 0;
    v = strtol(text, &end, 10);
    if (errno || end == text || *end || v < lo || v > hi)
        usage_error("%s needs a whole number from %ld to %ld, not '%s'", option, lo, hi, text);
    return v;
}

static fx_real parse_real(const char *text, const char *option)
{
    fx_real v;
    size_t used;
    if (fx_parse(text, strlen(text), &v, &used) != FXRT_OK || used != strlen(text))
        usage_error("%s needs a number, not '%s'", option, text);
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
        usage_error("%s needs %s, not '%s'", option, form, text);
    memcpy(part, text, n);
    part[n] = '\0';
    snprintf(name, sizeof name, "%s %s", option, name_a);
    *a = parse_whole(part, name, lo_a, hi_a);
    snprintf(name, sizeof name, "%s %s", option, name_b);
    *b = parse_whole(at + 1, name, lo_b, hi_b);
}

/* ---- the image, rendered in bands ---- */

typedef struct progress {
    pthread_mutex_t lock; /* of the queue and the count */
    uint32_t next_row, end_row, threads; /* the queue: rows not yet taken */
    uint32_t done, total;
    int show;
    double start, drawn; /* when the render began, when the bar was last drawn */
} progress;

typedef struct job {
    const fxrt_scene *scene;
    fxrt_render_options options; /* the image's; rows set per band */
    uint8_t *image;              /* the whole output, from row image_row */
    uint32_t image_row;
    uint8_t *pixels;             /* the current band's rows of the output */
    uint32_t first_row;          /* the current band's first row */
    void *workspace;             /* fxrt_render's, allocated with the image */
    size_t workspace_size;
    fxrt_stats stats;
    fxrt_status status;
    struct progress *progress;
} job;

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + (double)t.tv_nsec * 1e-9;
}

/* The bar on standard error, redrawn at most 10 times a second: the share of
 * rows done and the time the rest will take at the rate rows were finished so
 * far (measured: rows differ in cost, and threads finish several at once);
 * when the last row is done, the whole time and a newline. */
static void progress_step(progress *p)
{
    pthread_mutex_lock(&p->lock);
    p->done++;
    if (p->show) {
        double t = now(), elapsed = t - p->start;
        if (p->done == p->total || t - p->drawn >= 0.1) {
            char tail[40];
            int filled = (int)(30.0 * p->done / p->total);
            if (p->done == p->total)
                snprintf(tail, sizeof tail, "done in %.2f s", elapsed);
            else
                snprintf(tail, sizeof tail, "%.1f s left", elapsed / p->done * (p->total - p->done));
            fprintf(stderr, "\r[%-30.*s] %3u%%  %-20s", filled, "##############################",
                    (unsigned)(100.0 * p->done / p->total), tail);
            if (p->done == p->total)
                fputc('\n', stderr);
            fflush(stderr);
            p->drawn = t;
        }
    }
    pthread_mutex_unlock(&p->lock);
}

/* The next band of rows into [*a, *b); 0 when none is left.  With corner
 * sampling each band traces the row of corners above it once more, so bands are
 * not made smaller than 8 rows. */
static int take_band(progress *p, uint32_t *a, uint32_t *b)
{
    uint32_t left, size;
    pthread_mutex_lock(&p->lock);
    left = p->end_row - p->next_row;
    size = p->threads == 1 ? left : left / (2u * p->threads);
    if (size < 8)
        size = left < 8 ? left : 8;
    *a = p->next_row;
    *b = p->next_row + size;
    p->next_row = *b;
    pthread_mutex_unlock(&p->lock);
    return size > 0;
}

static int keep_row(void *context, uint32_t row, const uint8_t *rgb, uint32_t width)
{
    job *j = (job *)context;
    memcpy(j->pixels + (size_t)(row - j->first_row) * 3u * width, rgb, 3u * (size_t)width);
    progress_step(j->progress);
    return 0;
}

static void *render_bands(void *arg)
{
    job *j = (job *)arg;
    fxrt_row_output output;
    uint32_t a, b;
    output.sink = keep_row;
    output.context = j;
    while (j->status == FXRT_OK && take_band(j->progress, &a, &b)) {
        j->options.row_begin = a;
        j->options.row_end = b;
        j->first_row = a;
        j->pixels = j->image + (size_t)(a - j->image_row) * 3u * j->options.width;
        j->status = fxrt_render(j->scene, &j->options, j->workspace, j->workspace_size, &output, &j->stats);
    }
    return NULL;
}

/* ---- writing ---- */

static int file_sink(void *context, const uint8_t *bytes, size_t count)
{
    return fwrite(bytes, 1, count, (FILE *)context) == count ? 0 : 1;
}

static int write_image(FILE *f, const uint8_t *pixels, uint32_t width, uint32_t height, int text)
{
    fxrt_ppm ppm;
    uint32_t y;
    if (fxrt_ppm_begin(&ppm, file_sink, f, width, height, text) != FXRT_OK)
        return 1;
    for (y = 0; y < height; y++)
        if (fxrt_ppm_row(&ppm, y, pixels + (size_t)y * 3u * width, width) != 0)
            return 1;
    return fflush(f) != 0 || ferror(f);
}

/* Writes through a temporary file renamed into place; nothing is left on failure. */
static int save(const char *path, const uint8_t *pixels, uint32_t width, uint32_t height, int text)
{
    output_file out;
    if (output_file_open(&out, program, path))
        return 1;
    return output_file_close(&out, program, write_image(out.stream, pixels, width, height, text));
}

/* ---- memory ---- */

/* The most memory this process can have, in bytes, and in *what where that
 * limit comes from: the machine's physical memory, or less when an address
 * space or data size limit (ulimit -v, ulimit -d) says so; 0 when none is
 * known.  More than the machine has would be swapped for hours or ended by
 * the kernel half-way, so it counts as more than there is. */
static uint64_t memory_limit(const char **what)
{
    uint64_t limit = 0;
    struct rlimit r;
#if defined(_SC_PHYS_PAGES) && defined(_SC_PAGESIZE)
    long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
    if (pages > 0 && page > 0) {
        limit = (uint64_t)pages * (uint64_t)page;
        *what = "the machine's memory";
    }
#endif
    if (getrlimit(RLIMIT_AS, &r) == 0 && r.rlim_cur != RLIM_INFINITY && (!limit || (uint64_t)r.rlim_cur < limit)) {
        limit = (uint64_t)r.rlim_cur;
        *what = "the address space limit (ulimit -v)";
    }
    if (getrlimit(RLIMIT_DATA, &r) == 0 && r.rlim_cur != RLIM_INFINITY && (!limit || (uint64_t)r.rlim_cur < limit)) {
        limit = (uint64_t)r.rlim_cur;
        *what = "the data size limit (ulimit -d)";
    }
    return limit;
}

/* "center", "corners", "grid:4", "adaptive": the sampling the options say, as
 * --sampling spells it (a scene's own, when none was given). */
static const char *sampling_name(const fxrt_render_options *options, char *text, size_t size)
{
    if (options->sampling == FXRT_SAMPLING_GRID) {
        snprintf(text, size, "grid:%u", (unsigned)options->grid);
        return text;
    }
    return fxrt_sampling_name(options->sampling);
}

/* --sampling's choices: the library's modes, grid with its size */
static const char *sampling_choice(uint8_t mode)
{
    return mode == FXRT_SAMPLING_GRID ? "grid:N" : fxrt_sampling_name(mode);
}

/* --fov for a camera of this kind: a usage error when the kind has no field of
 * view to set (the dome and the panorama show fixed angles) or the value is
 * outside what fxrt_view_setup takes for it. */
static void check_fov(uint8_t kind, fx_real fov, const char *text)
{
    const char *name = fxrt_camera_kind_name(kind);
    switch (kind) {
    case FXRT_CAMERA_PINHOLE:
    case FXRT_CAMERA_CYLINDER:
        if (fov <= 0 || fov >= fx_from_int(180))
            usage_error("--fov for the %s camera is above 0 and below 180 degrees, not '%s'", name, text);
        break;
    case FXRT_CAMERA_FISHEYE:
        if (fov <= 0 || fov > fx_from_int(360))
            usage_error("--fov for the %s camera is above 0 and at most 360 degrees, not '%s'", name, text);
        break;
    case FXRT_CAMERA_ORTHO:
        if (fov <= 0)
            usage_error("--fov for the %s camera is the view's width in scene units, above 0, not '%s'", name,
                        text);
        break;
    case FXRT_CAMERA_DOME:
        usage_error("--fov is not for the %s camera: it always shows the 180-degree hemisphere", name);
        break;
    case FXRT_CAMERA_PANORAMA:
        usage_error("--fov is not for the %s camera: it always shows 360 x 180 degrees", name);
        break;
    default:
        usage_error("--fov: the scene's camera is of no kind fxrt knows (%u)", (unsigned)kind);
    }
}

/* --ray-tree: the tree of pixel (x, y), traced with a recorder (the same colour
 * as in the image).  It is traced before the image is rendered, so that a tree
 * that needs more memory than there is fails at once, not after the render.
 * 0 with the records in *records (the caller frees them), or 1 with a message. */
static int trace_ray_tree(const fxrt_scene *scene, const fxrt_render_options *options, uint32_t x, uint32_t y,
                          fxrt_ray_record **records, fxrt_ray_tree *tree, fx_vec3 *color)
{
    uint32_t capacity = 4096;
    fxrt_status status;
    for (;;) { /* once, or twice when the tree needs more room than the first guess */
        free(*records);
        *records = malloc((size_t)capacity * sizeof **records);
        if (!*records) {
            fprintf(stderr, "%s: out of memory for %u ray records\n", program, capacity);
            return 1;
        }
        fxrt_ray_tree_init(tree, *records, capacity);
        status = fxrt_trace_pixel(scene, options, x, y, tree, color);
        if (status != FXRT_ERR_CAPACITY || tree->needed == capacity || tree->needed > (1u << 24))
            break;
        capacity = tree->needed;
    }
    if (status != FXRT_OK) {
        fprintf(stderr, "%s: cannot trace pixel %u,%u: %s\n", program, x, y, fxrt_status_text(status));
        return 1;
    }
    return 0;
}

/* The traced tree printed, and drawn if asked.  0, or 1 with a message. */
static int show_ray_tree(const fxrt_ray_tree *tree, fx_vec3 color, const char *sampling,
                         const ray_tree_picture *picture, const char *svg, const char *obj)
{
    int failed = 0;
    ray_tree_print(stdout, tree, picture->x, picture->y, color, sampling);
    if (fflush(stdout) != 0 || ferror(stdout)) {
        fprintf(stderr, "%s: cannot write standard output: %s\n", program, strerror(errno));
        failed = 1;
    }
    if (!failed && svg)
        failed = ray_tree_svg(program, svg, tree, picture);
    if (!failed && obj)
        failed = ray_tree_obj(program, obj, tree, 0);
    return failed;
}

int main(int argc, char **argv)
{
    const fxrt_builtin *builtin = fxrt_builtin_at(0);
    const char *output = NULL, *sampling = NULL, *camera = NULL, *scene_path = NULL;
    int have_builtin = 0;
    nff_file_flags nff_flags;
    fxrt_nff_info nff_info;
    nff_file_arrays nff_arrays;
    double setup_seconds = 0;
    size_t nff_bytes = 0;
    long width = 0, height = 0, depth = 0, threads = 1, row_a = -1, row_b = -1;
    int text = 0, srgb = 0, stats = 0, use_bvh = 1, show_progress = -1; /* -1: when stderr is a terminal */
    cli args;
    heap_bvh tree = {{0}, NULL, NULL};
    fx_real fov = 0;
    const char *fov_text = "";
    int have_fov = 0;
    fxrt_scene scene;
    fxrt_plane_fit polygon_fits[FXRT_BUILTIN_MAX_FITS], patch_fits[FXRT_BUILTIN_MAX_FITS];
    fxrt_cone_fit cone_fits[FXRT_BUILTIN_MAX_FITS];
    fxrt_scene_fits fits;
    fxrt_render_options options;
    fxrt_view view;
    fxrt_status status;
    char default_output[64];
    uint8_t *pixels = NULL;
    uint32_t rows, t, started = 0;
    job *jobs = NULL;
    pthread_t *workers = NULL;
    int result = 1; /* every error after the scene is loaded goes to `done`, which frees */
    progress prog;
    fxrt_stats total;
    double start;
    long tree_x = -1, tree_y = -1;
    const char *tree_svg = NULL, *tree_obj = NULL;
    fxrt_ray_record *records = NULL;
    fxrt_ray_tree ray_tree;
    fx_vec3 tree_color;
    size_t workspace_size;

    nff_file_flags_init(&nff_flags);
    cli_init(&args, argc, argv, usage_error);
    while (cli_next(&args)) {
        const char *a = args.option, *value;
        if (nff_file_flag(&args, &nff_flags)) {
            continue;
        } else if (cli_flag(&args, "--help") || cli_flag(&args, "-h")) {
            help();
        } else if (cli_flag(&args, "--version")) {
            printf("%s %s (%s)\n", program, fxrt_version(), NUMBER_NAME);
            return 0;
        } else if ((value = cli_value(&args, "--builtin")) != NULL) {
            builtin = fxrt_builtin_find(value);
            if (!builtin)
                usage_error("no built-in scene '%s' (see --help)", value);
            have_builtin = 1;
        } else if ((value = cli_value(&args, "-o")) != NULL) {
            output = value;
        } else if ((value = cli_value(&args, "--size")) != NULL) {
            /* the limit of an NFF file's resolution, too */
            parse_pair(value, 'x', a, "WxH, e.g. 320x240", "width", 1, MAX_SIZE, "height", 1, MAX_SIZE, &width,
                       &height);
        } else if ((value = cli_value(&args, "--depth")) != NULL) {
            depth = parse_whole(value, a, 1, FXRT_MAX_DEPTH);
        } else if ((value = cli_value(&args, "--sampling")) != NULL) {
            sampling = value;
        } else if ((value = cli_value(&args, "--camera")) != NULL) {
            camera = value;
        } else if ((value = cli_value(&args, "--fov")) != NULL) {
            fov = parse_real(value, a);
            fov_text = value;
            have_fov = 1;
        } else if ((value = cli_value(&args, "--format")) != NULL) {
            if (strcmp(value, "p6") == 0 || strcmp(value, "P6") == 0)
                text = 0;
            else if (strcmp(value, "p3") == 0 || strcmp(value, "P3") == 0)
                text = 1;
            else
                usage_error("--format is p6 or p3, not '%s'", value);
        } else if (cli_flag(&args, "--gamma")) {
            srgb = 1;
        } else if (cli_flag(&args, "--stats")) {
            stats = 1;
        } else if (cli_flag(&args, "--no-bvh")) {
            use_bvh = 0;
        } else if (cli_flag(&args, "--progress")) {
            show_progress = 1;
        } else if (cli_flag(&args, "--no-progress")) {
            show_progress = 0;
        } else if ((value = cli_value(&args, "--threads")) != NULL) {
            threads = parse_whole(value, a, 1, 256);
        } else if ((value = cli_value(&args, "--rows")) != NULL) {
            parse_pair(value, ':', a, "A:B, e.g. 0:120", "start", 0, MAX_SIZE - 1, "end", 1, MAX_SIZE, &row_a, &row_b);
        } else if ((value = cli_value(&args, "--ray-tree")) != NULL) {
            parse_pair(value, ',', a, "X,Y, e.g. 160,120", "X", 0, MAX_SIZE - 1, "Y", 0, MAX_SIZE - 1, &tree_x,
                       &tree_y);
        } else if ((value = cli_value(&args, "--ray-tree-svg")) != NULL) {
            tree_svg = value;
        } else if ((value = cli_value(&args, "--ray-tree-obj")) != NULL) {
            tree_obj = value;
        } else if (a[0] == '-') {
            usage_error("unknown option '%s'", argv[args.i]);
        } else if (scene_path) {
            usage_error("one scene file at a time ('%s' and '%s')", scene_path, a);
        } else {
            scene_path = a;
        }
    }

    if (scene_path && have_builtin)
        usage_error("a scene file or --builtin, not both");
    if ((tree_svg || tree_obj) && tree_x < 0)
        usage_error("--ray-tree-svg and --ray-tree-obj draw the tree of --ray-tree X,Y");
    if (!scene_path && nff_file_flags_given(&nff_flags))
        usage_error("--spd, --two-sided, --strict, --scale and --lighting are for NFF scene files");
    if (!output && scene_path) { /* the file's name without its folder and .nff */
        char name[51];
        nff_file_name(scene_path, name, sizeof name);
        snprintf(default_output, sizeof default_output, "%s.ppm", name);
        output = default_output;
    } else if (!output) {
        snprintf(default_output, sizeof default_output, "%s.ppm", builtin->name);
        output = default_output;
    }
    if (tree_x >= 0 && strcmp(output, "-") == 0)
        usage_error("--ray-tree prints the tree on standard output: give the image a file (-o FILE)");
    if (scene_path) { /* before the file is read: no output may replace it */
        const char *const names[] = {"-o", "--ray-tree-svg", "--ray-tree-obj"};
        const char *const paths[] = {output, tree_svg, tree_obj};
        int k;
        for (k = 0; k < 3; k++)
            if (paths[k] && output_file_is(paths[k], scene_path))
                usage_error("%s %s is the scene file %s: it would be overwritten", names[k], paths[k], scene_path);
    }
    start = now();
    if (scene_path) {
        fxrt_nff_options nff;
        nff_file_options(&nff_flags, &nff);
        if (nff_file_load(program, scene_path, &nff, &nff_arrays, &scene, &nff_info))
            return 1;
        setup_seconds = nff_arrays.seconds;
        nff_bytes = nff_arrays.bytes;
        nff_file_render_options(&nff_info, nff_flags.spd, &options);
    } else {
        fits.polygon_fits = polygon_fits;
        fits.patch_fits = patch_fits;
        fits.cone_fits = cone_fits;
        status = fxrt_builtin_load(builtin, &scene, &fits, &options);
        if (status != FXRT_OK) {
            fprintf(stderr, "%s: cannot load scene %s: %s\n", program, builtin->name, fxrt_status_text(status));
            return 1;
        }
        setup_seconds = now() - start;
    }
    if (width) {
        options.width = (uint32_t)width;
        options.height = (uint32_t)height;
    }
    if (depth)
        options.trace.depth = (uint32_t)depth;
    options.srgb = (uint8_t)srgb;
    if (sampling) {
        uint8_t mode;
        if (strncmp(sampling, "grid:", 5) == 0) {
            options.sampling = FXRT_SAMPLING_GRID;
            options.grid = (uint8_t)parse_whole(sampling + 5, "--sampling grid:N", 1, 16);
        } else if (fxrt_sampling_from_name(sampling, &mode) == FXRT_OK && mode != FXRT_SAMPLING_GRID) {
            options.sampling = mode;
        } else {
            char names[80];
            cli_names(names, sizeof names, sampling_choice, FXRT_SAMPLINGS);
            usage_error("--sampling is %s, not '%s'", names, sampling);
        }
    }
    if (camera) {
        uint8_t k;
        if (fxrt_camera_kind_from_name(camera, &k) != FXRT_OK) {
            char names[80];
            cli_names(names, sizeof names, fxrt_camera_kind_name, FXRT_CAMERA_KINDS);
            usage_error("--camera is %s, not '%s'", names, camera);
        }
        if (k == FXRT_CAMERA_ORTHO && !have_fov) /* as wide as the pin-hole's view at the target */
            scene.camera.fov = fx_mul(fx_mul(fx_from_int(2), fx_vec3_length(fx_vec3_sub(scene.camera.at, scene.camera.from))),
                                      fx_tan(fx_div(fx_mul(scene.camera.fov, FX_CONST(3.14159265358979)), fx_from_int(360))));
        if (k == FXRT_CAMERA_FISHEYE && !have_fov)
            scene.camera.fov = fx_from_int(180);
        scene.camera.kind = k;
    }
    if (have_fov) { /* for the camera of --camera, or the scene's own */
        check_fov(scene.camera.kind, fov, fov_text);
        scene.camera.fov = fov;
    }
    if (row_a >= 0) {
        if (row_b <= row_a || row_b > (long)options.height)
            usage_error("--rows %ld:%ld is not within the image's %u rows", row_a, row_b, options.height);
        options.row_begin = (uint32_t)row_a;
        options.row_end = (uint32_t)row_b;
    } else {
        options.row_begin = 0;
        options.row_end = options.height;
    }
    if (fxrt_view_setup(&scene.camera, options.width, options.height, &view) != FXRT_OK)
        usage_error("the camera cannot be set up with these options (field of view?)");
    if (tree_x >= (long)options.width || tree_y >= (long)options.height)
        usage_error("--ray-tree %ld,%ld is not within the %ux%u image", tree_x, tree_y, options.width,
                    options.height);

    rows = options.row_end - options.row_begin;
    if ((uint32_t)threads > rows)
        threads = (long)rows;
    workspace_size = fxrt_render_workspace_size(&options);
    {
        /* Everything the render allocates, checked before any of it is: the
         * image (3 bytes a pixel of the rows rendered), a workspace and a job per
         * thread, the BVH's arrays, the ray tree's first records.  All of it is
         * allocated before the render's first ray, so a failed allocation too
         * stops the program before the work, with nothing written. */
        const char *what = "";
        uint64_t limit = memory_limit(&what);
        uint64_t need = (uint64_t)rows * options.width * 3u +
                        (uint64_t)threads * (workspace_size + sizeof *jobs + sizeof *workers) +
                        (use_bvh ? heap_bvh_bytes(&scene) : 0) + (tree_x >= 0 ? 4096u * sizeof(fxrt_ray_record) : 0);
        if (limit && need > limit) {
            fprintf(stderr, "%s: a %ux%u image needs %llu MiB of memory, more than %s of %llu MiB\n", program,
                    options.width, rows, (unsigned long long)((need + 0xFFFFFu) >> 20), what,
                    (unsigned long long)(limit >> 20));
            goto done;
        }
    }
    if (use_bvh) {
        double bvh_start = now();
        if (heap_bvh_build(&tree, program, &scene))
            goto done;
        scene.bvh = &tree.bvh;
        setup_seconds += now() - bvh_start;
    }
    if (tree_x >= 0 && trace_ray_tree(&scene, &options, (uint32_t)tree_x, (uint32_t)tree_y, &records, &ray_tree,
                                      &tree_color))
        goto done;
    pixels = malloc((size_t)rows * 3u * options.width);
    jobs = calloc((size_t)threads, sizeof *jobs);
    workers = calloc((size_t)threads, sizeof *workers);
    for (t = 0; jobs && t < (uint32_t)threads; t++)
        if (!(jobs[t].workspace = malloc(workspace_size)))
            break;
    if (!pixels || !jobs || !workers || t < (uint32_t)threads) {
        fprintf(stderr, "%s: out of memory for a %ux%u image\n", program, options.width, rows);
        goto done;
    }
    pthread_mutex_init(&prog.lock, NULL);
    prog.next_row = options.row_begin;
    prog.end_row = options.row_end;
    prog.threads = (uint32_t)threads;
    prog.done = 0;
    prog.total = rows;
    prog.show = show_progress >= 0 ? show_progress : isatty(2);
    prog.start = now();
    prog.drawn = prog.start;
    for (t = 0; t < (uint32_t)threads; t++) {
        job *j = &jobs[t];
        j->scene = &scene;
        j->options = options;
        j->image = pixels;
        j->image_row = options.row_begin;
        j->workspace_size = workspace_size;
        j->status = FXRT_OK;
        j->progress = &prog;
        if (pthread_create(&workers[t], NULL, render_bands, j) != 0) {
            fprintf(stderr, "%s: cannot start thread %u\n", program, t);
            break;
        }
        started++;
    }
    if (started < (uint32_t)threads) {
        /* the threads that run use the image and the scene: empty the queue so
         * that they stop after their band, and wait for them before freeing */
        pthread_mutex_lock(&prog.lock);
        prog.next_row = prog.end_row;
        pthread_mutex_unlock(&prog.lock);
        for (t = 0; t < started; t++)
            pthread_join(workers[t], NULL);
        goto done;
    }
    memset(&total, 0, sizeof total);
    status = FXRT_OK;
    for (t = 0; t < (uint32_t)threads; t++) {
        int k;
        pthread_join(workers[t], NULL);
        if (jobs[t].status != FXRT_OK)
            status = jobs[t].status;
        total.primary_rays += jobs[t].stats.primary_rays;
        total.primary_hits += jobs[t].stats.primary_hits;
        total.shadow_rays += jobs[t].stats.shadow_rays;
        total.shadow_hits += jobs[t].stats.shadow_hits;
        total.reflected_rays += jobs[t].stats.reflected_rays;
        total.refracted_rays += jobs[t].stats.refracted_rays;
        total.secondary_hits += jobs[t].stats.secondary_hits;
        for (k = 0; k < 5; k++)
            total.tests[k] += jobs[t].stats.tests[k];
        total.box_tests += jobs[t].stats.box_tests;
        total.node_visits += jobs[t].stats.node_visits;
        if (jobs[t].stats.deepest_stack > total.deepest_stack)
            total.deepest_stack = jobs[t].stats.deepest_stack;
    }
    if (status != FXRT_OK) {
        fprintf(stderr, "%s: render failed: %s\n", program, fxrt_status_text(status));
        goto done;
    }
    if (stats) {
        double trace_seconds = now() - prog.start;
        if (scene_path)
            fprintf(stderr, "nff_bytes: %zu\nnff_scale_log2: %d\nnff_dropped: %u\n", nff_bytes,
                    (int)nff_info.scale_log2, nff_info.dropped);
        fprintf(stderr,
                "primary_rays: %llu\nprimary_hits: %llu\nshadow_rays: %llu\nshadow_hits: %llu\n"
                "reflected_rays: %llu\nrefracted_rays: %llu\nsecondary_hits: %llu\n"
                "sphere_tests: %llu\nplane_tests: %llu\npolygon_tests: %llu\npatch_tests: %llu\n"
                "cone_tests: %llu\nsetup_seconds: %.3f\ntrace_seconds: %.3f\nseconds: %.3f\n",
                (unsigned long long)total.primary_rays, (unsigned long long)total.primary_hits,
                (unsigned long long)total.shadow_rays, (unsigned long long)total.shadow_hits,
                (unsigned long long)total.reflected_rays, (unsigned long long)total.refracted_rays,
                (unsigned long long)total.secondary_hits, (unsigned long long)total.tests[0],
                (unsigned long long)total.tests[1], (unsigned long long)total.tests[2],
                (unsigned long long)total.tests[3], (unsigned long long)total.tests[4], setup_seconds,
                trace_seconds, setup_seconds + trace_seconds);
        fprintf(stderr, "deepest_trace_stack: %u of %u\n", (unsigned)total.deepest_stack,
                (unsigned)FXRT_TRACE_STACK);
        if (use_bvh) {
            double rays = (double)(total.primary_rays + total.shadow_rays + total.reflected_rays +
                                   total.refracted_rays);
            fprintf(stderr,
                    "bvh_nodes: %u\nbvh_depth: %u\nbox_tests: %llu\nnode_visits: %llu\n"
                    "box_tests_per_ray: %.2f\nnode_visits_per_ray: %.2f\n",
                    tree.bvh.node_count, tree.bvh.depth, (unsigned long long)total.box_tests,
                    (unsigned long long)total.node_visits, rays > 0 ? (double)total.box_tests / rays : 0.0,
                    rays > 0 ? (double)total.node_visits / rays : 0.0);
        }
    }
    result = save(output, pixels, options.width, rows, text);
    if (result == 0 && tree_x >= 0) {
        ray_tree_picture picture;
        picture.view = &view;
        picture.pixels = pixels;
        picture.width = options.width;
        picture.height = options.height;
        picture.first = options.row_begin;
        picture.rows = rows;
        picture.x = (uint32_t)tree_x;
        picture.y = (uint32_t)tree_y;
        char name[16];
        result = show_ray_tree(&ray_tree, tree_color, sampling_name(&options, name, sizeof name), &picture, tree_svg,
                               tree_obj);
    }
done:
    /* freed also on the error paths, so that LeakSanitizer checks every exit
     * (the usage errors exit() with all of it still referenced from here) */
    free(pixels);
    heap_bvh_free(&tree);
    for (t = 0; jobs && t < (uint32_t)threads; t++)
        free(jobs[t].workspace);
    free(jobs);
    free(records);
    free(workers);
    if (scene_path)
        nff_file_free(&nff_arrays);
    return result;
}
