/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* heap_bvh.c - a scene's BVH in heap arrays (see heap_bvh.h). */
#include "heap_bvh.h"

#include <stdio.h>
#include <stdlib.h>

int heap_bvh_build(heap_bvh *tree, const char *program, const fxrt_scene *scene)
{
    uint32_t n = fxrt_bvh_primitive_count(scene), nodes;
    fxrt_status status;
    tree->bvh.node_count = 0;
    tree->nodes = NULL;
    tree->refs = NULL;
    /* before sizing anything by n: 2n - 1 would not fit 32 bits beyond it */
    if (n > FXRT_BVH_MAX_PRIMITIVES) {
        fprintf(stderr, "%s: cannot build the BVH: the scene has %lu bounded primitives, the BVH takes "
                        "at most %lu (FXRT_BVH_MAX_PRIMITIVES; --no-bvh tests them one by one)\n",
                program, (unsigned long)n, (unsigned long)FXRT_BVH_MAX_PRIMITIVES);
        return 1;
    }
    nodes = FXRT_BVH_NODE_CAPACITY(n);
    tree->nodes = malloc((size_t)nodes * sizeof *tree->nodes);
    tree->refs = malloc((n ? n : 1) * sizeof *tree->refs);
    if (!tree->nodes || !tree->refs) {
        fprintf(stderr, "%s: out of memory for the BVH (%lu nodes, %lu references)\n", program,
                (unsigned long)nodes, (unsigned long)n);
        return 1;
    }
    status = fxrt_bvh_build(&tree->bvh, scene, tree->nodes, nodes, tree->refs, n);
    if (status == FXRT_ERR_CAPACITY) /* cannot happen with these sizes; named if it does */
        fprintf(stderr, "%s: cannot build the BVH: it needs %lu nodes and %lu references, "
                        "there is room for %lu and %lu\n",
                program, (unsigned long)tree->bvh.nodes_needed, (unsigned long)tree->bvh.refs_needed,
                (unsigned long)nodes, (unsigned long)n);
    else if (status != FXRT_OK)
        fprintf(stderr, "%s: cannot build the BVH: %s\n", program, fxrt_status_text(status));
    return status != FXRT_OK;
}

uint64_t heap_bvh_bytes(const fxrt_scene *scene)
{
    uint32_t n = fxrt_bvh_primitive_count(scene);
    if (n > FXRT_BVH_MAX_PRIMITIVES)
        return 0;
    return (uint64_t)FXRT_BVH_NODE_CAPACITY(n) * sizeof(fxrt_bvh_node) + (uint64_t)(n ? n : 1) * sizeof(fxrt_bvh_ref);
}

void heap_bvh_free(heap_bvh *tree)
{
    free(tree->nodes);
    free(tree->refs);
    tree->nodes = NULL;
    tree->refs = NULL;
    tree->bvh.node_count = 0;
}
