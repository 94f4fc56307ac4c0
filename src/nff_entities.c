/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* nff_entities.c - keywords into entities: the groups of numbers each
 * reads, the view, lights, materials and the background. */
#include "nff_internal.h"

/* the keywords' names one after another, each ended by its NUL, in the order
 * of enum keyword (K_NONE: ""): one table of bytes, not one of pointers */
static const char keyword_names[] = "\0v\0from\0at\0up\0angle\0hither\0resolution\0b\0l\0f\0c\0s\0p\0pp";

/* the name of keyword k of enum keyword */
static const char *keyword_name(uint8_t k)
{
    const char *name = keyword_names;
    for (; k > 0; k--)
        while (*name++)
            ;
    return name;
}

static const uint8_t group_size[] = {0, 3, 3, 3, 1, 1, 2, 3, 3, 3, 8, 8, 4, 1, 3, 6};
FXRT__STATIC_ASSERT(sizeof group_size == G_PATCH_VERTEX + 1, a_size_for_every_group);

/* the group each keyword starts (v: none, its parts start theirs) */
static const uint8_t keyword_group[K_COUNT] = {G_NONE, G_NONE, G_FROM, G_AT, G_UP, G_ANGLE, G_HITHER,
                                               G_RESOLUTION, G_BACKGROUND, G_LIGHT, G_FILL, G_CONE,
                                               G_SPHERE, G_COUNT, G_COUNT};

void fxrt__nff_say_keyword(reader *r, uint8_t keyword)
{
    fxrt__nff_say_char(r, '\'');
    fxrt__nff_say(r, keyword_name(keyword < K_COUNT ? keyword : 0));
    fxrt__nff_say_char(r, '\'');
}

/* Every slot of [first, first + count) at least 0. */
static int not_negative(reader *r, uint32_t first, uint32_t count, const char *what)
{
    uint32_t i;
    for (i = first; i < first + count; i++)
        if (r->values[i].q < 0) {
            fxrt__nff_slot_error(r, F_RANGE, i, what);
            fxrt__nff_say(r, " must not be negative");
            return 0;
        }
    return 1;
}

static void view_part_done(reader *r)
{
    uint32_t i;
    switch (r->group) {
    case G_FROM:
    case G_AT:
        fxrt__nff_extent_of(r, 0, -1);
        for (i = 0; i < 3; i++) {
            (r->group == G_FROM ? r->from_q : r->at_q)[i] = r->values[i].q;
            r->view_rounded = (uint8_t)(r->view_rounded | r->values[i].rounded);
        }
        if (r->group == G_FROM)
            r->camera.from = fxrt__nff_slot_vec(r, 0);
        else
            r->camera.at = fxrt__nff_slot_vec(r, 0);
        return;
    case G_UP:
        if (!r->measuring && !fxrt__nff_direction(r, 0, &r->camera.up)) {
            fxrt__nff_slot_error(r, F_DEGENERATE, 0, "the up vector is zero");
        }
        return;
    case G_ANGLE:
        if (!r->measuring && (r->values[0].q <= 0 || r->values[0].q >= (int64_t)180 << 16)) {
            fxrt__nff_slot_error(r, F_RANGE, 0, "the angle must be above 0 and below 180 degrees");
        } else if (!r->measuring && !fxrt__nff_angle_resolves(r->values[0].value)) {
            fxrt__nff_slot_error(r, F_RANGE, 0, "the angle is too narrow for any view (its tangent rounds to 0)");
        }
        r->camera.fov = r->values[0].value;
        return;
    case G_HITHER:
        fxrt__nff_extent_one(r, 0);
        if (!not_negative(r, 0, 1, "hither"))
            return;
        r->camera.hither = r->values[0].value;
        return;
    default: /* G_RESOLUTION */
        for (i = 0; i < 2; i++)
            if (r->values[i].q < 1 || r->values[i].q > (int64_t)FXRT_MAX_IMAGE_SIZE) {
                fxrt__nff_slot_error(r, F_RANGE, i, "the resolution must be from 1 to ");
                fxrt__nff_say_u64(r, FXRT_MAX_IMAGE_SIZE);
                fxrt__nff_say(r, " pixels");
                return;
            }
        r->width = (uint32_t)r->values[0].q;
        r->height = (uint32_t)r->values[1].q;
        return;
    }
}

static const uint8_t view_required[] = {K_FROM, K_AT, K_UP, K_ANGLE};

