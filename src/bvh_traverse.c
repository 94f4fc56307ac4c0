/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* bvh_traverse.c - the traversals of a bounding volume hierarchy (built by
 * bvh_build.c): iterative, over an explicit stack, nearest child first for the
 * nearest hit, any order for shadow feelers.
 *
 * Conservative: the build rounds every primitive's box outward, and the slab
 * test widens its interval by a bound on its own rounding, so a primitive the
 * intersection routine would hit is never culled.  In the fixed build the slab
 * distances are exact 64-bit integers: (box - origin) times the reciprocal of
 * the direction (to one ulp), widened by the reciprocal's error; a direction
 * component too small for a useful reciprocal is divided instead, and a zero
 * component only asks whether the origin is in the slab. */
#include "bvh_internal.h"
#include "fx_internal.h"
#include "primitive.h"

#if FXRT_BVH
#if FXRT_NUMBER == FXRT_NUMBER_FIXED
typedef int64_t bvh_t; /* a distance along a ray in ulps, beyond the fx_real range */
#else
typedef fx_real bvh_t;
#endif

#define BVH_STACK (FXRT_BVH_MAX_DEPTH + 1)

typedef struct bvh_ray {
    bvh_t origin[3];
    fx_real inv[3]; /* 1 / direction, where mode is 1 */
    fx_real dir[3];
    uint8_t mode[3]; /* 0: a zero component, 1: by the reciprocal, 2: divide (fixed) or skip */
#if FXRT_NUMBER == FXRT_NUMBER_FIXED
    uint8_t fast;     /* every mode 1: box_enter_fast */
    /* byte offsets in a node of the side of each slab the ray enters (lo, or hi
     * for a negative component) and of the side it leaves */
    uint8_t near_side[3], far_side[3];
    int64_t slack[3]; /* a bound on the rounding of a slab distance, in ulps */
    /* origin x inv, and minus / plus the slack, in Q32: a slab's sides are at
     * side x inv - enter_offset and side x inv - leave_offset */
    int64_t enter_offset[3], leave_offset[3];
#endif
} bvh_ray;

#if FXRT_NUMBER == FXRT_NUMBER_FIXED
#define SMALL_DIRECTION 256 /* ulps: below, the reciprocal (over 256) is divided instead */
#else
#define SMALL_DIRECTION FX_CONST(1e-12) /* below, the slab is not tested (always safe) */
#endif

#if FXRT_NUMBER == FXRT_NUMBER_FIXED
static size_t lo_offset(int a) { return offsetof(fxrt_bvh_node, lo) + (size_t)a * sizeof(fx_real); }
static size_t hi_offset(int a) { return offsetof(fxrt_bvh_node, hi) + (size_t)a * sizeof(fx_real); }
FXRT__STATIC_ASSERT(sizeof(fxrt_bvh_node) <= 255, node_offsets_fit_a_byte);
#endif

/* 1 / d for the slab test.  Fixed: 2^32 / |d| truncated, by one 32-bit divide
 * (a 64-bit one takes twice as long, and the cores without a divider call a
 * routine either way): for |d| >= SMALL_DIRECTION at most 2^24, and within one
 * ulp of the true reciprocal, which the slack allows for. */
static fx_real slab_reciprocal(fx_real d)
{
#if FXRT_NUMBER == FXRT_NUMBER_FIXED
    uint32_t m = d < 0 ? 0u - (uint32_t)d : (uint32_t)d;
    fx_real q = (fx_real)(UINT32_MAX / m);
    return d < 0 ? -q : q;
#else
    return fx_recip(d);
#endif
}

