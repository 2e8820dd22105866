/* SPDX-License-Identifier: MIT */
/* End-to-end renders with a closed form per pixel: an orthographic camera looking straight
 * down at a plane under one or more point lamps, no anti-aliasing (one sample at each pixel
 * centre). The expected values are computed here in double from the formulas of
 * bi-lamp-model.md §1–§3, independently of the renderer. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "lucerna/render.h"
#include "lucerna/scene.h"
#include "shade/shaders.h"

enum { W = 32, H = 24 };
static const double ORTHO = 8.0; /* BU across the width */

static const char base_scene[] =
    "format: lucerna/1\n"
    "render: {resolution_x: 32, resolution_y: 24, resolution_percentage: 100,\n"
    "         use_antialiasing: false, color_management: NONE}\n"
    "world: {horizon_color: [0, 0, 0]}\n"
    "camera: {type: ORTHO, ortho_scale: 8, location: [0, 0, 10], rotation_euler: [0, 0, 0]}\n"
    "materials:\n"
    "  - {name: m, diffuse_color: [1, 0.5, 0.25], diffuse_intensity: 0.8, specular_intensity: 0,\n"
    "     specular_color: [1, 0.8, 0.6], specular_hardness: 20}\n"
    "objects:\n"
    "  - {name: Plane, type: MESH, material: m, mesh: {primitive: PLANE, radius: 10}}\n"
    "  - {name: Lamp, type: LAMP, location: [0.5, -0.3, 2],\n"
    "     lamp: {energy: 1.3, color: [1, 0.9, 0.8], distance: 3}}\n"
    "  - {name: Lamp2, type: LAMP, location: [-1.5, 1, 1.5], layers: [5],\n"
    "     lamp: {energy: 0.7, color: [0.5, 1, 1], distance: 4}}\n";

typedef struct lamp_model {
    double pos[3], color[3], energy, dist;
    int falloff;             /* lc_falloff */
    double lin, quad;        /* LINEAR_QUADRATIC_WEIGHTED */
    double c0, c1, c2;       /* INVERSE_COEFFICIENTS */
    int sphere, negative, diffuse, specular;
} lamp_model;

typedef struct material_model {
    double col[3], ref, spec, speccol[3];
    int har, phong;
} material_model;

static double falloff(const lamp_model *l, double r)
{
    double D = l->dist, v = 1;
    switch (l->falloff) {
    case LC_FALLOFF_CONSTANT: v = 1; break;
    case LC_FALLOFF_INVERSE_LINEAR: v = D / (D + r); break;
    case LC_FALLOFF_INVERSE_SQUARE: v = D / (D + r * r); break;
    case LC_FALLOFF_CUSTOM_CURVE: v = 1 - r / D; break; /* the default curve, r < D here */
    case LC_FALLOFF_LINEAR_QUADRATIC_WEIGHTED:
        if (l->lin > 0) v = D / (D + l->lin * r);
        if (l->quad > 0) v *= D * D / (D * D + l->quad * r * r);
        break;
    case LC_FALLOFF_INVERSE_COEFFICIENTS: v = 1 / (l->c0 + l->c1 * r + l->c2 * r * r); break;
    }
    if (l->sphere) v = r < D ? v * (D - r) / D : 0;
    return v <= 0.001 ? 0 : v;
}

/* The world point under pixel (x, y) of the ortho camera: z = 0. */
static void pixel_point(int x, int y, double p[3])
{
    p[0] = (x + 0.5 - W / 2.0) * ORTHO / W;
    p[1] = (H / 2.0 - (y + 0.5)) * ORTHO / W;
    p[2] = 0;
}