static void view_done(reader *r)
{
    uint32_t i;
    for (i = 0; i < sizeof view_required; i++)
        if (!(r->view_parts & (1u << view_required[i]))) {
            fxrt__nff_entity_error(r, F_MISSING, "'v' has no ");
            fxrt__nff_say_keyword(r, view_required[i]);
            fxrt__nff_say(r, " line");
            return;
        }
    if (!(r->view_parts & (1u << K_HITHER)))
        r->camera.hither = 0;
    r->has_view = 1;
    if (r->measuring)
        return;
    if (r->from_q[0] == r->at_q[0] && r->from_q[1] == r->at_q[1] && r->from_q[2] == r->at_q[2]) {
        fxrt__nff_entity_error(r, F_DEGENERATE, "'from' and 'at' are the same point");
        if (r->view_rounded) /* the scale made them one, or they are one in the file too */
            fxrt__nff_say_scale(r);
        return;
    }
    /* from and at differ and the angle resolves: only an up along the view
     * direction ((at - from) x up = 0) is left for the setup to refuse */
    if (!fxrt__nff_view_sets_up(&r->camera)) {
        fxrt__nff_entity_error(r, F_DEGENERATE, "'up' is parallel to the view direction");
        if (r->view_rounded)
            fxrt__nff_say_scale(r);
    }
}

/* How far an area light of the pending #fxrt light reaches from its position
 * along an axis: the radius of a sphere, |u| + |v| of a rectangle (the bound
 * fxrt_scene_check takes, a margin over the corners at +-u/2 +-v/2). */
static uint64_t light_reach(const reader *r, int axis)
{
    if (r->dir.light_shape == FXRT_LIGHT_SPHERE)
        return fxrt__nff_magnitude(r->dir.light_q[0]);
    return fxrt__nff_add_magnitudes(fxrt__nff_magnitude(r->dir.light_q[axis]),
                                    fxrt__nff_magnitude(r->dir.light_q[3 + axis]));
}

static void light_done(reader *r)
{
    uint64_t reach = 0;
    /* (a build without the directives or area lights has no #fxrt light to wait) */
    int axis, area = FXRT_NFF_DIRECTIVES && FXRT_AREA_LIGHTS && r->dir.light.set;
    /* the light's point is a position; all an area light reaches must be in
     * range too, like a sphere's, and it is the directive's length that makes
     * it reach further */
    fxrt__nff_extent_of(r, 0, -1);
    for (axis = 0; axis < 3; axis++) {
        uint64_t m = fxrt__nff_add_magnitudes(fxrt__nff_magnitude(r->values[axis].q),
                                              area ? light_reach(r, axis) : 0);
        reach = m > reach ? m : reach;
    }
    if (FXRT_NFF_DIRECTIVES && area) /* (FXRT_NFF_DIRECTIVES 0: no call, no function) */
        fxrt__nff_reach_value(r, reach, r->dir.light_line, r->dir.light_column);
    r->dir.light.set = 0; /* the directive was for this l */
    if (!r->measuring && reach >= LIMIT) { /* only with a scale given: the auto one fits it */
        fxrt__nff_entity_error(r, F_RANGE, "the area light reaches ");
        fxrt__nff_say_u64(r, LIMIT >> 16);
        fxrt__nff_say(r, " or more");
        fxrt__nff_say_scale(r); /* a scale given: no token set it */
        return;
    }
    r->light_stored = (uint8_t)fxrt__nff_room(r, A_LIGHTS, 1);
    if (r->light_stored) {
        fxrt_light *l = &r->arrays->lights[r->needed.lights - 1];
        l->position = fxrt__nff_slot_vec(r, 0);
        l->color = fx_vec3_make(FX_ONE, FX_ONE, FX_ONE);
        l->sphere = 0; /* (looked at for FXRT_LIGHT_ON_SPHERE only) */
        l->edge_u = l->edge_v = fx_vec3_make(0, 0, 0);
        l->radius = 0;
        l->shape = FXRT_LIGHT_POINT;
        l->samples = 1;
        if (area) {
            l->shape = r->dir.light_shape;
            l->samples = r->dir.light_samples;
            if (l->shape == FXRT_LIGHT_SPHERE) {
                l->radius = r->dir.light_radius;
            } else {
                l->edge_u = r->dir.light_u;
                l->edge_v = r->dir.light_v;
            }
        }
    }
}

