/* SPDX-License-Identifier: MIT */
/* The QMC sampling layer: radical inverses, Hammersley with offset, Keller's Halton step,
 * the disc warp and the disc basis. Expected values are worked out by hand in the comments. */
#include <float.h>
#include <stdint.h>

#include "check.h"
#include "qmc/qmc.h"

static void test_radical_inverse_2(void)
{
    /* k in binary, mirrored: 1 → .1, 2 → .01, 3 → .11, 4 → .001, 5 → .101, 6 → .011, 7 → .111 */
    const double expect[] = {0.0, 0.5, 0.25, 0.75, 0.125, 0.625, 0.375, 0.875, 0.0625, 0.5625};
    for (uint32_t k = 0; k < 10; k++) CHECK(lc_qmc_radical_inverse_2(k) == expect[k]);
    CHECK(lc_qmc_radical_inverse_2(0x80000000u) == 0x1p-32);
    CHECK(lc_qmc_radical_inverse_2(0xFFFFFFFFu) == 1.0 - 0x1p-32);
    CHECK(lc_qmc_radical_inverse_2(0x00010000u) == 0x1p-17);
    for (uint32_t k = 0; k < 1000; k++) CHECK(lc_qmc_radical_inverse(k, 2) == lc_qmc_radical_inverse_2(k));
}

static void test_radical_inverse_b(void)
{
    /* base 3: 1 → .1, 2 → .2, 3 = 10 → .01, 4 = 11 → .11, 5 = 12 → .21, 6 = 20 → .02,
     * 7 = 21 → .12, 8 = 22 → .22, 9 = 100 → .001 */
    const double e3[] = {0.0,       1.0 / 3.0, 2.0 / 3.0, 1.0 / 9.0, 4.0 / 9.0,
                         7.0 / 9.0, 2.0 / 9.0, 5.0 / 9.0, 8.0 / 9.0, 1.0 / 27.0};
    for (uint32_t k = 0; k < 10; k++) CHECK_NEAR(lc_qmc_radical_inverse(k, 3), e3[k], 1e-15);
    /* base 5: 7 = 12_5 → .21_5 = 2/5 + 1/25 */
    CHECK_NEAR(lc_qmc_radical_inverse(7, 5), 0.44, 1e-15);
    /* base 10: 1234 → .4321 */
    CHECK_NEAR(lc_qmc_radical_inverse(1234, 10), 0.4321, 1e-15);
    CHECK(lc_qmc_radical_inverse(5, 1) == 0.0);
    CHECK(lc_qmc_radical_inverse(5, 0) == 0.0);

    int in_range = 1;
    const uint32_t bases[] = {2, 3, 5, 7, 10, 65537, 4294967291u};
    for (size_t b = 0; b < sizeof bases / sizeof bases[0]; b++)
        for (uint32_t i = 0; i < 20000; i++) {
            uint32_t k = i < 10000 ? i : 0xFFFFFFFFu - (i - 10000);
            double r = lc_qmc_radical_inverse(k, bases[b]);
            in_range &= r >= 0.0 && r < 1.0;
        }
    CHECK(in_range);
}

static void test_hammersley_points(void)
{
    /* n = 4: (k/4, ri2(k)) = (0,0), (.25,.5), (.5,.25), (.75,.75) */
    const double eu[] = {0.0, 0.25, 0.5, 0.75}, ev[] = {0.0, 0.5, 0.25, 0.75};
    for (uint32_t k = 0; k < 4; k++) {
        lc_qmc_point p = lc_qmc_hammersley_point(k, 4);
        CHECK(p.u == eu[k]);
        CHECK(p.v == ev[k]);
    }
    lc_qmc_point p = lc_qmc_hammersley_point(5, 16); /* (5/16, .101 = 0.625) */
    CHECK(p.u == 0.3125);
    CHECK(p.v == 0.625);

    /* With offset (0.3, 0.4): k = 3 → (fmod(1.05, 1), fmod(1.15, 1)) = (0.05, 0.15);
     * k = 1 → (0.55, 0.9). */
    lc_qmc_point o = {0.3, 0.4};
    lc_qmc_point s = lc_qmc_hammersley_sample(3, 4, o);
    CHECK_NEAR(s.u, 0.05, 1e-15);
    CHECK_NEAR(s.v, 0.15, 1e-15);
    s = lc_qmc_hammersley_sample(1, 4, o);
    CHECK_NEAR(s.u, 0.55, 1e-15);
    CHECK_NEAR(s.v, 0.9, 1e-15);
}