static void expected(const lamp_model *lamps, int n, const material_model *m, int x, int y, double out[3])
{
    double p[3], diff[3] = {0, 0, 0}, spec[3] = {0, 0, 0};
    pixel_point(x, y, p);
    for (int k = 0; k < n; k++) {
        const lamp_model *l = &lamps[k];
        double d[3] = {l->pos[0] - p[0], l->pos[1] - p[1], l->pos[2] - p[2]};
        double r = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        double vis = falloff(l, r);
        if (vis == 0) continue;
        double e = l->negative ? -l->energy : l->energy;
        double nl = d[2] / r; /* N = +Z */
        if (l->diffuse && nl > 0)
            for (int c = 0; c < 3; c++) diff[c] += nl * vis * m->ref * e * l->color[c] * m->col[c];
        if (l->specular && m->spec != 0) {
            /* H = normalize(L + V), V = +Z in ortho */
            double hx = d[0] / r, hy = d[1] / r, hz = d[2] / r + 1;
            double nh = hz / sqrt(hx * hx + hy * hy + hz * hz);
            double sf = lc_shade_spec((float)nh, m->har);
            if (!m->phong) sf /= 1.1; /* CookTorr: / (0.1 + n·v), n·v = 1 */
            for (int c = 0; c < 3; c++) spec[c] += m->spec * vis * sf * e * l->color[c] * m->speccol[c];
        }
    }
    for (int c = 0; c < 3; c++)
        out[c] = (diff[c] > 0 ? diff[c] : 0) + (spec[c] > 0 ? spec[c] : 0);
}

/* Renders base_scene with the overrides and compares every pixel. Returns the largest error. */
static double run(const char *label, const char *const *sets, int nsets, const lamp_model *lamps,
                  int nl, const material_model *m)
{
    lc_scene *scene = NULL;
    lc_diag diag;
    lc_diag_init(&diag);
    char buf[2048];
    if (lc_scene_load_string(base_scene, "closed.yaml", sets, nsets, &scene, &diag) != LC_OK) {
        fprintf(stderr, "%s: %s\n", label, lc_diag_format(&diag, buf, sizeof buf));
        CHECK(0);
        return 1e9;
    }
    lc_image *img = NULL;
    lc_render_options opt;
    lc_render_options_init(&opt);
    opt.threads = 2;
    if (lc_render(scene, &opt, &img, NULL, &diag) != LC_OK) {
        fprintf(stderr, "%s: %s\n", label, lc_diag_format(&diag, buf, sizeof buf));
        CHECK(0);
        lc_scene_destroy(scene);
        return 1e9;
    }
    const float *px = lc_render_image_pixels(img);
    double worst = 0, peak = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            double e[3];
            expected(lamps, nl, m, x, y, e);
            for (int c = 0; c < 3; c++) {
                double got = px[4 * (y * W + x) + c];
                double err = fabs(got - e[c]) / (fabs(e[c]) > 1 ? fabs(e[c]) : 1);
                if (err > worst) worst = err;
                if (e[c] > peak) peak = e[c];
            }
            CHECK_NEAR(px[4 * (y * W + x) + 3], 1.0, 0);
        }
    if (worst > 2e-6)
        fprintf(stderr, "%s: worst error %g\n", label, worst);
    CHECK(worst <= 2e-6);
    lc_render_image_destroy(img);
    lc_scene_destroy(scene);
    return peak;
}

static lamp_model lamp1(int falloff)
{
    lamp_model l = {{0.5, -0.3, 2}, {1, 0.9, 0.8}, 1.3, 3, falloff, 0, 1, 1, 0, 0, 0, 0, 1, 1};
    return l;
}

static const material_model mat = {{1, 0.5, 0.25}, 0.8, 0, {1, 0.8, 0.6}, 20, 0};

static void test_falloffs(void)
{
    static const char *names[] = {"CONSTANT", "INVERSE_LINEAR", "INVERSE_SQUARE", "CUSTOM_CURVE",
                                  "LINEAR_QUADRATIC_WEIGHTED"};
    for (int t = 0; t < 5; t++) {
        char set[128];
        snprintf(set, sizeof set, "objects.Lamp.lamp.falloff_type=%s", names[t]);
        const char *sets[] = {set};
        lamp_model l = lamp1(t);
        double peak = run(names[t], sets, 1, &l, 1, &mat);
        CHECK(peak > 0.1); /* the scene is really lit */
        /* with the Sphere */
        const char *sets2[] = {set, "objects.Lamp.lamp.use_sphere=true"};
        l.sphere = 1;
        run(names[t], sets2, 2, &l, 1, &mat);
    }
    /* Lin/Quad with both sliders and with both 0 */
    const char *s3[] = {"objects.Lamp.lamp.falloff_type=LINEAR_QUADRATIC_WEIGHTED",
                        "objects.Lamp.lamp.linear_attenuation=0.5",
                        "objects.Lamp.lamp.quadratic_attenuation=0.5"};
    lamp_model l = lamp1(LC_FALLOFF_LINEAR_QUADRATIC_WEIGHTED);
    l.lin = 0.5, l.quad = 0.5;
    run("linquad 0.5", s3, 3, &l, 1, &mat);
    const char *s4[] = {s3[0], "objects.Lamp.lamp.quadratic_attenuation=0"};
    l.lin = 0, l.quad = 0;
    run("linquad 0", s4, 2, &l, 1, &mat);
    /* Inverse Coefficients, 2.79 */
    const char *s5[] = {"compat=\"2.79\"", "objects.Lamp.lamp.falloff_type=INVERSE_COEFFICIENTS",
                        "objects.Lamp.lamp.constant_coefficient=0.5",
                        "objects.Lamp.lamp.linear_coefficient=0.2",
                        "objects.Lamp.lamp.quadratic_coefficient=0.1", "render.color_management=NONE"};
    l = lamp1(LC_FALLOFF_INVERSE_COEFFICIENTS);
    l.c0 = 0.5, l.c1 = 0.2, l.c2 = 0.1;
    run("invcoeff", s5, 6, &l, 1, &mat);
}

