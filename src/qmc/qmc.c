/* SPDX-License-Identifier: MIT */
/* BI's QMC shadow sampling (rayshade.c: hammersley_create, halton_sample, QMC_initPixel,
 * QMC_getSample, QMC_sampleDisc) and the disc basis (ortho_basis_v3v3_v3, VecOrthoBasisf).
 * The float/double mix of each BI expression is kept so that samples match bit for bit. */
#include "qmc/qmc.h"

#include <float.h>
#include <math.h>

#define LC_QMC_PI 3.14159265358979323846

double lc_qmc_radical_inverse(uint32_t k, uint32_t base)
{
    if (base < 2) return 0.0;
    if (base == 2) return lc_qmc_radical_inverse_2(k);
    /* k = Σ d_i b^i  ->  Σ d_i b^(-i-1) = reversed / b^digits. With b^(digits-1) ≤ k < 2^32,
     * the denominator is below b·2^32 < 2^64: no overflow. */
    uint64_t reversed = 0, denom = 1;
    while (k) {
        reversed = reversed * base + k % base;
        denom *= base;
        k /= base;
    }
    double r = (double)reversed / (double)denom;
    /* Only for huge bases can rounding reach 1 (reversed < denom exactly). */
    return r < 1.0 ? r : 1.0 - DBL_EPSILON / 2.0;
}

lc_qmc_point lc_qmc_hammersley_point(uint32_t k, uint32_t n)
{
    lc_qmc_point p;
    p.u = n ? (double)k / (double)n : 0.0;
    p.v = lc_qmc_radical_inverse_2(k);
    return p;
}

lc_qmc_point lc_qmc_hammersley_offset(const lc_rng_key *key)
{
    /* QMC_initPixel: offs = 0.5f * frand, a float product stored in double (exact). */
    lc_qmc_point o;
    o.u = (double)(0.5f * lc_rng_float(key, LC_RNG_DIM_SHADOW_OFFSET_U));
    o.v = (double)(0.5f * lc_rng_float(key, LC_RNG_DIM_SHADOW_OFFSET_V));
    return o;
}

lc_qmc_point lc_qmc_hammersley_sample(uint32_t k, uint32_t n, lc_qmc_point offset)
{
    lc_qmc_point p = lc_qmc_hammersley_point(k, n);
    /* fmod(p + o, 1) without the libm call: both terms lie in [0, 1), so the sum lies in
     * [0, 2) and subtracting 1 is exact (Sterbenz) — the same bits as fmod. */
    p.u += offset.u;
    p.v += offset.v;
    if (p.u >= 1.0)
        p.u -= 1.0;
    if (p.v >= 1.0)
        p.v -= 1.0;
    return p;
}

double lc_qmc_keller_step(double x, double inv_base)
{
    /* k + 1 adds p to x's leading digit, with carry towards smaller digits. When digits
     * p^1..p^j are all b − 1 (1 − x ≤ p^j, found by the loop: last = p^j ≥ r > h = p^(j+1)),
     * they wrap to 0 (−(1 − p^j)) and digit p^(j+1) gains one: x + p^j + p^(j+1) − 1. The
     * 1e-10 absorbs rounding in 1 − x. */
    double r = fabs((1.0 - x) - 1e-10);
    if (inv_base >= r) {
        double last, h = inv_base;
        do {
            last = h;
            h *= inv_base;
        } while (h >= r);
        return x + ((last + h) - 1.0);
    }
    return x + inv_base;
}

lc_qmc_point lc_qmc_halton_start(const lc_rng_key *key)
{
    lc_qmc_point s;
    s.u = (double)lc_rng_float(key, LC_RNG_DIM_HALTON_START_U);
    s.v = (double)lc_rng_float(key, LC_RNG_DIM_HALTON_START_V);
    return s;
}

void lc_qmc_halton_init(lc_qmc_halton_state *state, lc_qmc_point start)
{
    state->x[0] = start.u;
    state->x[1] = start.v;
}

lc_qmc_point lc_qmc_halton_next(lc_qmc_halton_state *state)
{
    /* halton_sample: step first, then store (float)ht_nums[i] into the double table. The
     * float temporaries are volatile because GCC 12.2's SLP vectorizer at -O2 pairs the two
     * double→float→double round trips and then drops the rounding (wrong code, seen in the
     * tree dumps: the widened vector is computed but the unrounded one is returned). */
    state->x[0] = lc_qmc_keller_step(state->x[0], 0.5);
    state->x[1] = lc_qmc_keller_step(state->x[1], 1.0 / 3.0);
    volatile float u = (float)state->x[0], v = (float)state->x[1];
    lc_qmc_point p;
    p.u = (double)u;
    p.v = (double)v;
    return p;
}

lc_qmc_disc lc_qmc_sample_disc(lc_qmc_point s, float soft_size)
{
    /* QMC_sampleDisc: `float phi = s[0]*2*M_PI; float sqr = sqrt(s[1]);
     * vec = cos(phi)*sqr*radius/2.0` with radius = area_size, evaluated in double. Uniform in
     * the disc because the area within radius ρ grows as ρ². */
    float phi = (float)(s.u * 2.0 * LC_QMC_PI);
    float rho = (float)sqrt(s.v);
    /* BI took the double cos and sin of the float angle; single precision differs by about
     * one float ulp (1e-7 relative), far below any sampling noise, at a fifth of the cost
     * (libm's double sincos was a fifth of a 256-ray render, docs/performance.md). */
    float c = cosf(phi), sn = sinf(phi); /* GCC fuses the pair into one sincosf call */
    float scale = rho * soft_size * 0.5f;
    lc_qmc_disc d;
    d.dx = c * scale;
    d.dy = sn * scale;
    return d;
}

/* ru = (v.y, −v.x, 0)·d and rv = v × ru, written out as BI does (rv from the rounded ru). */
static void lc_qmc_basis_general(lc_vec3 v, float d, lc_vec3 *ru, lc_vec3 *rv)
{
    ru->x = v.y * d;
    ru->y = -v.x * d;
    ru->z = 0.0f;
    rv->x = -v.z * ru->y;
    rv->y = v.z * ru->x;
    rv->z = v.x * ru->y - v.y * ru->x;
}

/* v along ±Z: BI picks ru = (±1, 0, 0) by the sign of v.z and rv = (0, 1, 0), which keeps
 * (ru, rv, v) right-handed. */
static void lc_qmc_basis_degenerate(lc_vec3 v, lc_vec3 *ru, lc_vec3 *rv)
{
    *ru = lc_v3(v.z < 0.0f ? -1.0f : 1.0f, 0.0f, 0.0f);
    *rv = lc_v3(0.0f, 1.0f, 0.0f);
}

void lc_qmc_ortho_basis(lc_vec3 v, lc_vec3 *ru, lc_vec3 *rv)
{
    float f = v.x * v.x + v.y * v.y;
    if (f > FLT_EPSILON) lc_qmc_basis_general(v, 1.0f / sqrtf(f), ru, rv);
    else lc_qmc_basis_degenerate(v, ru, rv);
}

void lc_qmc_ortho_basis_249(lc_vec3 v, lc_vec3 *ru, lc_vec3 *rv)
{
    float f = (float)sqrt((double)(v.x * v.x + v.y * v.y));
    if (f < 1e-35f) lc_qmc_basis_degenerate(v, ru, rv);
    else lc_qmc_basis_general(v, 1.0f / f, ru, rv);
}
