/* SPDX-License-Identifier: MIT */
/* BI's lamp loop (shade_lamp_loop / shade_one_light) against hand-computed closed forms.
 *
 * Common set-up unless a test says otherwise: shading point at the origin, normal and
 * view +Z, default material (colour 0.8, ref 0.8, spec 0.5, har 50, Lambert + CookTorr),
 * world ambient 0, white lamp of energy 1 with Constant falloff at (0, 0, 2), so
 * N·L = 1, visifac = 1 and CookTorr = spec(1)/(0.1 + 1) = 1/1.1. */
#include "check.h"

#include "shade/shade.h"

static const double TOL = 2e-6;

typedef struct fake_shadow {
    int calls;
    float fraction[4]; /* per lamp index */
} fake_shadow;

static float fake_light_fraction(void *ctx, int lamp_index, const lc_shade_lamp *lamp,
                                 const lc_shade_input *input)
{
    fake_shadow *f = ctx;
    f->calls++;
    return f->fraction[lamp_index];
}

static lc_material g_mat;
static lc_lamp g_lamps[4];
static lc_shade_lamp g_shade_lamps[4];

static lc_shade_input base_input(lc_compat compat)
{
    lc_material_init(&g_mat, compat);
    lc_shade_input in = {0};
    in.position = lc_v3(0, 0, 0);
    in.normal = lc_v3(0, 0, 1);
    in.to_eye = lc_v3(0, 0, 1);
    in.object_layers = 1u;
    in.render_layers = (1u << 20) - 1u;
    in.compat = compat;
    in.use_shadows = true;
    in.use_raytrace = true;
    in.material = &g_mat;
    return in;
}

static lc_lamp *base_lamp(int k, lc_compat compat, float energy)
{
    lc_lamp *la = &g_lamps[k];
    lc_lamp_init(la, compat);
    la->falloff_type = LC_FALLOFF_CONSTANT;
    la->energy = energy;
    return la;
}

/* Prepares lamps 0..count-1 at their positions, all on layer 1. */
static void prepare(int count, const lc_vec3 *positions)
{
    for (int k = 0; k < count; k++)
        lc_shade_lamp_prepare(&g_shade_lamps[k], &g_lamps[k], positions[k], 1u);
}

static const lc_vec3 ABOVE[4] = {{0, 0, 2}, {0, 0, 2}, {0, 0, 2}, {0, 0, 2}};

static void test_lambert_above(void)
{
    for (int compat = 0; compat < 2; compat++) {
        lc_shade_input in = base_input((lc_compat)compat);
        lc_lamp *la = base_lamp(0, (lc_compat)compat, 2.0f);
        la->color[0] = 1.0f, la->color[1] = 0.5f, la->color[2] = 0.25f;
        la->falloff_type = LC_FALLOFF_INVERSE_LINEAR;
        la->distance = 2.0f; /* r = 2: visifac = 2/(2 + 2) = 0.5 */
        prepare(1, ABOVE);
        lc_shade_result r;
        lc_shade_sample(&in, g_shade_lamps, 1, NULL, NULL, &r);
        for (int c = 0; c < 3; c++) {
            double lacol = 2.0 * la->color[c];
            double diffuse = 0.5 * 0.8 * lacol * 0.8;      /* vis·ref·E·col·matcol */
            double specular = 0.5 * 0.5 * (1.0 / 1.1) * lacol; /* spec·vis·CookTorr·E·col */
            CHECK_NEAR(r.shad[c], diffuse, TOL);
            CHECK_NEAR(r.diff[c], diffuse, TOL);
            CHECK_NEAR(r.spec[c], specular, TOL);
            CHECK_NEAR(r.combined[c], diffuse + specular, TOL);
            CHECK_NEAR(r.emit[c], 0.0, 0);
        }
    }
}

