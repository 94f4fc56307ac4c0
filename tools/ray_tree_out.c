/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* ray_tree_out.c - a recorded ray tree as text, SVG and OBJ.
 *
 * The SVG holds the rendered image (as an embedded BMP, which every browser
 * shows) and, over it, each ray as a polyline of points along it projected by
 * the camera: sampled, because the fish-eye, dome, panorama and cylinder bend
 * straight lines.  A projection runs in double from the view's frame; it is a
 * drawing, not a number the tracer uses.
 */
#include "ray_tree_out.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "output_file.h"

static double real_of(fx_real v)
{
#if FXRT_NUMBER == FXRT_NUMBER_FIXED
    return (double)v / 65536.0;
#else
    return (double)v;
#endif
}

typedef struct v3 {
    double x, y, z;
} v3;

static v3 v3_of(fx_vec3 v)
{
    v3 r = {real_of(v.x), real_of(v.y), real_of(v.z)};
    return r;
}

static double dot(v3 a, v3 b)
{
    return a.x * b.x + a.y * b.y + a.z * b.z;
}

static v3 along(v3 o, v3 d, double t)
{
    v3 r = {o.x + d.x * t, o.y + d.y * t, o.z + d.z * t};
    return r;
}

void ray_tree_print(FILE *out, const fxrt_ray_tree *tree, uint32_t x, uint32_t y, fx_vec3 color,
                    const char *sampling)
{
    char line[FXRT_RAY_TREE_LINE];
    uint32_t i;
    int sample = -1;
    fprintf(out, "pixel %u,%u (%s sampling): colour %.4f %.4f %.4f, %u rays", x, y, sampling,
            real_of(color.x), real_of(color.y), real_of(color.z), tree->needed);
    if (tree->needed > tree->count)
        fprintf(out, " (only the first %u kept: the record array is full)", tree->count);
    fputc('\n', out);
    fxrt_ray_tree_heading(line, sizeof line);
    fprintf(out, "%s\n", line);
    for (i = 0; i < tree->count; i++) {
        if (tree->records[i].sample != sample) {
            const fxrt_ray_record *r = &tree->records[i];
            sample = r->sample;
            if (tree->records[tree->count - 1].sample > 0) /* several eye rays: say which */
                fprintf(out, "  eye ray %d of the pixel\n", sample);
        }
        fxrt_ray_tree_line(tree, i, line, sizeof line);
        fprintf(out, "%s\n", line);
    }
}

/* ---- SVG ---- */

/* Point p in image coordinates (pixels from the top-left corner) through the
 * view's camera, the inverse of fxrt_view_ray; 0 where it has none (behind a
 * pin-hole, outside a fish-eye's circle). */
static int project(const fxrt_view *view, v3 p, double *px, double *py)
{
    v3 from = v3_of(view->from), f = v3_of(view->forward), r = v3_of(view->right), u = v3_of(view->up);
    v3 rel = {p.x - from.x, p.y - from.y, p.z - from.z};
    double cx = real_of(view->center_x), cy = real_of(view->center_y), scale = real_of(view->scale) / real_of(view->pixel);
    double zf = dot(rel, f), xr = dot(rel, r), yu = dot(rel, u), len = sqrt(dot(rel, rel));
    const double pi = 3.14159265358979323846;
    switch (view->kind) {
    case FXRT_CAMERA_PINHOLE:
        if (zf <= 1e-6 * (len + 1e-9))
            return 0;
        *px = cx + xr * scale / zf;
        *py = cy - yu * scale / zf;
        return 1;
    case FXRT_CAMERA_ORTHO:
        *px = cx + xr * cx / scale;
        *py = cy - yu * cx / scale;
        return 1;
    case FXRT_CAMERA_FISHEYE:
    case FXRT_CAMERA_DOME: {
        double limit = view->kind == FXRT_CAMERA_DOME ? (cx < cy ? cx : cy) : cx, a, b, radius;
        if (len <= 0)
            return 0;
        a = acos(fmax(-1.0, fmin(1.0, zf / len)));
        b = atan2(yu, xr);
        radius = a * limit / scale;
        if (radius > limit)
            return 0;
        *px = cx + radius * cos(b);
        *py = cy - radius * sin(b);
        return 1;
    }
    case FXRT_CAMERA_PANORAMA:
        if (len <= 0)
            return 0;
        *px = cx + atan2(xr, zf) * cx / pi;
        *py = cy - asin(fmax(-1.0, fmin(1.0, yu / len))) * 2.0 * cx / pi;
        return 1;
    default: { /* cylinder */
        double around = sqrt(xr * xr + zf * zf);
        if (around <= 0)
            return 0;
        *px = cx + atan2(xr, zf) * cx / pi;
        *py = cy - yu * scale / around;
        return 1;
    }
    }
}

/* Bytes as base64, written as they come: three bytes make four digits. */
typedef struct base64 {
    FILE *out;
    uint32_t bits; /* the bytes of the group not yet written */
    int held;      /* how many */
} base64;

