/* SPDX-License-Identifier: MIT */
/* The sampling layer of BI's ray-traced soft shadows (rayshade.c, 2.49 and 2.79 identical):
 * Hammersley points with a per-call offset ("Constant QMC"), a randomly started Halton
 * sequence advanced with Keller's incremental step ("Adaptive QMC"), the disc warp of
 * QMC_sampleDisc and the lamp-disc basis of ortho_basis_v3v3_v3 / VecOrthoBasisf.
 *
 * Nothing here allocates; BI's per-sampler tables are replaced by on-the-fly evaluation
 * (Hammersley) and a caller-owned iterator (Halton) that yield the same values.
 * All functions are pure (the Halton iterator touches only the state passed in) and
 * thread-safe. */
#ifndef LC_QMC_QMC_H
#define LC_QMC_QMC_H

#include <stdint.h>

#include "core/rng.h"
#include "core/vec.h"

/* A point of the unit square, in double as BI's QMCSampler stores it. */
typedef struct lc_qmc_point { double u, v; } lc_qmc_point;

/* An offset in the lamp disc, along (ru, rv) of lc_qmc_ortho_basis. */
typedef struct lc_qmc_disc { float dx, dy; } lc_qmc_disc;

/* Van der Corput radical inverse in base 2 (bit reversal of k, times 2^-32): exact. */
static inline double lc_qmc_radical_inverse_2(uint32_t k)
{
    /* Reversing the 32 bits mirrors the binary digits about the radix point; the result is a
     * multiple of 2^-32, exact in double (hammersley_create sums the same powers of 1/2). */
    uint32_t r = k;
    r = (r << 16) | (r >> 16);
    r = ((r & 0x00FF00FFu) << 8) | ((r >> 8) & 0x00FF00FFu);
    r = ((r & 0x0F0F0F0Fu) << 4) | ((r >> 4) & 0x0F0F0F0Fu);
    r = ((r & 0x33333333u) << 2) | ((r >> 2) & 0x33333333u);
    r = ((r & 0x55555555u) << 1) | ((r >> 1) & 0x55555555u);
    return (double)r * 0x1p-32;
}

/* Radical inverse of k in `base` ≥ 2: the digits of k mirrored about the radix point,
 * computed as one integer ratio, so correctly rounded for bases below 2^21. Returns 0 for
 * base < 2. The result is always in [0, 1). */
double lc_qmc_radical_inverse(uint32_t k, uint32_t base);

/* Hammersley point k of n (hammersley_create): (k/n, radical_inverse_2(k)). Meant for
 * k < n; n = 0 gives u = 0. */
lc_qmc_point lc_qmc_hammersley_point(uint32_t k, uint32_t n);

/* The per-call offset of QMC_initPixel: o = 0.5·(frand, frand), so o ∈ [0, 0.5)², drawn from
 * LC_RNG_DIM_SHADOW_OFFSET_U/V of `key`. */
lc_qmc_point lc_qmc_hammersley_offset(const lc_rng_key *key);

/* Sample k of a Constant QMC call (QMC_getSample, Hammersley):
 * (fmod(p_k.u + o.u, 1), fmod(p_k.v + o.v, 1)) in double, p_k = hammersley_point(k, n).
 * In [0, 1)² for o ∈ [0, 1)². */
lc_qmc_point lc_qmc_hammersley_sample(uint32_t k, uint32_t n, lc_qmc_point offset);

/* One step of Keller's incremental radical inverse (halton_sample, from "Instant
 * Radiosity"): the successor of x in the van der Corput sequence of the base whose
 * reciprocal is `inv_base` (0.5, 1/3). From x = 0, step i yields radical_inverse(i). For
 * x ∈ [0, 1 − 4·10^-10] the result is in [0, 1 − 10^-10); the random starts (≤ 1 − 2^-24)
 * stay in that range for far more steps than any sample count (~2^33 in base 2). */
double lc_qmc_keller_step(double x, double inv_base);

/* Caller-owned Halton iterator: x[0] in base 2, x[1] in base 3. Plain data: copy freely. */
typedef struct lc_qmc_halton_state { double x[2]; } lc_qmc_halton_state;

/* The random start of QMC_initPixel (Halton): (frand, frand) from
 * LC_RNG_DIM_HALTON_START_U/V of `key`. */
lc_qmc_point lc_qmc_halton_start(const lc_rng_key *key);

/* Sets the iterator to `start`; the first lc_qmc_halton_next returns its successor. */
void lc_qmc_halton_init(lc_qmc_halton_state *state, lc_qmc_point start);

/* Advances both dimensions by one Keller step, then returns the new state rounded to float
 * and widened back, as halton_sample stores it (`v[i] = (float)ht_nums[i]`). The state stays
 * in [0, 1); the rounded value can only reach 1.0 when the state exceeds 1 − 2^-25. Successive
 * calls give sample 0, 1, … of an Adaptive QMC call. */
lc_qmc_point lc_qmc_halton_next(lc_qmc_halton_state *state);

/* QMC_sampleDisc: phi = 2π·s.u, ρ = sqrt(s.v), (dx, dy) = (cos phi, sin phi)·ρ·soft_size/2.
 * The radius is soft_size/2: BI's "Soft Size" (area_size) is the disc diameter. phi and ρ are
 * rounded to float as in BI, the products are formed in double. */
lc_qmc_disc lc_qmc_sample_disc(lc_qmc_point s, float soft_size);

/* Two vectors spanning the plane perpendicular to v, as 2.79's ortho_basis_v3v3_v3:
 * f = v.x² + v.y²; if f > FLT_EPSILON, ru = (v.y, −v.x, 0)/sqrt(f) and rv = v × ru;
 * otherwise ru = (±1, 0, 0) with the sign of v.z (+ for v.z = 0) and rv = (0, 1, 0).
 * For a unit v, (ru, rv, v) is a right-handed orthonormal frame. */
void lc_qmc_ortho_basis(lc_vec3 v, lc_vec3 *ru, lc_vec3 *rv);

/* The same for 2.4x (arithb.c VecOrthoBasisf): identical formulas, but the degenerate branch
 * is taken only when sqrt(v.x² + v.y²) < 1e-35. */
void lc_qmc_ortho_basis_249(lc_vec3 v, lc_vec3 *ru, lc_vec3 *rv);

#endif