static void test_ambient_and_shadeless(void)
{
    lc_shade_input in = base_input(LC_COMPAT_249); /* amb 0.5 */
    in.world_ambient[0] = 0.1f, in.world_ambient[1] = 0.2f, in.world_ambient[2] = 0.4f;
    base_lamp(0, LC_COMPAT_249, 1.0f);
    prepare(1, ABOVE);
    lc_shade_result r;
    lc_shade_sample(&in, g_shade_lamps, 1, NULL, NULL, &r);
    const double amb[3] = {0.05, 0.1, 0.2};
    for (int c = 0; c < 3; c++) {
        CHECK_NEAR(r.ambient[c], amb[c], 1e-7);
        CHECK_NEAR(r.combined[c], 0.64 + 0.5 / 1.1 + amb[c], TOL);
    }
    g_mat.use_shadeless = true;
    g_mat.diffuse_color[0] = 0.3f;
    lc_shade_sample(&in, g_shade_lamps, 1, NULL, NULL, &r);
    CHECK_NEAR(r.combined[0], 0.3, 1e-7);
    CHECK_NEAR(r.combined[1], 0.8, 1e-7);
    CHECK_NEAR(r.spec[0], 0.0, 0);
    CHECK_NEAR(r.ambient[2], 0.0, 0);
}

static void test_negative(void)
{
    lc_shade_input in = base_input(LC_COMPAT_279);
    lc_lamp *neg = base_lamp(0, LC_COMPAT_279, 0.5f);
    neg->use_negative = true;
    prepare(1, ABOVE);
    lc_shade_result r;
    lc_shade_sample(&in, g_shade_lamps, 1, NULL, NULL, &r);
    for (int c = 0; c < 3; c++) {
        CHECK_NEAR(r.shad[c], 0.0, 0);
        CHECK_NEAR(r.spec[c], 0.0, 0);
        CHECK_NEAR(r.combined[c], 0.0, 0);
        CHECK_NEAR(r.diff[c], -0.5 * 0.64, TOL); /* the unshadowed pass is not clamped */
    }
    /* A second, positive lamp of energy 2: the sums are (2 − 0.5)·… before the clamp. */
    base_lamp(1, LC_COMPAT_279, 2.0f);
    prepare(2, ABOVE);
    lc_shade_sample(&in, g_shade_lamps, 2, NULL, NULL, &r);
    for (int c = 0; c < 3; c++) {
        CHECK_NEAR(r.shad[c], 1.5 * 0.64, TOL);
        CHECK_NEAR(r.spec[c], 1.5 * 0.5 / 1.1, TOL);
        CHECK_NEAR(r.combined[c], 1.5 * (0.64 + 0.5 / 1.1), TOL);
    }
}

static void test_no_diffuse_no_specular(void)
{
    lc_shade_input in = base_input(LC_COMPAT_279);
    lc_lamp *la = base_lamp(0, LC_COMPAT_279, 1.0f);
    la->use_diffuse = false;
    prepare(1, ABOVE);
    lc_shade_result r;
    lc_shade_sample(&in, g_shade_lamps, 1, NULL, NULL, &r);
    CHECK_NEAR(r.shad[0], 0.0, 0);
    CHECK_NEAR(r.diff[1], 0.0, 0);
    CHECK_NEAR(r.spec[2], 0.5 / 1.1, TOL);
    CHECK_NEAR(r.combined[0], 0.5 / 1.1, TOL);

    la->use_diffuse = true;
    la->use_specular = false;
    lc_shade_sample(&in, g_shade_lamps, 1, NULL, NULL, &r);
    CHECK_NEAR(r.spec[0], 0.0, 0);
    CHECK_NEAR(r.shad[1], 0.64, TOL);
    CHECK_NEAR(r.combined[2], 0.64, TOL);
}

static void test_layers(void)
{
    lc_shade_input in = base_input(LC_COMPAT_279);
    lc_lamp *la = base_lamp(0, LC_COMPAT_279, 1.0f);
    prepare(1, ABOVE);
    g_shade_lamps[0].layers = 2u; /* object on layer bit 0, lamp on bit 1 */
    lc_shade_result r;
    lc_shade_sample(&in, g_shade_lamps, 1, NULL, NULL, &r);
    CHECK_NEAR(r.combined[0], 0.64 + 0.5 / 1.1, TOL); /* no Layer flag: lights everything */
    la->use_own_layer = true;
    lc_shade_sample(&in, g_shade_lamps, 1, NULL, NULL, &r);
    CHECK_NEAR(r.combined[0], 0.0, 0);
    g_shade_lamps[0].layers = 3u; /* shares bit 0 with the object */
    lc_shade_sample(&in, g_shade_lamps, 1, NULL, NULL, &r);
    CHECK_NEAR(r.combined[0], 0.64 + 0.5 / 1.1, TOL);
    /* The render layer mask always applies. */
    la->use_own_layer = false;
    g_shade_lamps[0].layers = 2u;
    in.render_layers = 1u;
    lc_shade_sample(&in, g_shade_lamps, 1, NULL, NULL, &r);
    CHECK_NEAR(r.combined[0], 0.0, 0);
}

