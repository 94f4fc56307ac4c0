/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* nff_internal.h - the NFF reader's state and the functions its files share
 * (private).  nff.c holds the entry points; the bytes go through nff_lexer.c
 * into tokens, a number's characters into fx_decimal.h; nff_number.c converts
 * numbers as their role asks, nff_entities.c and nff_shapes.c check and store
 * the groups of numbers of the entities, nff_directives.c reads the #fxrt
 * directives, nff_scale.c measures the scene for the auto scale, nff_scene.c
 * counts the arrays' room and makes the scene; nff_message.c writes the errors
 * and warnings.
 */
#ifndef FXRT_NFF_INTERNAL_H
#define FXRT_NFF_INTERNAL_H

#include "fxrt_nff.h"

#include "fxrt_intersect.h"
#include "fxrt_camera.h" /* FXRT_MAX_IMAGE_SIZE */
#include "fxrt_trace.h"  /* FXRT_SURFACE_OFFSET */
#include "fx_decimal.h"
#include "fx_internal.h"

#define KEEP 24          /* characters of a token kept for messages */
#define MAX_VALUES 9

/* magnitudes in units of 2^-16 */
/* FXRT_COORD_LIMIT: no coordinate may reach it (16384 in every number type) */
#define LIMIT ((uint64_t)(FXRT_COORD_LIMIT / FX_ONE) << 16)
/* A focus distance beyond LIMIT at the scale is read as this: the largest
 * whole number below it, the same in every number type. */
#define FOCUS_LARGEST ((int32_t)(FXRT_COORD_LIMIT / FX_ONE) - 1)
#define SMALL ((uint64_t)FXRT_NFF_SMALL_ULPS)
#define MAGNITUDE_LIMIT FX__DECIMAL_MAGNITUDE_LIMIT /* larger than anything that can be scaled */
#define BIG_SHINE ((uint64_t)32767 << 16)

enum keyword { K_NONE, K_V, K_FROM, K_AT, K_UP, K_ANGLE, K_HITHER, K_RESOLUTION,
               K_B, K_L, K_F, K_C, K_S, K_P, K_PP, K_COUNT };

/* the groups of numbers an entity reads */
enum group { G_NONE, G_FROM, G_AT, G_UP, G_ANGLE, G_HITHER, G_RESOLUTION, G_BACKGROUND, G_LIGHT,
             G_LIGHT_COLOR, G_FILL, G_CONE, G_SPHERE, G_COUNT, G_VERTEX, G_PATCH_VERTEX };

/* how a number is converted */
enum role { R_COORD, R_RADIUS, R_DISTANCE, R_FOCUS, R_PLAIN, R_SHINE, R_DIRECTION, R_WHOLE };

/* whether p or pp can be read: a build without both refuses them at their
 * keyword and leaves out their code and words */
#define NFF_POLYGONS (FXRT_POLYGONS || FXRT_PATCHES)
/* whether the lexer's state can be in a directive (FXRT_NFF_DIRECTIVES 0:
 * the '#' of every one is refused) */
#define IN_DIRECTIVE(r) (FXRT_NFF_DIRECTIVES && (r)->dir.in_directive)

enum array { A_MATERIALS, A_SPHERES, A_POLYGONS, A_VERTICES, A_PATCHES, A_CONES, A_LIGHTS };

/* NFF's camera is a pin-hole (with `v` or without): a build without the kind
 * (FXRT_CAMERA_MASK) refuses every file, at `v` or at the end */
#define NFF_NO_PINHOLE "pin-hole cameras, NFF's, are left out of this build (FXRT_CAMERA_MASK)"

/* #fxrt directives (fxrt_nff.h); light takes a shape word, sphere or rect */
enum directive { D_NONE, D_GLOSS, D_ABBE, D_LIGHT, D_LENS, D_COUNT };
#define DIRECTIVE_WORD "#fxrt"
#define DIRECTIVE_LENGTH 5 /* of DIRECTIVE_WORD */

/* What a directive left for the next f, the next l, or (lens) the camera. */
typedef struct pending {
    uint8_t set;           /* read and not used yet (lens: read) */
    uint32_t line, column; /* of its word, for the errors about it */
} pending;

/* One number of the group being read. */
typedef struct slot {
    int64_t q;     /* the exact integer: Q(16 + scale) coordinates, Q16 plain values,
                    * Q30 directions, whole numbers; the first pass: Q16 magnitudes */
    fx_real value; /* the number in the number type (second pass) */
    uint32_t line, column;
    uint8_t nonzero; /* the text's value is not 0 */
    uint8_t rounded; /* a coordinate of the second pass: q is not the text's value exactly */
} slot;

/* The bytes so far: where the next one is, the token being read, and the
 * comment that may be a directive. */
