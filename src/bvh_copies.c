/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* bvh_copies.c - copies: primitives no box can tell apart, which the BVH
 * build (bvh_build.c) sorts and keeps one of in a leaf. */
#include "bvh_internal.h"
#include "primitive.h"

#if FXRT_BVH
#if FXRT_NUMBER != FXRT_NUMBER_FIXED
#include <string.h>
#endif

/* An order of numbers as stored, with 0 exactly for the same bits: for two
 * primitives of the same numbers every routine computes the same. */
static int order_real(fx_real a, fx_real b)
{
#if FXRT_NUMBER == FXRT_NUMBER_FIXED
    return (a > b) - (a < b);
#else
    return memcmp(&a, &b, sizeof a); /* -0 and 0 apart, as a sum may keep them */
#endif
}

static int order_vec(fx_vec3 a, fx_vec3 b)
{
    int c = order_real(a.x, b.x);
    if (c == 0)
        c = order_real(a.y, b.y);
    return c != 0 ? c : order_real(a.z, b.z);
}

/* Seen from both sides (1), the front only (0), or a material beyond the array (2). */
static int sides(const fxrt_scene *scene, uint16_t material)
{
    return material < scene->material_count && scene->materials ? fxrt__two_sided(scene, material) : 2;
}

/* An order of primitives by kind, numbers and sides, 0 for copies: the same
 * kind, the same numbers and the same sides, which every ray meets at the same
 * t or not at all (the material aside, which goes with the lower index). */
static int order_shape(const fxrt_scene *scene, const fxrt_bvh_ref *a, const fxrt_bvh_ref *b)
{
    int c = (a->kind > b->kind) - (a->kind < b->kind), k;
    uint16_t ma, mb;
    if (c != 0)
        return c;
    switch (a->kind) {
    case FXRT_KIND_SPHERE: {
        const fxrt_sphere *x = &scene->spheres[a->index], *y = &scene->spheres[b->index];
        c = order_vec(x->center, y->center);
        if (c == 0)
            c = order_real(x->radius, y->radius);
        ma = x->material, mb = y->material;
        break;
    }
    case FXRT_KIND_POLYGON: {
        const fxrt_polygon *x = &scene->polygons[a->index], *y = &scene->polygons[b->index];
        uint32_t i;
        c = (x->count > y->count) - (x->count < y->count);
        for (i = 0; c == 0 && i < x->count; i++)
            c = order_vec(scene->vertices[x->first + i], scene->vertices[y->first + i]);
        ma = x->material, mb = y->material;
        break;
    }
    case FXRT_KIND_PATCH: {
        const fxrt_patch *x = &scene->patches[a->index], *y = &scene->patches[b->index];
        for (k = 0; c == 0 && k < 3; k++) {
            c = order_vec(x->vertex[k], y->vertex[k]);
            if (c == 0)
                c = order_vec(x->normal[k], y->normal[k]);
        }
        ma = x->material, mb = y->material;
        break;
    }
    default: {
        const fxrt_cone *x = &scene->cones[a->index], *y = &scene->cones[b->index];
        c = order_vec(x->base, y->base);
        if (c == 0)
            c = order_vec(x->apex, y->apex);
        if (c == 0)
            c = order_real(x->base_radius, y->base_radius);
        if (c == 0)
            c = order_real(x->apex_radius, y->apex_radius);
        ma = x->material, mb = y->material;
        break;
    }
    }
    return c != 0 ? c : sides(scene, ma) - sides(scene, mb);
}

/* order_shape, then the index */
static int order_ref(const fxrt_scene *scene, const fxrt_bvh_ref *a, const fxrt_bvh_ref *b)
{
    int c = order_shape(scene, a, b);
    return c != 0 ? c : (a->index > b->index) - (a->index < b->index);
}

static void sift_down(const fxrt_scene *scene, fxrt_bvh_ref *r, uint32_t root, uint32_t end)
{
    for (;;) {
        uint32_t child = 2 * root + 1; /* end <= 2^28: no overflow */
        if (child >= end)
            return;
        if (child + 1 < end && order_ref(scene, &r[child], &r[child + 1]) < 0)
            child++;
        if (order_ref(scene, &r[root], &r[child]) >= 0)
            return;
        fxrt__bvh_swap_refs(&r[root], &r[child]);
        root = child;
    }
}

/* Sorts refs[0, count) whose boxes are all alike (heapsort: in place, no
 * recursion) and moves to the front what a ray can tell apart: of each set of
 * copies the first, the lowest index, which wins every tie with the others in
 * the brute-force order, and of spheres the second too, for the shadow feeler
 * that skips one sphere (its light's).  The rest go to the back, in no leaf:
 * a ray that would hit one of them hits the one kept at the same t.  Returns
 * how many are kept. */
uint32_t fxrt__bvh_keep_distinct(const fxrt_scene *scene, fxrt_bvh_ref *r, uint32_t count)
{
    fxrt_bvh_ref prev, cur;
    uint32_t i, kept = 0, run = 0;
    for (i = count / 2; i-- > 0;)
        sift_down(scene, r, i, count);
    for (i = count; i-- > 1;) {
        fxrt__bvh_swap_refs(&r[0], &r[i]);
        sift_down(scene, r, 0, i);
    }
    prev = r[0];
    for (i = 0; i < count; i++) {
        cur = r[i];
        run = i > 0 && order_shape(scene, &prev, &cur) == 0 ? run + 1 : 0;
        prev = cur;
        if (run == 0 || (run == 1 && cur.kind == FXRT_KIND_SPHERE))
            fxrt__bvh_swap_refs(&r[kept++], &r[i]);
    }
    return kept;
}
#else
/* left out with FXRT_BVH 0: no build asks */
uint32_t fxrt__bvh_keep_distinct(const fxrt_scene *scene, fxrt_bvh_ref *r, uint32_t count)
{
    (void)scene;
    (void)r;
    return count;
}
#endif