static void base64_digits(base64 *b, int count)
{
    static const char digits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    int k;
    for (k = 0; k < 4; k++)
        fputc(k < count ? digits[b->bits >> (18 - 6 * k) & 63] : '=', b->out);
}

static void base64_byte(base64 *b, uint8_t byte)
{
    b->bits = b->bits << 8 | byte;
    if (++b->held == 3) {
        base64_digits(b, 4);
        b->bits = 0;
        b->held = 0;
    }
}

/* The last group, padded with '=' to four digits. */
static void base64_end(base64 *b)
{
    if (b->held == 0)
        return;
    b->bits <<= 8 * (3 - b->held);
    base64_digits(b, b->held + 1);
}

static void le32(uint8_t *p, uint32_t v)
{
    p[0] = (uint8_t)v;
    p[1] = (uint8_t)(v >> 8);
    p[2] = (uint8_t)(v >> 16);
    p[3] = (uint8_t)(v >> 24);
}

/* The image as a 24-bit BMP (rows bottom-up, BGR, padded to 4 bytes), base64,
 * encoded as it is written: no second copy of the image in memory.  The BMP of
 * the largest image, 54 + 49152 x 16384 bytes, fits its 32-bit sizes. */
static void put_bmp(FILE *out, const uint8_t *rgb, uint32_t width, uint32_t rows)
{
    uint32_t stride = (3u * width + 3u) & ~3u, size = 54u + stride * rows, y, x, i;
    uint8_t header[54] = {'B', 'M'};
    base64 b;
    le32(header + 2, size);
    le32(header + 10, 54);
    le32(header + 14, 40);
    le32(header + 18, width);
    le32(header + 22, rows);
    header[26] = 1;  /* planes */
    header[28] = 24; /* bits per pixel */
    le32(header + 34, size - 54u);
    b.out = out;
    b.bits = 0;
    b.held = 0;
    for (i = 0; i < 54u; i++)
        base64_byte(&b, header[i]);
    for (y = rows; y-- > 0;) {
        const uint8_t *src = rgb + (size_t)y * 3u * width;
        for (x = 0; x < width; x++) {
            base64_byte(&b, src[3 * x + 2]);
            base64_byte(&b, src[3 * x + 1]);
            base64_byte(&b, src[3 * x]);
        }
        for (x = 3u * width; x < stride; x++)
            base64_byte(&b, 0);
    }
    base64_end(&b);
}

static const char *kind_color(const fxrt_ray_record *r)
{
    switch (r->kind) {
    case FXRT_RAY_PRIMARY: return "#ffffff";
    case FXRT_RAY_REFLECTED: return "#00e5ff";
    case FXRT_RAY_REFRACTED: return "#7cff4f";
    default: return r->hit ? "#ff3b30" : "#ffd60a"; /* shadow: blocked, lit */
    }
}

/* The far end of a ray drawn as a miss: out of the image for every camera. */
static double miss_reach(const fxrt_ray_tree *tree)
{
    double extent = 1;
    uint32_t i;
    for (i = 0; i < tree->count; i++) {
        v3 o = v3_of(tree->records[i].ray.origin);
        extent = fmax(extent, fmax(fabs(o.x), fmax(fabs(o.y), fabs(o.z))));
    }
    return extent * 1e4;
}

/* One ray as polylines of projected points (broken where a point has no image,
 * or where the panorama wraps around); sampled geometrically toward the far end
 * of a miss, evenly along a hit. */
static void put_ray(FILE *out, const fxrt_view *view, const fxrt_ray_record *r, double reach, double width,
                    double stroke)
{
    enum { SAMPLES = 48 };
    v3 o = v3_of(r->ray.origin), d = v3_of(r->ray.direction);
    int missed = r->t == FX_MAX, open = 0, k;
    double end = missed ? reach : real_of(r->t), last_x = 0;
    for (k = 0; k <= SAMPLES; k++) {
        double s = (double)k / SAMPLES, t, px, py;
        t = missed ? (k == 0 ? 0 : end * pow(1e-7, 1.0 - s)) : end * s;
        if (!project(view, along(o, d, t), &px, &py) || (open && fabs(px - last_x) > width / 2)) {
            if (open)
                fputs("\"/>\n", out);
            open = 0;
            if (!project(view, along(o, d, t), &px, &py))
                continue;
        }
        if (!open) {
            fprintf(out, "<polyline fill=\"none\" stroke=\"%s\" stroke-width=\"%.3f\"%s points=\"",
                    kind_color(r), stroke,
                    r->kind == FXRT_RAY_SHADOW ? " stroke-dasharray=\"2 1.5\"" : "");
            open = 1;
        }
        fprintf(out, "%.2f,%.2f ", px, py);
        last_x = px;
    }
    if (open)
        fputs("\"/>\n", out);
}

