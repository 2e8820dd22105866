/* SPDX-License-Identifier: MIT */
/* BI's shader functions against hand-computed values (bi-lamp-model.md §3). */
#include "check.h"

#include "core/vec.h"
#include "lucerna/material.h"
#include "shade/shaders.h"

static const float TOL = 1e-5f;

static void test_spec(void)
{
    CHECK_NEAR(lc_shade_spec(1.0f, 50), 1.0, 0);
    CHECK_NEAR(lc_shade_spec(1.5f, 3), 1.0, 0);
    CHECK_NEAR(lc_shade_spec(0.0f, 50), 0.0, 0);
    CHECK_NEAR(lc_shade_spec(-0.3f, 1), 0.0, 0);
    CHECK_NEAR(lc_shade_spec(0.5f, 1), 0.5, 1e-7);
    CHECK_NEAR(lc_shade_spec(0.5f, 3), 0.125, 1e-7);
    /* 50 = 32 + 16 + 2: 0.9^50 = 0.00515378 (x^32 = 0.034 stays above 0.001). */
    CHECK_NEAR(lc_shade_spec(0.9f, 50), 0.00515377520732012, 1e-7);
    /* The 0.01 clamp on x²: 0.05² = 0.0025 is raised to 0.01. */
    CHECK_NEAR(lc_shade_spec(0.05f, 2), 0.01, 1e-8);
    CHECK_NEAR(lc_shade_spec(0.05f, 3), 0.05 * 0.01, 1e-9);
    CHECK_NEAR(lc_shade_spec(0.05f, 4), 0.0001, 1e-10);
    /* 0.8^31 = 9.9035e-4 uses the bits up to 16 only, no zeroing. */
    CHECK_NEAR(lc_shade_spec(0.8f, 31), 0.0009903520314283058, 1e-9);
    /* 0.8^32 = 7.9e-4 < 0.001: the base is zeroed after the x^32 step. */
    CHECK_NEAR(lc_shade_spec(0.8f, 32), 0.0, 0);
    CHECK_NEAR(lc_shade_spec(0.5f, 40), 0.0, 0);
    /* bit 256: 0.99^256 = 0.0763150; 0.99^511 = 0.00588280. */
    CHECK_NEAR(lc_shade_spec(0.99f, 256), 0.0763149839065938, 1e-6);
    CHECK_NEAR(lc_shade_spec(0.99f, 511), 0.00588280481683199, 1e-7);
    /* x^128: 0.95^128 = 0.00141 survives, 0.94^128 = 3.6e-4 is zeroed before bit 256. */
    CHECK_NEAR(lc_shade_spec(0.95f, 256), 0.001408061023535215 * 0.001408061023535215, 1e-8);
    CHECK_NEAR(lc_shade_spec(0.94f, 256), 0.0, 0);
    CHECK(lc_shade_spec(0.94f, 128) > 3.6e-4f);
}

static void test_cooktorr_phong(void)
{
    lc_vec3 n = lc_v3(0, 0, 1);
    /* N = L = V: h = n, spec(1) = 1, divided by 0.1 + 1. */
    CHECK_NEAR(lc_shade_specular_cooktorr(n, n, n, 50), 1.0 / 1.1, TOL);
    CHECK_NEAR(lc_shade_specular_phong(n, n, n, 50), 1.0, TOL);
    /* l = n, v = (0.6, 0, 0.8): h = (0.6, 0, 1.8)/√3.6, n·h = 3/√10, (n·h)² = 0.9, so
     * spec(n·h, 50) = 0.9^25 = 0.0717898; CookTorr divides by 0.1 + 0.8. */
    lc_vec3 v = lc_v3(0.6f, 0, 0.8f);
    float ph = lc_shade_specular_phong(n, n, v, 50);
    float ct = lc_shade_specular_cooktorr(n, n, v, 50);
    CHECK_NEAR(ph, 0.0717897987691853, 1e-6);
    CHECK_NEAR(ct, 0.0717897987691853 / 0.9, 1e-6);
    CHECK_NEAR(ct / ph, 1.0 / 0.9, TOL);
    /* n·h < 0: both zero. */
    lc_vec3 down = lc_v3(0, 0, -1);
    CHECK_NEAR(lc_shade_specular_cooktorr(n, down, lc_v3(0.6f, 0, -0.8f), 50), 0.0, 0);
    CHECK_NEAR(lc_shade_specular_phong(n, down, lc_v3(0.6f, 0, -0.8f), 50), 0.0, 0);
    /* Grazing view, n·v = 0: l = n, v = (1, 0, 0), h = (1, 0, 1)/√2, (n·h)² = 0.5,
     * har 2 → spec 0.5, divided by 0.1 + 0. */
    CHECK_NEAR(lc_shade_specular_cooktorr(n, n, lc_v3(1, 0, 0), 2), 0.5 / 0.1, 1e-4);
}

