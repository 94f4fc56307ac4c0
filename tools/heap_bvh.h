/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* heap_bvh.h - a scene's BVH in heap arrays, for the desktop programs: fxrt
 * builds it at run time, nff2c writes it into its tables, and both build it
 * here, so both search the same tree. */
#ifndef HEAP_BVH_H
#define HEAP_BVH_H

#include "fxrt_bvh.h"

typedef struct heap_bvh {
    fxrt_bvh bvh; /* node_count 0 until built */
    fxrt_bvh_node *nodes;
    fxrt_bvh_ref *refs;
} heap_bvh;

/* Builds the tree of a prepared scene into arrays of the size it needs (2n - 1
 * nodes, n references).  0, or 1 with a message on stderr (prefixed by
 * program); heap_bvh_free releases it either way. */
int heap_bvh_build(heap_bvh *tree, const char *program, const fxrt_scene *scene);
/* The bytes of the arrays heap_bvh_build allocates for the scene's tree (0 for
 * a scene it refuses before allocating: more than FXRT_BVH_MAX_PRIMITIVES). */
uint64_t heap_bvh_bytes(const fxrt_scene *scene);
void heap_bvh_free(heap_bvh *tree);

#endif
