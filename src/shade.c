/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* shade.c - the local lighting model, shadow feelers, reflection, refraction and
 * the Fresnel terms. */
#include "shade.h"
#include "primitive.h"

/* floor(coord / size) for size > 0: the index of the checker square.  In the
 * fixed build both are Q16.16, so their ratio is that of the raw integers: one
 * exact 32-bit divide, not a rounded fx_div (and no rounding up at the edge of a
 * square). */
static int32_t checker_cell(fx_real coord, fx_real size)
{
#if FXRT_NUMBER == FXRT_NUMBER_FIXED
    int32_t q = coord / size;
    return q * size > coord ? q - 1 : q; /* C rounds toward zero; floor */
#else
    return fx_floor_int(coord / size);
#endif
}

fx_vec3 fxrt__surface_color(const fxrt_material *m, fx_vec3 point)
{
    if (FXRT_PATTERNS && m->pattern == FXRT_PATTERN_CHECKER && m->pattern_scale > 0) {
        /* squares of pattern_scale on the x-z plane, as on Whitted's floor */
        int32_t i = checker_cell(point.x, m->pattern_scale);
        int32_t k = checker_cell(point.z, m->pattern_scale);
        if ((i ^ k) & 1) /* the parity of i + k, without the sum's overflow */
            return m->color2;
    }
    return m->color;
}

fx_vec3 fxrt__reflect(fx_vec3 d, fx_vec3 n)
{
    fx_real dn = fx_vec3_dot(d, n);
    return fx_vec3_sub(d, fx_vec3_scale(n, fx_add(dn, dn)));
}

int fxrt__refract(const fx_vec3 *incoming, const fx_vec3 *normal, fx_real eta, fx_vec3 *t, fx_real *cos_t)
{
    fx_vec3 d = *incoming, n = *normal;
    /* t = eta (d + n cos1) - n cos2, cos2^2 = 1 - eta^2 (1 - cos1^2) */
    fx_real cos1 = fx_neg(fx_vec3_dot(d, n));
    fx_real k = fx_sub(FX_ONE, fx_mul(fx_mul(eta, eta), fx_sub(FX_ONE, fx_mul(cos1, cos1))));
    fx_real cos2;
    if (k <= 0)
        return 0;
    cos2 = fx_sqrt(k);
    *t = fx_vec3_normalize(fx_vec3_sub(fx_vec3_scale(fx_vec3_add(d, fx_vec3_scale(n, cos1)), eta),
                                       fx_vec3_scale(n, cos2)));
    *cos_t = cos2;
    return 1;
}

#if FXRT_EXACT_FRESNEL || FXRT_SCHLICK_FRESNEL
fx_real fxrt__fresnel(int mode, fx_real cos_i, fx_real cos_t, fx_real eta)
{
    if (FXRT_SCHLICK_FRESNEL && mode == FXRT_FRESNEL_SCHLICK) {
        /* rho0 + (1 - rho0)(1 - cos)^5, cos on the side of the thinner medium */
        fx_real r = fx_div(fx_sub(eta, FX_ONE), fx_add(eta, FX_ONE));
        fx_real rho0 = fx_mul(r, r), c = fx_sub(FX_ONE, eta > FX_ONE ? cos_t : cos_i);
        fx_real c2 = fx_mul(c, c);
        return fx_add(rho0, fx_mul(fx_sub(FX_ONE, rho0), fx_mul(fx_mul(c2, c2), c)));
    }
    if (FXRT_EXACT_FRESNEL && mode == FXRT_FRESNEL_EXACT) {
        /* rho_par = (cos_i - eta cos_t)/(cos_i + eta cos_t),
         * rho_perp = (eta cos_i - cos_t)/(eta cos_i + cos_t) */
        fx_real ect = fx_mul(eta, cos_t), eci = fx_mul(eta, cos_i);
        fx_real par = fx_div(fx_sub(cos_i, ect), fx_add(cos_i, ect));
        fx_real perp = fx_div(fx_sub(eci, cos_t), fx_add(eci, cos_t));
        return fx_mul(fx_add(fx_mul(par, par), fx_mul(perp, perp)), FX_HALF);
    }
    return 0;
}
#endif

#define TWO_PI FX_CONST(6.28318530717959)

