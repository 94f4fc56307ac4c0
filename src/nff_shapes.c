/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* nff_shapes.c - the NFF reader's primitives: s, c, p and pp checked and
 * stored, and the warnings of primitives left out or small. */
#include "nff_internal.h"

/* A build without polygons and patches (fxrt_options.h) refuses p and pp at
 * their keyword, one without cones c: their code is left out with them. */
#if NFF_POLYGONS
/* Whether o, a and b do not lie on one line: (a - o) x (b - o) != 0, exact in
 * the fixed build (coordinates below 2^30 ulps, so the products fit). */
static int not_collinear(const fx_vec3 *o, const fx_vec3 *a, const fx_vec3 *b)
{
#if FXRT_NUMBER == FXRT_NUMBER_FIXED
    int64_t ax = (int64_t)a->x - o->x, ay = (int64_t)a->y - o->y, az = (int64_t)a->z - o->z;
    int64_t bx = (int64_t)b->x - o->x, by = (int64_t)b->y - o->y, bz = (int64_t)b->z - o->z;
    return ay * bz - az * by != 0 || az * bx - ax * bz != 0 || ax * by - ay * bx != 0;
#else
    fx_vec3 c = fx_vec3_cross(fx_vec3_sub(*a, *o), fx_vec3_sub(*b, *o));
    return c.x != 0 || c.y != 0 || c.z != 0;
#endif
}

static int same_point(const fx_vec3 *a, const fx_vec3 *b)
{
    return a->x == b->x && a->y == b->y && a->z == b->z;
}
#endif

/* A primitive `across` ulps across at the scale (fxrt_nff.h): under SMALL, a
 * warning, or the error that small_is_error asks for. */
static void small_primitive(reader *r, uint16_t kind, uint64_t across)
{
    if (across >= SMALL)
        return;
    if (!r->options->small_is_error) {
        fxrt__nff_warn(r, FXRT_NFF_WARNING_SMALL, kind, (uint32_t)across);
        return;
    }
    fxrt__nff_entity_error(r, F_DEGENERATE, "the ");
    fxrt__nff_say(r, fxrt_kind_name((uint8_t)kind)); /* a pp is a patch, as in the warning */
    fxrt__nff_say(r, " is ");
    fxrt__nff_say_u64(r, across);
    fxrt__nff_say(r, " ulps across");
    fxrt__nff_say_scale(r);
    fxrt__nff_say(r, ", under ");
    fxrt__nff_say_u64(r, SMALL);
}

static void radius_error(reader *r, uint32_t index, const char *what)
{
    fxrt__nff_slot_error(r, F_DEGENERATE, index, what);
    if (r->values[index].q == 0 && r->values[index].nonzero && r->values[index].q >= 0) {
        fxrt__nff_say(r, " rounds to 0");
        fxrt__nff_say_scale(r);
    } else {
        fxrt__nff_say(r, " must be above 0");
    }
}

void fxrt__nff_sphere_done(reader *r)
{
    uint16_t material = fxrt__nff_object_material(r);
    int stored = fxrt__nff_room(r, A_SPHERES, 1);
    fxrt__nff_extent_of(r, 0, 3);
    if (r->measuring)
        return;
    if (r->values[3].q <= 0 || !r->values[3].nonzero) {
        radius_error(r, 3, "the sphere's radius");
        return;
    }
    small_primitive(r, FXRT_KIND_SPHERE, 2 * (uint64_t)r->values[3].q);
    if (stored && !r->failed) {
        fxrt_sphere *s = &r->arrays->spheres[r->needed.spheres - 1];
        s->center = fxrt__nff_slot_vec(r, 0);
        s->radius = r->values[3].value;
        s->material = material;
    }
}

#if FXRT_CONES
/* A cone's size across in ulps: its length or its larger diameter, the less;
 * the length exact while it is below SMALL. */
static uint64_t cone_across(const reader *r)
{
    uint64_t rb = fxrt__nff_magnitude(r->values[3].q), ra = fxrt__nff_magnitude(r->values[7].q);
    uint64_t diameter = 2 * (rb > ra ? rb : ra), length2 = 0, length = 0;
    uint32_t i;
    for (i = 0; i < 3; i++) {
        uint64_t d = fxrt__nff_magnitude(r->values[4 + i].q - r->values[i].q);
        if (d >= SMALL)
            return diameter; /* the length is no less than SMALL */
        length2 += d * d;
    }
    while ((length + 1) * (length + 1) <= length2)
        length++;
    return length < diameter ? length : diameter;
}

