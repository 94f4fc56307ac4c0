/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* intersect_cone.c - where a ray meets a cone (fxrt_fit_cone its frame): a
 * quadratic for a slope up to 1, Newton steps on the distance from the wall for
 * a flared one. */
#include "intersect_internal.h"

/* ---- cone --------------------------------------------------------------- */

#if FXRT_CONES

int fxrt_fit_cone(const fxrt_cone *cone, fxrt_cone_fit *fit)
{
    fx_vec3 axis = fx_vec3_sub(cone->apex, cone->base);
    fit->length = fx_vec3_length(axis);
    fit->valid = 0;
    if (fit->length == 0 || cone->base_radius < 0 || cone->apex_radius < 0 ||
        (cone->base_radius == 0 && cone->apex_radius == 0))
        return 0;
    fit->axis = fx_vec3_normalize(axis);
    fit->slope = fx_div(fx_sub(cone->apex_radius, cone->base_radius), fit->length);
    fit->valid = 1;
    return 1;
}

/* v / 2^shift, rounded; the fixed build solves the cone in units of its size */
static fx_real scale_down(fx_real v, unsigned shift)
{
#if FXRT_NUMBER == FXRT_NUMBER_FIXED
    return shift ? (fx_real)(((int64_t)v + ((int64_t)1 << (shift - 1))) >> shift) : v;
#else
    (void)shift;
    return v;
#endif
}

static fx_real scale_up(fx_real v, unsigned shift)
{
#if FXRT_NUMBER == FXRT_NUMBER_FIXED
    return fx_mul_int(v, (int32_t)1 << shift);
#else
    (void)shift;
    return v;
#endif
}

/* One Newton step on f(p) = |p_perp| - r(h) along the ray, f evaluated at the
 * root with exact 64-bit lengths: the quadratic's coefficients are rounded, and
 * for a ray close to the axis they would leave the hit tens of ulps off the
 * surface; the step takes it to a few, except where the ray grazes the wall
 * (the derivative below vanishes there and the step is skipped). */
static fx_real refine_cone_root(const fxrt_cone *cone, const fxrt_cone_fit *fit, const fxrt_ray *ray,
                                fx_real t)
{
    fx_vec3 q = fx_vec3_sub(fxrt_ray_at(ray, t), cone->base);
    fx_real h = fx_vec3_dot(q, fit->axis);
    fx_vec3 radial = fx_vec3_sub(q, fx_vec3_scale(fit->axis, h));
    fx_real length = fx_vec3_length(radial), slope_of_f;
    if (length == 0)
        return t;
    slope_of_f = fx_sub(fx_div(fx_vec3_dot(radial, ray->direction), length),
                        fx_mul(fit->slope, fx_vec3_dot(ray->direction, fit->axis)));
    if (fx_abs(slope_of_f) < FX_CONST(0.05))
        return t;
    return fx_sub(t, fx_div(fx_sub(length, fx_add(cone->base_radius, fx_mul(fit->slope, h))), slope_of_f));
}

/* |v| <= largest + (the other two) / 2 of the |v_i|: with a >= b >= c >= 0,
 * (a + (b + c)/2)^2 >= a^2 + a (b + c) >= a^2 + b^2 + c^2; at most 15% over. */
static fxrt__wide norm_bound(fx_vec3 v)
{
    fxrt__wide a = fx_abs(v.x), b = fx_abs(v.y), c = fx_abs(v.z);
    fxrt__wide largest = a > b ? (a > c ? a : c) : (b > c ? b : c);
    return largest + (a + b + c - largest) / 2;
}

/* Whether the ray's line certainly passes the cone's axis line farther off than
 * the cone's larger radius: |(base - origin) . (d x w)| > reach |d x w|, with
 * |d x w| over-estimated by norm_bound, the rounding of the dot product added,
 * and reach widened far beyond the rounding of the full test below (which
 * therefore finds no hit for such a ray either).  Most rays that reach a cone in
 * a BVH leaf pass it like that, and this costs a tenth of the full test. */
