/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* scene.c - preparing a scene, and the two questions the tracer asks of it: the
 * nearest hit along a ray, and whether a shadow feeler is blocked.  Every
 * primitive is tested in turn, or, when the scene has a BVH (fxrt_bvh.h), the
 * infinite planes in turn and the rest through the tree.  The loops of a kind
 * a build leaves out (fxrt_options.h) go with it: the check refuses its scenes. */
#include "bvh_internal.h"
#include "fxrt_camera.h"
#include "fx_internal.h"
#include "primitive.h"

/* Whether to add up the work done: never in a build without statistics
 * (FXRT_STATS 0), whose tracer passes no counts. */
#define COUNTING(counts) (FXRT_STATS && (counts))

#if FXRT_NUMBER == FXRT_NUMBER_FIXED
/* |c| + r < FXRT_COORD_LIMIT, summed in 64 bits so that nothing wraps */
static int within(fx_real c, fx_real r)
{
    return (uint64_t)fx__magnitude(c) + fx__magnitude(r) < (uint64_t)FXRT_COORD_LIMIT;
}
#else
/* finite: false for NaN and infinities, which no comparison would stop later */
static int within(fx_real c, fx_real r)
{
    return fx_abs(c) + fx_abs(r) <= FX_MAX;
}
#endif

/* every coordinate of p grown by r in range */
static int point_within(fx_vec3 p, fx_real r)
{
    return within(p.x, r) && within(p.y, r) && within(p.z, r);
}

/* |n|^2 within 2^-10 of 1 (exact in the fixed build, 64 bits) */
static int unit_length(fx_vec3 n)
{
#if FXRT_NUMBER == FXRT_NUMBER_FIXED
    /* (|v|^2 by fx__mul_u64, Cortex-M0's one shared copy: the check runs once a scene) */
    uint64_t n2 = fx__mul_u64(fx__magnitude(n.x), fx__magnitude(n.x)) +
                  fx__mul_u64(fx__magnitude(n.y), fx__magnitude(n.y)) +
                  fx__mul_u64(fx__magnitude(n.z), fx__magnitude(n.z)),
             one = (uint64_t)1 << 32;
    return n2 >= one - (one >> 10) && n2 <= one + (one >> 10);
#else
    fx_real n2 = fx_vec3_dot(n, n);
    return n2 >= 1 - FX_CONST(1.0 / 1024) && n2 <= 1 + FX_CONST(1.0 / 1024);
#endif
}

/* a rectangular light in range: position +- (|edge_u| + |edge_v|), a margin
 * over its corners */
static int rectangle_within(const fxrt_light *l)
{
    return within(l->position.x, fx_add(fx_abs(l->edge_u.x), fx_abs(l->edge_v.x))) &&
           within(l->position.y, fx_add(fx_abs(l->edge_u.y), fx_abs(l->edge_v.y))) &&
           within(l->position.z, fx_add(fx_abs(l->edge_u.z), fx_abs(l->edge_v.z)));
}

/* Records where the check failed and returns its status.  Out of line: the
 * check runs once a scene, and its many exits share one copy. */
static FX__NOINLINE fxrt_status fault_at(fxrt_scene_fault *fault, uint8_t part, uint32_t index, fxrt_status status)
{
    if (fault) {
        fault->part = part;
        fault->index = index;
    }
    return status;
}

/* A scene that needs a part this build leaves out (fxrt_options.h), at the
 * first primitive of the kind (the scene itself for its BVH), the first material
 * or light that asks for it, the camera for its lens: FXRT_ERR_FEATURE.  The tests of a material are
 * those of fxrt_scene_features. */
