// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 the fxrt authors
// test_intersect.cpp - every ray-primitive routine against a long double oracle on
// random and hand-picked rays: hit and miss agree except inside a grazing band,
// and the errors of t, of the hit point's distance from the surface, and of the
// normal stay within measured, asserted limits.  The surface distance bound is
// what FXRT_SURFACE_OFFSET must exceed.
#include "test_support.h"

#include <cstdlib>

#include "fxrt_intersect.h"
#include "fxrt_render.h"

namespace {

typedef long double ld;
struct D {
    ld x, y, z;
};
D operator-(D a, D b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
D operator+(D a, D b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
D operator*(ld s, D a) { return {s * a.x, s * a.y, s * a.z}; }
ld dot(D a, D b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
D cross(D a, D b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
ld len(D a) { return std::sqrt(dot(a, a)); }
D unit(D a) { return (1 / len(a)) * a; }
D d_of(fx_vec3 v) { return {to_ld(v.x), to_ld(v.y), to_ld(v.z)}; }
fx_vec3 v_of(D d) { return fx_vec3_make(from_ld(d.x), from_ld(d.y), from_ld(d.z)); }

// Two draws never meet in one expression, where the order of the operands is
// open: each has a statement or a declarator of its own, so that every compiler
// tests the same inputs.
ld uniform(ld lo, ld hi) { return lo + (hi - lo) * (ld)(rng()() >> 11) / (ld)(1ull << 53); }
D random_point(ld extent) { return {uniform(-extent, extent), uniform(-extent, extent), uniform(-extent, extent)}; }
D random_unit()
{
    for (;;) {
        D d = random_point(1);
        if (dot(d, d) > 0.01 && dot(d, d) <= 1) return unit(d);
    }
}

fxrt_ray make_ray(D origin, D direction)
{
    fxrt_ray r;
    r.origin = v_of(origin);
    r.direction = fx_vec3_normalize(v_of(direction));
    r.t_min = 0;
    return r;
}

// Worst errors over one routine's cases.
struct Errors {
    ld t = 0, surface = 0, normal = 0; // t and surface distance in ulps; normal in radians
    long hits = 0, misses = 0, grazing_disagreements = 0;
};

void report(const char *name, const Errors &e, ld t_limit, ld surface_limit, ld normal_limit)
{
    std::printf("%-8s hits %ld misses %ld grazing disagreements %ld | max error: t %.2Lf ulp, "
                "surface %.2Lf ulp, normal %.2Le rad\n",
                name, e.hits, e.misses, e.grazing_disagreements, e.t, e.surface, e.normal);
    EXPECT_LE(e.t, t_limit) << name;
    EXPECT_LE(e.surface, surface_limit) << name;
    EXPECT_LE(e.normal, normal_limit) << name;
    EXPECT_GT(e.hits, 1000) << name;
    EXPECT_GT(e.misses, 1000) << name;
    if (kFixed) {
        record_accuracy(std::string(name) + ": hit t", "random and grazing rays", e.hits, ulps(e.t), "-",
                        "<= " + ulps(t_limit), e.t <= t_limit);
        record_accuracy(std::string(name) + ": hit point off the surface", "same", e.hits,
                        ulps(e.surface), "-", "< FXRT_SURFACE_OFFSET (16 ulp)", e.surface < 16);
    }
}

// A nearest positive root of |o + t d - c|^2 = r^2 in long double, entering side.
bool oracle_sphere(D o, D d, D c, ld r, ld *t, ld *grazing)
{
    D l = c - o;
    ld a = dot(d, d), b = dot(l, d) / a, perp2 = dot(l, l) - b * b * a;
    *grazing = std::fabs(std::sqrt(std::max((ld)0, perp2)) - r);
    ld disc = r * r - perp2;
    if (disc < 0) return false;
    *t = b - std::sqrt(disc / a);
    return *t > 0;
}

} // namespace

TEST(Intersect, SphereAgainstOracle)
{
    Errors e;
    const ld band = 0.002; // rays passing within this distance of tangency may disagree
    for (int i = 0; i < 300000; i++) {
        D c = random_point(40);
        ld r = std::pow((ld)10, uniform(-1.5, 1.4));
        D o = random_point(60), d;
        switch (i % 4) {
        case 0: d = random_unit(); break;
        case 1: { // near the centre
            D off = random_unit();
            d = unit((c - o) + (r * uniform(0, 1.5)) * off);
            break;
        }
        case 2: { // tangent within a hair
            D to = unit(c - o), side = unit(cross(to, random_unit()));
            D aim = c + (r * (1 + uniform(-0.002, 0.002))) * side;
            d = unit(aim - o);
            break;
        }
        default: { // on the surface
            D off = random_unit();
            o = c + (r * (1 + uniform(-1e-4, 1e-4))) * off;
            d = random_unit();
            break;
        }
        }
        fxrt_sphere s;
        s.center = v_of(c);
        s.radius = from_ld(r);
        s.material = 0;
        fxrt_ray ray = make_ray(o, d);
        D oo = d_of(ray.origin), dd = d_of(ray.direction), cc = d_of(s.center);
        ld rr = to_ld(s.radius), t_exact = 0, grazing = 0; // set by oracle_sphere
        bool want = oracle_sphere(oo, dd, cc, rr, &t_exact, &grazing);
        fx_real t;
        bool got = (t = FX_MAX, fxrt_hit_sphere(&s, 0, &ray, &t));
        bool near_origin = want && t_exact < 0.001;
        if (got != want) {
            ASSERT_TRUE(grazing < band || near_origin || std::fabs(len(oo - cc) - rr) < 0.001)
                << "hit " << got << " vs " << want << " at grazing " << (double)grazing << " case " << i;
            e.grazing_disagreements++;
            continue;
        }
        if (!got) {
            e.misses++;
            continue;
        }
        e.hits++;
        if (grazing < band || near_origin) continue; // t is ill-conditioned there; the point is not
        D p = d_of(fxrt_ray_at(&ray, t));
        ld cosine = std::fabs(dot(unit(p - cc), unit(dd)));
        if (cosine > 0.1) // t is conditioned by the angle of incidence, as for a plane
            e.t = std::max(e.t, std::fabs(to_ld(t) - t_exact) / kUlp * cosine);
        e.surface = std::max(e.surface, std::fabs(len(p - cc) - rr) / kUlp);
        D n = d_of(fxrt_sphere_normal(&s, v_of(p)));
        e.normal = std::max(e.normal, len(n - unit(p - cc)));
    }
    report("sphere", e, kFixed ? 3 : 4, kFixed ? 3 : 4, kFixed ? 2e-5L : 1e-5L);
}

// A BVH offers a sphere the best t so far as t_max: its answer must not depend
// on it, also for directions that mirror bounces have moved off unit length
// (|d|^2 - 1 up to ~2^-12 after five; fuzz/findings/huge_glass_sphere.nff).
TEST(Intersect, SphereHitDoesNotDependOnTMax)
{
    long hits = 0;
    for (int i = 0; i < 200000; i++) {
        D c = random_point(40);
        ld r = std::pow((ld)10, uniform(-1.5, 3));
        D o = random_point(800);
        D off = random_unit();
        D aim = c + (r * uniform(0, 1.02)) * off;
        fxrt_sphere s;
        s.center = v_of(c);
        s.radius = from_ld(r);
        s.material = 0;
        fxrt_ray ray = make_ray(o, aim - o);
        ld stretch = 1 + uniform(-1, 1) * std::ldexp((ld)1, -11); // |d| off by up to 2^-12
        ray.direction = v_of(stretch * d_of(ray.direction));
        for (int two_sided = 0; two_sided < 2; two_sided++) {
            fx_real t = FX_MAX;
            if (!fxrt_hit_sphere(&s, two_sided, &ray, &t)) continue;
            hits++;
            const fx_real nearest = t;
            for (fx_real above : {fx_real(1), fx_real(2), fx_real(1000), fx_real(from_ld(uniform(0, 50)) + 1)}) {
                fx_real limit = fx_add(nearest, above);
                t = limit;
                ASSERT_TRUE(fxrt_hit_sphere(&s, two_sided, &ray, &t)) << "case " << i << " t_max +" << above;
                ASSERT_EQ(t, nearest) << "case " << i << " t_max +" << above;
            }
            t = nearest; // nothing nearer
            ASSERT_FALSE(fxrt_hit_sphere(&s, two_sided, &ray, &t)) << "case " << i;
        }
    }
    EXPECT_GT(hits, 50000);
}

TEST(Intersect, PlaneAndPolygonAgainstOracle)
{
    Errors e;
    for (int i = 0; i < 300000; i++) {
        // a random triangle or quad (possibly concave: a dart), and a ray at it
        D n = random_unit(), u = unit(cross(n, random_unit())), w = cross(n, u);
        D base = random_point(30);
        ld size = std::pow((ld)10, uniform(-1.5, 1.2));
        std::vector<D> pts;
        pts.push_back(base);
        pts.push_back(base + size * u);
        if (i % 2) // the notch of a dart
            pts.push_back(base + (size * (ld)0.2) * u + (size * (ld)0.3) * w);
        pts.push_back(base + size * w);
        std::vector<fx_vec3> verts;
        for (D p : pts) verts.push_back(v_of(p));
        fxrt_plane_fit fit;
        if (!fxrt_fit_polygon(verts.data(), (uint32_t)verts.size(), &fit)) continue;
        ld along_w = uniform(-0.2, 1.0), along_u = uniform(-0.2, 1.0);
        D target = base + (size * along_u) * u + (size * along_w) * w;
        D way = random_unit();
        D o = target + uniform(0.5, 50) * way;
        fxrt_ray ray = make_ray(o, target - o);
        // the oracle: the stored plane (its Q16 normal is checked against the
        // vertices' below), the crossing test in 2D against the stored vertices
        std::vector<D> vd;
        for (fx_vec3 v : verts) vd.push_back(d_of(v));
        D newell = {0, 0, 0}; // the normal of the stored (not quite planar) vertices
        for (size_t a = 0, b = vd.size() - 1; a < vd.size(); b = a++)
            newell = newell + D{(vd[b].y - vd[a].y) * (vd[b].z + vd[a].z), (vd[b].z - vd[a].z) * (vd[b].x + vd[a].x),
                                (vd[b].x - vd[a].x) * (vd[b].y + vd[a].y)};
        D exact_normal = unit(newell);
        D nn = d_of(fit.normal);
        D oo = d_of(ray.origin), dd = d_of(ray.direction);
        ld denom = dot(nn, dd);
        if (std::fabs(denom) < 1e-3) continue; // parallel within a hair: no oracle answer
        ld t_exact = (to_ld(fit.offset) - dot(nn, oo)) / denom;
        D p = oo + t_exact * dd;
        // inside by the 2D crossing rule, and the distance of p from the nearest edge
        int axis = std::fabs(nn.x) >= std::fabs(nn.y) && std::fabs(nn.x) >= std::fabs(nn.z) ? 0
                   : std::fabs(nn.y) >= std::fabs(nn.z)                                    ? 1
                                                                                           : 2;
        auto pu = [&](D q) { return axis == 0 ? q.y : q.x; };
        auto pv = [&](D q) { return axis == 2 ? q.y : q.z; };
        bool inside = false;
        ld edge_distance = 1e9;
        for (size_t a = 0, b = vd.size() - 1; a < vd.size(); b = a++) {
            D A = vd[b], B = vd[a];
            if ((pv(A) > pv(p)) != (pv(B) > pv(p)) &&
                pu(p) < pu(A) + (pv(p) - pv(A)) * (pu(B) - pu(A)) / (pv(B) - pv(A)))
                inside = !inside;
            D ab = B - A;
            ld s = std::max((ld)0, std::min((ld)1, dot(p - A, ab) / dot(ab, ab)));
            edge_distance = std::min(edge_distance, len(p - (A + s * ab)));
        }
        bool want = inside && t_exact > 0;
        fx_real t;
        bool got = (t = FX_MAX, fxrt_hit_polygon(verts.data(), (uint32_t)verts.size(), &fit, 1, &ray, &t));
        if (got != want) {
            // near an edge, by the point's error along the plane: t's error (the
            // rounding of the numerator and of cos times t) over |cos|
            ASSERT_LT(edge_distance, 0.0005 + (4 + 2 * std::fabs(t_exact)) * kUlp / std::fabs(denom))
                << "case " << i << " got " << got;
            e.grazing_disagreements++;
            continue;
        }
        if (!got) {
            e.misses++;
            continue;
        }
        e.hits++;
        // t is conditioned by the angle: measure the point's distance from the plane
        e.t = std::max(e.t, std::fabs(to_ld(t) - t_exact) / kUlp * std::fabs(denom));
        D q = d_of(fxrt_ray_at(&ray, t));
        e.surface = std::max(e.surface, std::fabs(dot(nn, q) - to_ld(fit.offset)) / kUlp);
        D fn = unit(nn);
        e.normal = std::max(e.normal, std::min(len(fn - exact_normal), len(fn + exact_normal)));
    }
    report("polygon", e, kFixed ? 1 : 1, kFixed ? 2 : 1, kFixed ? 2e-5L : 1e-5L);
}

TEST(Intersect, ConeAgainstOracle)
{
    Errors e;
    for (int i = 0; i < 200000; i++) {
        D base = random_point(20), axis = random_unit();
        ld length = std::pow((ld)10, uniform(-1, 1.3));
        ld rb = std::pow((ld)10, uniform(-1.3, 0.7)), ra = i % 3 ? rb * uniform(0, 1.5) : rb;
        fxrt_cone c;
        c.base = v_of(base);
        c.apex = v_of(base + length * axis);
        c.base_radius = from_ld(rb);
        c.apex_radius = from_ld(ra);
        c.material = 0;
        fxrt_cone_fit fit;
        if (!fxrt_fit_cone(&c, &fit)) continue;
        D side = unit(cross(axis, random_unit()));
        ld across = uniform(0, 1.3), along = uniform(-0.1, 1.1);
        D target = base + (length * along) * axis + (std::max(rb, ra) * across) * side;
        D way = random_unit();
        D o = target + uniform(1, 60) * way;
        fxrt_ray ray = make_ray(o, target - o);
        // oracle: the same quadratic in long double from the stored values
        D B = d_of(c.base), A = d_of(c.apex), w = unit(A - B), oo = d_of(ray.origin), dd = d_of(ray.direction);
        ld L = len(A - B), r0 = to_ld(c.base_radius), k = (to_ld(c.apex_radius) - r0) / L;
        D q = oo - B;
        ld hq = dot(q, w), dw = dot(dd, w);
        D qp = q - hq * w, dp = dd - dw * w;
        ld rq = r0 + k * hq;
        ld qa = dot(dp, dp) - k * k * dw * dw, qb = dot(qp, dp) - k * rq * dw, qc = dot(qp, qp) - rq * rq;
        ld disc = qb * qb - qa * qc;
        bool want = false;
        ld t_exact = 0, grazing = std::sqrt(std::fabs(disc)); // small: the ray touches the cone
        if (disc >= 0 && std::fabs(qa) > 1e-12) {
            ld s = std::sqrt(disc), roots[2] = {(-qb - s) / qa, (-qb + s) / qa};
            if (roots[0] > roots[1]) std::swap(roots[0], roots[1]);
            for (ld root : roots) {
                ld h = hq + root * dw;
                if (root > 0 && h >= 0 && h <= L) {
                    D p = oo + root * dd, radial = unit((p - B) - dot(p - B, w) * w);
                    D n = unit(radial - k * w);
                    if (dot(n, dd) > 0) continue; // the inside, one-sided
                    want = true;
                    t_exact = root;
                    ld h_edge = std::min(h, L - h);
                    grazing = std::min(grazing, h_edge);
                    break;
                }
            }
            for (ld root : roots) grazing = std::min(grazing, std::min(std::fabs(hq + root * dw), std::fabs(hq + root * dw - L)));
        }
        fx_real t;
        bool got = (t = FX_MAX, fxrt_hit_cone(&c, &fit, 0, &ray, &t));
        if (got != want) {
            // the band widens with the slope: a steep cone is nearly a flat ring
            ASSERT_LT(grazing, 0.03 * (1 + std::fabs(k))) << "case " << i << " got " << got << " t " << (double)t_exact
                << " L " << (double)L << " rb " << (double)r0 << " ra " << (double)to_ld(c.apex_radius)
                << " hq " << (double)hq << " dw " << (double)dw << " |q| " << (double)len(q);
            e.grazing_disagreements++;
            continue;
        }
        if (!got) {
            e.misses++;
            continue;
        }
        e.hits++;
        if (grazing < 0.03 * (1 + std::fabs(k))) continue;
        D p = d_of(fxrt_ray_at(&ray, t));
        D qq = p - B;
        ld h = dot(qq, w);
        // within 10 degrees of the wall the quadratic's a = |d_perp|^2 - k^2 (d.w)^2
        // is small and, rounded to Q16.16, limits the hit to ~1e-3 units: a known
        // limit of the fixed build (see docs/ACCURACY.md), left out of the bound
        if (std::fabs(dot(unit(unit(qq - h * w) - k * w), dd)) < 0.17) continue;
        ld surf = std::fabs(len(qq - h * w) - (r0 + k * h)) / std::sqrt(1 + k * k) / kUlp;
        if (surf > e.surface && std::getenv("FXRT_DEBUG_CONE"))
            std::printf("worst so far %.1Lf ulp: L %.4Lf rb %.4Lf k %.3Lf t %.3Lf dw %.4Lf h %.4Lf\n", surf, L, r0, k,
                        t_exact, dw, h);
        e.surface = std::max(e.surface, surf);
        e.t = std::max(e.t, std::fabs(to_ld(t) - t_exact) / kUlp * std::fabs(dot(unit(unit(qq - h * w) - k * w), dd)));
        D n = d_of(fxrt_cone_normal(&c, &fit, v_of(p)));
        D exact_n = unit(unit(qq - h * w) - k * w);
        e.normal = std::max(e.normal, len(n - exact_n));
    }
    report("cone", e, kFixed ? 25 : 1, kFixed ? 25 : 1, kFixed ? 8e-3L : 2e-4L);
}

// Flared cones (|slope| > 1: lampshades, funnels, annuli nearly flat) of slopes up
// to 30,000 and radii up to 8,000 against the long double quadratic, from
// random rays at all angles and distances.  The oracle takes the cone as the
// fixed build holds it, the axis and length of its fit: a Q16.16 unit axis
// tilts a cone of radius R by up to R 2^-16.5 along it, as a polygon's fitted
// normal tilts its plane (docs/ACCURACY.md, "The intersection routines").
// Hit and miss must agree unless the oracle's answer changes when the wall moves
// by a few ulps of its height or radius (the rounding of h is k times that in
// the radius): a ray that touches the cone, or meets it at a rim.
namespace {
struct FlaredOracle {
    D base, w, o, d;
    ld length, r0, r1;
    bool two_sided;
    // the nearest hit with the wall moved outward by `shift` (radius units)
    bool hit(ld shift, ld *t_hit) const
    {
        ld k = (r1 - r0) / length, a0 = r0 + shift, lo = std::min(r0, r1) + shift, hi = std::max(r0, r1) + shift;
        // from near the cone, where the roots are not lost to cancellation (two
        // of them a few ulps apart ten thousand units away would be): where the
        // ray crosses the plane halfway up, or passes the axis closest
        ld dw = dot(d, w), t0;
        D dp = d - dw * w;
        if (std::fabs(dw) > 0.1L)
            t0 = (length / 2 - dot(o - base, w)) / dw;
        else
            t0 = -dot(o - base, dp) / dot(dp, dp);
        D q = o + t0 * d - base;
        ld hq = dot(q, w);
        D qp = q - hq * w;
        ld rq = a0 + k * hq;
        ld qa = dot(dp, dp) - k * k * dw * dw, qb = dot(qp, dp) - k * rq * dw, qc = dot(qp, qp) - rq * rq;
        ld disc = qb * qb - qa * qc;
        if (disc < 0 || qa == 0) return false;
        ld s = std::sqrt(disc), roots[2] = {(-qb - s) / qa, (-qb + s) / qa};
        if (roots[0] > roots[1]) std::swap(roots[0], roots[1]);
        for (ld root : roots) {
            D qq = q + root * d;
            ld h = dot(qq, w), rho = len(qq - h * w);
            root += t0;
            if (root <= 0 || a0 + k * h < 0 || rho < lo || rho > hi) continue; // behind, the other nappe, off the rims
            if (!two_sided && dot(unit(qq - h * w) - k * w, d) > 0) continue; // the inside, one-sided
            *t_hit = root;
            return true;
        }
        return false;
    }
};
} // namespace

TEST(Intersect, FlaredConeAgainstOracle)
{
    // its own stream, whose seed FXRT_FLARED_SEED can change to explore other inputs
    const char *seed = std::getenv("FXRT_FLARED_SEED");
    std::mt19937_64 gen(seed ? std::strtoull(seed, nullptr, 10) : 20270116);
    auto u = [&](ld lo, ld hi) { return lo + (hi - lo) * (ld)(gen() >> 11) / (ld)(1ull << 53); };
    auto unit_vector = [&]() {
        for (;;) {
            D d = {u(-1, 1), u(-1, 1), u(-1, 1)};
            if (dot(d, d) > 0.01 && dot(d, d) <= 1) return unit(d);
        }
    };
    Errors e;
    long cases = 0, two_sided_hits = 0;
    for (int i = 0; i < 200000; i++) {
        ld k = std::pow((ld)10, u(0.001L, 4.5L)) * (i % 2 ? 1 : -1);
        ld small = i % 5 == 0 ? 0 : std::pow((ld)10, u(-2, 3)), length = std::pow((ld)10, u(-2, 1));
        if (small + std::fabs(k) * length > 8000) length = (8000 - small) / std::fabs(k) * u(0.01L, 1);
        ld big = small + std::fabs(k) * length;
        D base = {u(-500, 500), u(-500, 500), u(-500, 500)}, axis = unit_vector();
        fxrt_cone c;
        c.base = v_of(base);
        c.apex = v_of(base + length * axis);
        c.base_radius = from_ld(k > 0 ? small : big);
        c.apex_radius = from_ld(k > 0 ? big : small);
        c.material = 0;
        fxrt_cone_fit fit;
        if (!fxrt_fit_cone(&c, &fit)) continue;
        FlaredOracle x;
        x.base = d_of(c.base);
        x.w = unit(d_of(fit.axis));
        x.length = to_ld(fit.length);
        x.r0 = to_ld(c.base_radius);
        x.r1 = to_ld(c.apex_radius);
        ld kk = (x.r1 - x.r0) / x.length, lo = std::min(x.r0, x.r1), hi = std::max(x.r0, x.r1);
        if (std::fabs(kk) <= 1.0001L) continue; // the other cone test's regime
        cases++;
        // a target on the wall or around its rims, then a ray toward it from near or far
        ld rho_t = u(lo - 0.1L * (hi - lo) - 0.01L, hi + 0.1L * (hi - lo) + 0.01L);
        D radial = unit(cross(x.w, unit_vector()));
        D target = x.base + ((rho_t - x.r0) / kk) * x.w + std::max((ld)0, rho_t) * radial;
        ld distance = i % 3 ? u(1, 60) : u(1, 2 * hi + 10); // (in turn: the order of
        D origin = target + distance * unit_vector();          //  operands is open)
        fxrt_ray ray = make_ray(origin, target - origin);
        x.o = d_of(ray.origin);
        x.d = d_of(ray.direction);
        x.two_sided = i % 4 == 0;
        ld t_exact = 0, t_out = 0, t_in = 0;
        bool want = x.hit(0, &t_exact);
        ld slack = (4 + 4 * std::fabs(kk)) * kUlp; // the wall's rounding, in radius
        bool out = x.hit(slack, &t_out), in = x.hit(-slack, &t_in);
        // ambiguous: the wall so moved gives another answer, or another root (a
        // rim passed, or the two roots of a ray that nearly touches the cone)
        bool ambiguous = out != want || in != want ||
                         (want && (std::fabs(t_out - t_exact) > 0.01L || std::fabs(t_in - t_exact) > 0.01L));
        fx_real t;
        bool got = (t = FX_MAX, fxrt_hit_cone(&c, &fit, x.two_sided, &ray, &t));
        // and a ray within a third of a degree of the wall where it meets it: one
        // that touches the cone there is a hit, one a hair off misses
        auto grazing_at = [&](ld t_at) {
            D qq = x.o + t_at * x.d - x.base;
            ld h = dot(qq, x.w);
            return std::fabs(dot(unit(unit(qq - h * x.w) - kk * x.w), x.d)) < 0.005L;
        };
        ambiguous = ambiguous || (want && grazing_at(t_exact)) || (got && grazing_at(to_ld(t)));
        if (got != want) {
            ASSERT_TRUE(ambiguous) << "case " << i << " got " << got << " k " << (double)kk << " L "
                                   << (double)x.length << " r0 " << (double)x.r0 << " r1 " << (double)x.r1
                                   << " t " << (double)t_exact;
            e.grazing_disagreements++;
            continue;
        }
        if (!got) {
            e.misses++;
            continue;
        }
        e.hits++;
        two_sided_hits += x.two_sided;
        D p = d_of(fxrt_ray_at(&ray, t)), qq = p - x.base;
        ld h = dot(qq, x.w);
        D exact_n = unit(unit(qq - h * x.w) - kk * x.w);
        ld cosine = std::fabs(dot(exact_n, x.d));
        if (ambiguous || cosine < 0.02) continue; // within about a degree of the wall
        ld nerr = len(d_of(fxrt_cone_normal(&c, &fit, v_of(p))) - exact_n);
        ld serr = std::fabs(len(qq - h * x.w) - (x.r0 + kk * h)) / std::sqrt(1 + kk * kk) / kUlp;
        e.surface = std::max(e.surface, serr);
        e.t = std::max(e.t, std::fabs(to_ld(t) - t_exact) / kUlp * cosine);
        // a normal 655 ulps from the axis or less is the direction of a vector
        // that short (its error grows as 1 / rho): left out of the bound
        if (len(qq - h * x.w) >= 0.01L) e.normal = std::max(e.normal, nerr);
    }
    std::printf("flared cones: %ld cases, %ld hits on two-sided ones\n", cases, two_sided_hits);
    EXPECT_LT(e.grazing_disagreements, cases / 1000);
    // (limits: over 60 seeds, 12 million rays, the worst were 2.4 ulps in t, 2.5 off
    // the surface, 3.6e-3 rad in the normal; a float's 24 bits are 31 ulps of
    // Q16.16 at the radius of 8,000, and it measures 73)
    const bool is_float = FXRT_NUMBER == FXRT_NUMBER_FLOAT;
    report("flared cone", e, kFixed ? 3 : is_float ? 160 : 1, kFixed ? 3 : is_float ? 160 : 1,
           kFixed ? 5e-3L : is_float ? 1e-4L : 1e-6L);
}

// The funnel of the fixed build's old defect (radius 1 to 500 over a length of 1,
// slope 499), with rays along its axis: each meets the wall where the radius is
// the ray's distance from the axis, at height (rho - 1) / 499.
TEST(Intersect, FlaredConeHandPicked)
{
    fxrt_cone c;
    c.base = fx_vec3_make(0, 0, 0);
    c.apex = fx_vec3_make(0, FX_ONE, 0);
    c.base_radius = FX_ONE;
    c.apex_radius = fx_from_int(500);
    c.material = 0;
    fxrt_cone_fit fit;
    ASSERT_TRUE(fxrt_fit_cone(&c, &fit));
    fxrt_ray ray;
    ray.t_min = 0;
    fx_real t;
    const ld tol = kFixed ? 2 * kUlp : FXRT_NUMBER == FXRT_NUMBER_FLOAT ? 4e-6L : 1e-12L; // 4 ulps of a float at 10
    for (int rho : {2, 100, 499}) {
        ld h = (ld)(rho - 1) / 499;
        // from below, seen from outside: hit by a one-sided cone
        ray.origin = fx_vec3_make(fx_from_int(rho), fx_from_int(-10), 0);
        ray.direction = fx_vec3_make(0, FX_ONE, 0);
        ASSERT_TRUE((t = FX_MAX, fxrt_hit_cone(&c, &fit, 0, &ray, &t))) << rho;
        EXPECT_NEAR((double)to_ld(t), (double)(10 + h), (double)tol) << rho;
        fx_real first = t;
        EXPECT_TRUE((t = first + 1, fxrt_hit_cone(&c, &fit, 0, &ray, &t))); // the same hit just
        EXPECT_EQ(t, first);                                                 // within t_max
        EXPECT_FALSE((t = first, fxrt_hit_cone(&c, &fit, 0, &ray, &t)));
        // from above, looking into the funnel: its inside, seen by a two-sided cone only
        ray.origin = fx_vec3_make(fx_from_int(rho), fx_from_int(10), 0);
        ray.direction = fx_vec3_make(0, -FX_ONE, 0);
        EXPECT_FALSE((t = FX_MAX, fxrt_hit_cone(&c, &fit, 0, &ray, &t))) << rho;
        ASSERT_TRUE((t = FX_MAX, fxrt_hit_cone(&c, &fit, 1, &ray, &t))) << rho;
        EXPECT_NEAR((double)to_ld(t), (double)(10 - h), (double)tol) << rho;
        // the normal faces down and out, tilted by 1/499 from the axis
        fx_vec3 n = fxrt_cone_normal(&c, &fit, fxrt_ray_at(&ray, t));
        EXPECT_NEAR((double)to_ld(n.y), -499 / std::sqrt(499.0 * 499 + 1), 1e-4);
        EXPECT_NEAR((double)to_ld(n.x), 1 / std::sqrt(499.0 * 499 + 1), 1e-4);
    }
    // through the hole and beyond the rim: no hit
    for (ld x : {0.5L, 0.0L, 500.5L, 2000.0L}) {
        ray.origin = fx_vec3_make(from_ld(x), fx_from_int(-10), 0);
        ray.direction = fx_vec3_make(0, FX_ONE, 0);
        EXPECT_FALSE((t = FX_MAX, fxrt_hit_cone(&c, &fit, 1, &ray, &t))) << (double)x;
    }
    // a ray across the funnel halfway up meets its wall first from outside, where
    // the radius is 250.5, for a one-sided cone as for a two-sided one
    ray.origin = fx_vec3_make(fx_from_int(-1000), FX_CONST(0.5), 0);
    ray.direction = fx_vec3_make(FX_ONE, 0, 0);
    const ld across = kFixed ? 16 * kUlp : FXRT_NUMBER == FXRT_NUMBER_FLOAT ? 4e-4L : 1e-9L;
    ASSERT_TRUE((t = FX_MAX, fxrt_hit_cone(&c, &fit, 0, &ray, &t)));
    EXPECT_NEAR((double)to_ld(t), (double)(1000 - (1 + 0.5L * 499)), (double)across);
    ASSERT_TRUE((t = FX_MAX, fxrt_hit_cone(&c, &fit, 1, &ray, &t)));
    EXPECT_NEAR((double)to_ld(t), (double)(1000 - (1 + 0.5L * 499)), (double)across);
}

TEST(Intersect, HandPickedCases)
{
    fxrt_sphere s;
    s.center = fx_vec3_make(0, 0, fx_from_int(5));
    s.radius = FX_ONE;
    s.material = 0;
    fx_real t;
    fxrt_ray ray;
    ray.t_min = 0;
    ray.origin = fx_vec3_make(0, 0, 0);
    ray.direction = fx_vec3_make(0, 0, FX_ONE);
    ASSERT_TRUE((t = FX_MAX, fxrt_hit_sphere(&s, 0, &ray, &t)));
    EXPECT_EQ(t, fx_from_int(4));
    EXPECT_FALSE((t = fx_from_int(3), fxrt_hit_sphere(&s, 0, &ray, &t))) << "t_max excludes it";
    ray.origin = s.center; // inside: a one-sided sphere is not seen, a two-sided one is
    EXPECT_FALSE((t = FX_MAX, fxrt_hit_sphere(&s, 0, &ray, &t)));
    ASSERT_TRUE((t = FX_MAX, fxrt_hit_sphere(&s, 1, &ray, &t)));
    EXPECT_EQ(t, FX_ONE);
    ray.origin = fx_vec3_make(FX_ONE, 0, 0); // tangent: touches at x = 1
    ASSERT_TRUE((t = FX_MAX, fxrt_hit_sphere(&s, 0, &ray, &t)));
    EXPECT_EQ(t, fx_from_int(5));

    fxrt_plane p;
    p.normal = fx_vec3_make(0, FX_ONE, 0);
    p.offset = 0;
    p.material = 0;
    ray.origin = fx_vec3_make(0, FX_ONE, 0);
    ray.direction = fx_vec3_make(FX_ONE, 0, 0); // parallel
    EXPECT_FALSE((t = FX_MAX, fxrt_hit_plane(&p, 1, &ray, &t)));
    ray.direction = fx_vec3_make(0, -FX_ONE, 0);
    ASSERT_TRUE((t = FX_MAX, fxrt_hit_plane(&p, 0, &ray, &t)));
    EXPECT_EQ(t, FX_ONE);
    ray.origin = fx_vec3_make(0, -FX_ONE, 0); // from behind
    ray.direction = fx_vec3_make(0, FX_ONE, 0);
    EXPECT_FALSE((t = FX_MAX, fxrt_hit_plane(&p, 0, &ray, &t)));
    EXPECT_TRUE((t = FX_MAX, fxrt_hit_plane(&p, 1, &ray, &t)));

    // degenerate polygons are never hit
    fx_vec3 collinear[3] = {fx_vec3_make(0, 0, 0), fx_vec3_make(FX_ONE, 0, 0), fx_vec3_make(2 * FX_ONE, 0, 0)};
    fx_vec3 same[3] = {fx_vec3_make(FX_ONE, 0, 0), fx_vec3_make(FX_ONE, 0, 0), fx_vec3_make(FX_ONE, 0, 0)};
    fxrt_plane_fit fit;
    EXPECT_FALSE(fxrt_fit_polygon(collinear, 3, &fit));
    EXPECT_FALSE(fit.valid);
    EXPECT_FALSE(fxrt_fit_polygon(same, 3, &fit));
    EXPECT_FALSE(fxrt_fit_polygon(same, 2, &fit));

    // a concave polygon (a U shape): the notch is not inside
    fx_vec3 u_shape[8] = {fx_vec3_make(0, 0, 0),           fx_vec3_make(3 * FX_ONE, 0, 0),
                          fx_vec3_make(3 * FX_ONE, 3 * FX_ONE, 0), fx_vec3_make(2 * FX_ONE, 3 * FX_ONE, 0),
                          fx_vec3_make(2 * FX_ONE, FX_ONE, 0), fx_vec3_make(FX_ONE, FX_ONE, 0),
                          fx_vec3_make(FX_ONE, 3 * FX_ONE, 0), fx_vec3_make(0, 3 * FX_ONE, 0)};
    ASSERT_TRUE(fxrt_fit_polygon(u_shape, 8, &fit));
    ray.direction = fx_vec3_make(0, 0, -FX_ONE);
    ray.origin = fx_vec3_make(FX_CONST(1.5), FX_CONST(2.0), fx_from_int(4)); // in the notch
    EXPECT_FALSE((t = FX_MAX, fxrt_hit_polygon(u_shape, 8, &fit, 1, &ray, &t)));
    ray.origin = fx_vec3_make(FX_CONST(0.5), FX_CONST(2.0), fx_from_int(4)); // in a leg
    ASSERT_TRUE((t = FX_MAX, fxrt_hit_polygon(u_shape, 8, &fit, 1, &ray, &t)));
    EXPECT_EQ(t, fx_from_int(4));

    // a patch interpolates its vertex normals
    fxrt_patch patch;
    patch.vertex[0] = fx_vec3_make(0, 0, 0);
    patch.vertex[1] = fx_vec3_make(2 * FX_ONE, 0, 0);
    patch.vertex[2] = fx_vec3_make(0, 2 * FX_ONE, 0);
    patch.normal[0] = fx_vec3_make(0, 0, FX_ONE);
    patch.normal[1] = fx_vec3_normalize(fx_vec3_make(FX_ONE, 0, FX_ONE));
    patch.normal[2] = fx_vec3_make(0, 0, FX_ONE);
    patch.material = 0;
    ASSERT_TRUE(fxrt_fit_polygon(patch.vertex, 3, &fit));
    fx_vec3 n;
    ray.direction = fx_vec3_make(0, 0, -FX_ONE);
    ray.origin = fx_vec3_make(FX_ONE, FX_CONST(0.5), fx_from_int(3));
    ASSERT_TRUE((t = FX_MAX, fxrt_hit_patch(&patch, &fit, 1, &ray, &t, &n)));
    EXPECT_GT(n.x, FX_CONST(0.2)); // leaning toward vertex 1's normal
    EXPECT_NEAR((double)to_ld(fx_vec3_length(n)), 1.0, 1e-4);
    ray.origin = fx_vec3_make(FX_CONST(1.5), FX_CONST(1.5), fx_from_int(3)); // outside the triangle
    EXPECT_FALSE((t = FX_MAX, fxrt_hit_patch(&patch, &fit, 1, &ray, &t, &n)));

    // a cylinder along z, radius 1, seen from the side and through its open end
    fxrt_cone cyl;
    cyl.base = fx_vec3_make(0, 0, 0);
    cyl.apex = fx_vec3_make(0, 0, fx_from_int(2));
    cyl.base_radius = cyl.apex_radius = FX_ONE;
    cyl.material = 0;
    fxrt_cone_fit cf;
    ASSERT_TRUE(fxrt_fit_cone(&cyl, &cf));
    ray.origin = fx_vec3_make(fx_from_int(-5), 0, FX_ONE);
    ray.direction = fx_vec3_make(FX_ONE, 0, 0);
    ASSERT_TRUE((t = FX_MAX, fxrt_hit_cone(&cyl, &cf, 0, &ray, &t)));
    EXPECT_EQ(t, fx_from_int(4));
    ray.origin = fx_vec3_make(0, 0, fx_from_int(5)); // down the axis: misses the open tube
    ray.direction = fx_vec3_make(0, 0, -FX_ONE);
    EXPECT_FALSE((t = FX_MAX, fxrt_hit_cone(&cyl, &cf, 0, &ray, &t)));
    cyl.apex = cyl.base; // coincident ends
    EXPECT_FALSE(fxrt_fit_cone(&cyl, &cf));
}
