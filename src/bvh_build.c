/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* bvh_build.c - a bounding volume hierarchy in caller memory: the binned SAH
 * build, with an explicit stack (the traversals are in bvh_traverse.c).
 *
 * Conservative: a primitive's box is rounded outward (a relative and an
 * absolute margin, far more than the rounding of the intersection routines), so
 * a primitive the intersection routine would hit is never outside its box;
 * bvh_traverse.c's slab test widens its own interval by a bound on its
 * rounding. */
#include "bvh_internal.h"
#include "fxrt_bvh.h"
#include "fx_internal.h"
#include "primitive.h"

#if FXRT_BVH
typedef struct bvh_box {
    fx_real lo[3], hi[3];
} bvh_box;

#if FXRT_NUMBER == FXRT_NUMBER_FIXED
typedef int64_t bvh_key;  /* lo + hi of a box: twice its centre, exact */
typedef int64_t bvh_cost; /* SAH cost on a scaled integer area */
#else
typedef fx_real bvh_key;
typedef fx_real bvh_cost;
#endif

/* ---- boxes ---- */

static void box_empty(bvh_box *b)
{
    int a;
    for (a = 0; a < 3; a++) {
        b->lo[a] = FX_MAX;
        b->hi[a] = FX_MIN;
    }
}

static void box_point(bvh_box *b, fx_vec3 p)
{
    b->lo[0] = fx_min(b->lo[0], p.x);
    b->lo[1] = fx_min(b->lo[1], p.y);
    b->lo[2] = fx_min(b->lo[2], p.z);
    b->hi[0] = fx_max(b->hi[0], p.x);
    b->hi[1] = fx_max(b->hi[1], p.y);
    b->hi[2] = fx_max(b->hi[2], p.z);
}

static void box_union(bvh_box *b, const bvh_box *c)
{
    int a;
    for (a = 0; a < 3; a++) {
        b->lo[a] = fx_min(b->lo[a], c->lo[a]);
        b->hi[a] = fx_max(b->hi[a], c->hi[a]);
    }
}

/* A point's box grown by r on every side, e.g. a sphere's centre and radius. */
static void box_ball(bvh_box *b, fx_vec3 p, fx_real r)
{
    bvh_box c;
    c.lo[0] = fx_sub(p.x, r);
    c.lo[1] = fx_sub(p.y, r);
    c.lo[2] = fx_sub(p.z, r);
    c.hi[0] = fx_add(p.x, r);
    c.hi[1] = fx_add(p.y, r);
    c.hi[2] = fx_add(p.z, r);
    box_union(b, &c);
}

/* Outward by 1/64 of the extent, 1/16384 of the coordinate and 1/1024: far
 * beyond the few ulps by which an intersection routine may stray. */
static void box_pad(bvh_box *b)
{
    int a;
    for (a = 0; a < 3; a++) {
        fx_real m;
        if (b->lo[a] > b->hi[a])
            continue; /* empty: a degenerate primitive, never hit */
        m = fx_add(fx_add(fx_mul(fx_sub(b->hi[a], b->lo[a]), FX_CONST(1.0 / 64)),
                          fx_mul(fx_max(fx_abs(b->lo[a]), fx_abs(b->hi[a])), FX_CONST(1.0 / 16384))),
                   FX_CONST(1.0 / 1024));
        b->lo[a] = fx_sub(b->lo[a], m);
        b->hi[a] = fx_add(b->hi[a], m);
    }
}

/* A polygon is hit on its fitted plane, inside its outline projected along the
 * plane's dominant axis.  When the vertices are not coplanar such a point lies
 * off them along that axis by up to the largest distance d of a vertex from the
 * plane over the normal's dominant component (at least 1/sqrt 3): the box grows
 * by 2 d along that axis. */
static void box_plane_slack(bvh_box *b, const fxrt_plane_fit *fit, const fx_vec3 *v, uint32_t count)
{
    fx_real far = 0, grow;
    uint32_t i;
    if (!fit->valid || fit->axis > 2)
        return;
    for (i = 0; i < count; i++) {
        fx_real d = fx_abs(fx_sub(fx_vec3_dot(fit->normal, v[i]), fit->offset));
        far = fx_max(far, d);
    }
    grow = fx_add(far, far);
    b->lo[fit->axis] = fx_sub(b->lo[fit->axis], grow);
    b->hi[fit->axis] = fx_add(b->hi[fit->axis], grow);
}