static fxrt_status part_left_out(const fxrt_scene *scene, fxrt_scene_fault *fault)
{
    uint32_t i;
    if (!FXRT_SPHERES && scene->sphere_count)
        return fault_at(fault, FXRT_PART_SPHERE, 0, FXRT_ERR_FEATURE);
    if (!FXRT_PLANES && scene->plane_count)
        return fault_at(fault, FXRT_PART_PLANE, 0, FXRT_ERR_FEATURE);
    if (!FXRT_POLYGONS && scene->polygon_count)
        return fault_at(fault, FXRT_PART_POLYGON, 0, FXRT_ERR_FEATURE);
    if (!FXRT_PATCHES && scene->patch_count)
        return fault_at(fault, FXRT_PART_PATCH, 0, FXRT_ERR_FEATURE);
    if (!FXRT_CONES && scene->cone_count)
        return fault_at(fault, FXRT_PART_CONE, 0, FXRT_ERR_FEATURE);
    if (!FXRT_BVH && scene->bvh)
        return fault_at(fault, FXRT_PART_SCENE, 0, FXRT_ERR_FEATURE);
    for (i = 0; (!FXRT_PATTERNS || !FXRT_BEER_LAMBERT || !FXRT_DISPERSION || !FXRT_GLOSS || !FXRT_EXACT_FRESNEL ||
                 !FXRT_SCHLICK_FRESNEL) && i < scene->material_count; i++) {
        const fxrt_material *m = &scene->materials[i];
        if ((!FXRT_PATTERNS && m->pattern == FXRT_PATTERN_CHECKER) || (!FXRT_DISPERSION && m->abbe > 0) ||
            (!FXRT_BEER_LAMBERT && (m->absorption.x > 0 || m->absorption.y > 0 || m->absorption.z > 0)) ||
            (!FXRT_GLOSS && m->gloss > 0) || (!FXRT_EXACT_FRESNEL && m->fresnel == FXRT_FRESNEL_EXACT) ||
            (!FXRT_SCHLICK_FRESNEL && m->fresnel == FXRT_FRESNEL_SCHLICK))
            return fault_at(fault, FXRT_PART_MATERIAL, i, FXRT_ERR_FEATURE);
    }
    /* (a light on a sphere is a sphere's part: without spheres it has none) */
    for (i = 0; (!FXRT_AREA_LIGHTS || !FXRT_SPHERES) && i < scene->light_count; i++)
        if ((!FXRT_AREA_LIGHTS && (scene->lights[i].shape == FXRT_LIGHT_SPHERE ||
                                   scene->lights[i].shape == FXRT_LIGHT_RECT)) ||
            (!FXRT_SPHERES && scene->lights[i].shape == FXRT_LIGHT_ON_SPHERE))
            return fault_at(fault, FXRT_PART_LIGHT, i, FXRT_ERR_FEATURE);
    if (scene->camera.kind < FXRT_CAMERA_KINDS && !FXRT_HAS_CAMERA(scene->camera.kind)) /* FXRT_CAMERA_MASK */
        return fault_at(fault, FXRT_PART_CAMERA, 0, FXRT_ERR_FEATURE);
    if (!FXRT_LENS && scene->camera.kind == FXRT_CAMERA_PINHOLE && scene->camera.lens_radius > 0)
        return fault_at(fault, FXRT_PART_CAMERA, 0, FXRT_ERR_FEATURE);
    return FXRT_OK;
}