static void light_color_done(reader *r)
{
    uint32_t i;
    if (r->measuring || !not_negative(r, 0, 3, "a light colour"))
        return;
    for (i = 0; i < 3; i++)
        if ((uint64_t)r->values[i].q >= LIMIT) { /* fxrt_scene_check's bound */
            fxrt__nff_slot_error(r, F_RANGE, i, "a light colour must be below ");
            fxrt__nff_say_u64(r, LIMIT >> 16);
            return;
        }
    if (r->light_stored)
        r->arrays->lights[r->needed.lights - 1].color = fxrt__nff_slot_vec(r, 0);
}

static void fill_done(reader *r)
{
    static const char *const names[8] = {"red", "green", "blue", "Kd", "Ks", "Shine", "T", "ior"};
    int stored, glossy = FXRT_NFF_DIRECTIVES && FXRT_GLOSS && r->dir.gloss.set;
    int dispersive = FXRT_NFF_DIRECTIVES && FXRT_DISPERSION && r->dir.abbe.set;
    uint32_t i;
    r->dir.gloss.set = r->dir.abbe.set = 0; /* the directives were for this f */
    stored = fxrt__nff_room(r, A_MATERIALS, 1);
    if (r->needed.materials > 65535) {
        fxrt__nff_entity_error(r, F_RANGE, "more than 65535 materials (f): the index has 16 bits");
        return;
    }
    r->material = (uint16_t)(r->needed.materials - 1);
    r->has_material = 1;
    if (r->measuring)
        return;
    for (i = 0; i < 7; i++)
        if (!not_negative(r, i, 1, names[i]))
            return;
    if (r->values[6].q > 0 && r->values[7].q <= 0) {
        fxrt__nff_slot_error(r, F_RANGE, 7, "ior must be above 0 for a transmitting surface");
        return;
    }
    if (stored) {
        fxrt_material *m = &r->arrays->materials[r->material];
        fxrt__nff_default_material(m, r->options);
        m->color = fxrt__nff_slot_vec(r, 0);
        m->diffuse = r->values[3].value;
        m->specular = r->values[4].value; /* Ks: the Phong highlight ... */
        m->reflect = r->values[4].value;  /* ... and the mirror ray */
        m->shine = r->values[5].value;
        m->transmit = r->values[6].value;
        m->ior = r->values[6].q > 0 ? r->values[7].value : FX_ONE;
        if (r->options->lighting == FXRT_NFF_LIGHTING_SPD) /* 1 - Kd - Ks - T, from 0 */
            m->ambient = fx_max(0, fx_sub(fx_sub(fx_sub(FX_ONE, m->diffuse), m->specular), m->transmit));
        if (glossy)
            m->gloss = r->dir.gloss_value;
        if (dispersive)
            m->abbe = r->dir.abbe_value;
    }
}

static void background_done(reader *r)
{
    if (!r->measuring && not_negative(r, 0, 3, "the background colour"))
        r->background = fxrt__nff_slot_vec(r, 0);
}

/* A group of numbers is complete. */
static void group_done(reader *r)
{
    switch (r->group) {
    case G_FROM:
    case G_AT:
    case G_UP:
    case G_ANGLE:
    case G_HITHER:
    case G_RESOLUTION:
        view_part_done(r);
        r->last_keyword = (uint8_t)(K_FROM + (r->group - G_FROM));
        r->group = G_NONE; /* the next part, or the end of the view */
        return;
    case G_LIGHT:
        light_done(r);
        r->can_end = 1; /* a colour may follow */
        return;
#if NFF_POLYGONS /* (without them p and pp are refused at their keyword) */
    case G_COUNT:
        fxrt__nff_count_done(r);
        return;
    case G_VERTEX:
    case G_PATCH_VERTEX:
        fxrt__nff_vertex_done(r);
        if (r->vertex_index < r->vertex_total)
            return;
        fxrt__nff_polygon_done(r);
        break;
#endif
    case G_LIGHT_COLOR: light_color_done(r); break;
    case G_FILL: fill_done(r); break;
#if FXRT_CONES
    case G_CONE: fxrt__nff_cone_done(r); break;
#endif
    case G_SPHERE: fxrt__nff_sphere_done(r); break;
    default: background_done(r); break;
    }
    r->last_keyword = r->entity;
    r->entity = K_NONE;
    r->group = G_NONE;
}