void fxrt__nff_cone_done(reader *r)
{
    uint16_t material = fxrt__nff_object_material(r);
    int stored = fxrt__nff_room(r, A_CONES, 1);
    int64_t rb = r->values[3].q, ra = r->values[7].q;
    fxrt_cone cone;
    fxrt_cone_fit fit;
    fxrt__nff_extent_of(r, 0, 3);
    fxrt__nff_extent_of(r, 4, 7);
    if (r->measuring)
        return;
    if ((rb > 0 && ra < 0) || (rb < 0 && ra > 0)) {
        fxrt__nff_slot_error(r, F_DEGENERATE, 7, "the cone's radii have opposite signs");
        return;
    }
    if (rb == 0 && ra == 0) {
        int rounded = r->values[3].nonzero || r->values[7].nonzero;
        fxrt__nff_slot_error(r, F_DEGENERATE, 3, rounded ? "the cone's radii round to 0" : "the cone's radii are both 0");
        if (rounded)
            fxrt__nff_say_scale(r);
        return;
    }
    if (r->values[0].q == r->values[4].q && r->values[1].q == r->values[5].q &&
        r->values[2].q == r->values[6].q) {
        uint32_t i;
        int rounded = 0;
        for (i = 0; i < 8; i++)
            rounded |= r->values[i].rounded;
        fxrt__nff_entity_error(r, F_DEGENERATE, "the cone's base and apex are the same point");
        if (rounded)
            fxrt__nff_say_scale(r);
        return;
    }
    /* negative radii (NFF: only the inside is seen) are drawn as positive ones */
    cone.base = fxrt__nff_slot_vec(r, 0);
    cone.apex = fxrt__nff_slot_vec(r, 4);
    cone.base_radius = fx_abs(r->values[3].value);
    cone.apex_radius = fx_abs(r->values[7].value);
    cone.material = material;
    if (!fxrt_fit_cone(&cone, &fit)) {
        fxrt__nff_entity_error(r, F_DEGENERATE, "the cone is too short to have an axis");
        fxrt__nff_say_scale(r);
        return;
    }
    small_primitive(r, FXRT_KIND_CONE, cone_across(r));
    if (stored && !r->failed)
        r->arrays->cones[r->needed.cones - 1] = cone;
}
#endif

#if NFF_POLYGONS
/* p n / pp n: the count; the vertices follow */
void fxrt__nff_count_done(reader *r)
{
    int64_t n = r->values[0].q;
    int patches = r->entity == K_PP;
    if (n < 0) {
        fxrt__nff_slot_error(r, F_RANGE, 0, "a negative vertex count");
        return;
    }
    if (n < 3) {
        fxrt__nff_slot_error(r, F_DEGENERATE, 0, "a polygon of ");
        fxrt__nff_say_int(r, (int32_t)n);
        fxrt__nff_say(r, n == 1 ? " vertex" : " vertices");
        fxrt__nff_say(r, ": it needs at least 3");
        return;
    }
    if (n > 65535) {
        fxrt__nff_slot_error(r, F_RANGE, 0, "a polygon of more than 65535 vertices");
        return;
    }
    (void)fxrt__nff_object_material(r);
    r->vertex_total = (uint32_t)n;
    r->vertex_index = 0;
    r->has_a = 0;
    r->spans = 0;
    r->fan_dropped = 0;
    r->polygon_rounded = 0;
    if (patches) {
        r->store_polygon = (uint8_t)fxrt__nff_room(r, A_PATCHES, (uint32_t)n - 2);
    } else {
        int polygon = fxrt__nff_room(r, A_POLYGONS, 1);
        r->polygon_first = r->needed.vertices;
        r->store_polygon = (uint8_t)(fxrt__nff_room(r, A_VERTICES, (uint32_t)n) && polygon);
    }
    r->group = patches ? G_PATCH_VERTEX : G_VERTEX;
}

