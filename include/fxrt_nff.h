/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* fxrt_nff.h - reading NFF scenes (Eric Haines' Neutral File Format, the format
 * of the Standard Procedural Databases) into a scene of the caller's arrays.
 *
 * The reader allocates nothing, keeps no state between calls and needs no
 * floating point in the fixed build.  It reads from a memory buffer or from a
 * byte source that hands it FXRT_NFF_CHUNK bytes at a time (flash, a serial
 * line, a file), and understands every NFF keyword: v (from, at, up, angle,
 * hither, resolution), b, l (with an optional colour), f, c (on one line or
 * three: it reads tokens), s, p, pp and # comments.  A light's colour is below
 * 16384 in each component: fxrt_scene_check's bound of a light's colour in the
 * fixed build (FXRT_COORD_LIMIT), which the reader checks in every build.
 *
 * Directives.  fxrt's distribution effects are written in comments, so that
 * other NFF readers skip them: a line whose first word is #fxrt (the '#' the
 * first thing on the line but blanks, then a blank) is a directive; any other
 * # comment, also "# fxrt" or "#fxrtx", is a comment.
 *     #fxrt gloss G          the next f: gloss G (>= 0; 0 a perfect mirror)
 *     #fxrt abbe V           the next f: Abbe number V (0 none, or >= 4)
 *     #fxrt light sphere R N the next l: a sphere of radius R, N x N shadow rays
 *     #fxrt light rect UX UY UZ VX VY VZ N
 *                            the next l: the rectangle position +- U/2 +- V/2,
 *                            N x N shadow rays (N from 1 to 16)
 *     #fxrt lens R [F]       the camera: a thin lens of radius R focused at the
 *                            distance F (left out or 0: from `from` to `at`);
 *                            anywhere in the file
 * gloss and abbe (both may precede one f) and light apply to the next f or l
 * only, whatever comes between; lengths (R, U, V, F) are scaled as coordinates
 * are (see Scale for how far they count for it).  An area light is a light
 * like any other for the lighting convention (its colour is weighted alike),
 * its N x N rays sharing it.  A # after the numbers starts a comment.  Errors:
 * a directive amid an entity's numbers, a second one of a kind before its f or
 * l (or a second lens), one without its f or l at the end of the text, and
 * bad, missing or extra words and numbers.  A build that leaves a directive's
 * part out (FXRT_DISPERSION, FXRT_GLOSS, FXRT_LENS, FXRT_AREA_LIGHTS 0) refuses
 * it at its word, one without directives (FXRT_NFF_DIRECTIVES 0) every
 * directive at its '#', with FXRT_ERR_FEATURE.
 *
 * Scale.  Q16.16 has a range of about +-32767 and a resolution of 2^-16, so the
 * reader scales every coordinate of the file by one power of two, 2^scale_log2,
 * chosen so that the largest position lands in (512, 1024] (well within
 * FXRT_COORD_LIMIT, the range the intersection routines need, and where the
 * float build still resolves FXRT_SURFACE_OFFSET): small scenes gain precision,
 * large ones become representable.  The positions are those of the geometry
 * (a sphere's centre plus its radius, a cone's ends plus theirs, the vertices),
 * of the view (from, at, and hither) and of the lights.  The lengths of
 * directives are no positions of geometry, and they count only as far as they
 * must: an area light (its position plus R, or plus |U| + |V| on each axis,
 * the bound fxrt_scene_check takes) and the lens (from plus R) must lie within
 * 8192 at the scale (half FXRT_COORD_LIMIT: a margin for the rounding of their
 * terms): one that reaches up to 8 times the largest position leaves the scale
 * alone, one that reaches further lowers it only as far as it must to fit.
 * The focus distance F never counts: it only aims the lens rays, so one beyond
 * the range is read as 16383, the largest whole number below FXRT_COORD_LIMIT
 * (at a scale given, too).
 * info->scale_line and scale_column name the token that set the scale (the
 * largest position, or the light's or lens's first length); the errors the
 * scale causes (a radius that rounds to 0, a view whose from and at become one
 * point, a polygon without area) and the warnings below name it as well.
 * Lighting is unchanged by the scale (directions and weights do not scale;
 * there is no distance falloff).  Choosing the scale takes a first pass over
 * the text, so a byte source then needs `rewind`; without it, give the scale
 * in the options (one pass).  The same scale is chosen in every number type,
 * so their images compare.
 *
 * Warnings.  What the reader accepts but the caller should hear of (the
 * library prints nothing): a polygon or pp triangle without area left out
 * (drop_degenerate), and a primitive less than FXRT_NFF_SMALL_ULPS ulps (units
 * of 2^-16 at the scale, the fixed-point resolution) across, which the fixed
 * build renders blocky: a sphere's diameter, a cone's length or its larger
 * diameter, the largest side of the box around a polygon's (p or pp) vertices.
 * The sizes are those of the exact integers the reader rounds, so every number
 * type warns alike.  info->warning_count counts them all; the first
 * FXRT_NFF_WARNINGS are kept, in the order of the text.
 *
 * Errors.  On any error the scene is empty (no primitives, lights or
 * materials; a default camera), info has no warnings, and info->error says
 * what (the status returned, and its problem), where (line and column of the
 * token at fault, from 1) and why, in one line.  A short group of numbers is
 * reported at its entity (its keyword; a polygon's vertex or a view's part:
 * where that starts), naming what was found where.  Errors of syntax and of counts (p n) are found in the first pass;
 * when an array is too small, info->needed holds what the whole file needs,
 * for every array.  A file with no primitive (s, c, p or pp; empty, comments
 * only, a view and lights only, or every polygon left out) is an error.  A
 * UTF-8 byte-order mark at the start of the text is skipped.
 */
