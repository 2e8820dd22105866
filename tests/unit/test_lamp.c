/* SPDX-License-Identifier: MIT */
/* The BI lamp model against values worked out by hand from bi-lamp-model.md §1, §2, §6. */
#include "check.h"

#include "lucerna/lamp.h"

static float vis(lc_lamp *l, lc_compat c, float r) { return lc_lamp_visibility(l, c, r); }

static lc_lamp lamp_with(lc_compat c, lc_falloff type, float dist)
{
    lc_lamp l;
    lc_lamp_init(&l, c);
    l.falloff_type = type;
    l.distance = dist;
    return l;
}

static void test_defaults(void)
{
    lc_lamp a, b;
    lc_lamp_init(&a, LC_COMPAT_249);
    lc_lamp_init(&b, LC_COMPAT_279);
    CHECK_NEAR(a.distance, 20.0, 0);
    CHECK_NEAR(b.distance, 25.0, 0);
    CHECK(a.falloff_type == LC_FALLOFF_INVERSE_LINEAR);
    CHECK(b.falloff_type == LC_FALLOFF_INVERSE_SQUARE);
    CHECK_NEAR(a.shadow_soft_size, 1.0, 0);
    CHECK_NEAR(b.shadow_soft_size, 0.1, 1e-7);
    CHECK_NEAR(a.linear_attenuation, 0.0, 0);
    CHECK_NEAR(a.quadratic_attenuation, 1.0, 0);
    CHECK_NEAR(b.constant_coefficient, 1.0, 0);
    CHECK(a.shadow_method == LC_SHADOW_NONE);
    CHECK(a.shadow_ray_sample_method == LC_SHADOW_ADAPTIVE_QMC);
    CHECK(a.shadow_ray_samples == 1);
    CHECK_NEAR(a.shadow_adaptive_threshold, 0.001, 1e-9);
    CHECK(a.use_diffuse && a.use_specular && !a.use_negative && !a.use_sphere);
    CHECK_NEAR(a.energy, 1.0, 0);
    CHECK(a.falloff_curve.count == 2);
}