int ray_tree_svg(const char *program, const char *path, const fxrt_ray_tree *tree, const ray_tree_picture *p)
{
    output_file file;
    FILE *out;
    uint32_t i;
    double zoom = p->width < 640 ? 640.0 / p->width : 1.0, stroke = 1.6 / zoom, reach = miss_reach(tree);
    if (output_file_open(&file, program, path))
        return 1;
    out = file.stream;
    fprintf(out,
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" viewBox=\"0 0 %u %u\">\n"
            "<title>fxrt: the ray tree of pixel %u,%u</title>\n"
            "<rect width=\"%u\" height=\"%u\" fill=\"#202020\"/>\n"
            "<image x=\"0\" y=\"%u\" width=\"%u\" height=\"%u\" style=\"image-rendering:pixelated\" "
            "preserveAspectRatio=\"none\" href=\"data:image/bmp;base64,",
            p->width * zoom, p->height * zoom, p->width, p->height, p->x, p->y, p->width, p->height, p->first,
            p->width, p->rows);
    put_bmp(out, p->pixels, p->width, p->rows);
    fputs("\"/>\n<g stroke-linejoin=\"round\" stroke-linecap=\"round\" opacity=\"0.9\">\n", out);
    /* deepest first, so that the primary ray is drawn on top */
    for (i = tree->count; i-- > 0;)
        put_ray(out, p->view, &tree->records[i], reach, (double)p->width, stroke);
    fputs("</g>\n", out);
    /* the pixel */
    fprintf(out,
            "<rect x=\"%u\" y=\"%u\" width=\"1\" height=\"1\" fill=\"none\" stroke=\"#ff00ff\" stroke-width=\"%.3f\"/>\n"
            "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"%.2f\" fill=\"none\" stroke=\"#ff00ff\" stroke-width=\"%.3f\"/>\n",
            p->x, p->y, stroke / 2, p->x + 0.5, p->y + 0.5, 6 / zoom, stroke);
    /* the legend */
    {
        /* the ray kinds, shadow rays twice: lit and blocked */
        static const char *const shadow[] = {"lit", "blocked"};
        static const char *const colors[] = {"#ffffff", "#00e5ff", "#7cff4f", "#ffd60a", "#ff3b30"};
        double size = 11 / zoom;
        int k;
        fprintf(out, "<g font-family=\"sans-serif\" font-size=\"%.2f\">\n", size);
        for (k = 0; k < 5; k++) {
            double ly = size * (1.4 * k + 1.5);
            fprintf(out,
                    "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"%s\" stroke-width=\"%.3f\"%s/>"
                    "<text x=\"%.2f\" y=\"%.2f\" fill=\"%s\" stroke=\"#000000\" stroke-width=\"%.3f\" "
                    "paint-order=\"stroke\">%s%s%s</text>\n",
                    size * 0.6, ly - size * 0.35, size * 2.4, ly - size * 0.35, colors[k], stroke,
                    k >= 3 ? " stroke-dasharray=\"2 1.5\"" : "", size * 2.9, ly, colors[k], stroke * 1.5,
                    fxrt_ray_kind_name((uint8_t)(k < FXRT_RAY_SHADOW ? k : FXRT_RAY_SHADOW)), k >= 3 ? ", " : "",
                    k >= 3 ? shadow[k - 3] : "");
        }
        fprintf(out,
                "<text x=\"%.2f\" y=\"%.2f\" fill=\"#ff00ff\" stroke=\"#000000\" stroke-width=\"%.3f\" "
                "paint-order=\"stroke\">pixel %u,%u: %u rays</text>\n</g>\n",
                size * 0.6, size * 8.9, stroke * 1.5, p->x, p->y, tree->needed);
    }
    fputs("</svg>\n", out);
    return output_file_close(&file, program, ferror(out) != 0);
}

/* ---- OBJ ---- */

int ray_tree_obj(const char *program, const char *path, const fxrt_ray_tree *tree, double reach)
{
    output_file file;
    FILE *out;
    uint32_t i;
    int kind;
    if (reach <= 0)
        reach = miss_reach(tree);
    if (output_file_open(&file, program, path))
        return 1;
    out = file.stream;
    fprintf(out, "# fxrt: the ray tree of one pixel, %u rays; a ray that hits nothing reaches %g\n", tree->count,
            reach);
    for (i = 0; i < tree->count; i++) {
        const fxrt_ray_record *r = &tree->records[i];
        v3 o = v3_of(r->ray.origin), e = along(o, v3_of(r->ray.direction), r->t == FX_MAX ? reach : real_of(r->t));
        fprintf(out, "v %.6f %.6f %.6f\nv %.6f %.6f %.6f\n", o.x, o.y, o.z, e.x, e.y, e.z);
    }
    for (kind = 0; kind < FXRT_RAY_KINDS; kind++) {
        fprintf(out, "g %s\n", fxrt_ray_kind_name((uint8_t)kind));
        for (i = 0; i < tree->count; i++)
            if (tree->records[i].kind == kind)
                fprintf(out, "l %u %u\n", 2 * i + 1, 2 * i + 2);
    }
    return output_file_close(&file, program, ferror(out) != 0);
}
