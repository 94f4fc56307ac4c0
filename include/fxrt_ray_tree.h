/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* fxrt_ray_tree.h - the rays of one pixel as the tracer took them, recorded into
 * an array of the caller's (fxrt_trace, fxrt_trace_pixel), and each record as a
 * line of text with aligned columns.  Recording is off unless a tree is given;
 * off, it costs a test of a null pointer per ray.
 */
#ifndef FXRT_RAY_TREE_H
#define FXRT_RAY_TREE_H

#include "fxrt_ray.h"

#ifdef __cplusplus
extern "C" {
#endif

enum fxrt_ray_kind { FXRT_RAY_PRIMARY, FXRT_RAY_REFLECTED, FXRT_RAY_REFRACTED, FXRT_RAY_SHADOW };
#define FXRT_RAY_KINDS 4 /* the kinds above: 0 to FXRT_RAY_KINDS - 1 */

#define FXRT_RECORD_NONE 0xFFFFFFFFu /* no parent (a primary ray), no primitive (a miss) */

/* One ray of a recorded tree.  The records of one eye ray come in the order the
 * tracer takes them (depth first: a ray, its shadow rays, then its reflected
 * ray's subtree, then its refracted ray's), each after its parent. */
typedef struct fxrt_ray_record {
    fxrt_ray ray;       /* as traced: origin, direction (unit), t_min */
    fx_real t;          /* where it ends: its hit, or for a shadow ray the light (or
                         * where it enters a luminous sphere) or the occluder;
                         * FX_MAX for a ray that hits nothing */
    fx_vec3 weight;     /* what its colour counts for in the eye ray's: the product of
                         * reflection, transmission and absorption on its path */
    fx_vec3 color;      /* what it adds to the eye ray's colour: weight x the local
                         * colour at its hit (or x the background, for a miss), so the
                         * colours of an eye ray's non-shadow records add up to what
                         * fxrt_trace returns.  A shadow ray: weight x the light it
                         * lets through (part of its parent's colour; 0 when blocked) */
    uint32_t parent;    /* the number of the record it came from, or FXRT_RECORD_NONE */
    uint32_t primitive; /* index of what it hit (or what blocked a shadow ray) in the
                         * array of hit_kind; FXRT_RECORD_NONE for none (or for a
                         * blocker of index 2^28 or more, which is not remembered) */
    uint32_t light;     /* a shadow ray's light; FXRT_RECORD_NONE for other rays */
    uint16_t material;  /* of the primitive hit (not for shadow rays) */
    uint16_t sample;    /* the eye ray of the pixel it belongs to (fxrt_trace_pixel) */
    uint8_t kind;       /* enum fxrt_ray_kind */
    uint8_t depth;      /* the primary ray is 1; shadow rays have their parent's */
    uint8_t hit_kind;   /* enum fxrt_kind of `primitive` */
    uint8_t hit;        /* 1: it hit something (a shadow ray: it was blocked) */
    uint8_t band;       /* 1..FXRT_BANDS: the wavelength band a ray split off by
                         * dispersion carries (its children the same); 0: all light */
} fxrt_ray_record;

/* Where the tracer records: the caller's array.  Records beyond the capacity are
 * counted, not kept, so an overflow shows (needed > capacity) instead of
 * passing silently; their children still name them by number. */
typedef struct fxrt_ray_tree {
    fxrt_ray_record *records;
    uint32_t capacity;
    uint32_t count;  /* records kept: min(needed, capacity) */
    uint32_t needed; /* records of the trees traced so far */
    uint16_t sample; /* set by the caller: what the next records' `sample` is */
} fxrt_ray_tree;

/* An empty tree over records[capacity]. */
void fxrt_ray_tree_init(fxrt_ray_tree *tree, fxrt_ray_record *records, uint32_t capacity);

/* "primary", "reflected", "refracted", "shadow": the name of an enum
 * fxrt_ray_kind; "unknown" for a value beyond it. */
const char *fxrt_ray_kind_name(uint8_t kind);
/* The kind of that name in *kind: FXRT_OK; FXRT_ERR_SYNTAX for a name of none
 * (*kind untouched), FXRT_ERR_ARGUMENT for a null pointer. */
fxrt_status fxrt_ray_kind_from_name(const char *name, uint8_t *kind);

/* Record i of the tree as one line of text, NUL-terminated, without a newline:
 * its number, its kind indented two spaces per level (shadow rays under their
 * parent; "band N" after a ray of dispersed light), t, what it hit, weight, colour, origin and direction, in columns
 * that line up from record to record (FXRT_RAY_TREE_LINE bytes hold it all).
 * Returns its length; 0 for a record the tree does not hold. */
size_t fxrt_ray_tree_line(const fxrt_ray_tree *tree, uint32_t i, char *text, size_t size);
/* The names of the columns, as a line to go above the records.
 * Both make no text in a build with FXRT_RAY_TREE 0 (fxrt_options.h), which
 * leaves their code out: they return 0, text an empty string if size > 0. */
size_t fxrt_ray_tree_heading(char *text, size_t size);
#define FXRT_RAY_TREE_LINE 192

#ifdef __cplusplus
}
#endif

#endif /* FXRT_RAY_TREE_H */