typedef struct lexer {
    uint32_t line, column; /* of the next byte */
    uint32_t token_line, token_column;
    uint8_t mark; /* the bytes of a byte-order mark at the start so far, or MARK_DONE (3) */
    uint8_t in_token, in_comment, token_is_number, text_length, text_cut;
    uint8_t line_blank;  /* only blanks so far on this line: a '#' here may start a directive */
    uint8_t hash_match;  /* in a comment: the characters of DIRECTIVE_WORD it starts with; 0: none */
    uint32_t hash_line, hash_column; /* of the comment's '#' */
    char text[KEEP + 1];
    fx__decimal number; /* the token's, when it is a number */
} lexer;

/* The #fxrt directives: the one being read, and what they left for the next
 * f, the next l, or (lens) the camera. */
typedef struct directives {
    /* what directives left */
    int64_t light_q[6];  /* the q of the radius ([0]) or of u and v: how far the light reaches */
    int64_t lens_q;      /* of the lens radius */
    pending gloss, abbe, light, lens;
    fx_real gloss_value, abbe_value;
    fx_real light_radius;
    fx_vec3 light_u, light_v;
    uint32_t light_line, light_column; /* of its first length */
    uint32_t lens_line, lens_column;
    uint8_t light_shape, light_samples;
    /* the one being read (the rest of its line) */
    uint8_t in_directive, directive, directive_shape, directive_have;
    uint32_t directive_line, directive_column; /* of its word */
} directives;

/* The fields the code reads most come first: Thumb-1 loads and stores reach
 * a byte field within 32 bytes of the start, a word within 128, without an
 * extra instruction to form the address. */
typedef struct reader {
    uint8_t measuring; /* the first pass: structure and magnitudes only */
    uint8_t failed;
    /* the entity being read */
    uint8_t entity, group, have, can_end, last_keyword, view_parts;
    uint8_t store_polygon, has_a, spans;
    uint8_t polygon_rounded, view_rounded; /* a vertex, or from or at, was rounded */
    uint8_t overflow;  /* 1 + the first array that overflowed, or 0 */
    uint8_t has_material, light_stored, has_view;
    uint16_t material;
    const fxrt_nff_options *options;
    const fxrt_nff_arrays *arrays;
    int32_t scale;     /* of the second pass */
    uint32_t entity_line, entity_column;
    uint32_t part_line, part_column; /* of the view's part being read (from, at, ...) */
    uint32_t message_length;
    lexer lex;      /* the bytes and the token */
    slot values[MAX_VALUES];
    uint32_t vertex_total, vertex_index, polygon_first;

    directives dir; /* the #fxrt directives */

    int32_t low[3], high[3];          /* the box around the polygon's vertices (q, below LIMIT) */
    fx_vec3 v0, va, vprev, n0, nprev; /* for the collinearity test and the pp fan */
    uint32_t fan_dropped;             /* triangles of the pp left out: no area */

    /* what was read */
    fxrt_nff_counts needed;
    uint32_t polygons_stored, patches_stored, dropped;
    uint32_t overflow_line, overflow_column;
    uint64_t extent;   /* largest position magnitude seen (first pass), Q16 */
    uint32_t extent_line, extent_column;
    uint64_t reach;    /* largest reach of an area light or the lens (first pass), Q16 */
    uint32_t reach_line, reach_column;
    uint32_t warning_count;
    fxrt_nff_warning warnings[FXRT_NFF_WARNINGS];
    int64_t from_q[3], at_q[3];
    fxrt_camera camera;
    fx_vec3 background;
    uint32_t width, height;
    uint32_t scale_line, scale_column; /* of the token that set the auto scale; 0: none did */
    fxrt_nff_error error;
} reader;

typedef struct input {
    const fxrt_nff_source *source; /* or, when NULL, the text */
    const char *text;
    size_t length;
} input;

/* Small helpers of every file, inline: they run for every number. */
/* the vector of three slots' values */
FX_INLINE fx_vec3 fxrt__nff_slot_vec(const reader *r, uint32_t first)
{
    return fx_vec3_make(r->values[first].value, r->values[first + 1].value, r->values[first + 2].value);
}

/* |q| */
FX_INLINE uint64_t fxrt__nff_magnitude(int64_t q)
{
    return q < 0 ? (uint64_t)-q : (uint64_t)q;
}

/* a sum of magnitudes, at most MAGNITUDE_LIMIT */
FX_INLINE uint64_t fxrt__nff_add_magnitudes(uint64_t a, uint64_t b)
{
    return a + b >= MAGNITUDE_LIMIT ? MAGNITUDE_LIMIT : a + b;
}

/* A failure's status and problem in one byte, one argument fewer at every
 * call: the status's negation (1 to 15) in the high four bits, the problem
 * (0 to 15) in the low four. */