fxrt_status fxrt_scene_check(const fxrt_scene *scene, fxrt_scene_fault *fault)
{
    fxrt_view view;
    uint32_t i, k;
    fxrt_status status;
    if (!scene || scene->material_count == 0 || !scene->materials ||
        (scene->sphere_count && !scene->spheres) || (scene->plane_count && !scene->planes) ||
        (scene->polygon_count && !scene->polygons) || (scene->vertex_count && !scene->vertices) ||
        (scene->patch_count && !scene->patches) || (scene->cone_count && !scene->cones) ||
        (scene->light_count && !scene->lights))
        return fault_at(fault, FXRT_PART_SCENE, 0, FXRT_ERR_ARGUMENT);
    status = part_left_out(scene, fault);
    if (status != FXRT_OK)
        return status;
    for (i = 0; i < scene->material_count; i++) {
        const fxrt_material *m = &scene->materials[i];
        /* (each test false for a NaN, which the range test below refuses) */
        if ((m->transmit > 0 && m->ior <= 0) || m->gloss < 0 || m->abbe < 0 ||
            (m->abbe > 0 && m->abbe < FXRT_MIN_ABBE) || m->shine < 0 || m->absorption.x < 0 ||
            m->absorption.y < 0 || m->absorption.z < 0 || m->fresnel > FXRT_FRESNEL_EXACT ||
            m->pattern > FXRT_PATTERN_CHECKER || (m->pattern == FXRT_PATTERN_CHECKER && m->pattern_scale <= 0))
            return fault_at(fault, FXRT_PART_MATERIAL, i, FXRT_ERR_SCENE);
#if FXRT_NUMBER != FXRT_NUMBER_FIXED
        /* every Q16.16 value is finite; a float may not be */
        if (!point_within(m->color, 0) || !point_within(m->color2, 0) || !point_within(m->absorption, 0) ||
            !point_within(m->emission, 0) || !within(m->pattern_scale, m->ambient) ||
            !within(m->diffuse, m->specular) || !within(m->shine, m->reflect) || !within(m->transmit, m->ior) ||
            !within(m->gloss, m->abbe))
            return fault_at(fault, FXRT_PART_MATERIAL, i, FXRT_ERR_RANGE);
#endif
    }
    for (i = 0; FXRT_SPHERES && i < scene->sphere_count; i++) {
        const fxrt_sphere *s = &scene->spheres[i];
        if (s->material >= scene->material_count)
            return fault_at(fault, FXRT_PART_SPHERE, i, FXRT_ERR_ARGUMENT);
        if (s->radius < 0)
            return fault_at(fault, FXRT_PART_SPHERE, i, FXRT_ERR_SCENE);
        if (!point_within(s->center, s->radius))
            return fault_at(fault, FXRT_PART_SPHERE, i, FXRT_ERR_RANGE);
    }
    for (i = 0; FXRT_PLANES && i < scene->plane_count; i++) {
        const fxrt_plane *p = &scene->planes[i];
        if (p->material >= scene->material_count)
            return fault_at(fault, FXRT_PART_PLANE, i, FXRT_ERR_ARGUMENT);
        if (!within(p->offset, 0) || !point_within(p->normal, 0))
            return fault_at(fault, FXRT_PART_PLANE, i, FXRT_ERR_RANGE);
        if (!unit_length(p->normal))
            return fault_at(fault, FXRT_PART_PLANE, i, FXRT_ERR_SCENE);
    }
    /* (a kind the build leaves out was refused above: its loop goes) */
    for (i = 0; FXRT_POLYGONS && i < scene->polygon_count; i++) {
        const fxrt_polygon *p = &scene->polygons[i];
        if (p->material >= scene->material_count || p->first > scene->vertex_count ||
            p->count > scene->vertex_count - p->first)
            return fault_at(fault, FXRT_PART_POLYGON, i, FXRT_ERR_ARGUMENT);
    }
    for (i = 0; i < scene->vertex_count; i++)
        if (!point_within(scene->vertices[i], 0))
            return fault_at(fault, FXRT_PART_VERTEX, i, FXRT_ERR_RANGE);
    for (i = 0; FXRT_PATCHES && i < scene->patch_count; i++) {
        const fxrt_patch *p = &scene->patches[i];
        if (p->material >= scene->material_count)
            return fault_at(fault, FXRT_PART_PATCH, i, FXRT_ERR_ARGUMENT);
        for (k = 0; k < 3; k++)
            if (!point_within(p->vertex[k], 0) || !point_within(p->normal[k], 0))
                return fault_at(fault, FXRT_PART_PATCH, i, FXRT_ERR_RANGE);
    }
    for (i = 0; FXRT_CONES && i < scene->cone_count; i++) {
        const fxrt_cone *c = &scene->cones[i];
        fx_real wider = c->base_radius > c->apex_radius ? c->base_radius : c->apex_radius;
        if (c->material >= scene->material_count)
            return fault_at(fault, FXRT_PART_CONE, i, FXRT_ERR_ARGUMENT);
        if (c->base_radius < 0 || c->apex_radius < 0)
            return fault_at(fault, FXRT_PART_CONE, i, FXRT_ERR_SCENE);
        if (!point_within(c->base, wider) || !point_within(c->apex, wider))
            return fault_at(fault, FXRT_PART_CONE, i, FXRT_ERR_RANGE);
    }
    for (i = 0; i < scene->light_count; i++) {
        const fxrt_light *l = &scene->lights[i];
        /* the tracer names the sphere to skip as an int32_t */
        if (l->shape == FXRT_LIGHT_ON_SPHERE && (l->sphere >= scene->sphere_count || l->sphere > INT32_MAX))
            return fault_at(fault, FXRT_PART_LIGHT, i, FXRT_ERR_ARGUMENT);
        if (l->shape > FXRT_LIGHT_ON_SPHERE ||
            (FXRT_AREA_LIGHTS && (l->shape == FXRT_LIGHT_SPHERE || l->shape == FXRT_LIGHT_RECT) &&
             (l->samples < 1 || l->samples > FXRT_MAX_LIGHT_SAMPLES || l->radius < 0)))
            return fault_at(fault, FXRT_PART_LIGHT, i, FXRT_ERR_SCENE);
        if (!point_within(l->position, FXRT_AREA_LIGHTS && l->shape == FXRT_LIGHT_SPHERE ? l->radius : 0) ||
            !point_within(l->color, 0) || !point_within(l->edge_u, 0) || !point_within(l->edge_v, 0) ||
            (FXRT_AREA_LIGHTS && l->shape == FXRT_LIGHT_RECT && !rectangle_within(l)))
            return fault_at(fault, FXRT_PART_LIGHT, i, FXRT_ERR_RANGE);
    }
    if (!point_within(scene->camera.from, scene->camera.lens_radius) || !point_within(scene->camera.at, 0) ||
        !point_within(scene->camera.up, 0) || !within(scene->camera.focus, 0))
        return fault_at(fault, FXRT_PART_CAMERA, 0, FXRT_ERR_RANGE);
#if FXRT_NUMBER != FXRT_NUMBER_FIXED
    if (!within(scene->camera.hither, 0) || !within(scene->camera.fov, 0)) /* finite, as Q16.16 values are */
        return fault_at(fault, FXRT_PART_CAMERA, 0, FXRT_ERR_RANGE);
#endif
    if (scene->camera.lens_radius < 0 || scene->camera.focus < 0 || scene->camera.hither < 0 ||
        scene->camera.kind > FXRT_CAMERA_CYLINDER)
        return fault_at(fault, FXRT_PART_CAMERA, 0, FXRT_ERR_SCENE);
    /* the view's frame and field of view, as a render sets them up: the image
     * of 1 x 1 pixels is the one any camera the kind can take resolves */
    if (fxrt_view_setup(&scene->camera, 1, 1, &view) != FXRT_OK)
        return fault_at(fault, FXRT_PART_CAMERA, 0, FXRT_ERR_SCENE);
    return FXRT_OK;
}

