/* SPDX-License-Identifier: MIT */
/* The counter-based hash RNG: known answers, determinism, key sensitivity, range and
 * uniformity. */
#include <stdint.h>

#include "check.h"
#include "core/rng.h"

/* Known answers of the documented construction, h ← mix((h + φ) ⊕ x) over seed, pixel,
 * sample, lamp, dimension with SplitMix64's mixer, from an independent Python transcription
 * of rng.h's description. (The mixer itself is pinned by SplitMix64's published first
 * output for seed 0, 0xE220A8397B1DCDAF = mix(φ), which is the first absorb of seed 0.) */
static void test_known_answers(void)
{
    lc_rng_key k0 = lc_rng_key_make(0, 0, 0, 0);
    CHECK(lc_rng_u64(&k0, 0) == UINT64_C(0x78AE5A9A6B5FD45E));
    CHECK(lc_rng_u32(&k0, 0) == UINT32_C(0x78AE5A9A));
    CHECK(lc_rng_float(&k0, 0) == (float)(0x78AE5A9Au >> 8) * 0x1p-24f);

    lc_rng_key k1 = lc_rng_key_make(1, 2, 3, 4);
    CHECK(lc_rng_u64(&k1, 5) == UINT64_C(0x41A8E3E57C927FDC));

    lc_rng_key k2 = lc_rng_key_make(0xDEADBEEFu, 1920u * 1080u - 1u, 15, 7);
    CHECK(lc_rng_u64(&k2, 4) == UINT64_C(0xC00E664229C1911D));
    CHECK(lc_rng_double(&k2, 4) == (double)(UINT64_C(0xC00E664229C1911D) >> 11) * 0x1p-53);
}

static void test_determinism(void)
{
    for (uint32_t i = 0; i < 1000; i++) {
        lc_rng_key a = lc_rng_key_make(i * 7u, (uint64_t)i * 1013u, i % 16u, i % 5u);
        lc_rng_key b = a;
        uint32_t d = i % LC_RNG_DIM_COUNT;
        CHECK(lc_rng_u64(&a, d) == lc_rng_u64(&b, d));
        CHECK(lc_rng_u64(&a, d) == lc_rng_u64(&a, d));
        CHECK(lc_rng_float(&a, d) == lc_rng_float(&b, d));
        CHECK(lc_rng_double(&a, d) == lc_rng_double(&b, d));
        CHECK(lc_rng_u32(&a, d) == (uint32_t)(lc_rng_u64(&a, d) >> 32));
    }
}

/* Changing any single field changes the value (the 64-bit hash always; the 32-bit output
 * here for every case tried). */
static void test_every_field_matters(void)
{
    int all_differ = 1;
    for (uint32_t i = 0; i < 500; i++) {
        lc_rng_key base = lc_rng_key_make(i * 2654435761u, (uint64_t)i * 977u, i % 9u, i % 3u);
        uint32_t d = i % LC_RNG_DIM_COUNT;
        uint32_t v = lc_rng_u32(&base, d);

        lc_rng_key k = base;
        k.seed ^= 1u;
        all_differ &= lc_rng_u32(&k, d) != v;
        k = base;
        k.pixel += 1u;
        all_differ &= lc_rng_u32(&k, d) != v;
        k = base;
        k.pixel ^= UINT64_C(1) << 40; /* the high half of the pixel index counts too */
        all_differ &= lc_rng_u32(&k, d) != v;
        k = base;
        k.sample += 1u;
        all_differ &= lc_rng_u32(&k, d) != v;
        k = base;
        k.lamp += 1u;
        all_differ &= lc_rng_u32(&k, d) != v;
        all_differ &= lc_rng_u32(&base, d + 1u) != v;
    }
    CHECK(all_differ);

    /* Swapping two fields' values is not a collision either (the order is part of the hash). */
    lc_rng_key ab = lc_rng_key_make(0, 0, 1, 2), ba = lc_rng_key_make(0, 0, 2, 1);
    CHECK(lc_rng_u64(&ab, 0) != lc_rng_u64(&ba, 0));
}

