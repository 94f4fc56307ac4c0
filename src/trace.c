/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* trace.c - the Whitted ray tree as a loop over an explicit stack.
 *
 * The lecture's traceRay, without recursion:
 *
 *     push the eye ray
 *     while a ray is pending:
 *         pop it; find the nearest hit          (none: add its weight x background)
 *         attenuate by the medium it crossed    (Lambert-Beer)
 *         add its weight x the local colour     (ambient, shadow feelers, Phong)
 *         push the refracted ray, unless total internal reflection (weight x kt)
 *         push the reflected ray                (weight x kr)
 *
 * A child that would carry less than options->min_weight, or nothing, is not
 * pushed.  The SPD's test procedure (options->spd) pushes every child whatever
 * its weight, and a mirror ray at every transmitting surface too, of weight 0
 * where it carries nothing (no Fresnel terms): the tree its statistics count.
 *
 * A ray's weight is the product of the coefficients on its path, so the pixel is
 * the sum of weight x local colour over the tree, which is what the recursion
 * computes.  Given a tree (fxrt_ray_tree.h), each ray is recorded as it is taken
 * from the stack, with what it hit and that sum's term: the records show the
 * tree that made the pixel.
 *
 * Distribution ray tracing changes three steps, never the shape of the loop:
 * area lights send several feelers (shade.c), a glossy mirror ray goes in a
 * random direction of its lobe, and at a dispersive material the refracted ray
 * is FXRT_BANDS rays, one per band of wavelength (split_into_bands).  Their
 * random numbers come from each ray's seed, the eye ray's mixed with the branch
 * taken at every level (fxrt_random.h).
 *
 * The stack's bound.  Depth-first: when a ray of level d is taken, the stack
 * holds, for each level 2..d of its path, the siblings of the path's ray there
 * that are still pending.  Children are pushed only when d < depth.  An ordinary
 * ray has two children, the refracted pushed first, so a path through the
 * reflected one leaves at most one pending: one per level.  A split has a
 * mirror ray, pushed first, and up to FXRT_BANDS bands: a path through a band
 * leaves at most FXRT_BANDS pending (the other bands and the mirror ray), one
 * through the mirror ray none.  Bands never split again, so a path has at most
 * one such level.  After a ray of level d pushes its children the stack holds
 * at most (d - 1) + FXRT_BANDS - 1 + 2 (it is a band's descendant) or
 * (d - 1) + FXRT_BANDS + 1 (it splits): d + FXRT_BANDS rays, with d < depth,
 * so at most depth - 1 + FXRT_BANDS <= FXRT_MAX_DEPTH + FXRT_BANDS - 1 (and
 * depth without dispersion): one less than FXRT_TRACE_STACK.  depth is clamped
 * to FXRT_MAX_DEPTH below, and that clamp is what bounds every write.  The
 * bound counts every child a ray can have; the weights (or the SPD's tree,
 * which ignores them) only decide which of them are pushed, so it holds in both
 * modes.
 */
#include "fx_internal.h"
#include "scene_read.h"
#include "shade.h"

/* pending_ray.kind: an enum fxrt_ray_kind in the low two bits, the wavelength
 * band (1..FXRT_BANDS, 0: all light) above them, and a flag: the ray travels
 * inside the material `medium`.  A flag, not a reserved material index, so that
 * all 65536 indices of a uint16_t are materials. */
#define INSIDE 0x80u
#define BAND_SHIFT 2
#define KIND_OF(k) ((k) & 0x3u)
#define BAND_OF(k) (((k) >> BAND_SHIFT) & 0x1Fu)
/* Whether rays carry random numbers: only glossy mirror rays and area lights'
 * feelers use them (a build without both keeps no seeds past the eye ray's). */
#define SEEDED (FXRT_GLOSS || FXRT_AREA_LIGHTS)

/* 44 bytes, which Cortex-M0 copies without a call. */
typedef struct pending_ray {
    fxrt_ray ray;
    fx_vec3 weight;
    uint16_t medium; /* with INSIDE: the material of the object the ray travels inside */
    uint8_t depth;   /* the eye ray is 1 */
    uint8_t kind;    /* enum fxrt_ray_kind | band << BAND_SHIFT | INSIDE */
} pending_ray;

FXRT__STATIC_ASSERT(FXRT_TRACE_STACK >= FXRT_MAX_DEPTH + (FXRT_DISPERSION ? FXRT_BANDS - 1 : 0),
                    trace_stack_holds_the_deepest_tree);
FXRT__STATIC_ASSERT(FXRT_MAX_DEPTH < 255, depth_fits_pending_ray_depth);
FXRT__STATIC_ASSERT(FXRT_BANDS < 32 && (KIND_OF(0xFFu) | 0x1Fu << BAND_SHIFT) < INSIDE, kind_band_and_flag_fit);

/* The helpers below are inline (FX_INLINE): each is used by the ordinary step and
 * by split_into_bands, and as calls they cost Cortex-M3 5% of a Whitted render. */

/* The pending rays, and what pushing one needs to know. */
typedef struct tree_walk {
    pending_ray stack[FXRT_TRACE_STACK];
    /* beside the stack, not in it, so that a pending ray stays 44 bytes: the
     * record numbers of their parents, and their random numbers' seeds (the eye
     * ray's, then mixed with the branch taken at each level) */
    uint32_t parent[FXRT_TRACE_STACK];
    uint32_t seed[FXRT_TRACE_STACK];
    unsigned pending;
    fx_real min_weight;
    int recording;
    uint8_t spd; /* every child, whatever its weight (options->spd) */
} tree_walk;

/* What a ray found where it hit, for its children. */
typedef struct surface {
    const fxrt_material *m;
    const fx_vec3 *point; /* the hit's */
    const fx_vec3 *d;     /* the ray's direction */
    fx_vec3 n;            /* facing the ray */
    uint32_t number; /* of the ray's record */
    uint32_t seed;   /* of the ray's random numbers */
    uint16_t material;
    uint8_t leaving; /* the ray leaves the object: n was flipped */
} surface;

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

/* Slot i of the stack as a child of r on `branch` carrying `weight`: its weight,
 * depth, seed (r's, mixed with the branch) and parent filled in. */
FX_INLINE pending_ray *child_at(tree_walk *w, unsigned i, const pending_ray *r, const surface *s, fx_vec3 weight,
                                uint32_t branch)
{
    pending_ray *c = &w->stack[i];
    if (w->recording)
        w->parent[i] = s->number;
    if (SEEDED)
        w->seed[i] = fxrt__random_child(s->seed, branch);
    c->weight = weight;
    c->depth = (uint8_t)(r->depth + 1);
    return c;
}

/* The next slot of the stack as such a child; NULL when it would carry too
 * little to be worth tracing (never in the SPD's tree). */
FX_INLINE pending_ray *push_child(tree_walk *w, const pending_ray *r, const surface *s, fx_vec3 weight,
                                  uint32_t branch)
{
    if (!worth_tracing(weight, w->min_weight) && !w->spd)
        return 0;
    return child_at(w, w->pending++, r, s, weight, branch);
}

/* The mirror ray of r into slot c: the mirror direction, or with a glossy
 * material a random one of its lobe around it. */
FX_INLINE void fill_reflected(pending_ray *c, const pending_ray *r, const surface *s)
{
    fx_vec3 mirror = fxrt__reflect(*s->d, s->n);
    c->ray.origin = fx_vec3_add(*s->point, fxrt__surface_offset(s->n));
    c->ray.direction = FXRT_GLOSS && s->m->gloss > 0
                           ? fxrt__glossy(mirror, s->n, s->m->gloss, fxrt__random(s->seed, FXRT__RANDOM_GLOSS))
                           : mirror;
    c->ray.t_min = 0;
    c->medium = r->medium;
    c->kind = (uint8_t)(FXRT_RAY_REFLECTED | (r->kind & ~0x3u)); /* its band and medium */
}

/* The refracted ray of r into slot c, of `band`, entering or leaving the object. */
FX_INLINE void fill_refracted(pending_ray *c, const surface *s, fx_vec3 direction, uint32_t band)
{
    c->ray.origin = fx_vec3_sub(*s->point, fxrt__surface_offset(s->n));
    c->ray.direction = direction;
    c->ray.t_min = 0;
    c->medium = s->material;
    c->kind = (uint8_t)(FXRT_RAY_REFRACTED | band << BAND_SHIFT | (s->leaving ? 0u : INSIDE));
}

/* The index of refraction r sees: a band's own in a dispersive material. */
FX_INLINE fx_real index_for(const fxrt_material *m, uint32_t band)
{
    if (!FXRT_DISPERSION || band == 0 || m->abbe <= 0)
        return m->ior;
    return fxrt__band_ior(m->ior, m->abbe, band);
}

/* The mirror ray's weight at s when `t` of the transmitted light gets through:
 * the material's reflection, and the rest of the transmitted light when Fresnel
 * terms say where it goes (without them, light totally reflected is lost). */
FX_INLINE fx_real reflected_share(const fxrt_material *m, fx_real t)
{
    if (t == 0 && m->fresnel == FXRT_FRESNEL_OFF)
        return m->reflect;
    return fx_add(m->reflect, fx_mul(m->transmit, fx_sub(FX_ONE, t)));
}

/* The transmitted share of light refracted at s with n1 / n2 = eta, Fresnel's
 * when asked (the rest is reflected); 0 on total internal reflection, where
 * *direction is not set. */
FX_INLINE fx_real transmitted(const surface *s, fx_real eta, fx_vec3 *direction)
{
    fx_real cos_t;
    if (!fxrt__refract(s->d, &s->n, eta, direction, &cos_t))
        return 0;
    if ((!FXRT_EXACT_FRESNEL && !FXRT_SCHLICK_FRESNEL) || s->m->fresnel == FXRT_FRESNEL_OFF)
        return FX_ONE;
    return fx_sub(FX_ONE, fxrt__fresnel(s->m->fresnel, fx_neg(fx_vec3_dot(*s->d, s->n)), cos_t, eta));
}

/* Light refracted at a dispersive surface splits into FXRT_BANDS rays, one per
 * band of wavelength, each refracted by its own index and carrying its share of
 * the colour; each band's reflected part joins one mirror ray.  The mirror ray
 * is pushed first, below the bands, so that they are traced before it: then
 * the ray being traced never has more than one split's rays pending below it
 * (the bound at the top). */
static void split_into_bands(tree_walk *w, const pending_ray *r, const surface *s)
{
    unsigned mirror = w->pending++; /* its slot, filled once its weight is known */
    fx_vec3 kr = fx_vec3_make(0, 0, 0);
    uint32_t band;
    for (band = 1; band <= FXRT_BANDS; band++) {
        /* (FXRT_DISPERSION 0 never splits; the test lets an unoptimised build
         * link without the bands' table) */
        fx_vec3 share = FXRT_DISPERSION ? fxrt__band_share(band) : r->weight, direction;
        fx_real ior = index_for(s->m, band);
        fx_real t = transmitted(s, s->leaving ? ior : fx_div(FX_ONE, ior), &direction);
        pending_ray *c;
        kr = fx_vec3_add(kr, fx_vec3_scale(share, reflected_share(s->m, t)));
        if (t == 0)
            continue;
        c = push_child(w, r, s, fx_vec3_scale(fx_vec3_mul(r->weight, share), fx_mul(s->m->transmit, t)), 1 + band);
        if (c)
            fill_refracted(c, s, direction, band);
    }
    kr = fx_vec3_mul(r->weight, kr);
    if (worth_tracing(kr, w->min_weight) || w->spd) {
        fill_reflected(child_at(w, mirror, r, s, kr, 0), r, s);
    } else { /* no mirror ray: the last band takes its slot */
        w->pending--;
        if (w->pending > mirror) {
            w->stack[mirror] = w->stack[w->pending];
            w->parent[mirror] = w->parent[w->pending];
            w->seed[mirror] = w->seed[w->pending];
        }
    }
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
        rec->band = (uint8_t)BAND_OF(r->kind);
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
    tree_walk w;
    uint32_t depth = options->depth < FXRT_MAX_DEPTH ? options->depth : FXRT_MAX_DEPTH;
    fx_vec3 pixel = fx_vec3_make(0, 0, 0);
    /* the work of the whole tree, counted only for stats: zeroing counters per
     * ray would cost more than the tests of a small scene */
    fxrt__tally tally;
#if FXRT_STATS
    fxrt_counts counts;
    int k;
    unsigned deepest = 1;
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
    w.min_weight = options->min_weight;
    w.recording = tree != 0;
    w.spd = options->spd;
    w.stack[0].ray = *eye;
    w.stack[0].weight = fx_vec3_make(FX_ONE, FX_ONE, FX_ONE);
    w.seed[0] = options->seed;
    w.parent[0] = FXRT_RECORD_NONE;
    w.stack[0].medium = 0;
    w.stack[0].depth = 1;
    w.stack[0].kind = FXRT_RAY_PRIMARY;
    w.pending = 1;

    while (w.pending > 0) {
        pending_ray r = w.stack[--w.pending];
        fxrt_hit hit;
        surface s;
        fx_real kr, kt;
        fxrt_occluder *shadow_cache;
        fx_vec3 color, refracted;
        uint32_t band = BAND_OF(r.kind);
        int found;

        if (tree) /* its number: what its shadow rays and children name */
            tally.parent = record_ray(tree, &r, w.parent[w.pending]);
        found = fxrt_scene_hit(scene, &r.ray, FX_MAX, &hit, tally.counts);
#if FXRT_STATS
        if (stats)
            count_ray(stats, &r, found);
#endif
        if (!found) {
            color = scene->background;
            goto add_color; /* the one weighting and sum of every ray's colour */
        }
        if (FXRT_BEER_LAMBERT && (r.kind & INSIDE)) {
            FXRT_SCENE_ENTRY(fxrt_material, medium, &scene->materials[r.medium]);
            r.weight = fx_vec3_mul(r.weight, beer_lambert(medium->absorption, hit.t));
        }

        /* the normal facing the ray: flipped when the ray leaves the object */
        FXRT_SCENE_ENTRY(fxrt_material, material, &scene->materials[hit.material]);
        s.m = material;
        s.point = &hit.point;
        s.d = &r.ray.direction;
        s.n = hit.normal;
        s.leaving = fx_vec3_dot(s.n, r.ray.direction) > 0;
        if (s.leaving)
            s.n = fx_vec3_neg(s.n);
        s.material = hit.material;
        s.number = tally.parent;
        shadow_cache = cache && r.depth <= FXRT_SHADOW_CACHE_LEVELS ? cache->last[r.depth - 1] : 0;
        if (tree)
            tally.weight = r.weight; /* what its shadow rays' records say */
        s.seed = SEEDED ? w.seed[w.pending] : 0;
        tally.seed = s.seed;
        color = fxrt__shade_local(scene, &hit, &s.n, s.d, shadow_cache, &tally);
    add_color:
        color = fx_vec3_mul(r.weight, color);
        pixel = fx_vec3_add(pixel, color);
        if (tree)
            record_hit(tree, tally.parent, &hit, found, &r.weight, &color);
        if (!found || r.depth >= depth)
            continue;

        /* split the light between the mirror and the refracted ray */
        kr = s.m->reflect;
        kt = s.m->transmit;
        if (FXRT_DISPERSION && kt > 0 && band == 0 && s.m->abbe > 0) {
            split_into_bands(&w, &r, &s);
        } else {
            if (kt > 0) {
                fx_real ior = index_for(s.m, band);
                fx_real t = transmitted(&s, s.leaving ? ior : fx_div(FX_ONE, ior), &refracted);
                kr = reflected_share(s.m, t);
                if (t > 0) {
                    pending_ray *c = push_child(&w, &r, &s, fx_vec3_scale(r.weight, fx_mul(kt, t)), 1);
                    if (c)
                        fill_refracted(c, &s, refracted, band);
                }
            }
            if (kr > 0 || (kt > 0 && w.spd)) { /* the SPD's tree: at every transmitter */
                pending_ray *c = push_child(&w, &r, &s, fx_vec3_scale(r.weight, kr), 0);
                if (c)
                    fill_reflected(c, &r, &s);
            }
        }
#if FXRT_STATS
        if (w.pending > deepest)
            deepest = w.pending;
#endif
    }
    if (tree)
        tree->sample++; /* the next eye ray's records */
#if FXRT_STATS
    if (stats) {
        for (k = 0; k < 5; k++)
            stats->tests[k] += counts.tests[k];
        stats->box_tests += counts.box_tests;
        stats->node_visits += counts.node_visits;
        if (deepest > stats->deepest_stack)
            stats->deepest_stack = deepest;
    }
#endif
    return pixel;
}

#if FXRT_STATS
void fxrt_stats_add(fxrt_stats *total, const fxrt_stats *part)
{
    int k;
    total->primary_rays += part->primary_rays;
    total->primary_hits += part->primary_hits;
    total->shadow_rays += part->shadow_rays;
    total->shadow_hits += part->shadow_hits;
    total->reflected_rays += part->reflected_rays;
    total->refracted_rays += part->refracted_rays;
    total->secondary_hits += part->secondary_hits;
    for (k = 0; k < 5; k++)
        total->tests[k] += part->tests[k];
    total->box_tests += part->box_tests;
    total->node_visits += part->node_visits;
    if (part->deepest_stack > total->deepest_stack)
        total->deepest_stack = part->deepest_stack;
}
#else
void fxrt_stats_add(fxrt_stats *total, const fxrt_stats *part)
{
    (void)total; /* nothing is counted: the statistics stay as they are */
    (void)part;
}
#endif