#define FAILURE(status, problem) ((unsigned)-(int)(status) << 4 | (unsigned)(problem))
#define F_RANGE FAILURE(FXRT_ERR_RANGE, FXRT_NFF_PROBLEM_NONE)
#define F_FEATURE FAILURE(FXRT_ERR_FEATURE, FXRT_NFF_PROBLEM_NONE)
#define F_DEGENERATE FAILURE(FXRT_ERR_SCENE, FXRT_NFF_PROBLEM_DEGENERATE)
#define F_MISSING FAILURE(FXRT_ERR_SYNTAX, FXRT_NFF_PROBLEM_MISSING_NUMBERS)
#define F_UNKNOWN FAILURE(FXRT_ERR_SYNTAX, FXRT_NFF_PROBLEM_UNKNOWN_KEYWORD)
#define F_EXTRA FAILURE(FXRT_ERR_SYNTAX, FXRT_NFF_PROBLEM_EXTRA_NUMBERS)
#define F_END FAILURE(FXRT_ERR_SYNTAX, FXRT_NFF_PROBLEM_END_OF_FILE)

/* nff_message.c: errors and warnings */
void fxrt__nff_fail_at(reader *r, unsigned failure, uint32_t line, uint32_t column);
void fxrt__nff_say_char(reader *r, char c);
void fxrt__nff_say(reader *r, const char *text);
void fxrt__nff_say_u64(reader *r, uint64_t v);
void fxrt__nff_say_numbers_read(reader *r, uint64_t have, uint64_t all);
void fxrt__nff_say_int(reader *r, int32_t v);
void fxrt__nff_say_position(reader *r, uint32_t line, uint32_t column);
void fxrt__nff_say_scale(reader *r);
void fxrt__nff_say_token(reader *r);
void fxrt__nff_slot_error(reader *r, unsigned failure, uint32_t index, const char *text);
void fxrt__nff_entity_error(reader *r, unsigned failure, const char *text);
void fxrt__nff_token_error(reader *r, unsigned failure, const char *text);
void fxrt__nff_out_of_range(reader *r, const char *why);
void fxrt__nff_warn(reader *r, uint16_t code, uint16_t kind, uint32_t value);

/* nff_entities.c */
void fxrt__nff_say_keyword(reader *r, uint8_t keyword);
void fxrt__nff_say_progress(reader *r);
uint8_t fxrt__nff_group_keyword(const reader *r);
void fxrt__nff_short_numbers(reader *r, int directive, uint32_t line, uint32_t column);
void fxrt__nff_end_entity(reader *r);
void fxrt__nff_on_word(reader *r);
void fxrt__nff_on_number(reader *r);

/* nff_scene.c */
int fxrt__nff_room(reader *r, int which, uint32_t add);
void fxrt__nff_default_camera(fxrt_camera *c);
int fxrt__nff_view_sets_up(const fxrt_camera *c);
int fxrt__nff_angle_resolves(fx_real fov);
void fxrt__nff_default_material(fxrt_material *m, const fxrt_nff_options *options);
uint16_t fxrt__nff_object_material(reader *r);
void fxrt__nff_check_capacity(reader *r);
void fxrt__nff_check_geometry(reader *r);
void fxrt__nff_empty_scene(fxrt_scene *scene, const fxrt_nff_arrays *arrays);
void fxrt__nff_build_scene(reader *r, fxrt_scene *scene);

/* nff_number.c */
void fxrt__nff_convert(reader *r, slot *s, uint8_t role);
int fxrt__nff_direction(const reader *r, uint32_t first, fx_vec3 *out);

/* nff_scale.c */
void fxrt__nff_extent_of(reader *r, uint32_t first, int radius);
void fxrt__nff_extent_one(reader *r, uint32_t index);
void fxrt__nff_reach_value(reader *r, uint64_t m, uint32_t line, uint32_t column);
void fxrt__nff_auto_scale(reader *r, int32_t *scale, uint32_t *line, uint32_t *column);

/* nff_shapes.c */
void fxrt__nff_sphere_done(reader *r);
void fxrt__nff_cone_done(reader *r);
void fxrt__nff_count_done(reader *r);
void fxrt__nff_vertex_done(reader *r);
void fxrt__nff_polygon_done(reader *r);

/* nff_directives.c */
void fxrt__nff_begin_directive(reader *r);
void fxrt__nff_directive_word(reader *r);
void fxrt__nff_directive_number(reader *r);
void fxrt__nff_end_directive(reader *r);
void fxrt__nff_end_directives(reader *r);

/* nff_lexer.c */
void fxrt__nff_run(reader *r, const input *in);

#endif /* FXRT_NFF_INTERNAL_H */
