/* heap_bvh.c - a scene's BVH in heap arrays (see heap_bvh.h). */
#include "heap_bvh.h"

#include <stdio.h>
#include <stdlib.h>

int heap_bvh_build(heap_bvh *tree, const char *program, const fxrt_scene *scene)
{
    uint32_t n = fxrt_bvh_primitive_count(scene);
    size_t nodes = n ? 2 * (size_t)n - 1 : 1;
    fxrt_status status;
    tree->bvh.node_count = 0;
    tree->nodes = malloc(nodes * sizeof *tree->nodes);
    tree->refs = malloc((n ? n : 1) * sizeof *tree->refs);
    if (!tree->nodes || !tree->refs) {
        fprintf(stderr, "%s: out of memory for the BVH\n", program);
        return 1;
    }
    status = fxrt_bvh_build(&tree->bvh, scene, tree->nodes, (uint32_t)nodes, tree->refs, n);
    if (status != FXRT_OK) {
        fprintf(stderr, "%s: cannot build the BVH: %s\n", program, fxrt_status_text(status));
        return 1;
    }
    return 0;
}

void heap_bvh_free(heap_bvh *tree)
{
    free(tree->nodes);
    free(tree->refs);
    tree->nodes = NULL;
    tree->refs = NULL;
    tree->bvh.node_count = 0;
}