/* One axis of ray_setup: origin o, direction d. */
FX_INLINE void axis_setup(bvh_ray *r, int a, fx_real o, fx_real d, const fxrt_bvh_node *root)
{
    r->origin[a] = (bvh_t)o;
    r->dir[a] = d;
    r->inv[a] = 0;
    if (d == 0)
        r->mode[a] = 0;
    else if (fx_abs(d) < SMALL_DIRECTION)
        r->mode[a] = 2;
    else {
        r->mode[a] = 1;
        r->inv[a] = slab_reciprocal(d);
    }
#if FXRT_NUMBER == FXRT_NUMBER_FIXED
    {
        /* Every box of a tree from fxrt_bvh_build lies in the root's, so
         * |box - origin| <= reach, and the error of a slab distance (below)
         * is at most reach / 2^16 + 2 ulps for every node. */
        int64_t lo = (int64_t)root->lo[a] - o, hi = (int64_t)root->hi[a] - o;
        int64_t reach = (lo < 0 ? -lo : lo) > (hi < 0 ? -hi : hi) ? (lo < 0 ? -lo : lo) : (hi < 0 ? -hi : hi);
        int64_t at = fx__mul_s64(o, r->inv[a]);
        r->slack[a] = (reach >> 16) + 2;
        r->near_side[a] = (uint8_t)(d < 0 ? hi_offset(a) : lo_offset(a));
        r->far_side[a] = (uint8_t)(d < 0 ? lo_offset(a) : hi_offset(a));
        r->enter_offset[a] = at + r->slack[a] * 65536;
        r->leave_offset[a] = at - r->slack[a] * 65536;
    }
#else
    (void)root;
#endif
}

/* The three axes written out: the loop over them cost a third of the setup. */
static void ray_setup(bvh_ray *r, const fxrt_ray *ray, const fxrt_bvh_node *root)
{
    axis_setup(r, 0, ray->origin.x, ray->direction.x, root);
    axis_setup(r, 1, ray->origin.y, ray->direction.y, root);
    axis_setup(r, 2, ray->origin.z, ray->direction.z, root);
#if FXRT_NUMBER == FXRT_NUMBER_FIXED
    r->fast = (uint8_t)(r->mode[0] == 1 && r->mode[1] == 1 && r->mode[2] == 1);
#endif
}

#if FXRT_NUMBER == FXRT_NUMBER_FIXED
/* box_enter for a ray without small direction components, the common case: per
 * axis one product for each side, in Q32 so that nothing is shifted and the
 * slack is part of the ray's offsets.  |side| < 2^31 and |inv| <= 2^24, so the
 * products fit; the reciprocal is off by at most one ulp, the distance so by at
 * most |side - origin| / 2^16 ulps, which the slack bounds. */
FX_INLINE fx_real node_side(const fxrt_bvh_node *n, uint8_t offset)
{
    return *(const fx_real *)(const void *)((const char *)n + offset);
}

/* One slab, narrowing [*t_lo, *t_hi] (Q32). */
FX_INLINE void slab(const bvh_ray *r, const fxrt_bvh_node *n, int a, int64_t *t_lo, int64_t *t_hi)
{
    int64_t x = fx__mul_s64(node_side(n, r->near_side[a]), r->inv[a]) - r->enter_offset[a];
    int64_t y = fx__mul_s64(node_side(n, r->far_side[a]), r->inv[a]) - r->leave_offset[a];
    *t_lo = x > *t_lo ? x : *t_lo;
    *t_hi = y < *t_hi ? y : *t_hi;
}

FX_INLINE int box_enter_fast(const bvh_ray *r, const fxrt_bvh_node *n, bvh_t *enter, bvh_t t_hi)
{
    int64_t lo = *enter * 65536, hi = t_hi * 65536;
    slab(r, n, 0, &lo, &hi);
    slab(r, n, 1, &lo, &hi);
    slab(r, n, 2, &lo, &hi);
    if (lo > hi)
        return 0;
    *enter = lo >> 16; /* floored: still a lower bound */
    return 1;
}
#endif

/* Whether the ray meets the box with t in [*enter, t_hi]; *enter comes in as the
 * lower bound and goes out as the (widened) distance of entry. */