static void test_flags(void)
{
    lamp_model l = lamp1(LC_FALLOFF_INVERSE_LINEAR);
    material_model m = mat;
    m.spec = 0.7;
    const char *spec_on = "materials.m.specular_intensity=0.7";
    /* CookTorr highlight plus diffuse */
    const char *s1[] = {spec_on};
    run("cooktorr", s1, 1, &l, 1, &m);
    /* Phong */
    const char *s2[] = {spec_on, "materials.m.specular_shader=PHONG"};
    m.phong = 1;
    run("phong", s2, 2, &l, 1, &m);
    m.phong = 0;
    /* No Diffuse: specular only */
    const char *s3[] = {spec_on, "objects.Lamp.lamp.use_diffuse=false"};
    l.diffuse = 0;
    double peak = run("no diffuse", s3, 2, &l, 1, &m);
    CHECK(peak > 0.05);
    l.diffuse = 1;
    /* No Specular: diffuse only */
    const char *s4[] = {spec_on, "objects.Lamp.lamp.use_specular=false"};
    l.specular = 0;
    run("no specular", s4, 2, &l, 1, &m);
    l.specular = 1;
    /* Negative alone: clamped to black */
    const char *s5[] = {"objects.Lamp.lamp.use_negative=true"};
    l.negative = 1;
    double p5 = run("negative", s5, 1, &l, 1, &mat);
    CHECK(p5 == 0);
    /* Negative with a positive second lamp (on a visible layer) */
    const char *s6[] = {"objects.Lamp.lamp.use_negative=true", "render.layers=[0, 5]",
                        "objects.Lamp2.lamp.energy=2"};
    lamp_model two[2] = {l, {{-1.5, 1, 1.5}, {0.5, 1, 1}, 2.0, 4, LC_FALLOFF_INVERSE_LINEAR, 0, 1, 1, 0, 0, 0, 0, 1, 1}};
    double p6 = run("negative + positive", s6, 3, two, 2, &mat);
    CHECK(p6 > 0.1);
}

static void test_layers(void)
{
    lamp_model l = lamp1(LC_FALLOFF_INVERSE_LINEAR);
    /* Lamp2 is on layer 5, not visible: it is not converted at all. */
    run("hidden lamp", NULL, 0, &l, 1, &mat);
    /* This Layer Only: the plane on layer 1, the lamp on layer 0, both visible → unlit. */
    const char *s1[] = {"render.layers=[0, 1]", "objects.Plane.layers=[1]",
                        "objects.Lamp.lamp.use_own_layer=true"};
    double p = run("own layer", s1, 3, &l, 0, &mat);
    CHECK(p == 0);
    /* Without it the lamp lights the plane on another layer. */
    const char *s2[] = {"render.layers=[0, 1]", "objects.Plane.layers=[1]"};
    run("other layer", s2, 2, &l, 1, &mat);
    /* With it, sharing a layer lights again. */
    const char *s3[] = {"render.layers=[0, 1]", "objects.Plane.layers=[0, 1]",
                        "objects.Lamp.lamp.use_own_layer=true"};
    run("shared layer", s3, 3, &l, 1, &mat);
}

int main(void)
{
    test_falloffs();
    test_flags();
    test_layers();
    return lc_check_finish();
}