static void primitive_box(const fxrt_scene *scene, const fxrt_bvh_ref *ref, bvh_box *b)
{
    uint32_t i;
    box_empty(b);
    switch (ref->kind) {
    case FXRT_KIND_SPHERE: {
        const fxrt_sphere *s = &scene->spheres[ref->index];
        box_ball(b, s->center, fx_abs(s->radius));
        break;
    }
    case FXRT_KIND_POLYGON: {
        const fxrt_polygon *p = &scene->polygons[ref->index];
        for (i = 0; i < p->count; i++)
            box_point(b, scene->vertices[p->first + i]);
        if (scene->polygon_fits)
            box_plane_slack(b, &scene->polygon_fits[ref->index], scene->vertices + p->first, p->count);
        break;
    }
    case FXRT_KIND_PATCH:
        for (i = 0; i < 3; i++)
            box_point(b, scene->patches[ref->index].vertex[i]);
        if (scene->patch_fits)
            box_plane_slack(b, &scene->patch_fits[ref->index], scene->patches[ref->index].vertex, 3);
        break;
    default: {
        const fxrt_cone *c = &scene->cones[ref->index];
        fx_real r = fx_max(fx_abs(c->base_radius), fx_abs(c->apex_radius));
        /* The test follows the rounded unit axis from the base: at the apex end
         * that line is off the true one by up to about length / 2^16 per
         * component (a needle of 559 units ends 280 ulps away): pad by 4x that. */
        if (scene->cone_fits)
            r = fx_add(r, fx_add(scene->cone_fits[ref->index].length / 16384, 2 * FX_EPSILON));
        box_ball(b, c->base, r);
        box_ball(b, c->apex, r);
        break;
    }
    }
    box_pad(b);
}

/* ---- the build ---- */

FX_INLINE bvh_key box_key(const bvh_box *b, int axis)
{
    return (bvh_key)b->lo[axis] + (bvh_key)b->hi[axis];
}

#define SIZE_KEY 3 /* for ref_key: not an axis but the sum of the box's three extents */

static bvh_key ref_key(const fxrt_scene *scene, const fxrt_bvh_ref *ref, int axis)
{
    bvh_box b;
    primitive_box(scene, ref, &b);
    if (axis == SIZE_KEY)
        return ((bvh_key)b.hi[0] - (bvh_key)b.lo[0]) + ((bvh_key)b.hi[1] - (bvh_key)b.lo[1]) +
               ((bvh_key)b.hi[2] - (bvh_key)b.lo[2]);
    return box_key(&b, axis);
}

/* The bin of a key in [kmin, kmax], kmin < kmax. */
static int bin_of(bvh_key k, bvh_key kmin, bvh_key kmax)
{
#if FXRT_NUMBER == FXRT_NUMBER_FIXED
    return (int)(((k - kmin) * FXRT_BVH_BINS) / (kmax - kmin + 1));
#else
    fx_real f = (k - kmin) / (kmax - kmin) * (fx_real)FXRT_BVH_BINS;
    if (!(f >= 0)) /* also NaN, whose conversion would be undefined */
        return 0;
    return f >= (fx_real)FXRT_BVH_BINS ? FXRT_BVH_BINS - 1 : (int)f;
#endif
}

#if FXRT_NUMBER == FXRT_NUMBER_FIXED
/* The shift that brings the largest extent of the node's box below 2^15, so an
 * area fits 32 bits and area times count (at most 2^28) fits 63. */
static int area_shift(const bvh_box *b)
{
    int64_t e = 0;
    int a, shift = 0;
    for (a = 0; a < 3; a++)
        if ((int64_t)b->hi[a] - b->lo[a] > e)
            e = (int64_t)b->hi[a] - b->lo[a];
    while ((e >> shift) >= 0x8000)
        shift++;
    return shift;
}
static bvh_cost box_area(const bvh_box *b, int shift)
{
    int64_t e[3];
    int a;
    for (a = 0; a < 3; a++) {
        if (b->lo[a] > b->hi[a])
            return 0;
        e[a] = (((int64_t)b->hi[a] - b->lo[a]) >> shift) + 1;
    }
    return e[0] * e[1] + e[1] * e[2] + e[2] * e[0];
}
#else
static int area_shift(const bvh_box *b)
{
    (void)b;
    return 0;
}
static bvh_cost box_area(const bvh_box *b, int shift)
{
    fx_real e[3];
    int a;
    (void)shift;
    for (a = 0; a < 3; a++) {
        if (b->lo[a] > b->hi[a])
            return 0;
        e[a] = b->hi[a] - b->lo[a];
    }
    return e[0] * e[1] + e[1] * e[2] + e[2] * e[0];
}
#endif

