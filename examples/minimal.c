/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* minimal.c - the smallest program: render the built-in whitted scene a row at a time
 * through a byte sink, with no frame buffer and no allocation. */
#include "fxrt.h"
#include "fxrt_builtin.h"

static int to_uart(void *context, const uint8_t *bytes, size_t count)
{
    (void)context, (void)bytes, (void)count; /* send the bytes; 0 when all went */
    return 0;
}

static int render_whitted(void)
{
    fxrt_scene scene;
    fxrt_plane_fit polygon_fits[FXRT_BUILTIN_MAX_FITS], patch_fits[FXRT_BUILTIN_MAX_FITS];
    fxrt_cone_fit cone_fits[FXRT_BUILTIN_MAX_FITS];
    fxrt_scene_fits fits = {polygon_fits, patch_fits, cone_fits};
    fxrt_render_options options;
    static uint8_t workspace[FXRT_RENDER_WORKSPACE(320)]; /* any sampling, 320 wide */
    fxrt_ppm ppm;
    fxrt_row_output output = {fxrt_ppm_row, &ppm};

    if (fxrt_builtin_load(&fxrt_builtin_whitted, &scene, &fits, &options) != FXRT_OK)
        return 1;
    fxrt_ppm_begin(&ppm, to_uart, NULL, options.width, options.height, 0);
    return fxrt_render(&scene, &options, workspace, sizeof workspace, &output, NULL) != FXRT_OK;
}

int main(void) { return render_whitted(); }
