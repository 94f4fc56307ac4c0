/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* sphere_pretest.c - fxrt_hit_sphere on random spheres and rays, most of them
 * close to the pretest's bound (FXRT_SPHERE_PRETEST, src/intersect_sphere_plane.c):
 * rays that graze the sphere, start on its surface or far away, directions
 * rounded to Q16.16 and moved by a few ulps as mirror bounces move them,
 * spheres from 1/16 to 4096 units.  Prints a hash of every answer (hit and t),
 * which scripts/check_sphere_pretest.sh compares between builds with and
 * without the pretest: they must be equal.
 *
 *     sphere_pretest CASES
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include "fxrt_intersect.h"

static uint64_t state = 0x9E3779B97F4A7C15u;

static uint64_t next(void) /* xorshift64* */
{
    state ^= state >> 12;
    state ^= state << 25;
    state ^= state >> 27;
    return state * 0x2545F4914F6CDD1Du;
}

static double uniform(double lo, double hi) { return lo + (hi - lo) * (double)(next() >> 11) / 9007199254740992.0; }

static fx_real fixed(double v)
{
    double f = floor(v * 65536.0 + 0.5);
    return f > 2147483647.0 ? INT32_MAX : f < -2147483647.0 ? -INT32_MAX : (fx_real)f;
}

static void random_unit(double u[3])
{
    double n;
    do {
        u[0] = uniform(-1, 1);
        u[1] = uniform(-1, 1);
        u[2] = uniform(-1, 1);
        n = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
    } while (n < 0.01 || n > 1);
    n = sqrt(n);
    u[0] /= n;
    u[1] /= n;
    u[2] /= n;
}

int main(int argc, char **argv)
{
    long cases = argc > 1 ? atol(argv[1]) : 1000000, i, hits = 0;
    uint64_t hash = 14695981039346656037u;
    if (cases < 1) {
        fprintf(stderr, "usage: sphere_pretest CASES\n");
        return 2;
    }
    for (i = 0; i < cases; i++) {
        double scale = pow(2.0, uniform(-4, 12)), c[3], o[3], u[3], w[3], r = scale * uniform(0.01, 1), aim, n;
        int k, kind = (int)(next() % 3), two_sided = (int)(next() & 1), hit;
        uint64_t spread;
        fxrt_sphere sphere;
        fxrt_ray ray;
        fx_real t;
        random_unit(u);
        for (k = 0; k < 3; k++)
            c[k] = uniform(-4, 4) * scale;
        /* the origin: anywhere within 16 radii of scale, on the surface, or far */
        for (k = 0; k < 3; k++)
            o[k] = kind == 0 ? c[k] + uniform(-16, 16) * scale : kind == 1 ? c[k] + r * u[k] : c[k] + u[k] * 8 * scale;
        /* the direction: towards a point at about the radius from the centre */
        random_unit(u);
        aim = r * uniform(0.9, 1.1);
        if (next() % 4 == 0)
            aim = r * uniform(0, 3);
        for (k = 0; k < 3; k++)
            w[k] = c[k] + aim * u[k] - o[k];
        n = sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
        if (n == 0)
            continue;
        sphere.center = fx_vec3_make(fixed(c[0]), fixed(c[1]), fixed(c[2]));
        sphere.radius = fixed(r);
        sphere.material = 0;
        ray.origin = fx_vec3_make(fixed(o[0]), fixed(o[1]), fixed(o[2]));
        ray.direction = fx_vec3_make(fixed(w[0] / n), fixed(w[1] / n), fixed(w[2] / n));
        /* up to 2 ulps off unit length per component, or up to 8 (beyond the
         * pretest's reach of |d|^2 - 1 <= 2^-14 at times) */
        spread = next() % 4 == 0 ? 8 : 2;
        ray.direction.x += (fx_real)(next() % (2 * spread + 1)) - (fx_real)spread;
        ray.direction.y += (fx_real)(next() % (2 * spread + 1)) - (fx_real)spread;
        ray.direction.z += (fx_real)(next() % (2 * spread + 1)) - (fx_real)spread;
        ray.t_min = next() & 1 ? 0 : fixed(scale / 1024);
        t = next() % 4 == 0 ? fixed(uniform(0, 32) * scale) : FX_MAX;
        hit = fxrt_hit_sphere(&sphere, two_sided, &ray, &t);
        hits += hit;
        hash = (hash ^ (uint64_t)(hit ? (uint32_t)t : 0xFFFFFFFFu)) * 1099511628211u;
    }
    printf("%ld cases, %ld hits, hash %016llx\n", cases, hits, (unsigned long long)hash);
    return 0;
}