static void test_only_shadow(void)
{
    for (int compat = 0; compat < 2; compat++) {
        lc_shade_input in = base_input((lc_compat)compat);
        lc_lamp *lit = base_lamp(0, (lc_compat)compat, 2.0f);
        lit->shadow_method = LC_SHADOW_RAY;
        lc_lamp *os = base_lamp(1, (lc_compat)compat, 1.0f);
        os->shadow_method = LC_SHADOW_RAY;
        os->use_only_shadow = true;
        prepare(2, ABOVE);
        fake_shadow f = {0, {1.0f, 0.25f, 1.0f, 1.0f}};
        lc_shade_result r;
        lc_shade_sample(&in, g_shade_lamps, 2, fake_light_fraction, &f, &r);
        CHECK(f.calls == 2);
        /* Lamp 1: i = N·L·vis·ref = 0.8, S = i·E·(1 − 0.25) = 0.6, subtracted times the
         * material colour (0.8) from shad and times the specular colour (1) from spec. */
        for (int c = 0; c < 3; c++) {
            CHECK_NEAR(r.shad[c], 2.0 * 0.64 - 0.6 * 0.8, TOL);
            CHECK_NEAR(r.spec[c], 2.0 * 0.5 / 1.1 - 0.6, TOL);
        }
        /* No Specular on the only-shadow lamp: 2.79 keeps the specular, 2.49 subtracts. */
        os->use_specular = false;
        lc_shade_sample(&in, g_shade_lamps, 2, fake_light_fraction, &f, &r);
        double spec = compat == LC_COMPAT_279 ? 2.0 * 0.5 / 1.1 : 2.0 * 0.5 / 1.1 - 0.6;
        CHECK_NEAR(r.spec[0], spec, TOL);
        CHECK_NEAR(r.shad[0], 2.0 * 0.64 - 0.48, TOL);
        os->use_specular = true;
        /* Shadow colour (0.5, 0, 1) scales the subtraction by 1 − shadow colour. */
        os->shadow_color[0] = 0.5f, os->shadow_color[1] = 0.0f, os->shadow_color[2] = 1.0f;
        lc_shade_sample(&in, g_shade_lamps, 2, fake_light_fraction, &f, &r);
        CHECK_NEAR(r.shad[0], 1.28 - 0.48 * 0.5, TOL);
        CHECK_NEAR(r.shad[1], 1.28 - 0.48, TOL);
        CHECK_NEAR(r.shad[2], 1.28, TOL);
        CHECK_NEAR(r.spec[0], 1.0 / 1.1 - 0.3, TOL);
        os->shadow_color[0] = os->shadow_color[1] = os->shadow_color[2] = 0.0f;
        /* A lone only-shadow lamp (index 0 of this call, fully lit) adds nothing. */
        lc_shade_sample(&in, g_shade_lamps + 1, 1, fake_light_fraction, &f, &r);
        CHECK_NEAR(r.combined[0], 0.0, 0);
        /* No callback = always lit: the only-shadow lamp subtracts 0 and adds nothing. */
        lc_shade_sample(&in, g_shade_lamps, 2, NULL, NULL, &r);
        CHECK_NEAR(r.combined[1], 2.0 * (0.64 + 0.5 / 1.1), TOL);
        /* Without scene shadows the only-shadow lamp is skipped, and so is the shadow. */
        in.use_shadows = false;
        f.calls = 0;
        lc_shade_sample(&in, g_shade_lamps, 2, fake_light_fraction, &f, &r);
        CHECK(f.calls == 0);
        CHECK_NEAR(r.combined[2], 2.0 * (0.64 + 0.5 / 1.1), TOL);
    }
}