/* Two unit vectors that make an orthonormal frame with the unit vector w. */
static void frame_around(fx_vec3 w, fx_vec3 *a, fx_vec3 *b)
{
    fx_vec3 other = fx_abs(w.x) > FX_HALF ? fx_vec3_make(0, FX_ONE, 0) : fx_vec3_make(FX_ONE, 0, 0);
    *a = fx_vec3_normalize(fx_vec3_cross(w, other));
    *b = fx_vec3_cross(w, *a);
}

/* a cos(angle) + b sin(angle) */
static fx_vec3 on_circle(const fx_vec3 *a, const fx_vec3 *b, fx_real angle)
{
    return fx_vec3_add(fx_vec3_scale(*a, fx_cos(angle)), fx_vec3_scale(*b, fx_sin(angle)));
}

#if FXRT_GLOSS
fx_vec3 fxrt__glossy(fx_vec3 mirror, fx_vec3 n, fx_real gloss, uint32_t bits)
{
    /* the lobe's density is proportional to cos^gloss of the angle to the mirror
     * direction: inverting its distribution, cos = u^(1 / (gloss + 1)) */
    fx_real cos_t = fx_pow(fxrt__unit(bits), fx_div(FX_ONE, fx_add(gloss, FX_ONE)));
    fx_real sin_t = fx_sqrt(fx_sub(FX_ONE, fx_mul(cos_t, cos_t)));
    fx_vec3 a, b, dir;
    frame_around(mirror, &a, &b);
    dir = fx_vec3_normalize(
        fx_vec3_add(fx_vec3_scale(mirror, cos_t),
                    fx_vec3_scale(on_circle(&a, &b, fx_mul(fxrt__unit(bits >> 16), TWO_PI)), sin_t)));
    if (fx_vec3_dot(dir, n) <= 0) /* below the surface: the mirror image above it */
        dir = fxrt__reflect(dir, n);
    return dir;
}
#endif

/* Where shadow ray j of an area light's samples x samples goes: a random point of
 * stratum j of the rectangle, or of the disc (a, b) of a sphere's silhouette as
 * seen from the shaded point (uniform in area: radius r sqrt(u)). */
static fx_vec3 light_point(const fxrt_light *light, const fx_vec3 *a, const fx_vec3 *b, uint32_t j,
                           uint32_t bits)
{
    uint32_t n = light->samples;
    fx_real u = fxrt__stratum(j % n, n, bits), v = fxrt__stratum(j / n, n, bits >> 16);
    if (light->shape == FXRT_LIGHT_RECT)
        return fx_vec3_add(light->position, fx_vec3_add(fx_vec3_scale(light->edge_u, fx_sub(u, FX_HALF)),
                                                        fx_vec3_scale(light->edge_v, fx_sub(v, FX_HALF))));
    return fx_vec3_add(light->position,
                       fx_vec3_scale(on_circle(a, b, fx_mul(v, TWO_PI)), fx_mul(light->radius, fx_sqrt(u))));
}

/* Whether the light reaches the point: a feeler along `dir` up to the light (or,
 * for a luminous sphere, up to where it enters that sphere). */
FX_INLINE int light_visible(const fxrt_scene *scene, const fxrt_light *light, const fxrt_ray *feeler,
                         fx_real distance, fxrt_occluder *last, const fxrt__tally *tally)
{
    fx_real limit = distance;
    int32_t skip = -1; /* no sphere */
    int blocked;
    if (light->shape == FXRT_LIGHT_ON_SPHERE) {
        limit = FX_MAX;
        FXRT_SCENE_ENTRY(fxrt_sphere, sphere, &scene->spheres[light->sphere]);
        if (!fxrt_hit_sphere(sphere, 0, feeler, &limit))
            return 0; /* cannot happen for a feeler aimed at the centre from outside */
        skip = (int32_t)light->sphere; /* at most INT32_MAX (fxrt_scene_check) */
    }
    blocked = fxrt_scene_blocked(scene, feeler, limit, skip, last, tally->counts);
#if FXRT_STATS
    if (tally->stats) {
        tally->stats->shadow_rays++;
        tally->stats->shadow_hits += (uint64_t)blocked;
    }
#endif
    return !blocked;
}

/* A blocked feeler whose blocker is not remembered (index 2^28 or more) */
#define BLOCKED_UNNAMED 0xFFFFFFFFu

/* The record of a feeler toward light `i`: where it ends (the light, or what
 * blocks it: `blocker`, FXRT_NO_OCCLUDER when the light is visible). */