void fxrt__nff_vertex_done(reader *r)
{
    fx_vec3 v = fxrt__nff_slot_vec(r, 0), n = fx_vec3_make(0, 0, 0);
    uint32_t i = r->vertex_index++, axis;
    fxrt__nff_extent_of(r, 0, -1);
    if (r->measuring)
        return;
    for (axis = 0; axis < 3; axis++) {
        int32_t q = (int32_t)r->values[axis].q; /* a coordinate converted: below LIMIT, 2^30 */
        r->low[axis] = i == 0 || q < r->low[axis] ? q : r->low[axis];
        r->high[axis] = i == 0 || q > r->high[axis] ? q : r->high[axis];
        r->polygon_rounded = (uint8_t)(r->polygon_rounded | r->values[axis].rounded);
    }
    if (r->group == G_PATCH_VERTEX && !fxrt__nff_direction(r, 3, &n)) {
        fxrt__nff_slot_error(r, FAILURE(FXRT_ERR_SCENE, FXRT_NFF_PROBLEM_ZERO_NORMAL), 3, "the vertex normal has zero length");
        return;
    }
    /* the collinearity test, one vertex at a time */
    if (i == 0) {
        r->v0 = v;
        r->n0 = n;
    } else if (!r->has_a) {
        if (!same_point(&v, &r->v0)) {
            r->va = v;
            r->has_a = 1;
        }
    } else if (!r->spans) {
        r->spans = (uint8_t)not_collinear(&r->v0, &r->va, &v);
    }
    if (r->group == G_VERTEX) {
        if (r->store_polygon)
            r->arrays->vertices[r->polygon_first + i] = v;
    } else if (i >= 2) {
        /* pp: a fan of triangles from the first vertex; degenerate ones of a
         * larger polygon are left out.  A stored one is written in its place
         * in the array (counted room, n - 2 of them), which the next one takes
         * while it is left out. */
        fxrt_patch own, *p = r->store_polygon ? &r->arrays->patches[r->patches_stored] : &own;
        fxrt_plane_fit fit;
        p->vertex[0] = r->v0;
        p->vertex[1] = r->vprev;
        p->vertex[2] = v;
        p->normal[0] = r->n0;
        p->normal[1] = r->nprev;
        p->normal[2] = n;
        p->material = r->material;
        if (!fxrt_fit_polygon(p->vertex, 3, &fit))
            r->fan_dropped++;
        else if (r->store_polygon)
            r->patches_stored++;
    }
    r->vprev = v;
    r->nprev = n;
}

/* Triangles or a polygon left out (drop_degenerate): counted and warned of. */
static void left_out(reader *r, uint32_t count)
{
    r->dropped += count;
    fxrt__nff_warn(r, FXRT_NFF_WARNING_LEFT_OUT, r->entity == K_PP ? FXRT_KIND_PATCH : FXRT_KIND_POLYGON,
                   count);
}

/* A polygon without area: an error, or left out (drop_degenerate).  When its
 * vertices span a plane in the number type (`spans`: it is the resolution that
 * leaves no area) or were rounded, the error names the scale. */
static void degenerate_polygon(reader *r, int spans, uint32_t count)
{
    if (r->options->drop_degenerate) {
        left_out(r, count);
        return;
    }
    if (spans || r->polygon_rounded) {
        fxrt__nff_entity_error(r, F_DEGENERATE, r->vertex_total == 3 ? "the triangle has no area" : "the polygon has no area");
        fxrt__nff_say_scale(r);
    } else {
        fxrt__nff_entity_error(r, F_DEGENERATE, "the polygon's vertices are collinear or fewer than 3 are distinct");
    }
}

/* The largest side of the box around the polygon's vertices, in ulps. */
static uint64_t polygon_across(const reader *r)
{
    uint64_t most = 0;
    uint32_t axis;
    for (axis = 0; axis < 3; axis++)
        if ((uint64_t)((int64_t)r->high[axis] - r->low[axis]) > most)
            most = (uint64_t)((int64_t)r->high[axis] - r->low[axis]);
    return most;
}

void fxrt__nff_polygon_done(reader *r)
{
    fxrt_plane_fit fit;
    uint16_t kind = r->entity == K_PP ? FXRT_KIND_PATCH : FXRT_KIND_POLYGON;
    if (r->measuring)
        return;
    if (!r->spans) {
        /* a pp: every triangle of its fan is without area */
        degenerate_polygon(r, 0, r->entity == K_PP ? r->fan_dropped : 1);
        return;
    }
    if (r->entity == K_PP) {
        /* the fan's triangles without area are left out: a larger polygon may
         * have some, a triangle is then degenerate itself */
        if (r->vertex_total == 3 && r->fan_dropped) {
            degenerate_polygon(r, 1, 1);
            return;
        }
        if (r->fan_dropped)
            left_out(r, r->fan_dropped);
        small_primitive(r, kind, polygon_across(r));
        return;
    }
    if (r->store_polygon) {
        fxrt_polygon *p = &r->arrays->polygons[r->polygons_stored];
        if (!fxrt_fit_polygon(r->arrays->vertices + r->polygon_first, r->vertex_total, &fit)) {
            degenerate_polygon(r, 1, 1);
            return;
        }
        small_primitive(r, kind, polygon_across(r));
        if (r->failed)
            return;
        p->first = r->polygon_first;
        p->count = (uint16_t)r->vertex_total;
        p->material = r->material;
        r->polygons_stored++;
    }
}
#endif