static int same_box(const bvh_box *a, const bvh_box *b)
{
    int k;
    for (k = 0; k < 3; k++)
        if (a->lo[k] != b->lo[k] || a->hi[k] != b->hi[k])
            return 0;
    return 1;
}

/* Reorders refs[0, count) so that the first count/2 have keys no larger than
 * the rest (quickselect, iterative); returns count / 2. */
static uint32_t split_median(const fxrt_scene *scene, fxrt_bvh_ref *refs, uint32_t count, int axis)
{
    int64_t lo = 0, hi = (int64_t)count - 1, target = (int64_t)(count / 2);
    while (lo < hi) {
        bvh_key pivot = ref_key(scene, &refs[lo + (hi - lo) / 2], axis);
        int64_t i = lo, j = hi;
        while (i <= j) {
            while (ref_key(scene, &refs[i], axis) < pivot)
                i++;
            while (ref_key(scene, &refs[j], axis) > pivot)
                j--;
            if (i <= j) {
                fxrt__bvh_swap_refs(&refs[i], &refs[j]);
                i++;
                j--;
            }
        }
        if (target <= j)
            hi = j;
        else if (target >= i)
            lo = i;
        else
            break;
    }
    return count / 2;
}

/* Binned SAH along one axis over the keys in [range[0], range[1]] (range[0] <
 * range[1]): the cost of the best split (area x count on both sides) and in
 * *best its last bin on the left; -1 when no split has both sides filled. */
static int sah_cost(const fxrt_scene *scene, const fxrt_bvh_ref *refs, uint32_t count, int axis,
                    const bvh_key range[2], int shift, bvh_cost *best_cost)
{
    bvh_box bins[FXRT_BVH_BINS], left, right_boxes[FXRT_BVH_BINS];
    uint32_t counts[FXRT_BVH_BINS], i, n_left = 0;
    int b, best = -1;
    for (b = 0; b < FXRT_BVH_BINS; b++) {
        box_empty(&bins[b]);
        counts[b] = 0;
    }
    for (i = 0; i < count; i++) {
        bvh_box pb;
        primitive_box(scene, &refs[i], &pb);
        b = bin_of(box_key(&pb, axis), range[0], range[1]);
        box_union(&bins[b], &pb);
        counts[b]++;
    }
    right_boxes[FXRT_BVH_BINS - 1] = bins[FXRT_BVH_BINS - 1];
    for (b = FXRT_BVH_BINS - 2; b >= 0; b--) {
        right_boxes[b] = right_boxes[b + 1];
        box_union(&right_boxes[b], &bins[b]);
    }
    box_empty(&left);
    for (b = 0; b < FXRT_BVH_BINS - 1; b++) {
        bvh_cost cost;
        box_union(&left, &bins[b]);
        n_left += counts[b];
        if (n_left == 0 || n_left == count)
            continue;
        cost = box_area(&left, shift) * (bvh_cost)n_left +
               box_area(&right_boxes[b + 1], shift) * (bvh_cost)(count - n_left);
        if (best < 0 || cost < *best_cost) {
            best = b;
            *best_cost = cost;
        }
    }
    return best;
}

/* Moves the references whose keys fall in bins [0, last] to the front; returns
 * how many they are. */
static uint32_t partition_bins(const fxrt_scene *scene, fxrt_bvh_ref *refs, uint32_t count, int axis,
                               const bvh_key range[2], int last)
{
    uint32_t i = 0, j = count;
    while (i < j) {
        bvh_box pb;
        primitive_box(scene, &refs[i], &pb);
        if (bin_of(box_key(&pb, axis), range[0], range[1]) <= last)
            i++;
        else
            fxrt__bvh_swap_refs(&refs[i], &refs[--j]);
    }
    return i;
}

/* The best binned SAH split over the three axes: reorders refs and returns the
 * size of the left part, 0 when no axis has a split with both sides filled. */