static void test_blinn(void)
{
    lc_vec3 n = lc_v3(0, 0, 1);
    /* N = L = V: nh = nv = nl = vh = 1, g = min(1, 2, 2) = 1, p = ior = 4,
     * F = (3²/5²)·(1 + (1·5 − 1)²/(1·3 + 1)²) = 0.36·2 = 0.72, angle 0. */
    CHECK_NEAR(lc_shade_specular_blinn(n, n, n, 4.0f, 50), 0.72, TOL);
    /* l = n, v = (0.96, 0, 0.28): h = (0.6, 0, 0.8); nh = 0.8, nv = 0.28, nl = 1, vh = 0.8.
     * g = 2·0.8·0.28/0.8 = 0.56; p = √(16 + 0.64 − 1) = 3.954744;
     * F = (3.154744/4.754744)²·(1 + (0.8·4.754744 − 1)²/(0.8·3.154744 + 1)²) = 0.718930;
     * width² = 1/10; exp(−acos(0.8)²/0.2) = 0.126127; result 0.0507787. */
    lc_vec3 v = lc_v3(0.96f, 0, 0.28f);
    CHECK_NEAR(lc_shade_specular_blinn(n, n, v, 4.0f, 10), 0.05077867541336096, 1e-5);
    CHECK_NEAR(lc_shade_specular_blinn(n, n, v, 0.5f, 10), 0.0, 0);  /* ior < 1 */
    /* n·l ≤ 0.01 gives 0. */
    CHECK_NEAR(lc_shade_specular_blinn(n, lc_v3(1, 0, 0), n, 4.0f, 10), 0.0, 0);
}

static void test_toon_wardiso(void)
{
    lc_vec3 n = lc_v3(0, 0, 1);
    lc_vec3 v = lc_v3(0.96f, 0, 0.28f); /* with l = n: n·h = 0.8 */
    /* Toon spec: angle acos(0.8) = 0.643501 in [0.5, 0.7): 1 − 0.143501/0.2 = 0.282494. */
    CHECK_NEAR(lc_shade_specular_toon(n, n, v, 0.5f, 0.2f), 0.2824944560335787, 1e-5);
    CHECK_NEAR(lc_shade_specular_toon(n, n, v, 0.5f, 0.1f), 0.0, 0);
    CHECK_NEAR(lc_shade_specular_toon(n, n, v, 0.7f, 0.1f), 1.0, 0);
    CHECK_NEAR(lc_shade_specular_toon(n, n, v, 0.5f, 0.0f), 0.0, 0);
    /* WardIso, N = L = V, rms 0.1: 1/(4π·0.01) = 7.957747. */
    CHECK_NEAR(lc_shade_specular_wardiso(n, n, n, 0.1f), 7.957747154594767, 1e-4);
    /* WardIso at n·h = 0.8 (tan δ = 0.75), nv = 0.28, nl = 1, rms 0.5:
     * exp(−0.5625/0.25)/(4π·0.25·√0.28) = 0.0634028. */
    CHECK_NEAR(lc_shade_specular_wardiso(n, n, v, 0.5f), 0.06340281309479398, 1e-6);
}