/* Counts points per stratum of width 1/n along u or v; true if every stratum has one. */
static int one_per_stratum(const lc_qmc_point *pts, int n, int along_v)
{
    int count[256] = {0};
    for (int i = 0; i < n; i++) {
        double c = along_v ? pts[i].v : pts[i].u;
        int s = (int)floor(c * n);
        if (s < 0 || s >= n) return 0;
        count[s]++;
    }
    for (int s = 0; s < n; s++)
        if (count[s] != 1) return 0;
    return 1;
}

static void test_hammersley_stratification(void)
{
    enum { N = 256 };
    lc_qmc_point pts[N];
    lc_qmc_point zero = {0.0, 0.0};
    for (int k = 0; k < N; k++) pts[k] = lc_qmc_hammersley_sample((uint32_t)k, N, zero);
    CHECK(one_per_stratum(pts, N, 0));
    CHECK(one_per_stratum(pts, N, 1));

    /* An offset shifts both coordinate sets (each a full set of multiples of 1/256) rigidly
     * modulo 1, so each stratum still holds exactly one point. */
    int all_ok = 1, in_range = 1;
    for (uint32_t pix = 0; pix < 200; pix++) {
        lc_rng_key key = lc_rng_key_make(99u, pix, pix % 4u, 1u);
        lc_qmc_point off = lc_qmc_hammersley_offset(&key);
        for (int k = 0; k < N; k++) {
            pts[k] = lc_qmc_hammersley_sample((uint32_t)k, N, off);
            in_range &= pts[k].u >= 0.0 && pts[k].u < 1.0 && pts[k].v >= 0.0 && pts[k].v < 1.0;
        }
        all_ok &= one_per_stratum(pts, N, 0) && one_per_stratum(pts, N, 1);
    }
    CHECK(all_ok);
    CHECK(in_range);

    /* The largest possible offset, 0.5·(1 − 2^-24), still keeps every sample in [0, 1). */
    lc_qmc_point omax = {0.5 * (1.0 - 0x1p-24), 0.5 * (1.0 - 0x1p-24)};
    in_range = 1;
    for (uint32_t n = 1; n <= 256; n++)
        for (uint32_t k = 0; k < n; k++) {
            lc_qmc_point q = lc_qmc_hammersley_sample(k, n, omax);
            in_range &= q.u >= 0.0 && q.u < 1.0 && q.v >= 0.0 && q.v < 1.0;
        }
    CHECK(in_range);
}

static void test_hammersley_offset(void)
{
    /* o = 0.5·frand ∈ [0, 0.5), exactly half the key's float in each dimension. */
    int ok = 1;
    double sum = 0.0;
    for (uint32_t i = 0; i < 10000; i++) {
        lc_rng_key key = lc_rng_key_make(5u, i, 2u, 0u);
        lc_qmc_point o = lc_qmc_hammersley_offset(&key);
        ok &= o.u >= 0.0 && o.u < 0.5 && o.v >= 0.0 && o.v < 0.5;
        ok &= o.u == 0.5 * (double)lc_rng_float(&key, LC_RNG_DIM_SHADOW_OFFSET_U);
        ok &= o.v == 0.5 * (double)lc_rng_float(&key, LC_RNG_DIM_SHADOW_OFFSET_V);
        ok &= o.u != o.v;
        sum += o.u;
    }
    CHECK(ok);
    CHECK_NEAR(sum / 10000.0, 0.25, 0.01);
}

static void test_keller_step(void)
{
    /* From 0, Keller's successor walks the van der Corput sequence: step i = ri(i). */
    double x2 = 0.0, x3 = 0.0;
    int ok2 = 1, ok3 = 1, exact2 = 1;
    for (uint32_t i = 1; i <= 5000; i++) {
        x2 = lc_qmc_keller_step(x2, 0.5);
        x3 = lc_qmc_keller_step(x3, 1.0 / 3.0);
        ok2 &= fabs(x2 - lc_qmc_radical_inverse_2(i)) <= 1e-9;
        ok3 &= fabs(x3 - lc_qmc_radical_inverse(i, 3)) <= 1e-9;
        exact2 &= x2 == lc_qmc_radical_inverse_2(i); /* dyadic arithmetic is exact */
    }
    CHECK(ok2);
    CHECK(ok3);
    CHECK(exact2);

    /* A random start 0.7: base 2, .1011… → the leading 1 wraps, the next 0 takes the carry:
     * 0.7 − 0.5 + 0.25 = 0.45. Base 3, .2012… → 0.7 − 2/3 + 1/9 = 13/90. */
    CHECK_NEAR(lc_qmc_keller_step(0.7, 0.5), 0.45, 1e-15);
    CHECK_NEAR(lc_qmc_keller_step(0.7, 1.0 / 3.0), 13.0 / 90.0, 1e-15);
    /* No carry: 0.2 + 1/2 and 0.2 + 1/3. */
    CHECK_NEAR(lc_qmc_keller_step(0.2, 0.5), 0.7, 1e-15);
    CHECK_NEAR(lc_qmc_keller_step(0.2, 1.0 / 3.0), 0.2 + 1.0 / 3.0, 1e-15);
    /* 0.875 = .111 → .0001 = 0.0625 */
    CHECK(lc_qmc_keller_step(0.875, 0.5) == 0.0625);
}

