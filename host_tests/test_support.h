// test_support.h - what every host test shares: the library headers, conversions
// between fx_real and long double, and the accuracy table the fixed tests fill.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <string>

#include "fxrt.h"
#include "fxrt_builtin.h"
extern "C" {
#include "fx_internal.h"
}

#ifndef FXRT_TEST_CONFIG
#define FXRT_TEST_CONFIG "unnamed"
#endif

constexpr bool kFixed = FXRT_NUMBER == FXRT_NUMBER_FIXED;
constexpr long double kUlp = 1.0L / 65536; // one unit of Q16.16

inline long double to_ld(fx_real v)
{
#if FXRT_NUMBER == FXRT_NUMBER_FIXED
    return (long double)v / 65536;
#else
    return (long double)v;
#endif
}

// The nearest fx_real to d (saturating in the fixed build).
inline fx_real from_ld(long double d)
{
#if FXRT_NUMBER == FXRT_NUMBER_FIXED
    long double r = std::floor(d * 65536 + 0.5L);
    if (r > INT32_MAX) return FX_MAX;
    if (r < -INT32_MAX) return FX_MIN;
    return (fx_real)r;
#else
    return (fx_real)d;
#endif
}

// The largest error seen, in ulps of Q16.16, and the input where it was seen.
struct MaxError {
    long double worst = 0;
    std::string where;
    long samples = 0;
    void add(long double got, long double exact, const std::string &input)
    {
        samples++;
        long double e = std::fabs(got - exact) / kUlp;
        if (e > worst || where.empty()) {
            worst = e;
            where = input;
        }
    }
    template <class F> void add_lazy(long double got, long double exact, F describe)
    {
        samples++;
        long double e = std::fabs(got - exact) / kUlp;
        if (e > worst || where.empty()) {
            worst = e;
            where = describe();
        }
    }
};

// One row of the accuracy table (README.md): written by main.cpp at exit.
void record_accuracy(const std::string &function, const std::string &domain, long samples,
                     const std::string &max_error, const std::string &where,
                     const std::string &goal, bool met);
std::string ulps(long double e); // "0.500 ulp"

// Random numbers with a fixed seed, so every run tests the same inputs.
inline std::mt19937_64 &rng()
{
    static std::mt19937_64 g(20261214);
    return g;
}
// A random int32 whose magnitude is spread over all bit lengths.
inline int32_t random_q16()
{
    uint64_t r = rng()();
    int bits = (int)(r % 32);                         // 0..31 bits of magnitude
    uint32_t m = (uint32_t)(r >> 8) & ((bits == 0) ? 0u : (0xFFFFFFFFu >> (32 - bits)));
    if (m > (uint32_t)INT32_MAX) m = INT32_MAX;
    return (r & (1ull << 6)) ? -(int32_t)m : (int32_t)m;
}
// A point light (or, with sphere >= 0, a luminous sphere) at p of colour c.
inline fxrt_light point_light(fx_vec3 p, fx_vec3 c, int32_t sphere = -1)
{
    fxrt_light l{};
    l.position = p;
    l.color = c;
    l.sphere = sphere;
    l.shape = FXRT_LIGHT_POINT;
    l.samples = 1;
    return l;
}

inline std::string q16_str(int32_t v) { return std::to_string((double)v / 65536); }

// A built-in scene copied and prepared, with its own render options.
struct BuiltinScene {
    fxrt_scene scene;
    fxrt_plane_fit polygon_fits[FXRT_BUILTIN_MAX_FITS], patch_fits[FXRT_BUILTIN_MAX_FITS];
    fxrt_cone_fit cone_fits[FXRT_BUILTIN_MAX_FITS];
    fxrt_render_options options;
    explicit BuiltinScene(const fxrt_builtin *b)
    {
        fxrt_scene_fits fits = {polygon_fits, patch_fits, cone_fits};
        EXPECT_EQ(fxrt_builtin_load(b, &scene, &fits, &options), FXRT_OK) << b->name;
    }
};