static void test_diffuse(void)
{
    lc_vec3 n = lc_v3(0, 0, 1);
    lc_vec3 l = lc_v3(0.6f, 0, 0.8f);
    /* Oren-Nayar with roughness 0: A = 1, B = 0, so i = n·l. */
    CHECK_NEAR(lc_shade_diffuse_oren_nayar(0.8f, n, l, n, 0.0f), 0.8, TOL);
    CHECK_NEAR(lc_shade_diffuse_oren_nayar(0.8f, n, l, lc_v3(-0.28f, 0, 0.96f), 0.0f), 0.8, TOL);
    /* σ = 0.5, v = n: view direction has no tangent part, so t = 0 and i = nl·A,
     * A = 1 − 0.5·0.25/0.58 = 0.784483. */
    CHECK_NEAR(lc_shade_diffuse_oren_nayar(0.8f, n, l, n, 0.5f), 0.8 * 0.7844827586206896, TOL);
    /* σ = 0.5, v = l: t = 1, α = β = acos 0.8, B = 0.45·0.25/0.34:
     * 0.8·(A + B·0.6·tan(0.95·acos 0.8)) = 0.738905. */
    CHECK_NEAR(lc_shade_diffuse_oren_nayar(0.8f, n, l, l, 0.5f), 0.7389047464681211, 1e-5);
    CHECK_NEAR(lc_shade_diffuse_oren_nayar(-0.8f, n, lc_v3(0.6f, 0, -0.8f), n, 0.5f), 0.0, 0);

    /* Minnaert darkness 1: exponent 0, so i = nl. */
    CHECK_NEAR(lc_shade_diffuse_minnaert(0.8f, n, lc_v3(0.96f, 0, 0.28f), 1.0f), 0.8, TOL);
    CHECK_NEAR(lc_shade_diffuse_minnaert(0.8f, n, n, 1.0f), 0.8, TOL);
    /* darkness 0.5, nv = 1: 0.8·0.8^−0.5 = √0.8. */
    CHECK_NEAR(lc_shade_diffuse_minnaert(0.8f, n, n, 0.5f), 0.8944271909999159, TOL);
    /* darkness 0.5, nv·nl = 0.28·0.2 = 0.056 is raised to 0.1: 0.2·0.1^−0.5. */
    CHECK_NEAR(lc_shade_diffuse_minnaert(0.2f, n, lc_v3(0.96f, 0, 0.28f), 0.5f), 0.2 * 3.1622776601683795, 1e-5);
    /* darkness 1.5 (Nvidia form), nl = 1, nv = 0.28: (1.001 − 0.28)^0.5. */
    CHECK_NEAR(lc_shade_diffuse_minnaert(1.0f, n, lc_v3(0.96f, 0, 0.28f), 1.5f), 0.8491171886141512, TOL);
    CHECK_NEAR(lc_shade_diffuse_minnaert(-0.1f, n, n, 0.5f), 0.0, 0);

    /* Toon diffuse: acos(0.8) = 0.6435 with size 0.5, smooth 0.2 → 0.282494; acos 0.9 < 0.5 → 1. */
    CHECK_NEAR(lc_shade_diffuse_toon(n, l, 0.5f, 0.2f), 0.2824944560335787, 1e-5);
    CHECK_NEAR(lc_shade_diffuse_toon(n, lc_v3(0.43588989f, 0, 0.9f), 0.5f, 0.2f), 1.0, 0);

    /* Fresnel: grad + (1 − grad)(1 + |n·l|)^power, clamped to [0, 1]. */
    CHECK_NEAR(lc_shade_diffuse_fresnel(n, n, 0.5f, 0.1f), 1.0, 0);  /* 1.0359 → 1 */
    CHECK_NEAR(lc_shade_diffuse_fresnel(n, n, 2.0f, 1.0f), 0.0, TOL); /* 2 − 2 */
    CHECK_NEAR(lc_shade_diffuse_fresnel(n, l, 2.0f, 1.0f), 0.2, TOL); /* 2 − 1.8 */
    CHECK_NEAR(lc_shade_diffuse_fresnel(n, lc_v3(0.6f, 0, -0.8f), 2.0f, 1.0f), 0.2, TOL);
    CHECK_NEAR(lc_shade_diffuse_fresnel(n, l, 2.0f, 0.0f), 1.0, 0);  /* power 0 */
}

static void test_material_defaults(void)
{
    lc_material m;
    lc_material_init(&m, LC_COMPAT_249);
    CHECK_NEAR(m.ambient, 0.5, 0);
    CHECK_NEAR(m.diffuse_color[1], 0.8, 1e-7);
    CHECK_NEAR(m.diffuse_intensity, 0.8, 1e-7);
    CHECK_NEAR(m.specular_intensity, 0.5, 0);
    CHECK(m.specular_hardness == 50);
    CHECK(m.diffuse_shader == LC_DIFFUSE_LAMBERT && m.specular_shader == LC_SPECULAR_COOKTORR);
    CHECK_NEAR(m.specular_ior, 4.0, 0);
    CHECK_NEAR(m.roughness, 0.5, 0);
    CHECK_NEAR(m.diffuse_toon_size, 0.5, 0);
    CHECK_NEAR(m.diffuse_toon_smooth, 0.1, 1e-7);
    CHECK_NEAR(m.darkness, 1.0, 0);
    CHECK_NEAR(m.diffuse_fresnel, 0.1, 1e-7);
    CHECK_NEAR(m.diffuse_fresnel_factor, 0.5, 0);
    CHECK_NEAR(m.specular_toon_size, 0.5, 0);
    CHECK_NEAR(m.specular_toon_smooth, 0.1, 1e-7);
    CHECK_NEAR(m.specular_slope, 0.1, 1e-7);
    CHECK_NEAR(m.specular_color[2], 1.0, 0);
    CHECK_NEAR(m.emit, 0.0, 0);
    CHECK(!m.use_shadeless && m.use_shadows && m.use_cast_shadows && m.use_ray_shadow_bias);
    CHECK(!m.use_full_oversampling);
    lc_material_init(&m, LC_COMPAT_279);
    CHECK_NEAR(m.ambient, 1.0, 0);
    CHECK(m.specular_hardness == 50);
}

int main(void)
{
    test_spec();
    test_cooktorr_phong();
    test_blinn();
    test_toon_wardiso();
    test_diffuse();
    test_material_defaults();
    return lc_check_finish();
}
