/* SPDX-License-Identifier: MIT */
/* Counter-based random numbers: every value is a pure function of (seed, pixel, sample, lamp,
 * dimension), so 1 or N threads, a full frame or a region, give the same bits. There is no
 * generator state to share or advance.
 *
 * BI drew its numbers from a per-thread lrand48-style generator reseeded per pixel
 * (BLI_thread_srandom); its estimators are kept, its call-order-dependent stream is not.
 *
 * Hash: SplitMix64's output mixer (Stafford's "Mix13" variant of the MurmurHash3 64-bit
 * finaliser) chained over the inputs: h ← mix((h + φ) ⊕ x) for x = seed, pixel, sample, lamp,
 * dimension in that order, φ = 0x9E3779B97F4A7C15. Every step is a bijection of h for fixed x
 * and of x for fixed h, so two keys differing in one field never share the 64-bit hash.
 *
 * All functions are pure and thread-safe. */
#ifndef LC_CORE_RNG_H
#define LC_CORE_RNG_H

#include <stdint.h>

/* Every random dimension used in the project, one value each, never reused for two purposes
 * (Cycles-style). Add new ones before LC_RNG_DIM_COUNT. */
typedef enum lc_rng_dimension {
    LC_RNG_DIM_SHADOW_OFFSET_U = 0, /* Constant QMC: Hammersley offset o.x (QMC_initPixel) */
    LC_RNG_DIM_SHADOW_OFFSET_V = 1, /* Constant QMC: Hammersley offset o.y */
    LC_RNG_DIM_HALTON_START_U = 2,  /* Adaptive QMC: Halton start, base 2 */
    LC_RNG_DIM_HALTON_START_V = 3,  /* Adaptive QMC: Halton start, base 3 */
    LC_RNG_DIM_DITHER = 4,          /* output dither noise, one number per pixel */
    LC_RNG_DIM_COUNT
} lc_rng_dimension;

/* Which draw a number belongs to. `pixel` is y·width + x in the full frame (never in a
 * region or tile), `sample` the shading sample within the pixel, `lamp` the lamp's index in
 * the scene. Fields that do not apply are 0. */
typedef struct lc_rng_key {
    uint32_t seed;
    uint32_t sample;
    uint32_t lamp;
    uint64_t pixel;
} lc_rng_key;

static inline lc_rng_key lc_rng_key_make(uint32_t seed, uint64_t pixel, uint32_t sample,
                                         uint32_t lamp)
{
    lc_rng_key k = {seed, sample, lamp, pixel};
    return k;
}

/* The full 64-bit hash of (key, dimension). */
uint64_t lc_rng_u64(const lc_rng_key *key, uint32_t dimension);

/* The top 32 bits of lc_rng_u64. */
uint32_t lc_rng_u32(const lc_rng_key *key, uint32_t dimension);

/* Uniform in [0, 1): 24 random bits · 2^-24, so the largest value is 1 − 2^-24, never 1. */
float lc_rng_float(const lc_rng_key *key, uint32_t dimension);

/* Uniform in [0, 1): 53 random bits · 2^-53. */
double lc_rng_double(const lc_rng_key *key, uint32_t dimension);

#endif
