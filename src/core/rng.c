/* SPDX-License-Identifier: MIT */
/* Counter-based hash RNG; the construction is described in rng.h. */
#include "core/rng.h"

#define LC_RNG_GOLDEN UINT64_C(0x9E3779B97F4A7C15)

/* SplitMix64's output function (Stafford Mix13): a bijection of 64-bit words with full
 * avalanche. */
static uint64_t lc_rng_mix(uint64_t z)
{
    z = (z ^ (z >> 30)) * UINT64_C(0xBF58476D1CE4E5B9);
    z = (z ^ (z >> 27)) * UINT64_C(0x94D049BB133111EB);
    return z ^ (z >> 31);
}

static uint64_t lc_rng_absorb(uint64_t h, uint64_t x) { return lc_rng_mix((h + LC_RNG_GOLDEN) ^ x); }

uint64_t lc_rng_u64(const lc_rng_key *key, uint32_t dimension)
{
    uint64_t h = lc_rng_absorb(0, key->seed);
    h = lc_rng_absorb(h, key->pixel);
    h = lc_rng_absorb(h, key->sample);
    h = lc_rng_absorb(h, key->lamp);
    return lc_rng_absorb(h, dimension);
}

uint32_t lc_rng_u32(const lc_rng_key *key, uint32_t dimension)
{
    return (uint32_t)(lc_rng_u64(key, dimension) >> 32);
}

float lc_rng_float(const lc_rng_key *key, uint32_t dimension)
{
    /* 24 bits fit a float mantissa exactly, so the product is exact and below 1. */
    return (float)(lc_rng_u32(key, dimension) >> 8) * 0x1p-24f;
}

double lc_rng_double(const lc_rng_key *key, uint32_t dimension)
{
    return (double)(lc_rng_u64(key, dimension) >> 11) * 0x1p-53;
}