static int passes_wide_of_axis(const fxrt_cone *cone, const fxrt_cone_fit *fit, const fxrt_ray *ray,
                               fx_real bound)
{
    fx_vec3 n = fx_vec3_cross(ray->direction, fit->axis);
#if FXRT_NUMBER == FXRT_NUMBER_FIXED
    int64_t size = norm_bound(n); /* >= every |n_i| */
    if (size > (INT32_C(1) << 17))
        return 0; /* not a unit direction: no shortcut */
    /* exact in 64 bits: |q_i| < 2^32, |n_i| <= 2^17 */
    int64_t qx = (int64_t)cone->base.x - ray->origin.x, qy = (int64_t)cone->base.y - ray->origin.y;
    int64_t qz = (int64_t)cone->base.z - ray->origin.z;
    int64_t dot = qx * n.x + qy * n.y + qz * n.z; /* Q32 */
    int64_t reach = fx_max(cone->base_radius, cone->apex_radius), q1;
    reach += (reach >> 2) + 1024 + (bound >> 10);
    q1 = (qx < 0 ? -qx : qx) + (qy < 0 ? -qy : qy) + (qz < 0 ? -qz : qz);
    /* each n_i is within half an ulp: the dot within q1 / 2 (Q32), |n| within 2 ulps */
    return (dot < 0 ? -dot : dot) > reach * (size + 2) + q1;
#else
    fx_vec3 q = fx_vec3_sub(cone->base, ray->origin);
    fx_real reach = fx_max(cone->base_radius, cone->apex_radius);
    fx_real q1 = fx_abs(q.x) + fx_abs(q.y) + fx_abs(q.z);
    reach += reach * FX_CONST(0.25) + FX_CONST(1024.0 / 65536) + bound * FX_CONST(1.0 / 1024);
    return fx_abs(fx_vec3_dot(q, n)) > reach * norm_bound(n) + (q1 + 2 * reach) * FX_CONST(1.0 / 65536);
#endif
}

/* Whether the point at t lies on the cone's wall between its ends, to within
 * `slack`: a root of the rounded quadratic is a hit only then.  A cone far
 * thinner or shorter than the resolution its quadratic is solved at (a needle
 * hundreds of units long and a few ulps thick, a cone a few ulps across) gives
 * roots nowhere near it.  Within 2 slack of the cone's ends and wall, the hit
 * is inside the box the BVH gives the cone (padded by 64 ulps and 1/32 of the
 * radius), so the tree and the brute-force search agree. */
static int on_wall(const fxrt_cone *cone, const fxrt_cone_fit *fit, const fxrt_ray *ray, fx_real t,
                   fx_real slack)
{
    fx_vec3 q = fx_vec3_sub(fxrt_ray_at(ray, t), cone->base);
    fx_real h = fx_vec3_dot(q, fit->axis);
    fx_real length = fx_vec3_length(fx_vec3_sub(q, fx_vec3_scale(fit->axis, h)));
    fx_real off = fx_abs(fx_sub(length, fx_add(cone->base_radius, fx_mul(fit->slope, h))));
    return off <= slack && h >= fx_neg(slack) && h <= fx_add(fit->length, slack);
}

/* ---- the flared cone: radius changing faster than height ------------------ */

/* A cone whose slope k is steeper than 1 (a lampshade, a funnel, an annulus
 * nearly flat) is a height over the radius rather than a radius over the
 * height.  Its quadratic, solved as below, takes k^2, which leaves the Q16.16
 * range beyond k = 181, and an end check on the height would misplace the rim
 * by k times the height's rounding.  So it is solved as the root of
 *
 *   G(t) = L rho(t) - dr h(t) - L r0,
 *
 * L the length, dr = apex radius - base radius, r0 the base radius, h the height
 * above the base and rho the distance from the axis of the point at t: L times
 * the distance from the wall in radius (no slope in it, so no limit on the
 * slope), zero on the cone, positive outside it.  rho is convex along the ray,
 * so G is: Newton steps from a point where G > 0 approach the nearest root on
 * that side without passing it (but for rounding), quadratically near it, and
 * a step that would go uphill means there is no root that way.  From where the
 * ray enters the sphere that holds the cone they find the entering root; from
 * where it leaves it, the leaving one (the inside facing the ray).  G is
 * evaluated in 64 bits from the Q16.16 point, to about an ulp of the height
 * and the radius; the rims are checked on the radius, and the roots depend on
 * the ray and the cone only, not on t_max. */