static void test_halton_iterator(void)
{
    /* From (0, 0) the stored sequence starts at the successor: (ri2(i), ri3(i)), i ≥ 1, with
     * each value rounded to float. The float nearest 1/3 is 11184811·2^-25. */
    lc_qmc_halton_state st;
    lc_qmc_point zero = {0.0, 0.0};
    lc_qmc_halton_init(&st, zero);
    lc_qmc_point p = lc_qmc_halton_next(&st);
    CHECK(p.u == 0.5);
    CHECK(p.v == 11184811.0 * 0x1p-25);
    CHECK(st.x[1] == 1.0 / 3.0); /* the state itself is not rounded */
    p = lc_qmc_halton_next(&st);
    CHECK(p.u == 0.25);
    CHECK_NEAR(p.v, 2.0 / 3.0, 3e-8);
    for (uint32_t i = 3; i <= 300; i++) {
        p = lc_qmc_halton_next(&st);
        CHECK_NEAR(p.u, lc_qmc_radical_inverse_2(i), 6e-8);
        CHECK_NEAR(p.v, lc_qmc_radical_inverse(i, 3), 6e-8);
        CHECK((double)(float)p.u == p.u && (double)(float)p.v == p.v);
    }

    /* A random start: 256 successive base-2 values hit every 1/256 stratum once and 243
     * base-3 values every 1/243 stratum once (the leading digits cycle like a counter). */
    lc_qmc_point start = {0.3, 0.3};
    lc_qmc_halton_init(&st, start);
    lc_qmc_point pts[256], pv[243];
    for (int i = 0; i < 256; i++) {
        pts[i] = lc_qmc_halton_next(&st);
        if (i < 243) pv[i] = pts[i];
    }
    CHECK(one_per_stratum(pts, 256, 0));
    CHECK(one_per_stratum(pv, 243, 1));
    /* The first successors, 0.3 + 1/2 and 0.3 + 1/3 (no carry), come back rounded to float. */
    CHECK(pts[0].u == (double)0.8f && pts[0].u != 0.8);
    CHECK_NEAR(pts[0].v, 0.3 + 1.0 / 3.0, 3e-8);
    CHECK((double)(float)pts[0].v == pts[0].v);

    /* Starts at the top of the frand range and many steps: the state stays in [0, 1), the
     * float-rounded values in [0, 1]. */
    const double starts[] = {1.0 - 0x1p-24, 0.999999, 0.5 - 0x1p-24, 2.0 / 3.0 - 1e-9, 0.0};
    for (size_t s = 0; s < sizeof starts / sizeof starts[0]; s++) {
        lc_qmc_point st0 = {starts[s], starts[s]};
        lc_qmc_halton_init(&st, st0);
        int state_ok = 1, out_ok = 1;
        for (int i = 0; i < 1000000; i++) {
            p = lc_qmc_halton_next(&st);
            state_ok &= st.x[0] >= 0.0 && st.x[0] < 1.0 && st.x[1] >= 0.0 && st.x[1] < 1.0;
            out_ok &= p.u >= 0.0 && p.u <= 1.0 && p.v >= 0.0 && p.v <= 1.0;
        }
        CHECK(state_ok);
        CHECK(out_ok);
    }

    /* The start helper draws (frand, frand) in [0, 1) from the two Halton dimensions. */
    lc_rng_key key = lc_rng_key_make(3u, 77u, 0u, 2u);
    lc_qmc_point hs = lc_qmc_halton_start(&key);
    CHECK(hs.u == (double)lc_rng_float(&key, LC_RNG_DIM_HALTON_START_U));
    CHECK(hs.v == (double)lc_rng_float(&key, LC_RNG_DIM_HALTON_START_V));
    CHECK(hs.u >= 0.0 && hs.u < 1.0 && hs.v >= 0.0 && hs.v < 1.0);
}

