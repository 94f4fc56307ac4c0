/* fxrt_random.h - the random numbers of distribution ray tracing (area lights,
 * glossy reflection, the thin lens).
 *
 * Not a generator with a state that every draw advances, but a hash of what the
 * number is for: the eye ray's seed (from its pixel and sample), the path of the
 * ray in the tree, and a counter (which light, which stratum).  So a number does
 * not depend on how many were drawn before it, by this pixel or any other: the
 * same on every thread, row band and board, and the same in the fixed, float and
 * double builds even where they take different branches elsewhere in the tree.
 * Integers only.
 */
#ifndef FXRT_RANDOM_H
#define FXRT_RANDOM_H

#include "fxrt_real.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A 32-bit hash whose output bits are all well mixed: one step of a linear
 * congruential generator, then PCG's "RXS M XS" output permutation (the
 * "pcg_hash" of Jarzynski and Olano, Hash Functions for GPU Rendering, JCGT
 * 2020).  Two 32 x 32 -> 32-bit products: cheap on every core, Cortex-M0 too. */
static inline uint32_t fxrt_hash(uint32_t v)
{
    uint32_t state = v * 747796405u + 2891336453u;
    uint32_t word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
    return (word >> 22u) ^ word;
}

/* The number `counter` of the sequence `seed`. */
static inline uint32_t fxrt_random(uint32_t seed, uint32_t counter)
{
    return fxrt_hash(seed ^ fxrt_hash(counter));
}

/* The counters of the numbers a ray draws, after the light samples' (light << 8
 * | stratum, for light < 2^24): the lens (the eye ray's), a glossy ray's
 * direction. */
#define FXRT_RANDOM_LENS 0xFFFF0000u
#define FXRT_RANDOM_GLOSS 0xFFFF0001u

/* The seed of a ray's child on `branch` (0: reflected, 1: refracted, 1 + band: a
 * band of dispersed light): one multiply-add, distinct for each branch, as every
 * use hashes the seed again (fxrt_random).  A hash here would cost every ray of
 * every render, random numbers or not. */
static inline uint32_t fxrt_random_child(uint32_t seed, uint32_t branch)
{
    return seed * 747796405u + 2891336453u * (2u * branch + 1u);
}

/* The seed of eye ray `sample` through pixel (x, y): what fxrt_render gives
 * fxrt_trace_options.seed. */
uint32_t fxrt_sample_seed(uint32_t x, uint32_t y, uint32_t sample);

/* A number in [0, 1) from the low 16 bits of `bits`: k / 65536, which every
 * number type holds exactly, so that all builds sample the same points. */
static inline fx_real fxrt_unit(uint32_t bits)
{
#if FXRT_NUMBER == FXRT_NUMBER_FIXED
    return (fx_real)(bits & 0xFFFFu);
#else
    return (fx_real)(bits & 0xFFFFu) * FX_CONST(1.0 / 65536.0);
#endif
}

/* (i + u) / n: a random point of stratum i of n equal strata of [0, 1), u from
 * the low 16 bits of `bits` (i < n <= 256). */
static inline fx_real fxrt_stratum(uint32_t i, uint32_t n, uint32_t bits)
{
#if FXRT_NUMBER == FXRT_NUMBER_FIXED
    return (fx_real)((i << 16 | (bits & 0xFFFFu)) / n); /* exact: the floor of the ratio */
#else
    return ((fx_real)i + fxrt_unit(bits)) / (fx_real)n;
#endif
}

#ifdef __cplusplus
}
#endif

#endif /* FXRT_RANDOM_H */