#if FXRT_NUMBER == FXRT_NUMBER_FIXED
typedef int64_t flare_wide; /* Q16 coordinates beyond 32 bits, G and G' in Q32 */
#define FLARE_CONVERGED(step, scale) ((step) <= 16) /* ulps: the step after is far below one */
#else
typedef fx_real flare_wide;
#if FXRT_NUMBER == FXRT_NUMBER_FLOAT
#define FLARE_CONVERGED(step, scale) ((step) <= (scale) * (fx_real)(4 * FLT_EPSILON))
#else
#define FLARE_CONVERGED(step, scale) ((step) <= (scale) * (fx_real)(64 * DBL_EPSILON))
#endif
#endif
#define FLARE_STEPS 24 /* a simple root takes 3 to 6; only a grazing ray goes on */

typedef struct flare {
    flare_wide o[3];   /* the ray's origin relative to the base */
    fx_real d[3], w[3]; /* the ray's direction, the axis */
    fx_real dw;        /* d . w */
    fx_real length, dr, r0;
    fx_real lo, hi;    /* the part of the ray in the bounding sphere, after t_min */
    fx_real scale;     /* the size of the numbers, for the float builds' convergence test */
#if FXRT_NUMBER == FXRT_NUMBER_FIXED
    int32_t e;         /* |w|^2 - 1 in Q32: the rounded axis is unit only to ~2^-16 */
#endif
} flare;

typedef struct flare_value {
    flare_wide g, slope; /* G(t) and G'(t) */
    flare_wide rho;      /* the distance from the axis (fixed: Q16) */
} flare_value;

#if FXRT_NUMBER == FXRT_NUMBER_FIXED
static int64_t round_q32(int64_t v) { return (v + 0x8000) >> 16; }
static uint64_t magnitude64(int64_t v) { return v < 0 ? 0u - (uint64_t)v : (uint64_t)v; }

/* G and G' at t.  |o + t d| stays within the padded bounding sphere, below
 * 2^31.01 (flare_setup), L and the radii below 2^30: the squares sum below 2^64,
 * the products stay below 2^62.  The height and the offset from the axis are
 * taken along the unit vector of w: h = q . w / |w| and q - (q . w / |w|^2) w,
 * to first order in e (which 10 units up would be 8 ulps). */
static void flare_at(const flare *f, fx_real t, flare_value *v)
{
    int64_t q[3], s, h, p, along = 0;
    fx_real rho_rate;
    uint64_t rho2 = 0;
    int i;
    for (i = 0; i < 3; i++)
        q[i] = f->o[i] + round_q32(fx__mul_s64(f->d[i], t));
    s = round_q32(q[0] * f->w[0] + q[1] * f->w[1] + q[2] * f->w[2]); /* q . w */
    h = s - ((s * f->e + ((int64_t)1 << 32)) >> 33);
    s -= (s * f->e + ((int64_t)1 << 31)) >> 32;
    for (i = 0; i < 3; i++) {
        p = q[i] - round_q32(s * f->w[i]);
        rho2 += magnitude64(p) * magnitude64(p);
        along += p * f->d[i];
    }
    v->rho = (int64_t)fx__sqrt_u64(rho2);
    /* rho' = p . d / rho, within [-1, 1] up to the rounding of d; 0 on the axis,
     * where any value between is a slope of the kink */
    rho_rate = v->rho > 0 ? (fx_real)(along / v->rho) : 0;
    v->g = f->length * v->rho - f->dr * h - fx__mul_s64(f->length, f->r0);
    v->slope = fx__mul_s64(f->length, rho_rate) - fx__mul_s64(f->dr, f->dw);
}

/* |num / den| in Q16 (num and den of one scale, den != 0), FX_MAX beyond the
 * range.  |den| < 2^47.01 (flare_at's G'). */