static void test_only_shadow_without_shadow_method(void)
{
    /* Only Shadow but no ray shadow: normal diffuse, no specular (§2 edge case). */
    lc_shade_input in = base_input(LC_COMPAT_279);
    lc_lamp *os = base_lamp(0, LC_COMPAT_279, 1.0f);
    os->use_only_shadow = true;
    prepare(1, ABOVE);
    lc_shade_result r;
    lc_shade_sample(&in, g_shade_lamps, 1, NULL, NULL, &r);
    CHECK_NEAR(r.shad[0], 0.64, TOL);
    CHECK_NEAR(r.spec[0], 0.0, 0);
    /* Same with raytracing off, which strips the ray shadow. */
    os->shadow_method = LC_SHADOW_RAY;
    in.use_raytrace = false;
    fake_shadow f = {0, {0.0f, 0.0f, 0.0f, 0.0f}};
    lc_shade_sample(&in, g_shade_lamps, 1, fake_light_fraction, &f, &r);
    CHECK(f.calls == 0);
    CHECK_NEAR(r.shad[0], 0.64, TOL);
    CHECK_NEAR(r.spec[0], 0.0, 0);
}

static void test_emit_and_negative(void)
{
    /* emit 0.5 × colour 0.8 = 0.4; a negative No-Specular lamp of energy 1 brings
     * −1·0.8·0.8 = −0.64. */
    for (int compat = 0; compat < 2; compat++) {
        lc_shade_input in = base_input((lc_compat)compat);
        g_mat.emit = 0.5f;
        lc_lamp *neg = base_lamp(0, (lc_compat)compat, 1.0f);
        neg->use_negative = true;
        neg->use_specular = false;
        prepare(1, ABOVE);
        lc_shade_result r;
        lc_shade_sample(&in, g_shade_lamps, 1, NULL, NULL, &r);
        CHECK_NEAR(r.emit[0], 0.4, 1e-7);
        /* 2.49: max(0.4 − 0.64, 0) = 0; 2.79: max(−0.64, 0) + 0.4. */
        CHECK_NEAR(r.combined[0], compat == LC_COMPAT_249 ? 0.0 : 0.4, TOL);
        CHECK_NEAR(r.shad[1], 0.0, 0);
        /* Energy 0.5: −0.32; 2.49 keeps 0.4 − 0.32 = 0.08, 2.79 still 0.4. */
        neg->energy = 0.5f;
        prepare(1, ABOVE);
        lc_shade_sample(&in, g_shade_lamps, 1, NULL, NULL, &r);
        CHECK_NEAR(r.combined[2], compat == LC_COMPAT_249 ? 0.08 : 0.4, TOL);
        /* Without lamps the emission shows in both. */
        lc_shade_sample(&in, g_shade_lamps, 0, NULL, NULL, &r);
        CHECK_NEAR(r.combined[0], 0.4, 1e-7);
    }
}

static void test_shadow_and_colour(void)
{
    lc_shade_input in = base_input(LC_COMPAT_279);
    lc_lamp *la = base_lamp(0, LC_COMPAT_279, 1.0f);
    la->shadow_method = LC_SHADOW_RAY;
    la->shadow_color[0] = 0.5f, la->shadow_color[1] = 0.0f, la->shadow_color[2] = 1.0f;
    prepare(1, ABOVE);
    fake_shadow f = {0, {0.25f, 0, 0, 0}};
    lc_shade_result r;
    lc_shade_sample(&in, g_shade_lamps, 1, fake_light_fraction, &f, &r);
    CHECK(f.calls == 1);
    /* i_noshad = 0.8, i = 0.2: shad = (0.2 + shdw·0.6)·matcol, diff = 0.8·matcol,
     * spec = 0.25·0.5/1.1. */
    CHECK_NEAR(r.shad[0], 0.5 * 0.8, TOL);
    CHECK_NEAR(r.shad[1], 0.2 * 0.8, TOL);
    CHECK_NEAR(r.shad[2], 0.8 * 0.8, TOL);
    for (int c = 0; c < 3; c++) {
        CHECK_NEAR(r.diff[c], 0.64, TOL);
        CHECK_NEAR(r.spec[c], 0.25 * 0.5 / 1.1, TOL);
    }
    /* A material that receives no shadow: the callback is not asked. */
    g_mat.use_shadows = false;
    f.calls = 0;
    lc_shade_sample(&in, g_shade_lamps, 1, fake_light_fraction, &f, &r);
    CHECK(f.calls == 0);
    CHECK_NEAR(r.shad[1], 0.64, TOL);
    /* A lamp without a shadow method: not asked either. */
    g_mat.use_shadows = true;
    la->shadow_method = LC_SHADOW_NONE;
    lc_shade_sample(&in, g_shade_lamps, 1, fake_light_fraction, &f, &r);
    CHECK(f.calls == 0);
}

