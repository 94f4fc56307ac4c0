/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* names.c - the names of the library's enums, as the programs spell them on
 * their command lines and in their output, and back: one table per enum, so
 * that no program carries its own.  A value beyond its enum is "unknown"
 * (never a null pointer, so it can always be printed); "unknown" is the name of
 * no value, so it never reads back as one. */
#include <string.h>

#include "fxrt_nff.h"
#include "fxrt_render.h"

#define COUNT(names) ((uint8_t)(sizeof names / sizeof names[0]))

static const char *name_at(const char *const *names, uint8_t count, uint8_t value)
{
    return value < count ? names[value] : "unknown";
}

/* FXRT_OK with *value the index of `name` in names[count]; FXRT_ERR_SYNTAX
 * (*value untouched) for a name that is none of them, FXRT_ERR_ARGUMENT for a
 * null pointer. */
#if FXRT_TEXT
static fxrt_status index_of(const char *const *names, uint8_t count, const char *name, uint8_t *value)
{
    uint8_t i;
    if (!name || !value)
        return FXRT_ERR_ARGUMENT;
    for (i = 0; i < count; i++)
        if (strcmp(name, names[i]) == 0) {
            *value = i;
            return FXRT_OK;
        }
    return FXRT_ERR_SYNTAX;
}
#else
/* FXRT_TEXT 0: no name reads back (fxrt_options.h) */
#define index_of(names, count, name, value) ((void)(name), (void)(value), FXRT_ERR_FEATURE)
#endif

/* In the order of enum fxrt_camera_kind. */
static const char *const camera_kinds[] = {"pinhole", "ortho", "fisheye", "dome", "panorama", "cylinder"};

const char *fxrt_camera_kind_name(uint8_t kind)
{
    return name_at(camera_kinds, COUNT(camera_kinds), kind);
}

fxrt_status fxrt_camera_kind_from_name(const char *name, uint8_t *kind)
{
    return index_of(camera_kinds, COUNT(camera_kinds), name, kind);
}

/* In the order of enum fxrt_kind. */
static const char *const kinds[] = {"sphere", "plane", "polygon", "patch", "cone"};

const char *fxrt_kind_name(uint8_t kind)
{
    return name_at(kinds, COUNT(kinds), kind);
}

fxrt_status fxrt_kind_from_name(const char *name, uint8_t *kind)
{
    return index_of(kinds, COUNT(kinds), name, kind);
}

/* In the order of enum fxrt_scene_part. */
static const char *const scene_parts[] = {"scene", "material", "sphere", "plane", "polygon",
                                          "vertex", "patch", "cone", "light", "camera"};

const char *fxrt_scene_part_name(uint8_t part)
{
    return name_at(scene_parts, COUNT(scene_parts), part);
}

/* In the order of enum fxrt_sampling. */
static const char *const samplings[] = {"center", "corners", "grid", "adaptive"};

const char *fxrt_sampling_name(uint8_t sampling)
{
    return name_at(samplings, COUNT(samplings), sampling);
}

fxrt_status fxrt_sampling_from_name(const char *name, uint8_t *sampling)
{
    return index_of(samplings, COUNT(samplings), name, sampling);
}

/* In the order of enum fxrt_ray_kind. */
static const char *const ray_kinds[] = {"primary", "reflected", "refracted", "shadow"};

const char *fxrt_ray_kind_name(uint8_t kind)
{
    return name_at(ray_kinds, COUNT(ray_kinds), kind);
}

fxrt_status fxrt_ray_kind_from_name(const char *name, uint8_t *kind)
{
    return index_of(ray_kinds, COUNT(ray_kinds), name, kind);
}

/* In the order of enum fxrt_nff_lighting. */
static const char *const lightings[] = {"spd", "notes", "raw"};

const char *fxrt_nff_lighting_name(uint8_t lighting)
{
    return name_at(lightings, COUNT(lightings), lighting);
}

fxrt_status fxrt_nff_lighting_from_name(const char *name, uint8_t *lighting)
{
    return index_of(lightings, COUNT(lightings), name, lighting);
}
