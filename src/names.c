/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* names.c - the names of the library's enums, as the programs spell them on
 * their command lines and in their output, and back: one table per enum, so
 * that no program carries its own.  A value beyond its enum is "unknown"
 * (never a null pointer, so it can always be printed); "unknown" is the name of
 * no value, so it never reads back as one. */
#include <string.h>

#include "fxrt_nff.h"
#include "fxrt_pixels.h"
#include "fxrt_render.h"

/* Each table is one string: the names in the order of their enum's values,
 * each ended by its NUL, and the table by an empty name (the literal's own NUL
 * after the last one's): no pointer per name, and no padding between them. */
static const char *next_name(const char *name)
{
    while (*name++)
        ;
    return name;
}

static const char *name_at(const char *names, uint8_t value)
{
    for (; *names; names = next_name(names))
        if (value-- == 0)
            return names;
    return "unknown";
}

/* FXRT_OK with *value the index of `name` in names; FXRT_ERR_SYNTAX (*value
 * untouched) for a name that is none of them, FXRT_ERR_ARGUMENT for a null
 * pointer. */
#if FXRT_TEXT
static fxrt_status index_of(const char *names, const char *name, uint8_t *value)
{
    uint8_t i;
    if (!name || !value)
        return FXRT_ERR_ARGUMENT;
    for (i = 0; *names; names = next_name(names), i++)
        if (strcmp(name, names) == 0) {
            *value = i;
            return FXRT_OK;
        }
    return FXRT_ERR_SYNTAX;
}
#else
/* FXRT_TEXT 0: no name reads back (fxrt_options.h) */
#define index_of(names, name, value) ((void)(name), (void)(value), FXRT_ERR_FEATURE)
#endif

/* In the order of enum fxrt_camera_kind. */
static const char camera_kinds[] = "pinhole\0ortho\0fisheye\0dome\0panorama\0cylinder\0";

const char *fxrt_camera_kind_name(uint8_t kind)
{
    return name_at(camera_kinds, kind);
}

fxrt_status fxrt_camera_kind_from_name(const char *name, uint8_t *kind)
{
    return index_of(camera_kinds, name, kind);
}

/* In the order of enum fxrt_pixel_format. */
static const char pixel_formats[] = "rgb888\0rgb565le\0rgb565be\0bgr565\0grey\0mono-bayer\0mono-fs\0";

const char *fxrt_pixel_format_name(uint8_t format)
{
    return name_at(pixel_formats, format);
}

fxrt_status fxrt_pixel_format_from_name(const char *name, uint8_t *format)
{
    return index_of(pixel_formats, name, format);
}

/* In the order of enum fxrt_kind. */
static const char kinds[] = "sphere\0plane\0polygon\0patch\0cone\0";

const char *fxrt_kind_name(uint8_t kind)
{
    return name_at(kinds, kind);
}

fxrt_status fxrt_kind_from_name(const char *name, uint8_t *kind)
{
    return index_of(kinds, name, kind);
}

/* In the order of enum fxrt_scene_part. */
static const char scene_parts[] = "scene\0material\0sphere\0plane\0polygon\0vertex\0patch\0cone\0light\0camera\0";

const char *fxrt_scene_part_name(uint8_t part)
{
    return name_at(scene_parts, part);
}

/* In the order of enum fxrt_row_order. */
static const char row_orders[] = "top-down\0progressive\0";

const char *fxrt_row_order_name(uint8_t order)
{
    return name_at(row_orders, order);
}

fxrt_status fxrt_row_order_from_name(const char *name, uint8_t *order)
{
    return index_of(row_orders, name, order);
}

/* In the order of enum fxrt_sampling. */
static const char samplings[] = "center\0corners\0grid\0adaptive\0";

const char *fxrt_sampling_name(uint8_t sampling)
{
    return name_at(samplings, sampling);
}

fxrt_status fxrt_sampling_from_name(const char *name, uint8_t *sampling)
{
    return index_of(samplings, name, sampling);
}

/* In the order of enum fxrt_ray_kind. */
static const char ray_kinds[] = "primary\0reflected\0refracted\0shadow\0";

const char *fxrt_ray_kind_name(uint8_t kind)
{
    return name_at(ray_kinds, kind);
}

fxrt_status fxrt_ray_kind_from_name(const char *name, uint8_t *kind)
{
    return index_of(ray_kinds, name, kind);
}

/* In the order of enum fxrt_nff_lighting. */
static const char lightings[] = "spd\0notes\0raw\0";

const char *fxrt_nff_lighting_name(uint8_t lighting)
{
    return name_at(lightings, lighting);
}

fxrt_status fxrt_nff_lighting_from_name(const char *name, uint8_t *lighting)
{
    return index_of(lightings, name, lighting);
}