#ifndef FXRT_NFF_H
#define FXRT_NFF_H

#include "fxrt_scene.h"

#ifdef __cplusplus
extern "C" {
#endif

/* What went wrong: fxrt_nff_error.status, the status fxrt_nff_load returned,
 * says it; its problem says more for two statuses.  Within FXRT_ERR_SYNTAX: */
enum fxrt_nff_problem {
    FXRT_NFF_PROBLEM_NONE = 0,             /* the status says it all: FXRT_ERR_RANGE (a value outside
                                            * what it may be, or the scene too large), FXRT_ERR_CAPACITY
                                            * (an array of the caller's is too small), FXRT_ERR_INPUT
                                            * (the byte source failed), FXRT_ERR_ARGUMENT (a missing
                                            * pointer, an array without room, a bad option),
                                            * FXRT_ERR_FEATURE (an s, c, p or pp of a kind the build
                                            * leaves out: fxrt_options.h; at its keyword, and the
                                            * message names the switch; a '#fxrt abbe' without
                                            * dispersion, a '#fxrt light sphere' or 'rect'
                                            * without area lights: at the word abbe, sphere or rect) */
    FXRT_NFF_PROBLEM_UNKNOWN_KEYWORD = 1,  /* a word that is no NFF keyword or directive, or one out of place */
    FXRT_NFF_PROBLEM_MISSING_NUMBERS = 2,  /* a keyword where a number belongs; a v without from/at/up/angle */
    FXRT_NFF_PROBLEM_EXTRA_NUMBERS = 3,    /* a number where a keyword belongs */
    FXRT_NFF_PROBLEM_MALFORMED_NUMBER = 4, /* a token that starts like a number but is none, e.g. 1.2.3 */
    FXRT_NFF_PROBLEM_END_OF_FILE = 5,      /* the text ends inside an entity, or before the f or l of a directive */
    /* within FXRT_ERR_SCENE: */
    FXRT_NFF_PROBLEM_DEGENERATE = 6,       /* a primitive or view that has no shape or direction */
    FXRT_NFF_PROBLEM_ZERO_NORMAL = 7,      /* a vertex normal of zero length */
    FXRT_NFF_PROBLEM_EMPTY_SCENE = 8       /* no primitive to render (no line: the whole file) */
};
#define FXRT_NFF_PROBLEMS 9 /* the problems above: 0 to FXRT_NFF_PROBLEMS - 1 */

#define FXRT_NFF_MESSAGE_SIZE 96

typedef struct fxrt_nff_error {
    fxrt_status status;    /* what fxrt_nff_load returned: FXRT_OK, or what went wrong */
    uint32_t problem;      /* enum fxrt_nff_problem: FXRT_NFF_PROBLEM_NONE, or the detail of the status */
    uint32_t line, column; /* of the token at fault, from 1; 0 when there is none */
    char message[FXRT_NFF_MESSAGE_SIZE]; /* one line, without the position */
} fxrt_nff_error;

/* A count per array the reader fills. */
typedef struct fxrt_nff_counts {
    uint32_t materials, spheres, polygons, vertices, patches, cones, lights;
} fxrt_nff_counts;

/* The caller's arrays and how many entries each can take.  The fit arrays hold
 * the derived data of fxrt_scene_prepare: one per polygon, patch and cone. */
typedef struct fxrt_nff_arrays {
    fxrt_material *materials;
    fxrt_sphere *spheres;
    fxrt_polygon *polygons;
    fx_vec3 *vertices; /* of the polygons */
    fxrt_patch *patches;
    fxrt_cone *cones;
    fxrt_light *lights;
    fxrt_plane_fit *polygon_fits; /* capacity.polygons entries */
    fxrt_plane_fit *patch_fits;   /* capacity.patches entries */
    fxrt_cone_fit *cone_fits;     /* capacity.cones entries */
    fxrt_nff_counts capacity;
} fxrt_nff_arrays;

/* How bright NFF's lights are: the format leaves it to the renderer. */
enum fxrt_nff_lighting {
    /* what the SPD's reference renders show (the default): each of the n lights
     * 1/sqrt(n) of its colour, and an ambient term of the surface colour times
     * max(0, 1 - Kd - Ks - T), the part of the light the file does not give to
     * the diffuse, mirror and transmitted terms */
    FXRT_NFF_LIGHTING_SPD = 0,
    /* the SPD's notes: lights and ambient (of the surface colour) sqrt(n)/(2n) */
    FXRT_NFF_LIGHTING_NOTES = 1,
    /* lights as the file gives them, no ambient light */
    FXRT_NFF_LIGHTING_RAW = 2
};
#define FXRT_NFF_LIGHTINGS 3 /* the kinds above: 0 to FXRT_NFF_LIGHTINGS - 1 */

/* "spd", "notes", "raw": the name of an enum fxrt_nff_lighting; "unknown" for a
 * value beyond it. */
const char *fxrt_nff_lighting_name(uint8_t lighting);
/* The lighting of that name in *lighting: FXRT_OK; FXRT_ERR_SYNTAX for a name
 * of none (*lighting untouched), FXRT_ERR_ARGUMENT for a null pointer. */
fxrt_status fxrt_nff_lighting_from_name(const char *name, uint8_t *lighting);

/* The range of scale_log2. */
#define FXRT_NFF_SCALE_MIN (-24)
#define FXRT_NFF_SCALE_MAX 16

typedef struct fxrt_nff_options {
    uint8_t auto_scale;  /* 1: the best power of two (two passes); 0: scale_log2 as given */
    int8_t scale_log2;   /* with auto_scale 0: coordinates times 2^scale_log2 */
    uint8_t two_sided;   /* 1: opaque surfaces are seen from both sides; 0: from the
                          * front only (the SPD rule).  Transmitting ones always are. */
    uint8_t lighting;    /* enum fxrt_nff_lighting */
    uint8_t drop_degenerate; /* 1: polygons (p) and triangles of patches (pp) without
                              * area are left out, counted in info->dropped and
                              * warned of (tessellated data has them: the SPD's
                              * teapot_1); 0: they are errors.  Other degenerate
                              * entities (spheres, cones, the view) are always errors. */
    uint8_t small_is_error;  /* 1: a primitive less than FXRT_NFF_SMALL_ULPS across
                              * at the scale is an error (degenerate); 0: a warning */
} fxrt_nff_options;

/* Defaults: auto scale, two-sided, FXRT_NFF_LIGHTING_SPD, degenerate
 * polygons are errors, small primitives warnings. */
void fxrt_nff_defaults(fxrt_nff_options *options);

/* What a warning is of (fxrt_nff_warning.code). */
enum fxrt_nff_warning_code {
    FXRT_NFF_WARNING_LEFT_OUT = 1, /* a polygon (p) or triangles of a pp without area, left out */
    FXRT_NFF_WARNING_SMALL = 2     /* a primitive less than FXRT_NFF_SMALL_ULPS across */
};

/* The size below which a primitive is warned of, in ulps (2^-16) at the scale:
 * a sphere in light 32, 64 and 2048 ulps across renders 37, 41 and 70 dB from
 * the double build's image (PSNR, 128x128). */
#define FXRT_NFF_SMALL_ULPS 64
/* The warnings info keeps (all are counted). */
#define FXRT_NFF_WARNINGS 4

typedef struct fxrt_nff_warning {
    uint16_t code;         /* enum fxrt_nff_warning_code */
    uint16_t kind;         /* the primitive: FXRT_KIND_SPHERE, _POLYGON (p), _PATCH (pp), _CONE */
    uint32_t line, column; /* of its keyword */
    uint32_t value;        /* LEFT_OUT: the triangles left out (a p: 1); SMALL: its size across in ulps */
} fxrt_nff_warning;

typedef struct fxrt_nff_info {
    int32_t scale_log2;    /* scene coordinates = file coordinates x 2^scale_log2 */
    uint32_t scale_line, scale_column; /* of the token that set the auto scale; 0 when none
                                        * did (a scale given, or the largest, FXRT_NFF_SCALE_MAX) */
    uint32_t width, height; /* the file's resolution; 0 when it gives none */
    uint8_t has_view;      /* the file has a v; otherwise the camera is a default one */
    fxrt_nff_counts needed; /* what the file needs (all of it, also when an array is too small) */
    uint32_t dropped;      /* polygons and patch triangles left out (drop_degenerate) */
    uint32_t lines;        /* lines read */
    uint32_t warning_count; /* all warnings; the first FXRT_NFF_WARNINGS are in warnings */
    fxrt_nff_warning warnings[FXRT_NFF_WARNINGS];
    fxrt_nff_error error;
} fxrt_nff_info;

/* A byte source: stores up to `capacity` bytes in `buffer` and returns how many
 * (0 at the end, negative on an error).  `rewind`, when not NULL, starts the
 * source again from its first byte and returns 0 (the auto scale needs it). */
typedef struct fxrt_nff_source {
    long (*read)(void *context, char *buffer, size_t capacity);
    int (*rewind)(void *context);
    void *context;
} fxrt_nff_source;

/* Reads NFF text from a byte source into the arrays and sets up *scene (its
 * fits prepared, ready to render).  info may be NULL.  Returns FXRT_OK;
 * FXRT_ERR_SYNTAX, FXRT_ERR_RANGE, FXRT_ERR_CAPACITY, FXRT_ERR_SCENE,
 * FXRT_ERR_INPUT or FXRT_ERR_FEATURE; FXRT_ERR_ARGUMENT for bad arguments.  info->error.status is
 * the same status (FXRT_OK on success), with the details beside it. */
fxrt_status fxrt_nff_load(const fxrt_nff_source *source, const fxrt_nff_options *options,
                          const fxrt_nff_arrays *arrays, fxrt_scene *scene, fxrt_nff_info *info);

/* The same, from `length` bytes of text in memory (no NUL needed). */
fxrt_status fxrt_nff_load_buffer(const char *text, size_t length, const fxrt_nff_options *options,
                                 const fxrt_nff_arrays *arrays, fxrt_scene *scene,
                                 fxrt_nff_info *info);

/* A short constant name of a problem, e.g. "unknown keyword"; "" for
 * FXRT_NFF_PROBLEM_NONE (print fxrt_status_text(status) then), "unknown
 * problem" for a value beyond the enum. */
const char *fxrt_nff_problem_name(uint32_t problem);

#ifdef __cplusplus
}
#endif

#endif /* FXRT_NFF_H */