static fx_real flare_quotient(flare_wide num, flare_wide den)
{
    uint64_t n = magnitude64(num), d = magnitude64(den), whole = n / d, rest = n - whole * d;
    if (whole >= (1u << 15) - 1)
        return FX_MAX;
    /* rest < d: shifted by 16 it stays below 2^64 */
    return (fx_real)((whole << 16) + ((rest << 16) + d / 2) / d);
}
#else
static void flare_at(const flare *f, fx_real t, flare_value *v)
{
    fx_vec3 d = fx_vec3_make(f->d[0], f->d[1], f->d[2]), w = fx_vec3_make(f->w[0], f->w[1], f->w[2]);
    fx_vec3 q = fx_vec3_make(f->o[0] + t * d.x, f->o[1] + t * d.y, f->o[2] + t * d.z);
    fx_real h = fx_vec3_dot(q, w);
    fx_vec3 p = fx_vec3_sub(q, fx_vec3_scale(w, h));
    v->rho = fx_vec3_length(p);
    v->g = f->length * v->rho - f->dr * h - f->length * f->r0;
    v->slope = f->length * (v->rho > 0 ? fx_vec3_dot(p, d) / v->rho : 0) - f->dr * f->dw;
}

static fx_real flare_quotient(flare_wide num, flare_wide den)
{
    fx_real q = fx_abs(num / den);
    return q < FX_MAX ? q : FX_MAX; /* also for NaN */
}
#endif

/* The frame of the search; 0 when the ray misses the bounding sphere (of radius
 * L + the larger radius around the base, padded by 2^-12 for the rounding of
 * the direction) after t_min. */
static int flare_setup(const fxrt_cone *cone, const fxrt_cone_fit *fit, const fxrt_ray *ray, flare *f)
{
    fx_real wider = fx_max(cone->base_radius, cone->apex_radius);
    f->d[0] = ray->direction.x, f->d[1] = ray->direction.y, f->d[2] = ray->direction.z;
    f->w[0] = fit->axis.x, f->w[1] = fit->axis.y, f->w[2] = fit->axis.z;
    f->dw = fx_vec3_dot(ray->direction, fit->axis);
    f->length = fit->length;
    f->dr = fx_sub(cone->apex_radius, cone->base_radius);
    f->r0 = cone->base_radius;
#if FXRT_NUMBER == FXRT_NUMBER_FIXED
    {
        int64_t o[3], b, v, bound, t_lo, t_hi;
        uint64_t dist2 = 0, r2;
        int32_t i;
        /* within FXRT_COORD_LIMIT radii and length are below 2^14 units and
         * differences of coordinates below 2^15; a unit direction */
        if (f->length >= (INT32_C(1) << 30) || wider >= (INT32_C(1) << 30) || fxrt__bits_beyond_two(ray->direction) ||
            fxrt__bits_beyond_two(fit->axis))
            return 0;
        /* d and w of unit length to 2^-10 (fxrt_fit_cone's axis is to 2^-15,
         * the tracer's directions to 2^-12): the bounds above hold */
        f->e = fxrt__low_word(fit->axis);
        i = fxrt__low_word(ray->direction);
        if (f->e > (INT32_C(1) << 22) || f->e < -(INT32_C(1) << 22) || i > (INT32_C(1) << 22) ||
            i < -(INT32_C(1) << 22))
            return 0;
        o[0] = (int64_t)ray->origin.x - cone->base.x;
        o[1] = (int64_t)ray->origin.y - cone->base.y;
        o[2] = (int64_t)ray->origin.z - cone->base.z;
        b = round_q32(o[0] * f->d[0] + o[1] * f->d[1] + o[2] * f->d[2]); /* -(the closest approach) */
        for (i = 0; i < 3; i++) {
            if (magnitude64(o[i]) >= ((uint64_t)1 << 31))
                return 0;
            f->o[i] = o[i];
            v = o[i] - round_q32(b * f->d[i]); /* the base's offset from the ray, < 2^32 */
            dist2 += (magnitude64(v) >> 1) * (magnitude64(v) >> 1); /* Q30, rounded down */
        }
        bound = (int64_t)f->length + wider;
        bound += (bound >> 12) + 16;
        r2 = (uint64_t)((bound + 1) >> 1) * (uint64_t)((bound + 1) >> 1); /* Q30, rounded up */
        if (dist2 >= r2)
            return 0;
        v = 2 * (int64_t)fx__sqrt_u64(r2 - dist2) + 2; /* the half chord, Q16, rounded up */
        t_lo = -b - v;
        t_hi = -b + v;
        f->scale = 0;
        if (t_lo < ray->t_min)
            t_lo = ray->t_min;
        if (t_hi > FX_MAX)
            t_hi = FX_MAX;
        if (t_lo > t_hi)
            return 0;
        f->lo = (fx_real)t_lo;
        f->hi = (fx_real)t_hi;
    }
#else
    {
        fx_vec3 o = fx_vec3_sub(ray->origin, cone->base);
        fx_real b = fx_vec3_dot(o, ray->direction), bound = (f->length + wider) * (1 + FX_CONST(1.0 / 4096)), half;
        fx_vec3 v = fx_vec3_sub(o, fx_vec3_scale(ray->direction, b));
        fx_real dist2 = fx_vec3_dot(v, v);
        if (!(dist2 < bound * bound))
            return 0;
        half = fx_sqrt(bound * bound - dist2);
        f->o[0] = o.x, f->o[1] = o.y, f->o[2] = o.z;
        f->lo = fx_max(-b - half, ray->t_min);
        f->hi = -b + half;
        f->scale = fx_abs(b) + bound;
        if (!(f->lo <= f->hi))
            return 0;
    }
#endif
    return 1;
}

