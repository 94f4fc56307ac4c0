/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* random.h - the random numbers of distribution ray tracing (area lights,
 * glossy reflection, the thin lens).
 *
 * Not a generator with a state that every draw advances, but a hash of what the
 * number is for: the eye ray's seed (from its pixel and sample), the path of the
 * ray in the tree, and a counter (which light, which stratum).  So a number does
 * not depend on how many were drawn before it, by this pixel or any other: the
 * same on every thread, row band and board, and the same in the fixed, float and
 * double builds even where they take different branches elsewhere in the tree.
 * Integers only.  Private: fxrt_sample_seed, the one a caller may want, is
 * public (fxrt_trace.h).
 */
#ifndef FXRT_RANDOM_INTERNAL_H
#define FXRT_RANDOM_INTERNAL_H

#include "fxrt_real.h"
#include "fxrt_trace.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A 32-bit hash whose output bits are all well mixed: one step of a linear
 * congruential generator, then PCG's "RXS M XS" output permutation (the
 * "pcg_hash" of Jarzynski and Olano, Hash Functions for GPU Rendering, JCGT
 * 2020).  Two 32 x 32 -> 32-bit products: cheap on every core, Cortex-M0 too. */
static inline uint32_t fxrt__hash(uint32_t v)
{
    uint32_t state = v * 747796405u + 2891336453u;
    uint32_t word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
    return (word >> 22u) ^ word;
}

/* The number `counter` of the sequence `seed`. */
static inline uint32_t fxrt__random(uint32_t seed, uint32_t counter)
{
    return fxrt__hash(seed ^ fxrt__hash(counter));
}

/* The counters of the numbers a ray draws, after the light samples' (light << 8
 * | stratum, for light < 2^24): the lens (the eye ray's), a glossy ray's
 * direction. */
#define FXRT__RANDOM_LENS 0xFFFF0000u
#define FXRT__RANDOM_GLOSS 0xFFFF0001u

/* The seed of a ray's child on `branch` (0: reflected, 1: refracted, 1 + band: a
 * band of dispersed light): one multiply-add, distinct for each branch, as every
 * use hashes the seed again (fxrt__random).  A hash here would cost every ray of
 * every render, random numbers or not. */
static inline uint32_t fxrt__random_child(uint32_t seed, uint32_t branch)
{
    return seed * 747796405u + 2891336453u * (2u * branch + 1u);
}

/* A number in [0, 1) from the low 16 bits of `bits`: k / 65536, which every
 * number type holds exactly, so that all builds sample the same points. */
static inline fx_real fxrt__unit(uint32_t bits)
{
#if FXRT_NUMBER == FXRT_NUMBER_FIXED
    return (fx_real)(bits & 0xFFFFu);
#else
    return (fx_real)(bits & 0xFFFFu) * FX_CONST(1.0 / 65536.0);
#endif
}

/* (i + u) / n: a random point of stratum i of n equal strata of [0, 1), u from
 * the low 16 bits of `bits` (i < n <= 256). */
static inline fx_real fxrt__stratum(uint32_t i, uint32_t n, uint32_t bits)
{
#if FXRT_NUMBER == FXRT_NUMBER_FIXED
    return (fx_real)((i << 16 | (bits & 0xFFFFu)) / n); /* exact: the floor of the ratio */
#else
    return ((fx_real)i + fxrt__unit(bits)) / (fx_real)n;
#endif
}

#ifdef __cplusplus
}
#endif

#endif /* FXRT_RANDOM_INTERNAL_H */