static int box_enter(const bvh_ray *r, const fxrt_bvh_node *n, bvh_t *enter, bvh_t t_hi)
{
    bvh_t t_lo = *enter;
    int a;
    for (a = 0; a < 3; a++) {
        bvh_t nl = (bvh_t)n->lo[a] - r->origin[a], nh = (bvh_t)n->hi[a] - r->origin[a], x, y;
        if (r->mode[a] == 0) {
            if (nl > 0 || nh < 0)
                return 0;
            continue;
        }
#if FXRT_NUMBER == FXRT_NUMBER_FIXED
        if (r->mode[a] == 1) {
            /* |nl|, |nh| < 2^33 and |inv| <= 2^24: the products fit; the
             * reciprocal is off by at most one ulp, so the distance by at most
             * |n| / 2^16 ulps, and the shift floors by less than one. */
            int64_t el = ((nl < 0 ? -nl : nl) >> 16) + 2, eh = ((nh < 0 ? -nh : nh) >> 16) + 2;
            x = (nl * r->inv[a]) >> 16;
            y = (nh * r->inv[a]) >> 16;
            if (r->inv[a] > 0) {
                x -= el;
                y += eh;
            } else {
                bvh_t s = x + el;
                x = y - eh;
                y = s;
            }
        } else {
            /* |n| 2^16 < 2^49; the quotient truncates by less than one ulp */
            x = (nl * 65536) / r->dir[a];
            y = (nh * 65536) / r->dir[a];
            if (r->dir[a] > 0) {
                x -= 2;
                y += 2;
            } else {
                bvh_t s = x + 2;
                x = y - 2;
                y = s;
            }
        }
#else
        if (r->mode[a] == 2)
            continue;
        x = nl * r->inv[a];
        y = nh * r->inv[a];
        if (r->inv[a] < 0) {
            bvh_t s = x;
            x = y;
            y = s;
        }
        x -= fx_abs(x) * FX_CONST(1.0 / 4096);
        y += fx_abs(y) * FX_CONST(1.0 / 4096);
#endif
        if (x > t_lo)
            t_lo = x;
        if (y < t_hi)
            t_hi = y;
        if (t_lo > t_hi)
            return 0;
    }
    *enter = t_lo;
    return 1;
}

/* The bound and result of one test */
typedef struct bvh_probe {
    fx_real t;
    fx_vec3 normal; /* of a patch hit */
} bvh_probe;

FX_INLINE int test_ref(const fxrt_scene *scene, const fxrt_bvh_ref *ref, const fxrt_ray *ray,
                       int shadow, bvh_probe *probe)
{
    return fxrt__hit_primitive(scene, ref->kind, ref->index, shadow, ray, &probe->t, &probe->normal);
}

FX_INLINE fx_real next_up(fx_real t)
{
#if FXRT_NUMBER == FXRT_NUMBER_FIXED
    return t < FX_MAX ? t + 1 : t;
#elif defined(__AVR__) /* avr-libc has no nextafter (C99); its float is IEEE binary32 */
    int e;
    if (!(t > 0 && t < FX_MAX)) /* distances are positive: a bound that is only safe */
        return t + (fx_real)FLT_MIN;
    (void)FX__M(frexp)(t, &e); /* t = m 2^e, 1/2 <= m < 1: one ulp is 2^(e - 24) */
    return t + (fx_real)FX__M(ldexp)(1, e - 24);
#else
    return FX__M(nextafter)(t, FX_MAX);
#endif
}

/* Tests refs[first, first + count) for the nearest hit. */
static int nearest_in(const fxrt_scene *scene, const fxrt_ray *ray, fxrt__bvh_query *q,
                      uint32_t first, uint32_t count)
{
    const fxrt_bvh *bvh = scene->bvh;
    uint32_t i;
    int changed = 0;
    if (first > bvh->ref_count || count > bvh->ref_count - first)
        return 0;
    for (i = first; i < first + count; i++) {
        FXRT_SCENE_ENTRY(fxrt_bvh_ref, ref, &bvh->refs[i]);
        /* one ulp beyond the best, so a tie is found and goes to the earlier primitive */
        bvh_probe probe;
        probe.t = q->found ? next_up(q->t) : q->t;
        if (q->counts && ref->kind < 5)
            q->counts->tests[ref->kind]++;
        if (test_ref(scene, ref, ray, 0, &probe) &&
            (!q->found || probe.t < q->t || ref->kind < q->kind ||
             (ref->kind == q->kind && ref->index < q->index))) {
            q->t = probe.t;
            q->kind = ref->kind;
            q->index = ref->index;
            q->found = 1;
            if (ref->kind == FXRT_KIND_PATCH)
                q->patch_normal = probe.normal;
            changed = 1;
        }
    }
    return changed;
}