static void test_skips(void)
{
    lc_shade_input in = base_input(LC_COMPAT_279);
    lc_lamp *la = base_lamp(0, LC_COMPAT_279, 0.0f);
    la->shadow_method = LC_SHADOW_RAY;
    prepare(1, ABOVE);
    fake_shadow f = {0, {1, 1, 1, 1}};
    lc_shade_result r;
    lc_shade_sample(&in, g_shade_lamps, 1, fake_light_fraction, &f, &r);
    CHECK(f.calls == 0);
    CHECK_NEAR(r.combined[0], 0.0, 0);
    /* Zero colour sum. */
    la->energy = 1.0f;
    la->color[0] = la->color[1] = la->color[2] = 0.0f;
    prepare(1, ABOVE);
    lc_shade_sample(&in, g_shade_lamps, 1, fake_light_fraction, &f, &r);
    CHECK(f.calls == 0);
    /* visifac ≤ 0.001: Inverse Linear with D = 0.001 at r = 2 gives 0.001/2.001. */
    la->color[0] = la->color[1] = la->color[2] = 1.0f;
    la->falloff_type = LC_FALLOFF_INVERSE_LINEAR;
    la->distance = 0.001f;
    prepare(1, ABOVE);
    lc_shade_sample(&in, g_shade_lamps, 1, fake_light_fraction, &f, &r);
    CHECK(f.calls == 0);
    CHECK_NEAR(r.combined[0], 0.0, 0);
    CHECK_NEAR(r.spec[0], 0.0, 0);
    /* D = 1 at r = 2: 1/3, lit. */
    la->distance = 1.0f;
    lc_shade_sample(&in, g_shade_lamps, 1, fake_light_fraction, &f, &r);
    CHECK(f.calls == 1);
    CHECK_NEAR(r.combined[0], (0.64 + 0.5 / 1.1) / 3.0, TOL);
}

static void test_specular_behind(void)
{
    /* Lamp below a flat face: L = (0.6, 0, −0.8), V = +Z, H = (0.6, 0, 0.2)/√0.4,
     * (N·H)² = 0.1; har 2: spec = 0.1, CookTorr = 0.1/1.1. No diffuse (N·L < 0). */
    lc_shade_input in = base_input(LC_COMPAT_279);
    g_mat.specular_hardness = 2;
    base_lamp(0, LC_COMPAT_279, 1.0f);
    const lc_vec3 below[1] = {{3, 0, -4}};
    prepare(1, below);
    lc_shade_result r;
    lc_shade_sample(&in, g_shade_lamps, 1, NULL, NULL, &r);
    CHECK_NEAR(r.shad[0], 0.0, 0);
    CHECK_NEAR(r.spec[0], 0.5 * 0.1 / 1.1, TOL);
    CHECK_NEAR(r.combined[0], 0.5 * 0.1 / 1.1, TOL);
}