static void test_disc(void)
{
    /* Radius is soft_size / 2. s = (0, 1): phi = 0, ρ = 1 → (1.5, 0) for soft size 3. */
    lc_qmc_point s = {0.0, 1.0};
    lc_qmc_disc d = lc_qmc_sample_disc(s, 3.0f);
    CHECK(d.dx == 1.5f);
    CHECK(d.dy == 0.0f);
    /* s = (0.25, 1): phi = π/2 → (≈0, 1.5). s = (0.5, 0.25): phi = π, ρ = 0.5 → (−0.75, ≈0). */
    s.u = 0.25;
    d = lc_qmc_sample_disc(s, 3.0f);
    CHECK_NEAR(d.dx, 0.0, 1e-6);
    CHECK_NEAR(d.dy, 1.5, 1e-6);
    s.u = 0.5;
    s.v = 0.25;
    d = lc_qmc_sample_disc(s, 3.0f);
    CHECK_NEAR(d.dx, -0.75, 1e-6);
    CHECK_NEAR(d.dy, 0.0, 1e-6);
    /* s = (1/8, 1/2): phi = π/4, ρ = 1/√2 → (0.5, 0.5) for soft size 2. */
    s.u = 0.125;
    s.v = 0.5;
    d = lc_qmc_sample_disc(s, 2.0f);
    CHECK_NEAR(d.dx, 0.5, 1e-6);
    CHECK_NEAR(d.dy, 0.5, 1e-6);
    /* Soft size 0: every sample at the centre. */
    d = lc_qmc_sample_disc(s, 0.0f);
    CHECK(d.dx == 0.0f && d.dy == 0.0f);

    /* 256 Hammersley points, soft size 2 (unit disc). All within the radius. The half-disc
     * dx > 0 holds half of them (±0.01); the inner disc ρ < 1/2 holds a quarter of them
     * (area ∝ ρ²; exactly 64 of the v = ri2(k) are below 1/4). */
    enum { N = 256 };
    lc_qmc_point zero = {0.0, 0.0}, off = {0.137, 0.291};
    int inside = 1, right = 0, inner = 0, right_off = 0;
    for (uint32_t k = 0; k < N; k++) {
        lc_qmc_disc a = lc_qmc_sample_disc(lc_qmc_hammersley_sample(k, N, zero), 2.0f);
        lc_qmc_disc b = lc_qmc_sample_disc(lc_qmc_hammersley_sample(k, N, off), 2.0f);
        double r2 = (double)a.dx * a.dx + (double)a.dy * a.dy;
        inside &= r2 <= 1.0 + 1e-6 && (double)b.dx * b.dx + (double)b.dy * b.dy <= 1.0 + 1e-6;
        right += a.dx > 0.0f;
        right_off += b.dx > 0.0f;
        inner += r2 < 0.25 - 1.0 / 512.0; /* v = 1/4 itself rounds either way; next below is 63/256 */
    }
    CHECK(inside);
    CHECK_NEAR(right / (double)N, 0.5, 0.01);
    CHECK_NEAR(right_off / (double)N, 0.5, 0.01);
    CHECK(inner == 64);
}

static void check_frame(lc_vec3 v, lc_vec3 ru, lc_vec3 rv)
{
    CHECK_NEAR(lc_v3_length(ru), 1.0, 1e-6);
    CHECK_NEAR(lc_v3_length(rv), 1.0, 1e-6);
    CHECK_NEAR(lc_v3_dot(ru, rv), 0.0, 1e-6);
    CHECK_NEAR(lc_v3_dot(ru, v), 0.0, 1e-6);
    CHECK_NEAR(lc_v3_dot(rv, v), 0.0, 1e-6);
    lc_vec3 c = lc_v3_cross(ru, rv); /* right-handed: ru × rv = v */
    CHECK_NEAR(c.x, v.x, 1e-6);
    CHECK_NEAR(c.y, v.y, 1e-6);
    CHECK_NEAR(c.z, v.z, 1e-6);
}