static uint32_t split_sah(const fxrt_scene *scene, fxrt_bvh_ref *refs, uint32_t count,
                          const bvh_key kmin[3], const bvh_key kmax[3], int shift)
{
    bvh_cost best_cost = 0;
    bvh_key range[2], best_range[2] = {0, 0};
    int a, best_axis = -1, best_bin = -1;
    for (a = 0; a < 3; a++) {
        bvh_cost cost = 0;
        int bin;
        range[0] = kmin[a];
        range[1] = kmax[a];
        if (!(range[0] < range[1]))
            continue;
        bin = sah_cost(scene, refs, count, a, range, shift, &cost);
        if (bin >= 0 && (best_axis < 0 || cost < best_cost)) {
            best_axis = a;
            best_bin = bin;
            best_cost = cost;
            best_range[0] = range[0];
            best_range[1] = range[1];
        }
    }
    if (best_axis < 0)
        return 0;
    return partition_bins(scene, refs, count, best_axis, best_range, best_bin);
}

typedef struct build_item {
    uint32_t node, first, count, depth;
} build_item;

uint32_t fxrt_bvh_primitive_count(const fxrt_scene *scene)
{
    uint64_t n = (uint64_t)scene->sphere_count + scene->polygon_count + scene->patch_count +
                 scene->cone_count;
    return n > UINT32_MAX ? UINT32_MAX : (uint32_t)n;
}

static void add_refs(fxrt_bvh_ref *refs, uint32_t *n, uint8_t kind, uint32_t count)
{
    uint32_t i;
    for (i = 0; i < count; i++) {
        refs[*n].kind = kind;
        refs[*n].index = i;
        (*n)++;
    }
}