/* The root of G nearest to `from` (where G > 0) in the direction `up` (1) or
 * down (0), within [f->lo, f->hi], into *t and *v; 0 when there is none.  The
 * rounding of G' (of d . w above all) can carry a long first step past the
 * root by about 2^-16 of its length; the steps from there come back. */
static int flare_root(const flare *f, fx_real from, int up, fx_real *t, flare_value *v)
{
    fx_real step;
    int i, toward;
    *t = from;
    flare_at(f, from, v);
    if (v->g <= 0)
        return 0;
    for (i = 0; i < FLARE_STEPS; i++) {
        /* The step heads for the root sought, before it (G > 0) or just
         * past it (G < 0), when G falls toward it: G' < 0 for the entering
         * root, > 0 for the leaving one. */
        toward = up ? v->slope < 0 : v->slope > 0;
        if (!toward)
            return v->g <= 0; /* G > 0: it grows that way and has no root there;
                               * G <= 0: past both roots of a ray that touches the cone */
        /* a step too long for the number type is cut short: from any point
         * before the root the steps go on toward it */
        step = flare_quotient(v->g, v->slope);
        if ((v->g > 0) == up ? step > fx_sub(f->hi, *t) : step > fx_sub(*t, f->lo))
            return 0; /* the root lies beyond the sphere */
        *t = (v->g > 0) == up ? fx_add(*t, step) : fx_sub(*t, step);
        flare_at(f, *t, v);
        if (FLARE_CONVERGED(step, f->scale))
            return 1; /* the step after would be far below the rounding */
    }
    return 1; /* a ray that touches the cone: as close as it gets */
}

/* Whether a root is a hit: in (t_min, t_max) and on the cone between its rims. */
static int flare_hit(const fxrt_cone *cone, const fxrt_ray *ray, fx_real t, fx_real t_max, flare_wide rho)
{
    return t > ray->t_min && t < t_max && rho >= fx_min(cone->base_radius, cone->apex_radius) &&
           rho <= fx_max(cone->base_radius, cone->apex_radius);
}