static void test_phongcorr(void)
{
    /* Smooth face, threshold t = 0.2, ray shadow, lamp at (3, 0, 4): N·L = 0.8,
     * phongcorr = 0.6/(0.8·0.8) = 0.9375, i = 0.75 → shad = 0.75·0.64.
     * Specular: 0.9375·0.5·CookTorr with n·h = 3/√10: 0.9^25/1.1. */
    lc_shade_input in = base_input(LC_COMPAT_279);
    in.smooth = true;
    in.smooth_threshold = 0.2f;
    lc_lamp *la = base_lamp(0, LC_COMPAT_279, 1.0f);
    la->shadow_method = LC_SHADOW_RAY;
    const lc_vec3 side[1] = {{3, 0, 4}};
    prepare(1, side);
    lc_shade_result r;
    lc_shade_sample(&in, g_shade_lamps, 1, NULL, NULL, &r);
    CHECK_NEAR(r.shad[0], 0.75 * 0.64, TOL);
    CHECK_NEAR(r.spec[0], 0.9375 * 0.5 * 0.0717897987691853 / 1.1, TOL);
    /* Any one condition missing: phongcorr = 1, shad = 0.8·0.64. */
    double plain = 0.8 * 0.64;
    in.smooth = false;
    lc_shade_sample(&in, g_shade_lamps, 1, NULL, NULL, &r);
    CHECK_NEAR(r.shad[0], plain, TOL);
    in.smooth = true;
    g_mat.use_ray_shadow_bias = false;
    lc_shade_sample(&in, g_shade_lamps, 1, NULL, NULL, &r);
    CHECK_NEAR(r.shad[0], plain, TOL);
    g_mat.use_ray_shadow_bias = true;
    la->shadow_method = LC_SHADOW_NONE;
    lc_shade_sample(&in, g_shade_lamps, 1, NULL, NULL, &r);
    CHECK_NEAR(r.shad[0], plain, TOL);
    la->shadow_method = LC_SHADOW_RAY;
    in.use_raytrace = false;
    lc_shade_sample(&in, g_shade_lamps, 1, NULL, NULL, &r);
    CHECK_NEAR(r.shad[0], plain, TOL);
    in.use_raytrace = true;
    /* N·L below the threshold: phongcorr 0 kills diffuse and specular. */
    in.smooth_threshold = 0.85f;
    lc_shade_sample(&in, g_shade_lamps, 1, NULL, NULL, &r);
    CHECK_NEAR(r.combined[0], 0.0, 0);
}

static void test_shaders_in_loop(void)
{
    /* Oren-Nayar with roughness 0 and Minnaert with darkness 1 equal Lambert. */
    lc_shade_input in = base_input(LC_COMPAT_279);
    base_lamp(0, LC_COMPAT_279, 1.0f);
    const lc_vec3 side[1] = {{3, 0, 4}};
    prepare(1, side);
    lc_shade_result lambert, other;
    lc_shade_sample(&in, g_shade_lamps, 1, NULL, NULL, &lambert);
    CHECK_NEAR(lambert.shad[0], 0.8 * 0.64, TOL);
    g_mat.diffuse_shader = LC_DIFFUSE_OREN_NAYAR;
    g_mat.roughness = 0.0f;
    lc_shade_sample(&in, g_shade_lamps, 1, NULL, NULL, &other);
    CHECK_NEAR(other.shad[0], lambert.shad[0], TOL);
    CHECK_NEAR(other.combined[1], lambert.combined[1], TOL);
    g_mat.diffuse_shader = LC_DIFFUSE_MINNAERT;
    g_mat.darkness = 1.0f;
    lc_shade_sample(&in, g_shade_lamps, 1, NULL, NULL, &other);
    CHECK_NEAR(other.shad[2], 0.8 * 0.64, TOL);
    /* Phong through the loop: 0.5·0.9^25 at this configuration. */
    g_mat.diffuse_shader = LC_DIFFUSE_LAMBERT;
    g_mat.specular_shader = LC_SPECULAR_PHONG;
    lc_shade_sample(&in, g_shade_lamps, 1, NULL, NULL, &other);
    CHECK_NEAR(other.spec[0], 0.5 * 0.0717897987691853, TOL);
    /* WardIso, lamp overhead: N = L = V, rms 0.1 → 0.5·7.957747. */
    g_mat.specular_shader = LC_SPECULAR_WARDISO;
    prepare(1, ABOVE);
    lc_shade_sample(&in, g_shade_lamps, 1, NULL, NULL, &other);
    CHECK_NEAR(other.spec[0], 0.5 * 7.957747154594767, 1e-5);
}

int main(void)
{
    test_lambert_above();
    test_ambient_and_shadeless();
    test_negative();
    test_no_diffuse_no_specular();
    test_layers();
    test_only_shadow();
    test_only_shadow_without_shadow_method();
    test_emit_and_negative();
    test_shadow_and_colour();
    test_skips();
    test_specular_behind();
    test_phongcorr();
    test_shaders_in_loop();
    return lc_check_finish();
}
