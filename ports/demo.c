/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* demo.c - the board demo: renders a built-in scene and streams the PPM a row at
 * a time through semihosting to a file on the host, with no frame buffer.
 *
 * Arguments come from qemu's -append:
 *     [--builtin whitted|card|gallery|soft|prism|tiny|NFF] [--size WxH]
 *     [--sampling center|corners|grid:N] [--depth N] [--order top-down|progressive]
 *     [--frames N --frame K --orbit DEG] [--ray-tree X,Y] [-o FILE]
 * (defaults: whitted; the scene's own size, sampling (grid N included) and
 * depth; top-down; fxrt-board.ppm).  grid:N is N x N stratified rays per
 * pixel, N 1..16, as fxrt --sampling grid:N.  In progressive order each row is
 * written in its place in the file (a semihosting seek), as a display would
 * show it: the file is the same.  --frames N --frame K --orbit DEG renders
 * frame K (1..N) of an orbit of DEG whole degrees (fxrt_camera_orbit), the
 * frame fxrt --frames N --frame K --orbit DEG writes.
 * It prints, on the semihosting console, `name: value` lines: the scene and
 * options (the sampling, and the eye rays it traces per pixel: 1, N x N, or
 * (W+1)(H+1) / WH for the shared corners), the instructions the render executed
 * (writing the file excluded), per pixel and per sample (per eye ray, the
 * distribution effects' unit of cost), and the most stack the program used.
 * Exit status 0, or 1 with a message.  The file is written under a temporary
 * name and renamed when done.
 * With --ray-tree X,Y it then prints that pixel's ray tree, one ray a line, as
 * fxrt --ray-tree does.
 * Built with -DDEMO_NFF_SCENE=fxrt_builtin_NAME and the C tables tools/nff2c
 * wrote of an NFF file, it also knows that scene by its name (e.g. balls_2).
 */
#include <semihost.h>
#include <stdio.h>
#include <string.h>

#include "board.h"
#include "fxrt.h"
#include "fxrt_builtin.h"
#include "fxrt_ppm.h"
#include "fxrt_render.h"

#if FXRT_NUMBER == FXRT_NUMBER_FIXED
#define NUMBER_NAME "fixed"
#else
#define NUMBER_NAME "float"
#endif

/* Room for the widest row the demo renders, corner sampling included. */
#define DEMO_MAX_WIDTH 320
static uint8_t workspace[FXRT_RENDER_WORKSPACE(DEMO_MAX_WIDTH)];

typedef struct output {
    int fd;
    fxrt_ppm ppm;
    uintptr_t header; /* bytes of the PPM header: where row 0 starts */
    const fxrt_render_options *options;
    uint32_t mark;   /* counter reading when the render last resumed */
    uint64_t ticks;  /* counter ticks spent rendering, not writing */
} output;

static int semihost_sink(void *context, const uint8_t *bytes, size_t count)
{
    output *o = (output *)context;
    o->header += count; /* only the header goes through here */
    return sys_semihost_write(o->fd, bytes, count) == 0 ? 0 : 1;
}

/* A row in progressive order, written in its place in the file: the rows of
 * binary PPM are the RGB bytes as they are, one after the other. */
static int row_in_place(output *o, uint32_t row, const uint8_t *rgb, uint32_t width)
{
    uintptr_t at = o->header + (uintptr_t)row * 3u * width;
    if (sys_semihost_seek(o->fd, at) != 0)
        return 1;
    return sys_semihost_write(o->fd, rgb, 3u * (size_t)width) == 0 ? 0 : 1;
}

/* Counts what the render spent since it last resumed, writes the row, resumes. */
static int row_sink(void *context, uint32_t row, const uint8_t *rgb, uint32_t width)
{
    output *o = (output *)context;
    int failed;
    o->ticks += board_counter_elapsed(o->mark, board_counter());
    failed = o->options->order == FXRT_ORDER_TOP_DOWN ? fxrt_ppm_row(&o->ppm, row, rgb, width)
                                                      : row_in_place(o, row, rgb, width);
    o->mark = board_counter();
    return failed;
}

/* ---- stack high-water mark: paint what lies below, see how much got used ---- */

extern char __heap_start[], __stack[];
#define PAINT 0xA5u

/* Not inlined, so its own frame lies below every frame of its caller's. */
__attribute__((noinline)) static void paint_stack(void)
{
    char here;
    char *p = __heap_start, *limit = (char *)__builtin_frame_address(0) - 64;
    if (limit > &here - 64)
        limit = &here - 64;
    if (limit - p > 65536) /* the stack never gets that deep: keep big boards quick */
        p = limit - 65536;
    while (p < limit)
        *p++ = (char)PAINT;
}

static uint32_t stack_used(void)
{
    uintptr_t deepest = (uintptr_t)__stack - 65536u - 512u; /* where the painting began, or lower */
    const char *p = deepest > (uintptr_t)__heap_start ? (const char *)deepest : __heap_start;
    while (p < __stack && (unsigned char)*p == PAINT)
        p++;
    return (uint32_t)(__stack - p);
}

/* v in decimal: printf's %llu may be left out of a small picolibc */
static const char *decimal(uint64_t v, char buf[24])
{
    char *p = buf + 23;
    *p = 0;
    do {
        *--p = (char)('0' + v % 10u);
        v /= 10u;
    } while (v);
    return p;
}

static int fail(const char *message)
{
    printf("fxrt-board: %s\n", message);
    return 1;
}

/* A whole number of 1 to 7 digits (at most 9,999,999): 1, or 0 for none. */
static int parse_whole(const char *s, uint32_t *n)
{
    const char *start = s;
    *n = 0;
    for (; *s >= '0' && *s <= '9' && s - start < 7; s++)
        *n = *n * 10u + (uint32_t)(*s - '0');
    return s != start && *s == '\0';
}

/* Digits stop counting past 10^6, so a long number cannot wrap into range. */
static int parse_size(const char *s, uint32_t *w, uint32_t *h)
{
    unsigned long a = 0, b = 0;
    for (; *s >= '0' && *s <= '9'; s++)
        if (a <= 1000000ul)
            a = a * 10 + (unsigned long)(*s - '0');
    if (*s++ != 'x')
        return 0;
    for (; *s >= '0' && *s <= '9'; s++)
        if (b <= 1000000ul)
            b = b * 10 + (unsigned long)(*s - '0');
    if (*s || a == 0 || b == 0 || a > DEMO_MAX_WIDTH || b > FXRT_MAX_IMAGE_SIZE)
        return 0;
    *w = (uint32_t)a;
    *h = (uint32_t)b;
    return 1;
}

#if defined(DEMO_NFF_SCENE)
extern const fxrt_builtin DEMO_NFF_SCENE;
#endif

/* A built-in scene, or the NFF scene linked in from nff2c's tables. */
static const fxrt_builtin *find_scene(const char *name)
{
#if defined(DEMO_NFF_SCENE)
    if (strcmp(name, DEMO_NFF_SCENE.name) == 0)
        return &DEMO_NFF_SCENE;
#endif
    return fxrt_builtin_find(name);
}

/* --ray-tree X,Y: the ray tree of one pixel, after the render, as the desktop's
 * fxrt --ray-tree prints it (the same library lines).  The records live on the
 * stack of this function, where the render's frames were: no RAM is set aside
 * for them.  Never inlined, or they would sit in main's frame during the render
 * (the micro:bit's 16 KB hold the render's 4.9 KB of stack or the tree's 16
 * records, 1.3 KB, over the tracer's 3.8 KB, not both). */
#define DEMO_RAY_RECORDS 16
__attribute__((noinline)) static int print_ray_tree(const fxrt_scene *scene, const fxrt_render_options *options, uint32_t x, uint32_t y)
{
    fxrt_ray_record records[DEMO_RAY_RECORDS];
    char line[FXRT_RAY_TREE_LINE];
    fxrt_ray_tree tree;
    fx_vec3 color;
    uint32_t i;
    fxrt_status status;
    fxrt_ray_tree_init(&tree, records, DEMO_RAY_RECORDS);
    status = fxrt_trace_pixel(scene, options, x, y, &tree, &color);
    if (status != FXRT_OK && status != FXRT_ERR_CAPACITY)
        return fail(fxrt_status_text(status));
    printf("ray_tree: %lu,%lu\nray_tree_rays: %lu\n", (unsigned long)x, (unsigned long)y,
           (unsigned long)tree.needed);
    if (tree.needed > tree.count)
        printf("ray_tree_kept: %lu (DEMO_RAY_RECORDS)\n", (unsigned long)tree.count);
    fxrt_ray_tree_heading(line, sizeof line);
    printf("%s\n", line);
    for (i = 0; i < tree.count; i++) {
        fxrt_ray_tree_line(&tree, i, line, sizeof line);
        printf("%s\n", line);
    }
    return 0;
}

/* "grid:N", N 1..16: N, or 0 */
static unsigned parse_grid(const char *s)
{
    unsigned n = 0;
    int digits = 0;
    if (strncmp(s, "grid:", 5) != 0)
        return 0;
    for (s += 5; *s >= '0' && *s <= '9' && digits < 3; s++, digits++)
        n = n * 10u + (unsigned)(*s - '0');
    return *s || !digits || n < 1 || n > 16 ? 0 : n;
}

/* "X,Y" */
static int parse_pixel(const char *s, uint32_t *x, uint32_t *y)
{
    uint32_t v[2] = {0, 0};
    int k = 0, digits = 0;
    for (; *s; s++) {
        if (*s == ',' && k == 0 && digits) {
            k = 1;
            digits = 0;
        } else if (*s >= '0' && *s <= '9' && digits < 5) {
            v[k] = v[k] * 10u + (uint32_t)(*s - '0');
            digits++;
        } else {
            return 0;
        }
    }
    *x = v[0];
    *y = v[1];
    return k == 1 && digits > 0;
}

/* The `sampling` and `rays_per_pixel` lines; returns the eye rays the render
 * traced (0 for adaptive sampling, whose count depends on the image).  Not
 * inlined, so that its locals do not sit in main's frame during the render. */
__attribute__((noinline)) static uint64_t print_sampling(const fxrt_render_options *options)
{
    uint64_t pixels = (uint64_t)options->width * options->height, rays, hundredths;
    char b[24];
    switch (options->sampling) {
    case FXRT_SAMPLING_CENTER:
        printf("sampling: %s\nrays_per_pixel: 1\n", fxrt_sampling_name(options->sampling));
        return pixels;
    case FXRT_SAMPLING_GRID:
        printf("sampling: %s:%u\nrays_per_pixel: %u\n", fxrt_sampling_name(options->sampling),
               (unsigned)options->grid, (unsigned)options->grid * options->grid);
        return pixels * options->grid * options->grid;
    case FXRT_SAMPLING_CORNERS: /* shared between neighbours: (W+1) x (H+1) */
        rays = (uint64_t)(options->width + 1u) * (options->height + 1u);
        hundredths = (rays * 100u + pixels / 2) / pixels;
        printf("sampling: %s\nrays_per_pixel: %s.%02u\n", fxrt_sampling_name(options->sampling),
               decimal(hundredths / 100u, b), (unsigned)(hundredths % 100u));
        return rays;
    default:
        printf("sampling: %s\n", fxrt_sampling_name(options->sampling));
        return 0;
    }
}

int main(int argc, char **argv)
{
    const fxrt_builtin *builtin = fxrt_builtin_find("whitted");
    const char *path = "fxrt-board.ppm";
    char temp[96];
    uint32_t width = 0, height = 0, depth = 0;
    int sampling = -1, progressive = 0, i;
    uint32_t frames = 0, frame = 0;
    int32_t orbit = 360; /* fxrt's default: a whole turn over the frames */
    unsigned grid = 0;
    fxrt_scene scene;
    fxrt_plane_fit polygon_fits[FXRT_BUILTIN_MAX_FITS], patch_fits[FXRT_BUILTIN_MAX_FITS];
    fxrt_cone_fit cone_fits[FXRT_BUILTIN_MAX_FITS];
    fxrt_scene_fits fits;
    fxrt_render_options options;
    fxrt_row_output rows;
    fxrt_status status;
    output out;
    uint64_t instructions, pixels;
    uint64_t eye_rays;
    char b1[24], b2[24], b3[24];
    uint32_t tree_x = 0, tree_y = 0;
    int want_tree = 0;

    for (i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (strcmp(a, "--builtin") == 0 && v) {
            builtin = find_scene(v);
            if (!builtin)
                return fail("no such built-in scene");
            i++;
        } else if (strcmp(a, "--size") == 0 && v) {
            if (!parse_size(v, &width, &height))
                return fail("--size needs WxH, at most 320 wide");
            i++;
        } else if (strcmp(a, "--sampling") == 0 && v) {
            /* by the names, which every build has (FXRT_TEXT 0 reads none back) */
            if (strcmp(v, fxrt_sampling_name(FXRT_SAMPLING_CENTER)) == 0)
                sampling = FXRT_SAMPLING_CENTER;
            else if (strcmp(v, fxrt_sampling_name(FXRT_SAMPLING_CORNERS)) == 0)
                sampling = FXRT_SAMPLING_CORNERS;
            else if ((grid = parse_grid(v)) != 0)
                sampling = FXRT_SAMPLING_GRID;
            else
                return fail("--sampling is center, corners or grid:N (N 1..16)");
            i++;
        } else if (strcmp(a, "--order") == 0 && v) {
            /* by the names, which every build has (FXRT_TEXT 0 reads none back) */
            if (strcmp(v, fxrt_row_order_name(FXRT_ORDER_PROGRESSIVE)) == 0)
                progressive = 1;
            else if (strcmp(v, fxrt_row_order_name(FXRT_ORDER_TOP_DOWN)) != 0)
                return fail("--order is top-down or progressive");
            i++;
        } else if (strcmp(a, "--frames") == 0 && v) {
            if (!parse_whole(v, &frames))
                return fail("--frames needs a whole number");
            i++;
        } else if (strcmp(a, "--frame") == 0 && v) {
            if (!parse_whole(v, &frame))
                return fail("--frame needs a whole number");
            i++;
        } else if (strcmp(a, "--orbit") == 0 && v) {
            uint32_t degrees;
            if (!parse_whole(v + (v[0] == '-'), &degrees) || degrees > 32767)
                return fail("--orbit needs whole degrees, -32767 to 32767");
            orbit = v[0] == '-' ? -(int32_t)degrees : (int32_t)degrees;
            i++;
        } else if (strcmp(a, "--depth") == 0 && v) {
            depth = (uint32_t)(v[0] - '0');
            if (v[0] < '1' || v[0] > '0' + FXRT_MAX_DEPTH || v[1])
                return fail("--depth needs 1 to FXRT_MAX_DEPTH");
            i++;
        } else if (strcmp(a, "--ray-tree") == 0 && v) {
            if (!parse_pixel(v, &tree_x, &tree_y))
                return fail("--ray-tree needs X,Y");
            want_tree = 1;
            i++;
        } else if (strcmp(a, "-o") == 0 && v) {
            path = v;
            i++;
        } else if (i > 1 || a[0] == '-') { /* argv[1] may be the kernel's own name */
            printf("fxrt-board: unknown argument '%s'\n", a);
            return 1;
        }
    }

    fits.polygon_fits = polygon_fits;
    fits.patch_fits = patch_fits;
    fits.cone_fits = cone_fits;
    if (fxrt_builtin_load(builtin, &scene, &fits, &options) != FXRT_OK)
        return fail("cannot load the scene");
    if (width) {
        options.width = width;
        options.height = height;
    }
    if (options.width > DEMO_MAX_WIDTH) { /* the workspace is sized for DEMO_MAX_WIDTH */
        printf("fxrt-board: the scene is %lu pixels wide, the workspace has room for %d (DEMO_MAX_WIDTH)\n",
               (unsigned long)options.width, DEMO_MAX_WIDTH);
        return 1;
    }
    if (sampling >= 0)
        options.sampling = (uint8_t)sampling;
    if (grid)
        options.grid = (uint8_t)grid;
    if (depth)
        options.trace.depth = depth;
    if (progressive)
        options.order = FXRT_ORDER_PROGRESSIVE;
    if (frames || frame) {
        fxrt_camera base = scene.camera;
        if (frame < 1 || frame > frames ||
            fxrt_camera_orbit(&base, fx_from_int(orbit), frame - 1, frames, &scene.camera) != FXRT_OK)
            return fail("--frames N --frame K (K 1..N) --orbit DEG: no such frame");
    }
    if (strlen(path) + 5 > sizeof temp)
        return fail("output path too long");
    strcpy(temp, path);
    strcat(temp, ".tmp");

    out.fd = sys_semihost_open(temp, SH_OPEN_W_B);
    if (out.fd < 0)
        return fail("cannot create the output file");
    out.header = 0;
    out.options = &options;
    if (fxrt_ppm_begin(&out.ppm, semihost_sink, &out, options.width, options.height, 0) != FXRT_OK)
        return fail("cannot write the output file");
    rows.sink = row_sink;
    rows.context = &out;

    paint_stack();
    board_counter_start();
    out.ticks = 0;
    out.mark = board_counter();
    status = fxrt_render(&scene, &options, workspace, sizeof workspace, &rows, NULL);
    out.ticks += board_counter_elapsed(out.mark, board_counter());

    if (sys_semihost_close(out.fd) != 0 || status != FXRT_OK) {
        sys_semihost_remove(temp);
        if (status == FXRT_ERR_CAPACITY) /* not with the check above; named if it happens */
            printf("fxrt-board: the render needs %lu bytes of workspace, there are %lu\n",
                   (unsigned long)fxrt_render_workspace_size(&options), (unsigned long)sizeof workspace);
        return fail(status != FXRT_OK ? fxrt_status_text(status) : "cannot close the output file");
    }
    sys_semihost_remove(path);
    if (sys_semihost_rename(temp, path) != 0)
        return fail("cannot rename the output file");

    instructions = out.ticks * BOARD_NS_PER_TICK_X1000 / 1000u;
    pixels = (uint64_t)options.width * options.height;
    printf("scene: %s\nnumber: %s\nsize: %lux%lu\n", builtin->name, NUMBER_NAME,
           (unsigned long)options.width, (unsigned long)options.height);
    eye_rays = print_sampling(&options);
    printf("instructions: %s\ninstructions_per_pixel: %s\n", decimal(instructions, b1),
           decimal((instructions + pixels / 2) / pixels, b2));
    if (eye_rays)
        printf("instructions_per_sample: %s\n", decimal((instructions + eye_rays / 2) / eye_rays, b1));
    printf("stack_bytes: %s\n", decimal(stack_used(), b3));
    if (want_tree) {
        if (tree_x >= options.width || tree_y >= options.height)
            return fail("--ray-tree X,Y is not within the image");
        if (print_ray_tree(&scene, &options, tree_x, tree_y) != 0)
            return 1;
        printf("stack_bytes_with_tree: %s\n", decimal(stack_used(), b3));
    }
    return 0;
}