/* fxrt_hit_cone for |slope| > 1 */
static FX__NOINLINE int hit_flared_cone(const fxrt_cone *cone, const fxrt_cone_fit *fit, int two_sided,
                                        const fxrt_ray *ray, fx_real *t)
{
    flare f;
    flare_value v;
    fx_real root;
    if (passes_wide_of_axis(cone, fit, ray, fx_add(fit->length, fx_max(cone->base_radius, cone->apex_radius))) ||
        !flare_setup(cone, fit, ray, &f))
        return 0;
    if (flare_root(&f, f.lo, 1, &root, &v)) {
        /* entering, the outside facing the ray: the nearest hit if on the cone */
        if (flare_hit(cone, ray, root, *t, v.rho)) {
            *t = root;
            return 1;
        }
        if (root >= *t)
            return 0; /* the other root is farther still */
        f.lo = root;
    } else if (v.g > 0) {
        return 0; /* G > 0 from the start on: the ray misses the cone */
    }
    /* leaving, the inside facing the ray */
    if (!two_sided || !flare_root(&f, f.hi, 0, &root, &v) || !flare_hit(cone, ray, root, *t, v.rho))
        return 0;
    *t = root;
    return 1;
}

/* fxrt_hit_cone for |slope| <= 1 */
static FX__NOINLINE int hit_cone_quadratic(const fxrt_cone *cone, const fxrt_cone_fit *fit, int two_sided,
                                           const fxrt_ray *ray, fx_real *t)
{
    fx_real t_min = ray->t_min, t_max = *t, bound, start, hq, dw, rq, a, b, c, h, roots[2], k = fit->slope;
    fx_vec3 q, qp, dp;
    unsigned shift = 0;
    int i, found;
    /* Start the ray at the sphere around the base that holds the cone: no hit
     * lies before it, and what follows is small numbers only. */
    bound = fx_add(fit->length, fx_max(cone->base_radius, cone->apex_radius));
    if (passes_wide_of_axis(cone, fit, ray, bound))
        return 0;
    q = fx_vec3_sub(cone->base, ray->origin);
    start = fx_max(0, fx_sub(fx_vec3_dot(q, ray->direction), bound));
    q = fx_vec3_sub(fxrt_ray_at(ray, start), cone->base); /* origin relative to the base */
    if (fx_vec3_longer_than(q, fx_add(bound, bound)))
        return 0; /* the ray passes the bounding sphere by */
#if FXRT_NUMBER == FXRT_NUMBER_FIXED
    while ((bound >> shift) >= (INT32_C(64) << 16))
        shift++; /* now |q| < 128: the squares below stay within range */
#endif
    dw = fx_vec3_dot(ray->direction, fit->axis);
    dp = fx_vec3_sub(ray->direction, fx_vec3_scale(fit->axis, dw));
    a = fx_vec3_dot(dp, dp);
    if (a > FX_CONST(1.0 / 64)) { /* 7 degrees or more from the axis */
        /* Then move to where the ray passes the axis closest: there the terms of
         * the quadratic are small and b^2 - ac does not cancel (a thin cone seen
         * from afar would otherwise be missed). */
        qp = fx_vec3_sub(q, fx_vec3_scale(fit->axis, fx_vec3_dot(q, fit->axis)));
        start = fx_sub(start, fx_div(fx_vec3_dot(qp, dp), a));
        q = fx_vec3_sub(fxrt_ray_at(ray, start), cone->base);
    }
    q = fx_vec3_make(scale_down(q.x, shift), scale_down(q.y, shift), scale_down(q.z, shift));
    /* |q_perp + t d_perp| = r(h), r(h) = base_radius + k h, h = q.w + t d.w */
    hq = fx_vec3_dot(q, fit->axis);
    qp = fx_vec3_sub(q, fx_vec3_scale(fit->axis, hq));
    rq = fx_add(scale_down(cone->base_radius, shift), fx_mul(k, hq));
    a = fx_sub(fx_vec3_dot(dp, dp), fx_mul(fx_mul(k, k), fx_mul(dw, dw)));
    b = fx_sub(fx_vec3_dot(qp, dp), fx_mul(fx_mul(k, rq), dw)); /* half of the linear term */
    c = fx_sub(fx_vec3_dot(qp, qp), fx_mul(rq, rq));
    if (a == 0) { /* a ray along the cone's side: one root */
        if (b == 0)
            return 0;
        roots[0] = roots[1] = fx_div(fx_neg(c), fx_add(b, b));
    } else {
#if FXRT_NUMBER == FXRT_NUMBER_FIXED
        int64_t disc = FXRT__WIDE_MUL(b, b) - FXRT__WIDE_MUL(a, c); /* Q32, exact */
        if (disc < 0)
            return 0;
        h = (fx_real)fx__sqrt_u64((uint64_t)disc);
#else
        fx_real disc = b * b - a * c;
        if (disc < 0)
            return 0;
        h = fx_sqrt(disc);
#endif
        /* the stable pair: q = -(b + sign(b) h), roots q / a and c / q; the other
         * form loses the near root when a is small (a ray almost along the side) */
        {
            fx_real q2 = fx_neg(b >= 0 ? fx_add(b, h) : fx_sub(b, h));
            if (q2 == 0)
                return 0;
            roots[0] = fx_div(q2, a);
            roots[1] = fx_div(c, q2);
        }
        if (roots[0] > roots[1]) {
            fx_real swap = roots[0];
            roots[0] = roots[1];
            roots[1] = swap;
        }
    }
    /* The nearer of the roots that hit: refined, a far root can come out nearer
     * than the near one (a cone of a few ulps), and taking the first that fits
     * would make the answer depend on t_max. */
    found = 0;
    for (i = 0; i < 2; i++) {
        fx_real height = fx_add(hq, fx_mul(roots[i], dw)), along;
        if (height < 0 || height > scale_down(fit->length, shift))
            continue; /* beyond the ends: the cone has no caps */
        along = refine_cone_root(cone, fit, ray, fx_add(start, scale_up(roots[i], shift)));
        if (along <= t_min || along >= t_max || (found && along >= *t))
            continue;
        /* on the wall to 24 ulps and 1/256 of the radius (the accuracy tests
         * find every hit within 20 ulps) */
        if (!on_wall(cone, fit, ray, along,
                     fx_add(24 * FX_EPSILON, fx_max(cone->base_radius, cone->apex_radius) / 256)))
            continue;
        if (!two_sided) {
            fx_vec3 n = fxrt_cone_normal(cone, fit, fxrt_ray_at(ray, along));
            if (fx_vec3_dot(n, ray->direction) > 0)
                continue; /* the inside, seen through the open end */
        }
        *t = along;
        found = 1;
    }
    return found;
}