static void record_feeler(const fxrt_scene *scene, uint32_t i, const fxrt_ray *feeler, fx_real distance,
                          fxrt_occluder blocker, const fxrt__tally *tally)
{
    FXRT_SCENE_ENTRY(fxrt_light, light, &scene->lights[i]);
    uint32_t number;
    fxrt_ray_record *rec = fxrt__ray_tree_add(tally->tree, &number);
    fx_real t = distance;
    fx_vec3 normal;
    if (!rec)
        return;
    rec->ray = *feeler;
    rec->parent = tally->parent;
    rec->light = i;
    rec->kind = FXRT_RAY_SHADOW;
    rec->band = 0;
    rec->depth = tally->tree->records[rec->parent].depth; /* kept, as it comes before */
    rec->weight = tally->weight;
    rec->color = fx_vec3_make(0, 0, 0); /* the light's share, once known (note_light) */
    rec->material = 0;
    rec->hit_kind = 0;
    rec->primitive = FXRT_RECORD_NONE;
    rec->hit = (uint8_t)(blocker != FXRT_NO_OCCLUDER);
    if (blocker != FXRT_NO_OCCLUDER && blocker != BLOCKED_UNNAMED) {
        t = FX_MAX;
        rec->hit_kind = (uint8_t)fxrt__occluder_kind(blocker);
        rec->primitive = fxrt__occluder_index(blocker);
        (void)fxrt__hit_primitive(scene, rec->hit_kind, rec->primitive, 1, feeler, &t, &normal);
    } else if (blocker == FXRT_NO_OCCLUDER && light->shape == FXRT_LIGHT_ON_SPHERE) {
        t = FX_MAX; /* where it enters the luminous sphere */
        FXRT_SCENE_ENTRY(fxrt_sphere, sphere, &scene->spheres[light->sphere]);
        (void)fxrt_hit_sphere(sphere, 0, feeler, &t);
    }
    rec->t = t;
}

/* The light a feeler let through, into its record (the latest one, if kept). */
static void note_light(fxrt_ray_tree *tree, fx_vec3 weight, fx_vec3 light)
{
    if (tree->count > 0 && tree->count == tree->needed)
        tree->records[tree->count - 1].color = fx_vec3_mul(weight, light);
}

/* What every shadow feeler of one shaded point shares. */
typedef struct shading {
    const fxrt_scene *scene;
    const fxrt_hit *hit;
    const fxrt_material *m;
    const fxrt__tally *tally;
    fx_vec3 n, d;  /* the normal facing the viewer, the viewing direction */
    fx_vec3 side;  /* the side of the surface the viewer is on (a patch's plane) */
    fx_vec3 color; /* the surface's */
    fxrt_ray feeler;
} shading;

/* The light of light i that reaches the point from `target` on it:
 * (kd cos phi color + ks cos^shine theta) light, or 0 when the surface faces
 * away or something is in the way; its record says `share` of that (the part
 * of the light this feeler stands for).  `last` is the light's shadow cache
 * entry.  Inline: a point light's one feeler should cost no call. */
FX_INLINE fx_vec3 feeler_light(shading *c, uint32_t i, fx_vec3 target, fxrt_occluder *last, fx_real share)
{
    FXRT_SCENE_ENTRY(fxrt_light, light, &c->scene->lights[i]);
    const fxrt_material *m = c->m;
    fx_real distance, cos_phi;
    fx_vec3 term;
    int visible;
    c->feeler.direction = fx_vec3_normalize_length(fx_vec3_sub(target, c->feeler.origin), &distance);
    if (distance == 0)
        return fx_vec3_make(0, 0, 0);
    cos_phi = fx_vec3_dot(c->n, c->feeler.direction);
    if (cos_phi <= 0 || (FXRT_PATCHES && c->hit->kind == FXRT_KIND_PATCH && fx_vec3_dot(c->side, c->feeler.direction) <= 0))
        return fx_vec3_make(0, 0, 0); /* the surface faces away: no feeler at all */
    visible = light_visible(c->scene, light, &c->feeler, distance, last, c->tally);
    if (FXRT_RAY_TREE && c->tally->tree)
        record_feeler(c->scene, i, &c->feeler, distance,
                      visible ? FXRT_NO_OCCLUDER : *last != FXRT_NO_OCCLUDER ? *last : BLOCKED_UNNAMED, c->tally);
    if (!visible)
        return fx_vec3_make(0, 0, 0);
    term = fx_vec3_scale(c->color, fx_mul(m->diffuse, cos_phi));
    if (m->specular > 0) {
        /* Phong: the light's mirror direction against the way to the viewer,
         * (2 (L.n) n - L) . (-d) = reflect(L, n) . d */
        fx_real cos_theta = fx_vec3_dot(fxrt__reflect(c->feeler.direction, c->n), c->d);
        if (cos_theta > 0) {
            fx_real highlight = fx_mul(m->specular, fx_pow(cos_theta, m->shine));
            term = fx_vec3_add(term, fx_vec3_make(highlight, highlight, highlight));
        }
    }
    term = fx_vec3_mul(term, light->color);
    if (FXRT_RAY_TREE && c->tally->tree)
        note_light(c->tally->tree, c->tally->weight, share == FX_ONE ? term : fx_vec3_scale(term, share));
    return term;
}

