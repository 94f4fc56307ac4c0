/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* fxrt.c - the desktop program: renders a built-in scene or an NFF file to a
 * PPM file (or another of --format's, image_out.c), or a film of them
 * (film.c).  The command line is read by fxrt_args.c, the image rendered on
 * worker threads by bands.c; here the scene is loaded, what the render needs
 * checked against the memory there is and allocated before the first ray, and
 * the results reported.
 *
 * The image is written to a temporary file next to the file it replaces (a
 * link's target) and renamed into place only when every byte was written, so a
 * failed or interrupted run leaves nothing that looks valid (output_file.h).
 * Exit status: 0 done, 1 runtime error, 2 usage error.
 */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <unistd.h>

#include "fxrt.h"
#include "fxrt_builtin.h"
#include "band_cuts.h"
#include "bands.h"
#include "film.h"
#include "keyframes.h"
#include "fxrt_args.h"
#include "heap_bvh.h"
#include "image_out.h"
#include "fxrt_nff.h"
#include "fxrt_render.h"
#include "nff_file.h"
#include "output_file.h"
#include "ray_tree_out.h"

static const char *const program = FXRT_PROGRAM;

/* What one run holds: after the scene is loaded, run_free releases it on
 * every path (the usage errors exit() with all of it still referenced from
 * main, so that LeakSanitizer checks every exit). */
typedef struct run {
    fxrt_scene scene;
    fxrt_render_options options;
    fxrt_view view;
    fxrt_plane_fit polygon_fits[FXRT_BUILTIN_MAX_FITS], patch_fits[FXRT_BUILTIN_MAX_FITS];
    fxrt_cone_fit cone_fits[FXRT_BUILTIN_MAX_FITS];
    fxrt_nff_info nff_info;     /* of an NFF file */
    nff_file_arrays nff_arrays; /* of an NFF file */
    heap_bvh tree;
    uint32_t *cuts; /* of --bands: cuts[0..N], band K rows cuts[K-1] to cuts[K]-1 */
    bands bands;
    fxrt_ray_record *records; /* of --ray-tree */
    fxrt_ray_tree ray_tree;
    fx_vec3 tree_color;
    fxrt_stats stats;
    double setup_seconds, trace_seconds;
} run;

/* ---- loading ---- */

/* The NFF file or the built-in scene into r->scene and r->options: 0, or 1
 * with a message. */
static int load_scene(const fxrt_args *a, run *r)
{
    double start = bands_clock();
    fxrt_scene_fits fits;
    fxrt_status status;
    if (a->scene_path) {
        fxrt_nff_options nff;
        nff_file_options(&a->nff, &nff);
        if (nff_file_load(program, a->scene_path, &nff, &r->nff_arrays, &r->scene, &r->nff_info))
            return 1;
        r->setup_seconds = r->nff_arrays.seconds;
        nff_file_render_options(&r->nff_info, a->nff.spd, &r->options);
        return 0;
    }
    fits.polygon_fits = r->polygon_fits;
    fits.patch_fits = r->patch_fits;
    fits.cone_fits = r->cone_fits;
    status = fxrt_builtin_load(a->builtin, &r->scene, &fits, &r->options);
    if (status != FXRT_OK) {
        fprintf(stderr, "%s: cannot load scene %s: %s\n", program, a->builtin->name, fxrt_status_text(status));
        return 1;
    }
    r->setup_seconds = bands_clock() - start;
    return 0;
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

/* Everything the render allocates, checked before any of it is: the image (3
 * bytes a pixel of the rows rendered), a workspace and a job per thread, the
 * BVH's arrays, the ray tree's first records.  All of it is allocated before
 * the render's first ray, so a failed allocation too stops the program before
 * the work, with nothing written.  0, or 1 with a message. */
static int check_memory(const fxrt_args *a, const run *r, uint32_t rows, uint32_t threads, size_t workspace_size)
{
    const char *what = "";
    uint64_t limit = memory_limit(&what);
    uint64_t need = (uint64_t)rows * r->options.width * 3u + threads * bands_thread_bytes(workspace_size) +
                    (a->use_bvh ? heap_bvh_bytes(&r->scene) : 0) +
                    (a->tree_x >= 0 ? 4096u * sizeof(fxrt_ray_record) : 0);
    if (limit && need > limit) {
        fprintf(stderr, "%s: a %ux%u image needs %llu MiB of memory, more than %s of %llu MiB\n", program,
                r->options.width, rows, (unsigned long long)((need + 0xFFFFFu) >> 20), what,
                (unsigned long long)(limit >> 20));
        return 1;
    }
    return 0;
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

/* ---- rendering ---- */

/* The BVH, unless --no-bvh or it is built: 0, or 1 with a message. */
static int build_bvh(const fxrt_args *a, run *r)
{
    double start = bands_clock();
    if (!a->use_bvh || r->scene.bvh)
        return 0;
    if (heap_bvh_build(&r->tree, program, &r->scene))
        return 1;
    r->scene.bvh = &r->tree.bvh;
    r->setup_seconds += bands_clock() - start;
    return 0;
}

/* --bands N: the BVH built (the pre-pass traces with it, as the render does)
 * and the bands' rows into r->cuts.  0, or 1 with a message. */
static int cut_bands(const fxrt_args *a, run *r, size_t workspace_size)
{
    double start;
    if (check_memory(a, r, 0, 1, workspace_size) || build_bvh(a, r))
        return 1;
    r->cuts = malloc(((size_t)a->bands + 1u) * sizeof *r->cuts);
    if (!r->cuts) {
        fprintf(stderr, "%s: out of memory for %ld bands\n", program, a->bands);
        return 1;
    }
    start = bands_clock();
    if (band_cuts(program, &r->scene, &r->options, (uint32_t)a->bands, r->cuts))
        return 1;
    r->setup_seconds += bands_clock() - start;
    return 0;
}

/* --print-bands: "K A B" a band.  0, or 1 with a message. */
static int print_bands(const fxrt_args *a, run *r)
{
    uint32_t k;
    if (cut_bands(a, r, fxrt_render_workspace_size(&r->options)))
        return 1;
    for (k = 1; k <= (uint32_t)a->bands; k++)
        printf("%u %u %u\n", k, r->cuts[k - 1], r->cuts[k]);
    if (fflush(stdout) != 0 || ferror(stdout)) {
        fprintf(stderr, "%s: cannot write standard output: %s\n", program, strerror(errno));
        return 1;
    }
    return 0;
}

/* The options' rows rendered into r->bands, set up by render: 0, or 1 with a
 * message. */
static int render_rows(const fxrt_args *a, run *r)
{
    return bands_render(&r->bands, program, &r->scene, &r->options,
                        a->show_progress >= 0 ? a->show_progress : isatty(2), &r->stats, &r->trace_seconds);
}

/* Everything the render needs, checked and allocated (the BVH built, the rows
 * of --band chosen, the ray tree of --ray-tree traced), then the image
 * rendered: 0, or 1 with a message. */
static int render(const fxrt_args *a, run *r)
{
    size_t workspace_size = fxrt_render_workspace_size(&r->options);
    uint32_t rows, threads;
    if (a->bands) {
        if (cut_bands(a, r, workspace_size))
            return 1;
        r->options.row_begin = r->cuts[a->band - 1];
        r->options.row_end = r->cuts[a->band];
    }
    rows = r->options.row_end - r->options.row_begin;
    threads = (uint32_t)a->threads > rows ? rows : (uint32_t)a->threads;
    if (check_memory(a, r, rows, threads, workspace_size) || build_bvh(a, r))
        return 1;
    if (a->tree_x >= 0 && trace_ray_tree(&r->scene, &r->options, (uint32_t)a->tree_x, (uint32_t)a->tree_y,
                                         &r->records, &r->ray_tree, &r->tree_color))
        return 1;
    if (bands_alloc(&r->bands, program, &r->options, threads, workspace_size))
        return 1;
    return render_rows(a, r);
}

/* ---- writing ---- */

/* Writes through a temporary file renamed into place; nothing is left on failure. */
static int save(const char *path, const image_out_format *format, const uint8_t *pixels, uint32_t width,
                uint32_t height, uint32_t first)
{
    output_file out;
    if (output_file_open(&out, program, path))
        return 1;
    return output_file_close(&out, program, image_out_write(out.stream, format, pixels, width, height, first));
}

/* ---- reporting ---- */

/* --stats on standard error: the NFF file's, the rays and tests, the seconds,
 * the trace stack, the BVH's. */
static void print_stats(const fxrt_args *a, const run *r)
{
    const fxrt_stats *s = &r->stats;
    if (a->scene_path)
        fprintf(stderr, "nff_bytes: %zu\nnff_scale_log2: %d\nnff_dropped: %u\n", r->nff_arrays.bytes,
                (int)r->nff_info.scale_log2, r->nff_info.dropped);
    fprintf(stderr,
            "primary_rays: %llu\nprimary_hits: %llu\nshadow_rays: %llu\nshadow_hits: %llu\n"
            "reflected_rays: %llu\nrefracted_rays: %llu\nsecondary_hits: %llu\n"
            "sphere_tests: %llu\nplane_tests: %llu\npolygon_tests: %llu\npatch_tests: %llu\n"
            "cone_tests: %llu\nsetup_seconds: %.3f\ntrace_seconds: %.3f\nseconds: %.3f\n",
            (unsigned long long)s->primary_rays, (unsigned long long)s->primary_hits,
            (unsigned long long)s->shadow_rays, (unsigned long long)s->shadow_hits,
            (unsigned long long)s->reflected_rays, (unsigned long long)s->refracted_rays,
            (unsigned long long)s->secondary_hits, (unsigned long long)s->tests[0], (unsigned long long)s->tests[1],
            (unsigned long long)s->tests[2], (unsigned long long)s->tests[3], (unsigned long long)s->tests[4],
            r->setup_seconds, r->trace_seconds, r->setup_seconds + r->trace_seconds);
    fprintf(stderr, "deepest_trace_stack: %u of %u\n", (unsigned)s->deepest_stack, (unsigned)FXRT_TRACE_STACK);
    if (a->use_bvh) {
        double rays = (double)(s->primary_rays + s->shadow_rays + s->reflected_rays + s->refracted_rays);
        fprintf(stderr,
                "bvh_nodes: %u\nbvh_depth: %u\nbox_tests: %llu\nnode_visits: %llu\n"
                "box_tests_per_ray: %.2f\nnode_visits_per_ray: %.2f\n",
                r->tree.bvh.node_count, r->tree.bvh.depth, (unsigned long long)s->box_tests,
                (unsigned long long)s->node_visits, rays > 0 ? (double)s->box_tests / rays : 0.0,
                rays > 0 ? (double)s->node_visits / rays : 0.0);
    }
}

/* The statistics, the image, the ray tree: 0, or 1 with a message. */
static int report(const fxrt_args *a, const run *r)
{
    uint32_t rows = r->options.row_end - r->options.row_begin;
    ray_tree_picture picture;
    char name[16];
    int failed;
    if (a->stats)
        print_stats(a, r);
    failed = save(a->output, &a->format, r->bands.pixels, r->options.width, rows, r->options.row_begin);
    if (failed || a->tree_x < 0)
        return failed;
    picture.view = &r->view;
    picture.pixels = r->bands.pixels;
    picture.width = r->options.width;
    picture.height = r->options.height;
    picture.first = r->options.row_begin;
    picture.rows = rows;
    picture.x = (uint32_t)a->tree_x;
    picture.y = (uint32_t)a->tree_y;
    return show_ray_tree(&r->ray_tree, r->tree_color, fxrt_args_sampling_name(&r->options, name, sizeof name),
                         &picture, a->tree_svg, a->tree_obj);
}

/* ---- films ---- */

static int save_frame(const char *path, const uint8_t *rgb, uint32_t width, uint32_t height, void *context)
{
    return save(path, (const image_out_format *)context, rgb, width, height, 0);
}

/* --frames N: frame after frame (or frame K alone) with its camera from the
 * orbit, rendered as an image is and written to its file or the stream.  0, or
 * 1 with a message. */
static int render_film(const fxrt_args *a, run *r)
{
    fxrt_camera base = r->scene.camera;
    uint32_t k, first = a->frame ? (uint32_t)a->frame : 1u, last = a->frame ? (uint32_t)a->frame : (uint32_t)a->frames;
    fxrt_stats total;
    double seconds = 0;
    film f;
    image_out_format format = a->format;
    fxrt_keyframe *keys = NULL;
    uint32_t key_count = 0;
    int failed = 0;
    memset(&total, 0, sizeof total);
    if (a->keyframes && keyframes_read(program, a->keyframes, &keys, &key_count))
        return 1;
    if (film_open(&f, program, a->output, r->options.width, r->options.height, (int)a->chroma)) {
        free(keys);
        return 1;
    }
    for (k = first; k <= last && !failed; k++) {
        fxrt_status path = keys ? fxrt_camera_keyframes(&base, keys, key_count, k, &r->scene.camera)
                                : fxrt_camera_orbit(&base, a->orbit, k - 1, (uint32_t)a->frames, &r->scene.camera);
        if (path != FXRT_OK ||
            fxrt_view_setup(&r->scene.camera, r->options.width, r->options.height, &r->view) != FXRT_OK) {
            fprintf(stderr, "%s: frame %u: the camera of the %s cannot be set up (from = at, or a field of view "
                    "the camera cannot take)\n", program, k, keys ? "keyframes" : "orbit");
            failed = 1;
            break;
        }
        /* the first frame sets the render up, the others render again */
        failed = (k == first ? render(a, r) : render_rows(a, r)) ||
                 film_frame(&f, k, r->bands.pixels, save_frame, &format);
        fxrt_stats_add(&total, &r->stats);
        seconds += r->trace_seconds;
    }
    free(keys);
    r->stats = total;
    r->trace_seconds = seconds;
    failed = film_close(&f, failed);
    if (!failed && a->stats)
        print_stats(a, r);
    return failed;
}

static void run_free(const fxrt_args *a, run *r)
{
    bands_free(&r->bands);
    heap_bvh_free(&r->tree);
    free(r->cuts);
    free(r->records);
    if (a->scene_path)
        nff_file_free(&r->nff_arrays);
}

int main(int argc, char **argv)
{
    fxrt_args args;
    run r;
    int result;
    fxrt_args_parse(&args, argc, argv);
    memset(&r, 0, sizeof r);
    if (load_scene(&args, &r))
        return 1;
    fxrt_args_apply(&args, &r.scene, &r.options, &r.view);
    if (args.print_bands)
        result = print_bands(&args, &r);
    else if (args.frames)
        result = render_film(&args, &r);
    else
        result = render(&args, &r) || report(&args, &r);
    run_free(&args, &r);
    return result;
}