uint32_t fxrt_scene_features(const fxrt_scene *scene)
{
    uint32_t f = 0, i;
    if (!scene)
        return 0;
    f |= scene->sphere_count ? FXRT_FEATURE_SPHERE : 0;
    f |= scene->plane_count ? FXRT_FEATURE_PLANE : 0;
    f |= scene->polygon_count ? FXRT_FEATURE_POLYGON : 0;
    f |= scene->patch_count ? FXRT_FEATURE_PATCH : 0;
    f |= scene->cone_count ? FXRT_FEATURE_CONE : 0;
    f |= scene->bvh ? FXRT_FEATURE_BVH : 0;
    for (i = 0; scene->materials && i < scene->material_count; i++) {
        const fxrt_material *m = &scene->materials[i];
        /* the tests the tracer makes: a weight counts above 0 */
        f |= m->specular > 0 ? FXRT_FEATURE_HIGHLIGHT : 0;
        f |= m->reflect > 0 ? FXRT_FEATURE_REFLECT : 0;
        f |= m->transmit > 0 ? FXRT_FEATURE_TRANSMIT : 0;
        f |= m->gloss > 0 ? FXRT_FEATURE_GLOSS : 0;
        f |= m->abbe > 0 ? FXRT_FEATURE_DISPERSION : 0;
        f |= m->fresnel == FXRT_FRESNEL_SCHLICK ? FXRT_FEATURE_FRESNEL_SCHLICK : 0;
        f |= m->fresnel == FXRT_FRESNEL_EXACT ? FXRT_FEATURE_FRESNEL_EXACT : 0;
        f |= m->absorption.x > 0 || m->absorption.y > 0 || m->absorption.z > 0 ? FXRT_FEATURE_ABSORPTION : 0;
        f |= m->pattern == FXRT_PATTERN_CHECKER ? FXRT_FEATURE_CHECKER : 0;
        f |= m->emission.x != 0 || m->emission.y != 0 || m->emission.z != 0 ? FXRT_FEATURE_EMISSION : 0;
    }
    for (i = 0; scene->lights && i < scene->light_count; i++) {
        uint8_t shape = scene->lights[i].shape;
        f |= shape == FXRT_LIGHT_SPHERE ? FXRT_FEATURE_LIGHT_SPHERE : 0;
        f |= shape == FXRT_LIGHT_RECT ? FXRT_FEATURE_LIGHT_RECT : 0;
        f |= shape == FXRT_LIGHT_ON_SPHERE ? FXRT_FEATURE_LIGHT_ON_SPHERE : 0;
    }
    /* (the lens of a pin-hole only: the other kinds have none) */
    f |= scene->camera.kind == FXRT_CAMERA_PINHOLE && scene->camera.lens_radius > 0 ? FXRT_FEATURE_LENS : 0;
    f |= scene->camera.kind <= FXRT_CAMERA_CYLINDER ? FXRT_FEATURE_CAMERA(scene->camera.kind) : 0;
    return f;
}

