/* trace.c - the Whitted ray tree as a loop over an explicit stack.
 *
 * The lecture's traceRay, without recursion:
 *
 *     push the eye ray
 *     while a ray is pending:
 *         pop it; find the nearest hit          (none: add its weight x background)
 *         attenuate by the medium it crossed    (Lambert-Beer)
 *         add its weight x the local colour     (ambient, shadow feelers, Phong)
 *         push the reflected ray                (weight x kr)
 *         push the refracted ray, unless total internal reflection (weight x kt)
 *
 * A ray's weight is the product of the coefficients on its path, so the pixel is
 * the sum of weight x local colour over the tree, which is what the recursion
 * computes.  Given a tree (fxrt_ray_tree.h), each ray is recorded as it is taken
 * from the stack, with what it hit and that sum's term: the records show the
 * tree that made the pixel.
 *
 * The stack's bound.  Depth-first, the stack is ordered by level, with at most
 * one ray of each level below its top one and at most two of the top one.  A
 * ray of level d has children (two at most, of level d + 1) only when d < depth,
 * so once they are pushed the stack holds at most one ray of each level
 * 2..d and two of d + 1: d + 1 <= depth <= FXRT_MAX_DEPTH rays; depth is
 * clamped to FXRT_MAX_DEPTH below, and that clamp is what bounds every write.
 */
#include "shade.h"

/* A flag in pending_ray.kind: the ray travels inside the material `medium`.  A
 * flag, not a reserved material index, so that all 65536 indices of a uint16_t
 * are materials. */
#define INSIDE 0x80u
#define KIND_OF(k) ((k) & 0x7Fu)

typedef struct pending_ray {
    fxrt_ray ray;
    fx_vec3 weight;
    uint16_t medium; /* with INSIDE: the material of the object the ray travels inside */
    uint8_t depth;   /* the eye ray is 1 */
    uint8_t kind;    /* enum fxrt_ray_kind, | INSIDE */
} pending_ray;

#define TRACE_STACK_SIZE (FXRT_MAX_DEPTH + 1) /* one more than the bound above shows */
FXRT_STATIC_ASSERT(TRACE_STACK_SIZE >= FXRT_MAX_DEPTH, trace_stack_holds_the_deepest_tree);
FXRT_STATIC_ASSERT(FXRT_MAX_DEPTH < 255, depth_fits_pending_ray_depth);

static int worth_tracing(fx_vec3 w, fx_real min_weight)
{
    fx_real largest = fx_max(w.x, fx_max(w.y, w.z));
    return largest >= min_weight && largest > 0;
}

/* e^(-alpha t) per channel: what a medium lets through over a distance t */
static fx_vec3 beer_lambert(fx_vec3 absorption, fx_real t)
{
    return fx_vec3_make(fx_exp(fx_neg(fx_mul(absorption.x, t))),
                        fx_exp(fx_neg(fx_mul(absorption.y, t))),
                        fx_exp(fx_neg(fx_mul(absorption.z, t))));
}

#if FXRT_STATS
static void count_ray(fxrt_stats *stats, const pending_ray *r, int hit)
{
    if (KIND_OF(r->kind) == FXRT_RAY_PRIMARY) {
        stats->primary_rays++;
        stats->primary_hits += (uint64_t)hit;
    } else {
        if (KIND_OF(r->kind) == FXRT_RAY_REFLECTED)
            stats->reflected_rays++;
        else
            stats->refracted_rays++;
        stats->secondary_hits += (uint64_t)hit;
    }
}
#endif

/* Starts the record of a ray taken from the stack, if there is room; returns
 * its number (which its children and shadow rays name) either way. */
static uint32_t record_ray(fxrt_ray_tree *tree, const pending_ray *r, uint32_t parent)
{
    uint32_t number;
    fxrt_ray_record *rec = fxrt__ray_tree_add(tree, &number);
    if (rec) {
        rec->ray = r->ray;
        rec->parent = parent;
        rec->light = FXRT_RECORD_NONE;
        rec->kind = (uint8_t)KIND_OF(r->kind);
        rec->depth = r->depth;
    }
    return number;
}

/* What record `number` says of its ray's hit (found or not) and its colour. */
static void record_hit(fxrt_ray_tree *tree, uint32_t number, const fxrt_hit *hit, int found,
                       const fx_vec3 *weight, const fx_vec3 *color)
{
    fxrt_ray_record *rec;
    if (number >= tree->count)
        return; /* not kept */
    rec = &tree->records[number];
    rec->t = found ? hit->t : FX_MAX;
    rec->primitive = found ? hit->index : FXRT_RECORD_NONE;
    rec->hit_kind = found ? hit->kind : 0;
    rec->material = found ? hit->material : 0;
    rec->hit = (uint8_t)(found != 0);
    rec->weight = *weight;
    rec->color = *color;
}