static void test_ortho_basis(void)
{
    lc_vec3 ru, rv;
    /* v = X: ru = (v.y, −v.x, 0) = −Y, rv = X × (−Y) = −Z. */
    lc_qmc_ortho_basis(lc_v3(1, 0, 0), &ru, &rv);
    CHECK(ru.x == 0.0f && ru.y == -1.0f && ru.z == 0.0f);
    CHECK(rv.x == 0.0f && rv.y == 0.0f && rv.z == -1.0f);
    /* v = Y: ru = X, rv = Y × X = −Z. */
    lc_qmc_ortho_basis(lc_v3(0, 1, 0), &ru, &rv);
    CHECK(ru.x == 1.0f && ru.y == 0.0f && ru.z == 0.0f);
    CHECK(rv.x == 0.0f && rv.y == 0.0f && rv.z == -1.0f);
    /* v = (0.6, 0, 0.8): ru = (0, −1, 0), rv = v × ru = (0.8, 0, −0.6). */
    lc_qmc_ortho_basis(lc_v3(0.6f, 0.0f, 0.8f), &ru, &rv);
    CHECK_NEAR(ru.y, -1.0, 1e-7);
    CHECK_NEAR(rv.x, 0.8, 1e-7);
    CHECK_NEAR(rv.z, -0.6, 1e-7);

    /* Degenerate ±Z: ru = (±1, 0, 0) by the sign of v.z, rv = (0, 1, 0). */
    lc_qmc_ortho_basis(lc_v3(0, 0, 1), &ru, &rv);
    CHECK(ru.x == 1.0f && ru.y == 0.0f && ru.z == 0.0f);
    CHECK(rv.x == 0.0f && rv.y == 1.0f && rv.z == 0.0f);
    check_frame(lc_v3(0, 0, 1), ru, rv);
    lc_qmc_ortho_basis(lc_v3(0, 0, -1), &ru, &rv);
    CHECK(ru.x == -1.0f && ru.y == 0.0f && ru.z == 0.0f);
    CHECK(rv.x == 0.0f && rv.y == 1.0f && rv.z == 0.0f);
    check_frame(lc_v3(0, 0, -1), ru, rv);
    lc_qmc_ortho_basis_249(lc_v3(0, 0, 1), &ru, &rv);
    CHECK(ru.x == 1.0f && rv.y == 1.0f);
    lc_qmc_ortho_basis_249(lc_v3(0, 0, -1), &ru, &rv);
    CHECK(ru.x == -1.0f && rv.y == 1.0f);

    /* Nearly +Z, |v.xy|² = 1e-10 < FLT_EPSILON: 2.79 takes the degenerate branch, 2.49 not
     * (ru = (0, −1, 0), rv = (v.z, 0, −v.x)). */
    lc_vec3 nz = lc_v3(1e-5f, 0.0f, 1.0f);
    lc_qmc_ortho_basis(nz, &ru, &rv);
    CHECK(ru.x == 1.0f && ru.y == 0.0f && rv.y == 1.0f);
    lc_qmc_ortho_basis_249(nz, &ru, &rv);
    CHECK(ru.x == 0.0f && ru.z == 0.0f);
    CHECK_NEAR(ru.y, -1.0, 1e-7);
    CHECK_NEAR(rv.x, 1.0, 1e-7);
    CHECK(rv.y == 0.0f);
    CHECK_NEAR(rv.z, -1e-5, 1e-12);

    /* General directions: an orthonormal right-handed frame, the same in both versions. */
    const lc_vec3 dirs[] = {lc_v3(1, 2, 3), lc_v3(-0.3f, 0.5f, -0.8f), lc_v3(0.02f, -0.01f, 1),
                            lc_v3(-1, -1, 0), lc_v3(0.001f, 0.0f, -1.0f), lc_v3(5, -7, 0.1f)};
    for (size_t i = 0; i < sizeof dirs / sizeof dirs[0]; i++) {
        lc_vec3 v = lc_v3_normalize(dirs[i]);
        lc_vec3 ru9, rv9;
        lc_qmc_ortho_basis(v, &ru, &rv);
        lc_qmc_ortho_basis_249(v, &ru9, &rv9);
        check_frame(v, ru, rv);
        check_frame(v, ru9, rv9);
        CHECK(ru.x == ru9.x && ru.y == ru9.y && rv.x == rv9.x && rv.z == rv9.z);
    }
}

int main(void)
{
    test_radical_inverse_2();
    test_radical_inverse_b();
    test_hammersley_points();
    test_hammersley_stratification();
    test_hammersley_offset();
    test_keller_step();
    test_halton_iterator();
    test_disc();
    test_ortho_basis();
    return lc_check_finish();
}