fxrt_status fxrt_scene_prepare(fxrt_scene *scene, const fxrt_scene_fits *fits,
                               uint32_t *degenerate)
{
    uint32_t i, bad = 0;
    fxrt_status status;
    if (degenerate)
        *degenerate = 0;
    status = fxrt_scene_check(scene, NULL);
    if (status != FXRT_OK)
        return status;
    if (!fits || (scene->polygon_count && !fits->polygon_fits) ||
        (scene->patch_count && !fits->patch_fits) || (scene->cone_count && !fits->cone_fits))
        return FXRT_ERR_ARGUMENT;
    for (i = 0; FXRT_POLYGONS && i < scene->polygon_count; i++) {
        const fxrt_polygon *p = &scene->polygons[i];
        bad += !fxrt_fit_polygon(scene->vertices + p->first, p->count, &fits->polygon_fits[i]);
    }
    for (i = 0; FXRT_PATCHES && i < scene->patch_count; i++) {
        const fxrt_patch *p = &scene->patches[i];
        fxrt_plane_fit *fit = &fits->patch_fits[i];
        bad += !fxrt_fit_polygon(p->vertex, 3, fit);
        /* a patch's front is where its vertex normals point, whatever its winding */
        if (fit->valid && fx_vec3_dot(fit->normal, fx_vec3_add(fx_vec3_add(p->normal[0], p->normal[1]),
                                                               p->normal[2])) < 0) {
            fit->normal = fx_vec3_neg(fit->normal);
            fit->offset = fx_neg(fit->offset);
        }
    }
    for (i = 0; FXRT_CONES && i < scene->cone_count; i++)
        bad += !fxrt_fit_cone(&scene->cones[i], &fits->cone_fits[i]);
    scene->polygon_fits = fits->polygon_fits;
    scene->patch_fits = fits->patch_fits;
    scene->cone_fits = fits->cone_fits;
    if (degenerate)
        *degenerate = bad;
    return FXRT_OK;
}