/* r = 0, D/2, D, 2D and 1e6 for D = 20. */
static void test_golden(void)
{
    const lc_compat c = LC_COMPAT_249;
    lc_lamp l = lamp_with(c, LC_FALLOFF_CONSTANT, 20);
    CHECK_NEAR(vis(&l, c, 0), 1, 0);
    CHECK_NEAR(vis(&l, c, 10), 1, 0);
    CHECK_NEAR(vis(&l, c, 1e6f), 1, 0);

    l = lamp_with(c, LC_FALLOFF_INVERSE_LINEAR, 20);
    CHECK_NEAR(vis(&l, c, 0), 1, 1e-7);
    CHECK_NEAR(vis(&l, c, 10), 20.0 / 30.0, 1e-7);
    CHECK_NEAR(vis(&l, c, 20), 0.5, 1e-7);
    CHECK_NEAR(vis(&l, c, 40), 1.0 / 3.0, 1e-7);
    CHECK_NEAR(vis(&l, c, 1e6f), 0, 0); /* 2e-5 is under the 0.001 cut-off */

    /* D / (D + r²), so half intensity is NOT at r = D. */
    l = lamp_with(c, LC_FALLOFF_INVERSE_SQUARE, 20);
    CHECK_NEAR(vis(&l, c, 0), 1, 1e-7);
    CHECK_NEAR(vis(&l, c, 10), 20.0 / 120.0, 1e-7);
    CHECK_NEAR(vis(&l, c, 20), 20.0 / 420.0, 1e-7);
    CHECK_NEAR(vis(&l, c, 40), 20.0 / 1620.0, 1e-7);
    CHECK_NEAR(vis(&l, c, 1e6f), 0, 0);

    /* Lin/Quad with Linear 0, Quad 1: D² / (D² + r²). */
    l = lamp_with(c, LC_FALLOFF_LINEAR_QUADRATIC_WEIGHTED, 20);
    CHECK_NEAR(vis(&l, c, 0), 1, 1e-7);
    CHECK_NEAR(vis(&l, c, 10), 400.0 / 500.0, 1e-7);
    CHECK_NEAR(vis(&l, c, 20), 0.5, 1e-7);
    CHECK_NEAR(vis(&l, c, 40), 400.0 / 2000.0, 1e-7);
    CHECK_NEAR(vis(&l, c, 1e6f), 0, 0);
    /* Both 0.5: the product of the two terms. */
    l.linear_attenuation = 0.5f;
    l.quadratic_attenuation = 0.5f;
    CHECK_NEAR(vis(&l, c, 20), (20.0 / 30.0) * (400.0 / 600.0), 1e-7);
    CHECK_NEAR(vis(&l, c, 40), (20.0 / 40.0) * (400.0 / 1200.0), 1e-7);
    /* Linear 1, Quad 0 equals Inverse Linear. */
    l.linear_attenuation = 1.0f;
    l.quadratic_attenuation = 0.0f;
    CHECK_NEAR(vis(&l, c, 40), 1.0 / 3.0, 1e-7);
    /* Both 0: constant. */
    l.linear_attenuation = 0.0f;
    CHECK_NEAR(vis(&l, c, 40), 1, 0);
    CHECK_NEAR(vis(&l, c, 1e6f), 1, 0);

    /* Inverse Coefficients (2.79): 1 / (c0 + c1·r + c2·r²); D unused. */
    const lc_compat n = LC_COMPAT_279;
    l = lamp_with(n, LC_FALLOFF_INVERSE_COEFFICIENTS, 20);
    CHECK_NEAR(vis(&l, n, 10), 1, 0); /* defaults 1, 0, 0 */
    l.linear_coefficient = 0.1f;
    l.quadratic_coefficient = 0.01f;
    CHECK_NEAR(vis(&l, n, 0), 1, 1e-7);
    CHECK_NEAR(vis(&l, n, 10), 1.0 / 3.0, 1e-6);
    CHECK_NEAR(vis(&l, n, 20), 1.0 / 7.0, 1e-6);
    l.constant_coefficient = 0.0f;
    l.linear_coefficient = 0.0f;
    l.quadratic_coefficient = 0.0f;
    CHECK_NEAR(vis(&l, n, 10), 0, 0); /* den = 0 gives 0, not infinity */
}

static void test_curve_falloff(void)
{
    for (int ci = 0; ci < 2; ci++) {
        lc_compat c = (lc_compat)ci;
        lc_lamp l = lamp_with(c, LC_FALLOFF_CUSTOM_CURVE, 20);
        CHECK_NEAR(vis(&l, c, 0), 1, 1e-3);
        CHECK_NEAR(vis(&l, c, 10), 0.5, 1e-3);
        CHECK_NEAR(vis(&l, c, 5), 0.75, 1e-3);
        CHECK_NEAR(vis(&l, c, 20), 0, 1e-3);
        CHECK_NEAR(vis(&l, c, 40), 0, 0);   /* 2.49: −1 then cut off; 2.79: clipped to 0 */
        CHECK_NEAR(vis(&l, c, 1e6f), 0, 0);
    }
    /* Beyond D the curve itself is negative in 2.49 and clipped in 2.79. */
    lc_lamp l;
    lc_lamp_init(&l, LC_COMPAT_249);
    CHECK_NEAR(lc_curve_evaluate(&l.falloff_curve, LC_COMPAT_249, 2.0f), -1.0, 1e-3);
    CHECK_NEAR(lc_curve_evaluate(&l.falloff_curve, LC_COMPAT_279, 2.0f), 0.0, 0);
}

static void test_sphere(void)
{
    const lc_compat c = LC_COMPAT_249;
    lc_lamp l = lamp_with(c, LC_FALLOFF_INVERSE_LINEAR, 20);
    l.use_sphere = true;
    CHECK_NEAR(vis(&l, c, 0), 1, 1e-7);
    CHECK_NEAR(vis(&l, c, 10), (2.0 / 3.0) * 0.5, 1e-7);
    CHECK_NEAR(vis(&l, c, 20), 0, 0);
    CHECK_NEAR(vis(&l, c, 40), 0, 0);
    l.falloff_type = LC_FALLOFF_CONSTANT;
    CHECK_NEAR(vis(&l, c, 5), 0.75, 1e-7);
    CHECK_NEAR(vis(&l, c, 19.99f), 0, 0); /* 0.01/20 = 0.0005: under the cut-off */
}