static void test_dimensions_distinct(void)
{
    int dims[] = {LC_RNG_DIM_SHADOW_OFFSET_U, LC_RNG_DIM_SHADOW_OFFSET_V, LC_RNG_DIM_HALTON_START_U,
                  LC_RNG_DIM_HALTON_START_V, LC_RNG_DIM_DITHER};
    int n = (int)(sizeof dims / sizeof dims[0]);
    for (int i = 0; i < n; i++) {
        CHECK(dims[i] >= 0 && dims[i] < LC_RNG_DIM_COUNT);
        for (int j = i + 1; j < n; j++) CHECK(dims[i] != dims[j]);
    }
}

/* Range, resolution and moments over 1e5 draws. For U(0,1): mean 1/2 (σ of the mean
 * ≈ 0.29/316 ≈ 0.0009, so ±0.01 is > 10σ), variance 1/12; each output bit is set half of the
 * time (σ ≈ 0.0016). */
static void test_uniformity(void)
{
    enum { N = 100000 };
    double sum_f = 0.0, sum_f2 = 0.0, sum_d = 0.0;
    int in_range = 1, on_grid = 1;
    int bits[32] = {0};
    for (uint32_t i = 0; i < N; i++) {
        lc_rng_key k = lc_rng_key_make(12345u, i, 0, 0);
        float f = lc_rng_float(&k, LC_RNG_DIM_DITHER);
        double d = lc_rng_double(&k, LC_RNG_DIM_DITHER);
        in_range &= f >= 0.0f && f < 1.0f && d >= 0.0 && d < 1.0;
        double f24 = (double)f * 0x1p24, d53 = d * 0x1p53;
        on_grid &= f24 == floor(f24) && d53 == floor(d53);
        sum_f += f;
        sum_f2 += (double)f * f;
        sum_d += d;
        uint32_t u = lc_rng_u32(&k, LC_RNG_DIM_DITHER);
        for (int b = 0; b < 32; b++) bits[b] += (int)((u >> b) & 1u);
    }
    CHECK(in_range);
    CHECK(on_grid);
    CHECK_NEAR(sum_f / N, 0.5, 0.01);
    CHECK_NEAR(sum_d / N, 0.5, 0.01);
    CHECK_NEAR(sum_f2 / N - (sum_f / N) * (sum_f / N), 1.0 / 12.0, 0.005);
    int bits_ok = 1;
    for (int b = 0; b < 32; b++) bits_ok &= fabs(bits[b] / (double)N - 0.5) < 0.01;
    CHECK(bits_ok);

    /* The same along the other axes: samples and dimensions of one pixel. */
    double sum_s = 0.0;
    for (uint32_t i = 0; i < N; i++) {
        lc_rng_key k = lc_rng_key_make(7u, 4242u, i, 3u);
        sum_s += lc_rng_float(&k, LC_RNG_DIM_HALTON_START_U);
    }
    CHECK_NEAR(sum_s / N, 0.5, 0.01);
    double sum_dim = 0.0;
    lc_rng_key kd = lc_rng_key_make(7u, 4242u, 1u, 3u);
    for (uint32_t i = 0; i < N; i++) sum_dim += lc_rng_float(&kd, i);
    CHECK_NEAR(sum_dim / N, 0.5, 0.01);
}

/* Two neighbouring pixels' draws are uncorrelated: the sample correlation of 1e5 pairs is
 * ~N(0, 1/√N) = ±0.003. */
static void test_neighbours_uncorrelated(void)
{
    enum { N = 100000 };
    double sx = 0, sy = 0, sxy = 0, sxx = 0, syy = 0;
    for (uint32_t i = 0; i < N; i++) {
        lc_rng_key a = lc_rng_key_make(1u, 2u * i, 0, 0), b = lc_rng_key_make(1u, 2u * i + 1u, 0, 0);
        double x = lc_rng_double(&a, 0), y = lc_rng_double(&b, 0);
        sx += x, sy += y, sxy += x * y, sxx += x * x, syy += y * y;
    }
    double cov = sxy / N - (sx / N) * (sy / N);
    double corr = cov / sqrt((sxx / N - (sx / N) * (sx / N)) * (syy / N - (sy / N) * (sy / N)));
    CHECK_NEAR(corr, 0.0, 0.02);
}

int main(void)
{
    test_known_answers();
    test_determinism();
    test_every_field_matters();
    test_dimensions_distinct();
    test_uniformity();
    test_neighbours_uncorrelated();
    return lc_check_finish();
}