typedef struct bvh_entry {
    uint32_t node;
    fx_real enter; /* clamped to the fx_real range: compared with hit distances only */
} bvh_entry;

FX_INLINE fx_real clamp_enter(bvh_t e)
{
#if FXRT_NUMBER == FXRT_NUMBER_FIXED
    return e > FX_MAX ? FX_MAX : e < FX_MIN ? FX_MIN : (fx_real)e;
#else
    return e;
#endif
}

/* box_enter, counted */
FX_INLINE int box_test(const bvh_ray *r, const fxrt_bvh_node *n, bvh_t *enter, bvh_t t_hi,
                       fxrt_counts *counts)
{
    if (counts)
        counts->box_tests++;
#if FXRT_NUMBER == FXRT_NUMBER_FIXED
    if (r->fast)
        return box_enter_fast(r, n, enter, t_hi);
#endif
    return box_enter(r, n, enter, t_hi);
}

/* box_test of child `i` of the tree, read through the scene's accessor where
 * it is tested (not before the other child's test: a pointer kept across it
 * costs gcc a register, 3% of a BVH scene on Cortex-M3) */
FX_INLINE int child_test(const bvh_ray *r, const fxrt_bvh *bvh, uint32_t i, bvh_t *enter, bvh_t t_hi,
                         fxrt_counts *counts)
{
    FXRT_SCENE_ENTRY(fxrt_bvh_node, child, &bvh->nodes[i]);
    return box_test(r, child, enter, t_hi, counts);
}

int fxrt__bvh_nearest(const fxrt_scene *scene, const fxrt_ray *ray, fxrt__bvh_query *q)
{
    const fxrt_bvh *bvh = scene->bvh;
    bvh_entry stack[BVH_STACK];
    bvh_ray r;
    uint32_t sp = 0, node = 0;
    bvh_t enter = (bvh_t)ray->t_min;
    int changed = 0;
    if (bvh->node_count == 0)
        return 0;
    {
        FXRT_SCENE_ENTRY(fxrt_bvh_node, root, &bvh->nodes[0]);
        ray_setup(&r, ray, root);
        if (!box_test(&r, root, &enter, (bvh_t)q->t, q->counts))
            return 0;
    }
    for (;;) {
        FXRT_SCENE_ENTRY(fxrt_bvh_node, n, &bvh->nodes[node]);
        if (q->counts)
            q->counts->node_visits++;
        if (n->count == 0 && n->index < bvh->node_count - 1 && n->index > node) {
            bvh_t e0 = (bvh_t)ray->t_min, e1 = e0;
            int h0 = child_test(&r, bvh, n->index, &e0, (bvh_t)q->t, q->counts);
            int h1 = child_test(&r, bvh, n->index + 1, &e1, (bvh_t)q->t, q->counts);
            if (h0 && h1) {
                uint32_t near = e1 < e0 ? n->index + 1 : n->index;
                if (sp == BVH_STACK) /* a tree not from fxrt_bvh_build: test everything */
                    return nearest_in(scene, ray, q, 0, bvh->ref_count) || changed;
                stack[sp].node = near == n->index ? n->index + 1 : n->index;
                stack[sp].enter = clamp_enter(near == n->index ? e1 : e0);
                sp++;
                node = near;
                continue;
            }
            if (h0 || h1) {
                node = h0 ? n->index : n->index + 1;
                continue;
            }
        } else if (n->count > 0)
            changed |= nearest_in(scene, ray, q, n->index, n->count);
        /* the next pending node the best hit so far does not rule out */
        for (;;) {
            if (sp == 0)
                return changed;
            sp--;
            if (stack[sp].enter <= q->t)
                break;
        }
        node = stack[sp].node;
    }
}