static void test_cutoff_and_edges(void)
{
    const lc_compat c = LC_COMPAT_249;
    lc_lamp l = lamp_with(c, LC_FALLOFF_INVERSE_LINEAR, 1);
    CHECK_NEAR(vis(&l, c, 999), 0, 0);         /* exactly 0.001: cut */
    CHECK_NEAR(vis(&l, c, 998), 1.0 / 999.0, 1e-9);
    /* D near 0 */
    l = lamp_with(c, LC_FALLOFF_INVERSE_LINEAR, 1e-30f);
    CHECK_NEAR(vis(&l, c, 0), 1, 0);
    CHECK_NEAR(vis(&l, c, 1), 0, 0);
    l.falloff_type = LC_FALLOFF_INVERSE_SQUARE;
    CHECK_NEAR(vis(&l, c, 0), 1, 0);
    /* D = 0: no light and no NaN, whatever the type */
    for (int t = 0; t <= 5; t++) {
        l = lamp_with(c, (lc_falloff)t, 0.0f);
        l.use_sphere = true;
        float v0 = vis(&l, c, 0), v1 = vis(&l, c, 1);
        CHECK(v0 == 0.0f && v1 == 0.0f);
    }
    /* huge r never produces NaN */
    for (int t = 0; t <= 5; t++) {
        l = lamp_with(LC_COMPAT_279, (lc_falloff)t, 20.0f);
        float v = vis(&l, LC_COMPAT_279, 1e30f);
        CHECK(v == v && v >= 0.0f && v <= 1.0f);
    }
}

static void test_monotone(void)
{
    const lc_falloff types[] = {LC_FALLOFF_CONSTANT, LC_FALLOFF_INVERSE_LINEAR,
                                LC_FALLOFF_INVERSE_SQUARE, LC_FALLOFF_LINEAR_QUADRATIC_WEIGHTED,
                                LC_FALLOFF_INVERSE_COEFFICIENTS};
    for (int s = 0; s < 2; s++)
        for (unsigned t = 0; t < sizeof types / sizeof types[0]; t++) {
            lc_lamp l = lamp_with(LC_COMPAT_279, types[t], 17.0f);
            l.use_sphere = s;
            l.linear_attenuation = 0.3f;
            l.quadratic_coefficient = 0.02f;
            int ok = 1;
            float prev = vis(&l, LC_COMPAT_279, 0);
            for (int i = 1; i <= 4000; i++) {
                float v = vis(&l, LC_COMPAT_279, i * 0.05f);
                if (v > prev) ok = 0;
                prev = v;
            }
            CHECK(ok);
        }
}

static void test_energy_and_negative(void)
{
    lc_lamp l;
    lc_lamp_init(&l, LC_COMPAT_249);
    l.color[0] = 1.0f;
    l.color[1] = 0.5f;
    l.color[2] = 0.25f;
    l.energy = 2.0f;
    float rgb[3];
    lc_lamp_shading_color(&l, rgb);
    CHECK_NEAR(rgb[0], 2.0, 0);
    CHECK_NEAR(rgb[1], 1.0, 0);
    CHECK_NEAR(rgb[2], 0.5, 0);
    l.energy = 4.0f;
    lc_lamp_shading_color(&l, rgb);
    CHECK_NEAR(rgb[1], 2.0, 0); /* linear in energy */
    l.use_negative = true;
    float neg[3];
    lc_lamp_shading_color(&l, neg);
    for (int c = 0; c < 3; c++)
        CHECK(neg[c] == -rgb[c]);
    CHECK(lc_lamp_signed_energy(&l) == -4.0f);
    /* Negative does not change the distance factor. */
    lc_lamp p = l;
    p.use_negative = false;
    CHECK(vis(&l, LC_COMPAT_249, 7) == vis(&p, LC_COMPAT_249, 7));
}

int main(void)
{
    test_defaults();
    test_golden();
    test_curve_falloff();
    test_sphere();
    test_cutoff_and_edges();
    test_monotone();
    test_energy_and_negative();
    return lc_check_finish();
}