/* What the current group still lacks, for the messages. */
void fxrt__nff_say_progress(reader *r)
{
    if (NFF_POLYGONS && r->group == G_COUNT) {
        fxrt__nff_say(r, " before its vertex count");
    } else if (NFF_POLYGONS && (r->group == G_VERTEX || r->group == G_PATCH_VERTEX)) {
        fxrt__nff_say(r, " in vertex ");
        fxrt__nff_say_u64(r, r->vertex_index + 1u);
        fxrt__nff_say(r, " of ");
        fxrt__nff_say_u64(r, r->vertex_total);
    } else if (r->group == G_LIGHT_COLOR) { /* l: its position, then its colour */
        fxrt__nff_say_numbers_read(r, (uint64_t)(group_size[G_LIGHT] + r->have),
                                   (uint64_t)(group_size[G_LIGHT] + group_size[G_LIGHT_COLOR]));
    } else {
        fxrt__nff_say_numbers_read(r, r->have, group_size[r->group]);
    }
}

uint8_t fxrt__nff_group_keyword(const reader *r)
{
    return r->group >= G_FROM && r->group <= G_RESOLUTION ? (uint8_t)(K_FROM + (r->group - G_FROM))
                                                          : r->entity;
}

/* The current group's numbers end short: `found` (the current word, or the
 * directive word) came at line:column instead.  The error is where the group
 * starts: a polygon's vertex at its first number, a view's part at its word,
 * any other group at its entity's keyword. */
void fxrt__nff_short_numbers(reader *r, int directive, uint32_t line, uint32_t column)
{
    uint8_t keyword = fxrt__nff_group_keyword(r);
    uint32_t at_line = r->entity_line, at_column = r->entity_column;
    if (NFF_POLYGONS && (r->group == G_VERTEX || r->group == G_PATCH_VERTEX) && r->have > 0) {
        at_line = r->values[0].line;
        at_column = r->values[0].column;
    } else if (r->entity == K_V) {
        at_line = r->part_line;
        at_column = r->part_column;
    }
    fxrt__nff_fail_at(r, F_MISSING, at_line, at_column);
    fxrt__nff_say_keyword(r, keyword);
    fxrt__nff_say(r, " lacks numbers: found ");
    if (directive)
        fxrt__nff_say(r, "'" DIRECTIVE_WORD "'");
    else
        fxrt__nff_say_token(r);
    fxrt__nff_say(r, " at ");
    fxrt__nff_say_position(r, line, column);
    fxrt__nff_say_progress(r);
}

void fxrt__nff_end_entity(reader *r)
{
    if (r->entity == K_V)
        view_done(r);
    if (r->entity == K_L)
        r->last_keyword = K_L;
    r->entity = K_NONE;
    r->group = G_NONE;
    r->can_end = 0;
}

/* A primitive of a kind this build leaves out (fxrt_options.h) is refused at
 * its keyword, with FXRT_ERR_FEATURE and the switch named: never dropped.
 * "KINDS are left out of this build (FXRT_SWITCH 0)", the kind and the
 * switch's name one after the other in a string, the rest of the words once. */
static int keyword_left_out(reader *r, uint8_t k)
{
    const char *what = !FXRT_SPHERES && k == K_S     ? "spheres\0SPHERES"
                       : !FXRT_CONES && k == K_C     ? "cones\0CONES"
                       : !FXRT_POLYGONS && k == K_P  ? "polygons\0POLYGONS"
                       : !FXRT_PATCHES && k == K_PP ? "patches\0PATCHES"
                                                     : NULL;
    if (!FXRT_HAS_CAMERA(FXRT_CAMERA_PINHOLE) && k == K_V) {
        fxrt__nff_token_error(r, F_FEATURE, NFF_NO_PINHOLE);
        return 1;
    }
    if (!what)
        return 0;
    fxrt__nff_token_error(r, F_FEATURE, what);
    fxrt__nff_say(r, " are left out of this build (FXRT_");
    while (*what++) /* to the switch's name */
        ;
    fxrt__nff_say(r, what);
    fxrt__nff_say(r, " 0)");
    return 1;
}

static void begin_entity(reader *r, uint8_t k)
{
    r->entity_line = r->lex.token_line;
    r->entity_column = r->lex.token_column;
    r->have = 0;
    r->can_end = 0;
    if (keyword_left_out(r, k))
        return;
    if (k == K_NONE) {
        fxrt__nff_token_error(r, F_UNKNOWN, "unknown keyword ");
        fxrt__nff_say_token(r);
        return;
    }
    if (k >= K_FROM && k <= K_RESOLUTION) {
        fxrt__nff_token_error(r, F_UNKNOWN, "");
        fxrt__nff_say_token(r);
        fxrt__nff_say(r, " outside a view: it belongs after 'v'");
        return;
    }
    r->group = keyword_group[k];
    r->view_parts = 0;
    r->view_rounded = 0;
    r->entity = k;
}

