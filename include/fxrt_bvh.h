/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* fxrt_bvh.h - a bounding volume hierarchy over a scene's bounded primitives.
 *
 * Spheres, polygons, patches and cones go into the tree; infinite planes stay
 * outside and are still tested one by one.  The caller owns the memory: at most
 * 2N - 1 nodes (FXRT_BVH_NODE_CAPACITY) and N primitive references for N bounded
 * primitives; the build says what it needed when they are too small.  The build
 * is binned SAH (FXRT_BVH_BINS bins) with an explicit stack; below depth
 * FXRT_BVH_SAH_DEPTH it splits at the object median instead, so no node lies
 * deeper than FXRT_BVH_MAX_DEPTH and traversal needs a stack of fixed size.
 * Primitives whose boxes share one centre are split by the size of their boxes,
 * and primitives whose boxes are all the same, which no split can tell apart,
 * make one leaf.  In it copies (the same kind, the same numbers, seen from the
 * same sides) count once: the leaf holds the copy of lowest index, which every
 * ray meets where the others would and which wins the tie, and for spheres the
 * next one too (a shadow feeler may skip one sphere); the other copies'
 * references follow in refs, in no leaf.  500,000 copies of a sphere so cost a
 * ray what one does.
 * Boxes are rounded outward and the slab test only ever widens the interval, so
 * the tree never hides a hit that the brute-force search would find: with
 * scene->bvh set, fxrt_scene_hit and fxrt_scene_blocked give the same answers
 * as without (ties in t go to the lower kind, then the lower index, as in the
 * brute-force order).
 * A build with FXRT_BVH 0 (fxrt_options.h) leaves the tree out: there
 * fxrt_bvh_primitive_count is 0, fxrt_bvh_build returns FXRT_ERR_FEATURE with
 * an empty tree, and fxrt_scene_check refuses a scene whose bvh is set
 * (FXRT_ERR_FEATURE at FXRT_PART_SCENE); every primitive is tested in turn.
 */
#ifndef FXRT_BVH_H
#define FXRT_BVH_H

#include "fxrt_scene.h"

#ifdef __cplusplus
extern "C" {
#endif

#define FXRT_BVH_BINS 12
#define FXRT_BVH_LEAF_SIZE 2       /* a node of this many references or fewer is a leaf
                                    * (a leaf of boxes all alike may hold more) */
#define FXRT_BVH_SAH_DEPTH 24      /* deeper nodes are split at the median */
#define FXRT_BVH_MAX_DEPTH 56      /* FXRT_BVH_SAH_DEPTH + 32: the median halves */
#define FXRT_BVH_MAX_PRIMITIVES ((uint32_t)1 << 28) /* keeps the integer SAH costs within 63 bits */

/* A node: a box and either two children (count == 0: nodes index and index + 1)
 * or `count` references from refs[index]. */
typedef struct fxrt_bvh_node {
    fx_real lo[3], hi[3];
    uint32_t index;
    uint32_t count;
} fxrt_bvh_node;

typedef struct fxrt_bvh_ref {
    uint32_t index; /* in the array of its kind */
    uint8_t kind;   /* enum fxrt_kind, never FXRT_KIND_PLANE */
} fxrt_bvh_ref;

typedef struct fxrt_bvh {
    const fxrt_bvh_node *nodes; /* nodes[0] is the root (when node_count > 0) */
    const fxrt_bvh_ref *refs;
    uint32_t node_count, ref_count;
    uint32_t depth; /* of the deepest node, the root at 0 */
    /* What fxrt_bvh_build needed, set also when it fails with FXRT_ERR_CAPACITY
     * (the library cannot print, so this is how it says which array and how
     * much): the references, n, and the nodes of this very tree, or, when the
     * references had no room and so no tree was made, FXRT_BVH_NODE_CAPACITY(n),
     * enough for any.  Not read by the traversal. */
    uint32_t nodes_needed, refs_needed;
} fxrt_bvh;

/* The number of bounded primitives of a scene: what the arrays are sized by
 * (nodes: FXRT_BVH_NODE_CAPACITY(n); refs: n). */
uint32_t fxrt_bvh_primitive_count(const fxrt_scene *scene);

/* Nodes that hold the tree of any n primitives: a leaf holds at least one, so a
 * binary tree has at most n leaves and 2n - 1 nodes (1 for n = 0).  For n up to
 * FXRT_BVH_MAX_PRIMITIVES (2n - 1 then fits 32 bits); a constant expression for
 * a constant n, e.g. for a static array. */
#define FXRT_BVH_NODE_CAPACITY(n) ((n) > 0u ? 2u * (uint32_t)(n) - 1u : 1u)

/* Builds the tree of a prepared scene into nodes[node_capacity] and
 * refs[ref_capacity] and describes it in *bvh (point scene->bvh at it to use
 * it).  Writes no entry beyond either capacity.  FXRT_ERR_CAPACITY when an
 * array is too small, with bvh->nodes_needed and bvh->refs_needed saying what
 * it takes and an empty tree (node_count 0) in *bvh; node_capacity 0 (nodes
 * may then be NULL) so asks for the exact node count of the tree.
 * FXRT_ERR_ARGUMENT for a missing pointer or a polygon outside the vertex
 * array, FXRT_ERR_RANGE for more than FXRT_BVH_MAX_PRIMITIVES. */
fxrt_status fxrt_bvh_build(fxrt_bvh *bvh, const fxrt_scene *scene, fxrt_bvh_node *nodes,
                           uint32_t node_capacity, fxrt_bvh_ref *refs, uint32_t ref_capacity);

#ifdef __cplusplus
}
#endif

#endif /* FXRT_BVH_H */