/* The light of area light i: samples x samples feelers, one to a random point
 * of each stratum of it, each with 1 / samples^2 of its light. */
static fx_vec3 area_light(shading *c, uint32_t i, fxrt_occluder *last)
{
    FXRT_SCENE_ENTRY(fxrt_light, light, &c->scene->lights[i]);
    uint32_t count = (uint32_t)light->samples * light->samples, j;
    fx_real share = fx_ratio(1, (int32_t)count);
    fx_vec3 sum = fx_vec3_make(0, 0, 0), a, b;
    if (light->shape == FXRT_LIGHT_SPHERE) /* the disc it shows the point */
        frame_around(fx_vec3_normalize(fx_vec3_sub(light->position, c->feeler.origin)), &a, &b);
    else if (!FXRT_GLOSS) /* unread (a rect); gcc, inlining frame_around here alone, cannot see it */
        a = b = sum;
    for (j = 0; j < count; j++) {
        fx_vec3 target = light_point(light, &a, &b, j, fxrt__random(c->tally->seed, i << 8 | j));
        sum = fx_vec3_add(sum, feeler_light(c, i, target, last, share));
    }
    return fx_vec3_scale(sum, share); /* once: n equal feelers give the point light's, exactly */
}

fx_vec3 fxrt__shade_local(const fxrt_scene *scene, const fxrt_hit *hit, const fx_vec3 *normal,
                          const fx_vec3 *incoming, fxrt_occluder *shadow_cache, const fxrt__tally *tally)
{
    shading c;
    fx_vec3 result;
    uint32_t i;
    c.scene = scene;
    c.hit = hit;
    FXRT_SCENE_ENTRY(fxrt_material, material, &scene->materials[hit->material]);
    c.m = material;
    c.tally = tally;
    c.n = *normal;
    c.d = *incoming;
    c.color = fxrt__surface_color(c.m, hit->point);
    result = fx_vec3_add(c.m->emission, fx_vec3_scale(fx_vec3_mul(scene->ambient, c.color), c.m->ambient));
    c.side = c.n;
    if (FXRT_PATCHES && hit->kind == FXRT_KIND_PATCH) {
        /* A smooth patch's shading normal can face a light its plane faces
         * away from: the patch itself is then in the way.  Feelers start off
         * the plane, on the ray's side. */
        FXRT_SCENE_READ(c.side, &scene->patch_fits[hit->index].normal);
        if (fx_vec3_dot(c.side, c.d) > 0)
            c.side = fx_vec3_neg(c.side);
    }
    c.feeler.origin = fx_vec3_add(hit->point, fxrt__surface_offset(c.side));
    c.feeler.t_min = 0;
    for (i = 0; i < scene->light_count; i++) {
        FXRT_SCENE_ENTRY(fxrt_light, light, &scene->lights[i]);
        fxrt_occluder *last = shadow_cache && i < FXRT_SHADOW_CACHE_LIGHTS ? &shadow_cache[i] : 0, spare;
        if (FXRT_RAY_TREE && tally->tree && !last) { /* a record names the blocker: a cache entry of its own */
            spare = FXRT_NO_OCCLUDER;
            last = &spare;
        }
        /* (a build without area lights has refused the scenes with them) */
        result = fx_vec3_add(result, !FXRT_AREA_LIGHTS || light->shape == FXRT_LIGHT_POINT ||
                                             light->shape == FXRT_LIGHT_ON_SPHERE
                                         ? feeler_light(&c, i, light->position, last, FX_ONE)
                                         : area_light(&c, i, last));
    }
    return result;
}