int fxrt_scene_hit(const fxrt_scene *scene, const fxrt_ray *ray, fx_real t_max, fxrt_hit *hit,
                   fxrt_counts *counts)
{
    fx_real t = t_max; /* each hit lowers it: a later hit must be nearer */
    fx_vec3 patch_normal = fx_vec3_make(0, 0, 0), normal;
    uint32_t i;
    int found = 0;
    for (i = 0; FXRT_SPHERES && i < scene->sphere_count && !(FXRT_BVH && scene->bvh); i++) {
        FXRT_SCENE_ENTRY(fxrt_sphere, s, &scene->spheres[i]);
        if (fxrt_hit_sphere(s, fxrt__two_sided(scene, s->material), ray, &t)) {
            hit->kind = FXRT_KIND_SPHERE;
            hit->index = i;
            found = 1;
        }
    }
    for (i = 0; FXRT_PLANES && i < scene->plane_count; i++) {
        FXRT_SCENE_ENTRY(fxrt_plane, p, &scene->planes[i]);
        if (fxrt_hit_plane(p, fxrt__two_sided(scene, p->material), ray, &t)) {
            hit->kind = FXRT_KIND_PLANE;
            hit->index = i;
            found = 1;
        }
    }
    if (FXRT_BVH && scene->bvh) {
        fxrt__bvh_query q;
        if (COUNTING(counts))
            counts->tests[FXRT_KIND_PLANE] += scene->plane_count;
        q.t = t;
        q.index = found ? hit->index : 0;
        q.kind = found ? hit->kind : 0;
        q.found = (uint8_t)found;
        q.patch_normal = patch_normal;
        q.counts = counts;
        if (fxrt__bvh_nearest(scene, ray, &q)) {
            t = q.t;
            hit->index = q.index;
            hit->kind = q.kind;
            patch_normal = q.patch_normal;
            found = 1;
        }
        goto done;
    }
    for (i = 0; FXRT_POLYGONS && i < scene->polygon_count; i++) {
        FXRT_SCENE_ENTRY(fxrt_polygon, p, &scene->polygons[i]);
        FXRT_SCENE_ENTRY(fxrt_plane_fit, fit, &scene->polygon_fits[i]);
        if (fxrt_hit_polygon(scene->vertices + p->first, p->count, fit, fxrt__two_sided(scene, p->material),
                             ray, &t)) {
            hit->kind = FXRT_KIND_POLYGON;
            hit->index = i;
            found = 1;
        }
    }
    for (i = 0; FXRT_PATCHES && i < scene->patch_count; i++) {
        FXRT_SCENE_ENTRY(fxrt_patch, p, &scene->patches[i]);
        FXRT_SCENE_ENTRY(fxrt_plane_fit, fit, &scene->patch_fits[i]);
        if (fxrt_hit_patch(p, fit, fxrt__two_sided(scene, p->material), ray, &t, &normal)) {
            patch_normal = normal;
            hit->kind = FXRT_KIND_PATCH;
            hit->index = i;
            found = 1;
        }
    }
    for (i = 0; FXRT_CONES && i < scene->cone_count; i++) {
        FXRT_SCENE_ENTRY(fxrt_cone, c, &scene->cones[i]);
        FXRT_SCENE_ENTRY(fxrt_cone_fit, fit, &scene->cone_fits[i]);
        if (fxrt_hit_cone(c, fit, fxrt__two_sided(scene, c->material), ray, &t)) {
            hit->kind = FXRT_KIND_CONE;
            hit->index = i;
            found = 1;
        }
    }
    if (COUNTING(counts)) {
        counts->tests[FXRT_KIND_SPHERE] += scene->sphere_count;
        counts->tests[FXRT_KIND_PLANE] += scene->plane_count;
        counts->tests[FXRT_KIND_POLYGON] += scene->polygon_count;
        counts->tests[FXRT_KIND_PATCH] += scene->patch_count;
        counts->tests[FXRT_KIND_CONE] += scene->cone_count;
    }
done:
    if (!found)
        return 0;
    hit->t = t;
    hit->point = fxrt_ray_at(ray, t);
    switch (hit->kind) {
    case FXRT_KIND_SPHERE: {
        FXRT_SCENE_ENTRY(fxrt_sphere, s, &scene->spheres[hit->index]);
        hit->normal = fxrt_sphere_normal(s, hit->point);
        hit->material = s->material;
        break;
    }
    case FXRT_KIND_PLANE: {
        FXRT_SCENE_ENTRY(fxrt_plane, p, &scene->planes[hit->index]);
        hit->normal = p->normal;
        hit->material = p->material;
        break;
    }
    /* (only the kinds the build has can be hit) */
#if FXRT_POLYGONS
    case FXRT_KIND_POLYGON: {
        FXRT_SCENE_ENTRY(fxrt_plane_fit, fit, &scene->polygon_fits[hit->index]);
        FXRT_SCENE_ENTRY(fxrt_polygon, p, &scene->polygons[hit->index]);
        hit->normal = fit->normal;
        hit->material = p->material;
        break;
    }
#endif
#if FXRT_PATCHES
    case FXRT_KIND_PATCH: {
        FXRT_SCENE_ENTRY(fxrt_patch, p, &scene->patches[hit->index]);
        hit->normal = patch_normal;
        hit->material = p->material;
        break;
    }
#endif
    default: {
#if FXRT_CONES
        FXRT_SCENE_ENTRY(fxrt_cone, c, &scene->cones[hit->index]);
        FXRT_SCENE_ENTRY(fxrt_cone_fit, fit, &scene->cone_fits[hit->index]);
        hit->normal = fxrt_cone_normal(c, fit, hit->point);
        hit->material = c->material;
#endif
        break;
    }
    }
    return 1;
}

/* Whether the primitive an occluder names lies along the feeler (not the skipped sphere). */
static int occluder_blocks(const fxrt_scene *scene, fxrt_occluder o, const fxrt_ray *ray, fx_real t_max,
                           int32_t skip_sphere, fxrt_counts *counts)
{
    uint32_t kind = fxrt__occluder_kind(o), index = fxrt__occluder_index(o);
    fx_real t = t_max;
    fx_vec3 normal;
    if (kind > FXRT_KIND_CONE || (kind == FXRT_KIND_SPHERE && (int64_t)index == (int64_t)skip_sphere))
        return 0;
    if (COUNTING(counts))
        counts->tests[kind]++;
    return fxrt__hit_primitive(scene, kind, index, 1, ray, &t, &normal);
}