#define NO_REF 0xFFFFFFFFu

/* The first reference of leaf n that blocks the feeler, or NO_REF. */
static uint32_t blocked_in(const fxrt_scene *scene, const fxrt_ray *ray, fx_real t_max,
                           int32_t skip_sphere, const fxrt_bvh_node *n, fxrt_counts *counts)
{
    const fxrt_bvh *bvh = scene->bvh;
    uint32_t i, end;
    if (n->index > bvh->ref_count || n->count > bvh->ref_count - n->index)
        return NO_REF;
    end = n->index + n->count;
    for (i = n->index; i < end; i++) {
        FXRT_SCENE_ENTRY(fxrt_bvh_ref, ref, &bvh->refs[i]);
        bvh_probe probe;
        probe.t = t_max;
        if (ref->kind == FXRT_KIND_SPHERE && (int64_t)ref->index == (int64_t)skip_sphere)
            continue;
        if (counts && ref->kind < 5)
            counts->tests[ref->kind]++;
        if (test_ref(scene, ref, ray, 1, &probe))
            return i;
    }
    return NO_REF;
}

/* Whether reference i (or NO_REF) blocks; names it in *found. */
FX_INLINE int blocking(const fxrt_bvh *bvh, uint32_t i, fxrt_occluder *found)
{
    if (i >= bvh->ref_count)
        return 0;
    FXRT_SCENE_ENTRY(fxrt_bvh_ref, ref, &bvh->refs[i]);
    *found = fxrt__occluder(ref->kind, ref->index);
    return 1;
}

int fxrt__bvh_blocked(const fxrt_scene *scene, const fxrt_ray *ray, fx_real t_max,
                      int32_t skip_sphere, fxrt_occluder *found, fxrt_counts *counts)
{
    const fxrt_bvh *bvh = scene->bvh;
    uint32_t stack[BVH_STACK];
    bvh_ray r;
    uint32_t sp = 0;
    if (bvh->node_count == 0)
        return 0;
    {
        FXRT_SCENE_ENTRY(fxrt_bvh_node, root, &bvh->nodes[0]);
        ray_setup(&r, ray, root);
    }
    stack[sp++] = 0;
    while (sp > 0) {
        uint32_t at = stack[--sp];
        FXRT_SCENE_ENTRY(fxrt_bvh_node, n, &bvh->nodes[at]);
        bvh_t enter = (bvh_t)ray->t_min;
        if (!box_test(&r, n, &enter, (bvh_t)t_max, counts))
            continue;
        if (counts)
            counts->node_visits++;
        if (n->count > 0) {
            if (blocking(bvh, blocked_in(scene, ray, t_max, skip_sphere, n, counts), found))
                return 1;
        } else if (n->index < bvh->node_count - 1 && n->index > at) {
            if (sp + 2 > BVH_STACK) { /* not from fxrt_bvh_build: test every leaf */
                fxrt_bvh_node all;
                all.index = 0;
                all.count = bvh->ref_count;
                return blocking(bvh, blocked_in(scene, ray, t_max, skip_sphere, &all, counts), found);
            }
            stack[sp++] = n->index + 1;
            stack[sp++] = n->index;
        }
    }
    return 0;
}
#else
/* left out with FXRT_BVH 0: scene.c never asks (its scenes have no tree) */
int fxrt__bvh_nearest(const fxrt_scene *scene, const fxrt_ray *ray, fxrt__bvh_query *q)
{
    (void)scene;
    (void)ray;
    (void)q;
    return 0;
}

int fxrt__bvh_blocked(const fxrt_scene *scene, const fxrt_ray *ray, fx_real t_max,
                      int32_t skip_sphere, fxrt_occluder *found, fxrt_counts *counts)
{
    (void)scene;
    (void)ray;
    (void)t_max;
    (void)skip_sphere;
    (void)found;
    (void)counts;
    return 0;
}
#endif