static uint8_t keyword_of(const char *text, uint32_t length)
{
    uint8_t k;
    const char *name = keyword_names + 1;
    for (k = 1; k < K_COUNT; k++) {
        uint32_t i = 0;
        while (i < length && name[i] && name[i] == text[i])
            i++;
        if (i == length && name[i] == 0)
            return k;
        while (*name++) /* to the next name */
            ;
    }
    return K_NONE;
}

void fxrt__nff_on_word(reader *r)
{
    uint8_t k = r->lex.text_cut ? (uint8_t)K_NONE : keyword_of(r->lex.text, r->lex.text_length);
    if (r->entity != K_NONE) {
        if (r->entity == K_V && r->group == G_NONE && k >= K_FROM && k <= K_RESOLUTION) {
            r->group = (uint8_t)(G_FROM + (k - K_FROM));
            r->have = 0;
            r->part_line = r->lex.token_line;
            r->part_column = r->lex.token_column;
            r->view_parts = (uint8_t)(r->view_parts | (1u << k));
            return;
        }
        if (r->group != G_NONE && !r->can_end) {
            fxrt__nff_short_numbers(r, 0, r->lex.token_line, r->lex.token_column);
            return;
        }
        fxrt__nff_end_entity(r);
        if (r->failed)
            return;
    }
    begin_entity(r, k);
}

/* How number `index` of a group is converted. */
static uint8_t role_of(uint8_t group, uint32_t index)
{
    switch (group) {
    case G_UP: return R_DIRECTION;
    case G_ANGLE:
    case G_BACKGROUND:
    case G_LIGHT_COLOR: return R_PLAIN;
    case G_HITHER: return R_DISTANCE;
    case G_RESOLUTION:
    case G_COUNT: return R_WHOLE;
    case G_FILL: return index == 5 ? R_SHINE : R_PLAIN;
#if FXRT_CONES
    case G_CONE: return index == 3 || index == 7 ? R_RADIUS : R_COORD;
#endif
    case G_SPHERE: return index == 3 ? R_RADIUS : R_COORD;
#if FXRT_PATCHES
    case G_PATCH_VERTEX: return index >= 3 ? R_DIRECTION : R_COORD;
#endif
    default: return R_COORD; /* from, at, light, vertex (and what a build leaves out) */
    }
}

void fxrt__nff_on_number(reader *r)
{
    slot *s;
    if (r->entity == K_NONE || (r->entity == K_V && r->group == G_NONE)) {
        uint8_t last = r->last_keyword;
        fxrt__nff_token_error(r, F_EXTRA, "number ");
        fxrt__nff_say_token(r);
        fxrt__nff_say(r, " where a keyword belongs");
        if (NFF_POLYGONS && (last == K_P || last == K_PP)) {
            fxrt__nff_say(r, " (after the vertices of ");
            fxrt__nff_say_keyword(r, last);
            fxrt__nff_say_char(r, ')');
        } else if (last != K_NONE) {
            fxrt__nff_say(r, " (");
            fxrt__nff_say_keyword(r, last);
            fxrt__nff_say(r, " takes ");
            if (last == K_L)
                fxrt__nff_say(r, "3 or 6");
            else
                fxrt__nff_say_u64(r, group_size[keyword_group[last]]);
            fxrt__nff_say_char(r, ')');
        }
        return;
    }
    if (r->can_end) { /* l: the colour follows its position */
        r->group = G_LIGHT_COLOR;
        r->have = 0;
        r->can_end = 0;
    }
    /* have < group_size[group] <= 8 < MAX_VALUES: every group a number reaches
     * here has a size of at least 1 (begin_entity gives every entity but v one,
     * and v's numbers need one of its parts), and group_done is called, and
     * have reset, when have reaches it */
    s = &r->values[r->have];
    s->line = r->lex.token_line;
    s->column = r->lex.token_column;
    fxrt__nff_convert(r, s, role_of(r->group, r->have));
    if (r->failed)
        return;
    if (++r->have == group_size[r->group]) {
        r->have = 0;
        group_done(r);
    }
}