int fxrt_hit_cone(const fxrt_cone *cone, const fxrt_cone_fit *fit, int two_sided,
                  const fxrt_ray *ray, fx_real *t)
{
    if (!fit->valid)
        return 0;
    /* one or the other, each out of line: the stack holds the frame of one */
    if (fx_abs(fit->slope) > FX_ONE)
        return hit_flared_cone(cone, fit, two_sided, ray, t);
    return hit_cone_quadratic(cone, fit, two_sided, ray, t);
}

fx_vec3 fxrt_cone_normal(const fxrt_cone *cone, const fxrt_cone_fit *fit, fx_vec3 point)
{
    /* outward: the radial direction, tilted back along the axis by the slope */
    fx_vec3 q = fx_vec3_sub(point, cone->base);
    fx_vec3 radial = fx_vec3_normalize(fx_vec3_sub(q, fx_vec3_scale(fit->axis, fx_vec3_dot(q, fit->axis))));
    return fx_vec3_normalize(fx_vec3_sub(radial, fx_vec3_scale(fit->axis, fit->slope)));
}
#else
/* left out with FXRT_CONES 0 (fxrt_intersect.h): marked invalid, no hit, no normal */
int fxrt_fit_cone(const fxrt_cone *cone, fxrt_cone_fit *fit)
{
    (void)cone;
    fit->valid = 0;
    return 0;
}

int fxrt_hit_cone(const fxrt_cone *cone, const fxrt_cone_fit *fit, int two_sided,
                  const fxrt_ray *ray, fx_real *t)
{
    (void)cone;
    (void)fit;
    (void)two_sided;
    (void)ray;
    (void)t;
    return 0;
}

fx_vec3 fxrt_cone_normal(const fxrt_cone *cone, const fxrt_cone_fit *fit, fx_vec3 point)
{
    (void)cone;
    (void)fit;
    (void)point;
    return fx_vec3_make(0, 0, 0);
}
#endif