/* The search of fxrt_scene_blocked without the cache; *found gets the occluder. */
static int first_occluder(const fxrt_scene *scene, const fxrt_ray *ray, fx_real t_max,
                          int32_t skip_sphere, fxrt_occluder *found, fxrt_counts *counts)
{
    fx_real t = t_max; /* a miss leaves it, and the first hit ends the search */
    uint32_t i;
    /* Shadows fall from both sides of every surface: a one-sided surface seen from
     * behind is invisible, but it still stops light. */
    for (i = 0; FXRT_PLANES && i < scene->plane_count; i++) {
        if (COUNTING(counts))
            counts->tests[FXRT_KIND_PLANE]++;
        FXRT_SCENE_ENTRY(fxrt_plane, p, &scene->planes[i]);
        if (fxrt_hit_plane(p, 1, ray, &t)) {
            *found = fxrt__occluder(FXRT_KIND_PLANE, i);
            return 1;
        }
    }
    if (FXRT_BVH && scene->bvh)
        return fxrt__bvh_blocked(scene, ray, t_max, skip_sphere, found, counts);
    /* the brute-force loops by kind, each test direct (boards use no tree) */
    for (i = 0; FXRT_SPHERES && i < scene->sphere_count; i++) {
        FXRT_SCENE_ENTRY(fxrt_sphere, s, &scene->spheres[i]);
        if (COUNTING(counts))
            counts->tests[FXRT_KIND_SPHERE]++;
        if ((int32_t)i != skip_sphere && fxrt_hit_sphere(s, 1, ray, &t)) {
            *found = fxrt__occluder(FXRT_KIND_SPHERE, i);
            return 1;
        }
    }
    for (i = 0; FXRT_POLYGONS && i < scene->polygon_count; i++) {
        FXRT_SCENE_ENTRY(fxrt_polygon, p, &scene->polygons[i]);
        FXRT_SCENE_ENTRY(fxrt_plane_fit, fit, &scene->polygon_fits[i]);
        if (COUNTING(counts))
            counts->tests[FXRT_KIND_POLYGON]++;
        if (fxrt_hit_polygon(scene->vertices + p->first, p->count, fit, 1, ray, &t)) {
            *found = fxrt__occluder(FXRT_KIND_POLYGON, i);
            return 1;
        }
    }
    for (i = 0; FXRT_PATCHES && i < scene->patch_count; i++) {
        fx_vec3 normal;
        FXRT_SCENE_ENTRY(fxrt_patch, p, &scene->patches[i]);
        FXRT_SCENE_ENTRY(fxrt_plane_fit, fit, &scene->patch_fits[i]);
        if (COUNTING(counts))
            counts->tests[FXRT_KIND_PATCH]++;
        if (fxrt_hit_patch(p, fit, 1, ray, &t, &normal)) {
            *found = fxrt__occluder(FXRT_KIND_PATCH, i);
            return 1;
        }
    }
    for (i = 0; FXRT_CONES && i < scene->cone_count; i++) {
        FXRT_SCENE_ENTRY(fxrt_cone, c, &scene->cones[i]);
        FXRT_SCENE_ENTRY(fxrt_cone_fit, fit, &scene->cone_fits[i]);
        if (COUNTING(counts))
            counts->tests[FXRT_KIND_CONE]++;
        if (fxrt_hit_cone(c, fit, 1, ray, &t)) {
            *found = fxrt__occluder(FXRT_KIND_CONE, i);
            return 1;
        }
    }
    return 0;
}

int fxrt_scene_blocked(const fxrt_scene *scene, const fxrt_ray *ray, fx_real t_max,
                       int32_t skip_sphere, fxrt_occluder *last, fxrt_counts *counts)
{
    fxrt_occluder found = FXRT_NO_OCCLUDER;
    int blocked;

    if (last && *last != FXRT_NO_OCCLUDER &&
        occluder_blocks(scene, *last, ray, t_max, skip_sphere, counts))
        return 1;
    /* the cache names what blocked the last feeler, or nothing after one that
     * got through: a run of lit points then costs no extra test */
    blocked = first_occluder(scene, ray, t_max, skip_sphere, &found, counts);
    if (last)
        *last = found;
    return blocked;
}