fx_vec3 fxrt_trace(const fxrt_scene *scene, const fxrt_ray *eye, const fxrt_trace_options *options,
                   fxrt_shadow_cache *cache, fxrt_stats *stats, fxrt_ray_tree *tree)
{
    pending_ray stack[TRACE_STACK_SIZE];
    /* beside the stack, not in it, so that a pending ray stays 44 bytes, which
     * Cortex-M0 copies without a call: the record numbers of their parents */
    uint32_t parent[TRACE_STACK_SIZE];
    unsigned pending = 0;
    uint32_t depth = options->depth < FXRT_MAX_DEPTH ? options->depth : FXRT_MAX_DEPTH;
    fx_vec3 pixel = fx_vec3_make(0, 0, 0);
    /* the work of the whole tree, counted only for stats: zeroing counters per
     * ray would cost more than the tests of a small scene */
    fxrt__tally tally;
#if FXRT_STATS
    fxrt_counts counts;
    int k;
#endif
    tally.stats = stats;
    tally.counts = 0;
    if (!FXRT_RAY_TREE) /* compiled out: every test of it below goes */
        tree = 0;
    tally.tree = tree;
    tally.parent = FXRT_RECORD_NONE;
#if FXRT_STATS
    if (stats) {
        for (k = 0; k < 5; k++)
            counts.tests[k] = 0;
        counts.box_tests = counts.node_visits = 0;
        tally.counts = &counts;
    }
#endif
    stack[0].ray = *eye;
    stack[0].weight = fx_vec3_make(FX_ONE, FX_ONE, FX_ONE);
    parent[0] = FXRT_RECORD_NONE;
    stack[0].medium = 0;
    stack[0].depth = 1;
    stack[0].kind = FXRT_RAY_PRIMARY;
    pending = 1;

    while (pending > 0) {
        pending_ray r = stack[--pending];
        const fxrt_material *m;
        fxrt_hit hit;
        fx_vec3 n, d = r.ray.direction;
        fx_real kr, kt, cos_i, eta, cos_t = 0;
        fx_vec3 refracted = d;
        fxrt_occluder *shadow_cache;
        fx_vec3 color;
        int leaving, refracts, found;

        if (tree) /* its number: what its shadow rays and children name */
            tally.parent = record_ray(tree, &r, parent[pending]);
        found = fxrt_scene_hit(scene, &r.ray, FX_MAX, &hit, tally.counts);
#if FXRT_STATS
        if (stats)
            count_ray(stats, &r, found);
#endif
        if (!found) {
            color = fx_vec3_mul(r.weight, scene->background);
            pixel = fx_vec3_add(pixel, color);
            if (tree)
                record_hit(tree, tally.parent, &hit, 0, &r.weight, &color);
            continue;
        }
        if (r.kind & INSIDE)
            r.weight = fx_vec3_mul(r.weight, beer_lambert(scene->materials[r.medium].absorption, hit.t));

        /* the normal facing the ray: flipped when the ray leaves the object */
        n = hit.normal;
        leaving = fx_vec3_dot(n, d) > 0;
        if (leaving)
            n = fx_vec3_neg(n);
        m = &scene->materials[hit.material];
        shadow_cache = cache && r.depth <= FXRT_SHADOW_CACHE_LEVELS ? cache->last[r.depth - 1] : 0;
        if (tree)
            tally.weight = r.weight; /* what its shadow rays' records say */
        color = fx_vec3_mul(r.weight, fxrt_shade_local(scene, &hit, &n, &d, shadow_cache, &tally));
        pixel = fx_vec3_add(pixel, color);
        if (tree)
            record_hit(tree, tally.parent, &hit, 1, &r.weight, &color);
        if (r.depth >= depth)
            continue;

        /* split the light between the mirror and the refracted ray */
        kr = m->reflect;
        kt = m->transmit;
        refracts = 0;
        if (kt > 0) {
            eta = leaving ? m->ior : fx_div(FX_ONE, m->ior); /* n1 / n2 */
            cos_i = fx_neg(fx_vec3_dot(d, n));
            refracts = fxrt_refract(&d, &n, eta, &refracted, &cos_t);
            if (m->fresnel != FXRT_FRESNEL_OFF) {
                fx_real f = refracts ? fxrt_fresnel(m->fresnel, cos_i, cos_t, eta) : FX_ONE;
                kr = fx_add(kr, fx_mul(kt, f));
                kt = fx_mul(kt, fx_sub(FX_ONE, f));
            }
        }
        if (refracts && kt > 0) {
            pending_ray *c = &stack[pending];
            c->weight = fx_vec3_scale(r.weight, kt);
            if (worth_tracing(c->weight, options->min_weight)) {
                c->ray.origin = fx_vec3_sub(hit.point, fxrt_surface_offset(n));
                c->ray.direction = refracted;
                c->ray.t_min = 0;
                if (tree)
                    parent[pending] = tally.parent;
                c->medium = hit.material;
                c->depth = (uint8_t)(r.depth + 1);
                c->kind = (uint8_t)(leaving ? FXRT_RAY_REFRACTED : FXRT_RAY_REFRACTED | INSIDE);
                pending++;
            }
        }
        if (kr > 0) {
            pending_ray *c = &stack[pending];
            c->weight = fx_vec3_scale(r.weight, kr);
            if (worth_tracing(c->weight, options->min_weight)) {
                c->ray.origin = fx_vec3_add(hit.point, fxrt_surface_offset(n));
                c->ray.direction = fxrt_reflect(d, n);
                c->ray.t_min = 0;
                if (tree)
                    parent[pending] = tally.parent;
                c->medium = r.medium;
                c->depth = (uint8_t)(r.depth + 1);
                c->kind = (uint8_t)(FXRT_RAY_REFLECTED | (r.kind & INSIDE));
                pending++;
            }
        }
    }
    if (tree)
        tree->sample++; /* the next eye ray's records */
#if FXRT_STATS
    if (stats) {
        for (k = 0; k < 5; k++)
            stats->tests[k] += counts.tests[k];
        stats->box_tests += counts.box_tests;
        stats->node_visits += counts.node_visits;
    }
#endif
    return pixel;
}
