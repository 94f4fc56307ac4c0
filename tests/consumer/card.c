/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* card.c - a program of a user's own, built against an installed or embedded
 * fxrt: renders the built-in card scene through the public API and writes it as
 * a binary PPM, a row at a time.  Usage: card [OUT.ppm [WIDTHxHEIGHT]] (default
 * card.ppm at the scene's own size); the bytes equal `fxrt --builtin card`'s. */
#include <stdio.h>
#include <stdlib.h>

#include "fxrt.h"
#include "fxrt_builtin.h"

#define MAX_WIDTH 160 /* the workspace of a row this wide leaves room on a 16 KB board */

static int to_file(void *context, const uint8_t *bytes, size_t count)
{
    return fwrite(bytes, 1, count, (FILE *)context) == count ? 0 : -1;
}

/* "WxH" into two sizes from 1 to MAX_WIDTH wide; 0 when it is none */
static int parse_size(const char *text, uint32_t *width, uint32_t *height)
{
    char *end;
    unsigned long w = strtoul(text, &end, 10), h;
    if (end == text || *end != 'x')
        return 0;
    text = end + 1;
    h = strtoul(text, &end, 10);
    if (end == text || *end != 0 || w < 1 || w > MAX_WIDTH || h < 1 || h > 16384)
        return 0;
    *width = (uint32_t)w;
    *height = (uint32_t)h;
    return 1;
}

int main(int argc, char **argv)
{
    const char *path = argc > 1 ? argv[1] : "card.ppm";
    static uint8_t workspace[FXRT_RENDER_WORKSPACE(MAX_WIDTH)];
    fxrt_plane_fit polygon_fits[FXRT_BUILTIN_MAX_FITS], patch_fits[FXRT_BUILTIN_MAX_FITS];
    fxrt_cone_fit cone_fits[FXRT_BUILTIN_MAX_FITS];
    fxrt_scene_fits fits = {polygon_fits, patch_fits, cone_fits};
    fxrt_scene scene;
    fxrt_render_options options;
    fxrt_ppm ppm;
    fxrt_row_output rows = {fxrt_ppm_row, &ppm};
    fxrt_status status;
    FILE *out;

    if (fxrt_builtin_load(&fxrt_builtin_card, &scene, &fits, &options) != FXRT_OK) {
        fprintf(stderr, "card: the built-in scene does not load\n");
        return 1;
    }
    if (argc > 2 && !parse_size(argv[2], &options.width, &options.height)) {
        fprintf(stderr, "card: '%s' is no size WIDTHxHEIGHT (width 1 to %d)\n", argv[2], MAX_WIDTH);
        return 2;
    }
    if (options.width > MAX_WIDTH) {
        fprintf(stderr, "card: the scene is wider than %d pixels\n", MAX_WIDTH);
        return 1;
    }
    out = fopen(path, "wb");
    if (!out) {
        fprintf(stderr, "card: cannot write %s\n", path);
        return 1;
    }
    status = fxrt_ppm_begin(&ppm, to_file, out, options.width, options.height, 0);
    if (status == FXRT_OK)
        status = fxrt_render(&scene, &options, workspace, sizeof workspace, &rows, NULL);
    if (fclose(out) != 0 && status == FXRT_OK)
        status = FXRT_ERR_OUTPUT;
    if (status != FXRT_OK) {
        fprintf(stderr, "card: %s: %s\n", path, fxrt_status_text(status));
        remove(path);
        return 1;
    }
    return 0;
}
