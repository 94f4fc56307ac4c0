/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* builtin.c - the list of built-in scenes. */
#include <string.h>

#include "fxrt_builtin.h"

static const fxrt_builtin *const all[] = {&fxrt_builtin_whitted, &fxrt_builtin_card, &fxrt_builtin_gallery,
                                          &fxrt_builtin_soft, &fxrt_builtin_prism, &fxrt_builtin_tiny};

const fxrt_builtin *fxrt_builtin_at(uint32_t i)
{
    return i < sizeof all / sizeof all[0] ? all[i] : NULL;
}

const fxrt_builtin *fxrt_builtin_find(const char *name)
{
    uint32_t i;
    for (i = 0; name && i < sizeof all / sizeof all[0]; i++)
        if (strcmp(all[i]->name, name) == 0)
            return all[i];
    return NULL;
}

fxrt_status fxrt_builtin_load(const fxrt_builtin *builtin, fxrt_scene *scene,
                              const fxrt_scene_fits *fits, fxrt_render_options *options)
{
    if (!builtin || !scene || !options)
        return FXRT_ERR_ARGUMENT;
    *scene = *builtin->scene;
    fxrt_render_defaults(options);
    options->width = builtin->width;
    options->height = builtin->height;
    options->trace.depth = builtin->depth;
    options->trace.min_weight = builtin->min_weight;
    options->trace.spd = builtin->spd;
    options->sampling = builtin->sampling;
    options->sample_offset = builtin->sample_offset;
    options->grid = builtin->grid;
    if (builtin->prepared) /* tables of nff2c: the reader checked the scene and made its fits */
        return FXRT_OK;
    if (!fits)
        return FXRT_ERR_ARGUMENT;
    /* the fits arrays' room: the scene's counts are the sizes they would need */
    if (scene->polygon_count > FXRT_BUILTIN_MAX_FITS || scene->patch_count > FXRT_BUILTIN_MAX_FITS ||
        scene->cone_count > FXRT_BUILTIN_MAX_FITS)
        return FXRT_ERR_CAPACITY;
    return fxrt_scene_prepare(scene, fits, NULL);
}