fxrt_status fxrt_bvh_build(fxrt_bvh *bvh, const fxrt_scene *scene, fxrt_bvh_node *nodes,
                           uint32_t node_capacity, fxrt_bvh_ref *refs, uint32_t ref_capacity)
{
    /* Depth-first: when a node at depth d < FXRT_BVH_MAX_DEPTH is split, the
     * stack holds at most one pending sibling for each depth 1..d plus its two
     * children, d + 2 <= FXRT_BVH_MAX_DEPTH + 1 items; nodes at
     * FXRT_BVH_MAX_DEPTH become leaves and push nothing. */
    build_item stack[FXRT_BVH_MAX_DEPTH + 2];
    uint32_t n, i, sp = 0, node_count, depth = 0;
    if (!bvh || !scene || (!nodes && node_capacity) || (!refs && ref_capacity))
        return FXRT_ERR_ARGUMENT;
    bvh->nodes = nodes;
    bvh->refs = refs;
    bvh->node_count = bvh->ref_count = bvh->depth = 0;
    bvh->nodes_needed = bvh->refs_needed = 0;
    if ((scene->sphere_count && !scene->spheres) || (scene->polygon_count && !scene->polygons) ||
        (scene->patch_count && !scene->patches) || (scene->cone_count && !scene->cones))
        return FXRT_ERR_ARGUMENT;
    for (i = 0; i < scene->polygon_count; i++) { /* as fxrt_scene_prepare checks them */
        const fxrt_polygon *p = &scene->polygons[i];
        if (!scene->vertices || p->first > scene->vertex_count || p->count > scene->vertex_count - p->first)
            return FXRT_ERR_ARGUMENT;
    }
    n = fxrt_bvh_primitive_count(scene);
    if (n > FXRT_BVH_MAX_PRIMITIVES)
        return FXRT_ERR_RANGE;
    if (n == 0)
        return FXRT_OK;
    bvh->refs_needed = n;
    if (ref_capacity < n) { /* the build works in the references: no tree without them */
        bvh->nodes_needed = FXRT_BVH_NODE_CAPACITY(n);
        return FXRT_ERR_CAPACITY;
    }
    n = 0;
    add_refs(refs, &n, FXRT_KIND_SPHERE, scene->sphere_count);
    add_refs(refs, &n, FXRT_KIND_POLYGON, scene->polygon_count);
    add_refs(refs, &n, FXRT_KIND_PATCH, scene->patch_count);
    add_refs(refs, &n, FXRT_KIND_CONE, scene->cone_count);
    stack[sp].node = 0;
    stack[sp].first = 0;
    stack[sp].count = n;
    stack[sp].depth = 0;
    sp++;
    node_count = 1;
    /* Nodes are only written, never read back, so the build goes on past the
     * capacity and counts what the whole tree takes: the same tree, whatever
     * room there is.  node_count stays below 2n <= 2^29. */
    while (sp > 0) {
        build_item it = stack[--sp];
        fxrt_bvh_node node;
        fxrt_bvh_ref *r = refs + it.first;
        bvh_box box, pb;
        bvh_key kmin[3], kmax[3], range[2];
        uint32_t mid = 0;
        int a, axis = 0, alike = 1;
        box_empty(&box);
        for (i = 0; i < it.count; i++) {
            primitive_box(scene, &r[i], &pb);
            alike = alike && (i == 0 || same_box(&pb, &box));
            box_union(&box, &pb);
            for (a = 0; a < 3; a++) {
                bvh_key k = box_key(&pb, a);
                if (i == 0 || k < kmin[a])
                    kmin[a] = k;
                if (i == 0 || k > kmax[a])
                    kmax[a] = k;
            }
        }
        for (a = 0; a < 3; a++) {
            node.lo[a] = box.lo[a];
            node.hi[a] = box.hi[a];
        }
        if (it.depth > depth)
            depth = it.depth;
        if (it.count <= FXRT_BVH_LEAF_SIZE || it.depth >= FXRT_BVH_MAX_DEPTH) {
            node.index = it.first;
            node.count = it.count;
            if (it.node < node_capacity)
                nodes[it.node] = node;
            continue;
        }
        for (a = 1; a < 3; a++)
            if (kmax[a] - kmin[a] > kmax[axis] - kmin[axis])
                axis = a;
        range[0] = kmin[axis];
        range[1] = kmax[axis];
        if (!(range[0] < range[1]) && alike) {
            /* every box the same: no split would tell them apart, and a leaf of
             * the ones a ray can tell apart is all the tree can do */
            node.index = it.first;
            node.count = fxrt__bvh_keep_distinct(scene, r, it.count);
            if (it.node < node_capacity)
                nodes[it.node] = node;
            continue;
        }
        if (!(range[0] < range[1]))
            mid = split_median(scene, r, it.count, SIZE_KEY); /* every centre in one place: the
                                                               * smaller boxes apart from the larger */
        else {
            if (it.depth < FXRT_BVH_SAH_DEPTH)
                mid = split_sah(scene, r, it.count, kmin, kmax, area_shift(&box));
            if (mid == 0 || mid >= it.count)
                mid = split_median(scene, r, it.count, axis);
        }
        /* mid in [1, count - 1]: no leaf is empty, hence at most 2n - 1 nodes */
        node.index = node_count;
        node.count = 0;
        if (it.node < node_capacity)
            nodes[it.node] = node;
        stack[sp].node = node_count + 1;
        stack[sp].first = it.first + mid;
        stack[sp].count = it.count - mid;
        stack[sp].depth = it.depth + 1;
        sp++;
        stack[sp].node = node_count;
        stack[sp].first = it.first;
        stack[sp].count = mid;
        stack[sp].depth = it.depth + 1;
        sp++;
        node_count += 2;
    }
    bvh->nodes_needed = node_count;
    if (node_count > node_capacity)
        return FXRT_ERR_CAPACITY;
    bvh->node_count = node_count;
    bvh->ref_count = n;
    bvh->depth = depth;
    return FXRT_OK;
}
#else
/* left out with FXRT_BVH 0 (fxrt_bvh.h): no tree */
uint32_t fxrt_bvh_primitive_count(const fxrt_scene *scene)
{
    (void)scene;
    return 0;
}

fxrt_status fxrt_bvh_build(fxrt_bvh *bvh, const fxrt_scene *scene, fxrt_bvh_node *nodes,
                           uint32_t node_capacity, fxrt_bvh_ref *refs, uint32_t ref_capacity)
{
    (void)scene;
    (void)node_capacity;
    (void)ref_capacity;
    if (bvh) {
        bvh->nodes = nodes;
        bvh->refs = refs;
        bvh->node_count = bvh->ref_count = bvh->depth = 0;
        bvh->nodes_needed = bvh->refs_needed = 0;
    }
    return FXRT_ERR_FEATURE;
}
#endif
