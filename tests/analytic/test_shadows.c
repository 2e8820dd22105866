/* SPDX-License-Identifier: MIT */
/* Ray-traced shadows end to end, against geometry worked out here (bi-lamp-model.md §2 Only
 * Shadow and shadow colour, §4 ray_shadow_qmc; scene-format.md). Most cases look straight down
 * with an orthographic camera at a floor (z = 0) and an opaque square at height SQ_H under
 * point lamps; whether a segment floor point → lamp sample crosses the square is decided
 * here, in double, and the pixel is compared with the closed-form Lambert value. Pixels whose
 * decisive point lies within EDGE of an outline are skipped. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "render_check.h"
#include "lucerna/render.h"
#include "lucerna/scene.h"

enum { W = 64, H = 48 };
static const double PX = 8.0 / W; /* BU per pixel: ortho_scale 8 across the width */
static const double SQ_C[2] = {0.3, 0.2}, SQ_A = 0.9, SQ_H = 1.2;
static const double EDGE = 1e-4;

static const char base_scene[] =
    "format: lucerna/1\n"
    "render: {resolution_x: 64, resolution_y: 48, resolution_percentage: 100,\n"
    "         use_antialiasing: false, color_management: NONE, layers: [0, 1]}\n"
    "world: {horizon_color: [0, 0, 0], ambient_color: [0, 0, 0]}\n"
    "camera: {type: ORTHO, ortho_scale: 8, location: [0, 0, 10], rotation_euler: [0, 0, 0]}\n"
    "materials:\n"
    "  - {name: mf, diffuse_color: [1, 0.5, 0.25], diffuse_intensity: 0.8,\n"
    "     specular_intensity: 0, ambient: 0.5}\n"
    "  - {name: ms, diffuse_color: [0.3, 0.9, 0.6], diffuse_intensity: 0.7,\n"
    "     specular_intensity: 0, ambient: 0.5}\n"
    "objects:\n"
    "  - {name: Floor, type: MESH, material: mf, mesh: {primitive: PLANE, radius: 10}}\n"
    "  - {name: Square, type: MESH, material: ms, location: [0.3, 0.2, 1.2],\n"
    "     mesh: {primitive: PLANE, radius: 0.9}}\n"
    "  - {name: Lamp, type: LAMP, location: [0.9, -0.6, 4],\n"
    "     lamp: {energy: 1.3, color: [1, 0.9, 0.8], distance: 6, shadow_method: RAY_SHADOW,\n"
    "            shadow_ray_samples: 1, shadow_soft_size: 1.0}}\n"
    "  - {name: Lamp2, type: LAMP, location: [-1.0, 0.8, 3.5], layers: [5],\n"
    "     lamp: {energy: 0.9, color: [0.6, 1, 0.7], distance: 5, shadow_method: RAY_SHADOW,\n"
    "            shadow_ray_samples: 1, use_only_shadow: true, shadow_color: [0.2, 0.5, 0]}}\n";

static const double FLOOR_COL[3] = {1, 0.5, 0.25}, FLOOR_REF = 0.8;
static const double SQ_COL[3] = {0.3, 0.9, 0.6}, SQ_REF = 0.7;

/* ---- scene and render helpers ---- */

static lc_scene *load(const char *label, const char *text, const char *const *sets, int n)
{
    return lc_check_load(label, "shadows.yaml", text, sets, n);
}

/* Loads and renders; NULL on failure (counted). stats may be NULL, region NULL = whole frame.
 * The stats' lamp names point into the scene: pass `keep` to own it (else it is freed). */
static lc_image *render_keep(const char *label, const char *text, const char *const *sets, int n,
                             lc_render_stats *stats, const int *region, lc_scene **keep)
{
    lc_scene *scene = load(label, text, sets, n);
    if (!scene)
        return NULL;
    lc_image *img = lc_check_render(label, scene, 2, region, stats);
    if (keep)
        *keep = scene;
    else
        lc_scene_destroy(scene);
    return img;
}

static lc_image *render(const char *label, const char *text, const char *const *sets, int n,
                        lc_render_stats *stats, const int *region)
{
    return render_keep(label, text, sets, n, stats, region, NULL);
}

/* ---- geometry ---- */

/* Where (x, y) lies against the square's outline: 1 inside, 0 outside, −1 within EDGE of it.
 * max(|dx| − a, |dy| − a) never exceeds the true distance to the outline, so ±EDGE is safe. */
static int in_square(double x, double y)
{
    double d = fmax(fabs(x - SQ_C[0]) - SQ_A, fabs(y - SQ_C[1]) - SQ_A);
    if (fabs(d) < EDGE)
        return -1;
    return d < 0;
}

/* Does the segment from the floor point p (z = 0) to e (e.z > SQ_H) cross the square?
 * It meets z = SQ_H at p + s·(e − p), s = SQ_H/e.z. 1 yes, 0 no, −1 within EDGE. */
static int blocked(const double p[2], const double e[3])
{
    double s = SQ_H / e[2];
    return in_square(p[0] + s * (e[0] - p[0]), p[1] + s * (e[1] - p[1]));
}

/* The ortho camera: the world (x, y) under image position (u, v) (v down, pixel centres at
 * +0.5); BI jitter is y up. */
static void world_xy(double u, double v, double out[2])
{
    out[0] = (u - W / 2.0) * PX;
    out[1] = (H / 2.0 - v) * PX;
}

/* ---- the closed-form model of the ortho scene ---- */

typedef struct lamp_model {
    int on;
    double pos[3], energy, col[3], dist; /* INVERSE_LINEAR; energy signed */
    int ray_shadow, only;
    double shdw[3];
} lamp_model;

typedef struct scene_model {
    lamp_model lamp[2];
    int use_shadows, use_raytrace;
    int square_casts;    /* the square occludes for these lamps */
    int floor_receives;  /* material use_shadows of the floor */
    int square_dark;     /* the lamps do not light the square (Layer lamp, other layer) */
    int no_square;       /* the scene has only the floor */
    double world_amb[3];
} scene_model;

static scene_model default_model(void)
{
    scene_model m;
    memset(&m, 0, sizeof m);
    lamp_model l0 = {1, {0.9, -0.6, 4}, 1.3, {1, 0.9, 0.8}, 6, 1, 0, {0, 0, 0}};
    lamp_model l1 = {0, {-1.0, 0.8, 3.5}, 0.9, {0.6, 1, 0.7}, 5, 1, 1, {0.2, 0.5, 0}};
    m.lamp[0] = l0;
    m.lamp[1] = l1;
    m.use_shadows = m.use_raytrace = 1;
    m.square_casts = m.floor_receives = 1;
    return m;
}

typedef struct pixel_expect {
    double rgb[3];
    double unshadowed[3]; /* the same with every light fraction 1 (no ambient) */
    int surface;          /* 0 floor, 1 square */
    int shadowed;         /* some lamp's light fraction is 0 here */
    int dark;             /* nothing lights it: the value is the ambient alone, exactly */
    int clamped;          /* the ≥ 0 clamp cut a channel */
} pixel_expect;

/* shade_one_light for every lamp at the point under image position (u, v), hard shadows.
 * Returns 0, or −1 when the surface or a shadow is within EDGE of an outline. */
static int expect_at(const scene_model *m, double u, double v, pixel_expect *out)
{
    double p[2];
    world_xy(u, v, p);
    int surf = m->no_square ? 0 : in_square(p[0], p[1]);
    if (surf < 0)
        return -1;
    memset(out, 0, sizeof *out);
    out->surface = surf;
    out->dark = 1;
    const double *matcol = surf ? SQ_COL : FLOOR_COL;
    double ref = surf ? SQ_REF : FLOOR_REF, z = surf ? SQ_H : 0;
    int receives = m->use_shadows && (surf || m->floor_receives);
    double shad[3] = {0, 0, 0}, spec[3] = {0, 0, 0}, unsh[3] = {0, 0, 0};
    for (int k = 0; k < 2; k++) {
        const lamp_model *l = &m->lamp[k];
        if (!l->on || (surf && m->square_dark))
            continue;
        if (l->only && !receives)
            continue;
        double d[3] = {l->pos[0] - p[0], l->pos[1] - p[1], l->pos[2] - z};
        double r = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        double vis = l->dist / (l->dist + r);
        if (vis <= 0.001)
            continue;
        double i = d[2] / r; /* Lambert, N = +Z */
        if (i > 0)
            i *= vis * ref;
        int ray = l->ray_shadow && m->use_raytrace;
        double lf = 1;
        if (receives && ray && !surf && m->square_casts) {
            int b = blocked(p, l->pos);
            if (b < 0)
                return -1;
            lf = b ? 0 : 1;
        }
        if (lf == 0)
            out->shadowed = 1;
        if (l->only && receives && ray) {
            if (i > 0)
                for (int c = 0; c < 3; c++) {
                    /* S·matcol from the diffuse, S·speccol (white) from the specular: 2.49
                     * subtracts it even at specular intensity 0, so a negative lamp adds. */
                    double s = i * l->energy * (1 - lf) * (1 - l->shdw[c]);
                    shad[c] -= s * matcol[c];
                    spec[c] -= s;
                    if (s != 0)
                        out->dark = 0;
                }
            continue;
        }
        double il = i * lf;
        int tinted = l->shdw[0] != 0 || l->shdw[1] != 0 || l->shdw[2] != 0;
        for (int c = 0; c < 3; c++) {
            double lacol = l->energy * l->col[c];
            if (il > 0)
                shad[c] += il * lacol * matcol[c], out->dark = 0;
            if (i > il && tinted)
                shad[c] += l->shdw[c] * (i - il) * lacol * matcol[c], out->dark = 0;
            if (i > 0)
                unsh[c] += i * lacol * matcol[c];
        }
    }
    for (int c = 0; c < 3; c++) {
        double amb = (double)(0.5f * (float)m->world_amb[c]);
        if (shad[c] < 0)
            shad[c] = 0, out->clamped = 1;
        out->rgb[c] = shad[c] + amb + (spec[c] > 0 ? spec[c] : 0);
        out->unshadowed[c] = unsh[c];
    }
    return 0;
}

typedef struct compare_counts {
    int compared, skipped, shadowed, lit_floor, square, clamped;
    double worst;
} compare_counts;

/* Compares a no-OSA render with the model at every pixel centre: within 2e-6 (relative above
 * 1), exactly the ambient where nothing lights the point. */
static compare_counts compare_image(const char *label, const float *px, const scene_model *m)
{
    compare_counts cc;
    memset(&cc, 0, sizeof cc);
    int reported = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            pixel_expect e;
            if (expect_at(m, x + 0.5, y + 0.5, &e) < 0) {
                cc.skipped++;
                continue;
            }
            cc.compared++;
            cc.shadowed += e.shadowed && !e.surface;
            cc.lit_floor += !e.shadowed && !e.surface;
            cc.square += e.surface;
            cc.clamped += e.clamped;
            for (int c = 0; c < 3; c++) {
                double got = px[4 * (y * W + x) + c];
                double err;
                if (e.dark)
                    err = got == (float)e.rgb[c] ? 0 : 1; /* exactly 0.5f · ambient */
                else
                    err = fabs(got - e.rgb[c]) / (fabs(e.rgb[c]) > 1 ? fabs(e.rgb[c]) : 1);
                if (err > cc.worst)
                    cc.worst = err;
                if (err > 2e-6 && reported++ < 5)
                    fprintf(stderr, "%s: pixel (%d, %d) channel %d: expected %.9g, got %.9g%s\n",
                            label, x, y, c, e.rgb[c], got, e.dark ? " (exact)" : "");
            }
        }
    CHECK(cc.worst <= 2e-6);
    return cc;
}

static compare_counts run_hard(const char *label, const char *const *sets, int n,
                               const scene_model *m, lc_render_stats *stats)
{
    compare_counts cc;
    memset(&cc, 0, sizeof cc);
    lc_image *img = render(label, base_scene, sets, n, stats, NULL);
    if (!img)
        return cc;
    CHECK(lc_render_image_width(img) == W && lc_render_image_height(img) == H);
    cc = compare_image(label, lc_render_image_pixels(img), m);
    lc_render_image_destroy(img);
    return cc;
}

/* ---- 1. hard shadow of a square, exact per pixel ---- */

static void test_hard(void)
{
    scene_model m = default_model();
    compare_counts cc = run_hard("hard", NULL, 0, &m, NULL);
    /* The shadow and lit floor and the square are all really there. */
    CHECK(cc.shadowed > 150);
    CHECK(cc.lit_floor > 1500);
    CHECK(cc.square > 150);
    CHECK(cc.skipped < 10);

    /* With a world ambient: shadowed pixels are exactly 0.5 × ambient, lit ones add it. */
    const char *s1[] = {"world.ambient_color=[0.1, 0.2, 0.3]"};
    m.world_amb[0] = 0.1, m.world_amb[1] = 0.2, m.world_amb[2] = 0.3;
    cc = run_hard("hard ambient", s1, 1, &m, NULL);
    CHECK(cc.shadowed > 150);

    /* Without the shadow the model's unshadowed values hold everywhere. */
    const char *s2[] = {"objects.Lamp.lamp.shadow_method=NOSHADOW"};
    m = default_model();
    m.lamp[0].ray_shadow = 0;
    cc = run_hard("no shadow", s2, 1, &m, NULL);
    CHECK(cc.shadowed == 0);
}

/* ---- 2. soft shadow against the numerically integrated visible fraction of the disc ---- */

enum { DISC_N = 200 };

/* The fraction of BI's disc (radius R, centred on the lamp, perpendicular to lamp → point)
 * visible from the floor point p, over a DISC_N² grid of cell centres inside the disc. */
static double disc_visible(const double p[2], const double lamp[3], double R)
{
    double v[3] = {p[0] - lamp[0], p[1] - lamp[1], -lamp[2]};
    double len = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (int c = 0; c < 3; c++)
        v[c] /= len;
    /* Any orthonormal pair across v: the disc is rotationally symmetric. */
    double f = sqrt(v[0] * v[0] + v[1] * v[1]);
    double ru[3] = {1, 0, 0};
    if (f > 1e-12)
        ru[0] = v[1] / f, ru[1] = -v[0] / f;
    double rv[3] = {v[1] * ru[2] - v[2] * ru[1], v[2] * ru[0] - v[0] * ru[2],
                    v[0] * ru[1] - v[1] * ru[0]};
    long total = 0, seen = 0;
    for (int a = 0; a < DISC_N; a++) {
        double du = -R + (a + 0.5) * 2 * R / DISC_N;
        for (int b = 0; b < DISC_N; b++) {
            double dv = -R + (b + 0.5) * 2 * R / DISC_N;
            if (du * du + dv * dv > R * R)
                continue;
            double e[3];
            for (int c = 0; c < 3; c++)
                e[c] = lamp[c] + du * ru[c] + dv * rv[c];
            double s = SQ_H / e[2];
            double qx = p[0] + s * (e[0] - p[0]), qy = p[1] + s * (e[1] - p[1]);
            total++;
            seen += !(fabs(qx - SQ_C[0]) < SQ_A && fabs(qy - SQ_C[1]) < SQ_A);
        }
    }
    return (double)seen / (double)total;
}

static void test_soft(void)
{
    const double lamp[3] = {0.9, -0.6, 4}, R = 0.5; /* soft size 1 = the disc diameter */
    scene_model m = default_model();
    static double frac[H][W];
    static int use[H][W];
    int penumbra = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            pixel_expect e;
            use[y][x] = 0;
            if (expect_at(&m, x + 0.5, y + 0.5, &e) < 0 || e.surface)
                continue;
            double p[2];
            world_xy(x + 0.5, y + 0.5, p);
            frac[y][x] = disc_visible(p, lamp, R);
            if (frac[y][x] > 0 && frac[y][x] < 1)
                use[y][x] = 1, penumbra++;
        }
    CHECK(penumbra > 150);

    static const char *methods[2] = {"CONSTANT_QMC", "ADAPTIVE_QMC"};
    uint64_t rays[2] = {0, 0};
    for (int k = 0; k < 2; k++) {
        char set[96];
        snprintf(set, sizeof set, "objects.Lamp.lamp.shadow_ray_sample_method=%s", methods[k]);
        /* The ray counts below are those of tracing every ray: culling off (with it, most of
         * these calls are answered without rays; test_shadow_cull checks the same image). */
        const char *sets[] = {"objects.Lamp.lamp.shadow_ray_samples=16", set, "render.shadow_culling=OFF"};
        lc_render_stats st;
        lc_render_stats_init(&st);
        lc_scene *scene = NULL;
        lc_image *img = render_keep(methods[k], base_scene, sets, 3, &st, NULL, &scene);
        if (!img) {
            lc_render_stats_free(&st);
            lc_scene_destroy(scene);
            continue;
        }
        const float *px = lc_render_image_pixels(img);
        double sum = 0;
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++) {
                if (!use[y][x])
                    continue;
                pixel_expect e;
                expect_at(&m, x + 0.5, y + 0.5, &e);
                double got = px[4 * (y * W + x)] / e.unshadowed[0];
                sum += fabs(got - frac[y][x]);
            }
        double mae = sum / penumbra;
        fprintf(stderr, "soft %s: %d penumbra pixels, mean |error| %.5f, %llu shadow rays, "
                        "%llu early exits\n", methods[k], penumbra, mae,
                (unsigned long long)st.shadow_rays, (unsigned long long)st.adaptive_early_exits);
        CHECK(mae <= (k == 0 ? 0.01 : 0.02));
        /* Every pixel is shaded once and reaches the shadow step. */
        CHECK(st.shading_points == (uint64_t)W * H);
        CHECK(st.lamp_count == 1);
        if (st.lamp_count == 1) {
            CHECK(st.lamp_names[0] && strcmp(st.lamp_names[0], "Lamp") == 0);
            CHECK(st.lamp_shadow_rays[0] == st.shadow_rays);
        }
        if (k == 0) {
            CHECK(st.shadow_rays == 256 * st.shading_points);
            CHECK(st.adaptive_early_exits == 0);
        } else {
            CHECK(st.adaptive_early_exits > (uint64_t)W * H / 2);
        }
        rays[k] = st.shadow_rays;
        lc_render_stats_free(&st);
        lc_render_image_destroy(img);
        lc_scene_destroy(scene);
    }
    CHECK(rays[1] > 0 && rays[1] < rays[0] / 2);
}

/* ---- 3. Only Shadow and the shadow colour ---- */

static void test_only_shadow(void)
{
    /* Lamp lights without a shadow; Lamp2 (Only Shadow, hard) only darkens its shadow. */
    scene_model m = default_model();
    m.lamp[0].ray_shadow = 0;
    m.lamp[1].on = 1;
    const char *s1[] = {"render.layers=[0, 1, 5]", "objects.Lamp.lamp.shadow_method=NOSHADOW"};
    compare_counts cc = run_hard("only shadow", s1, 2, &m, NULL);
    CHECK(cc.shadowed > 150);

    /* Unshadowed it adds nothing: where Lamp2 is not blocked, the value is Lamp's alone. */
    scene_model plain = m;
    plain.lamp[1].on = 0;
    lc_image *img = render("only shadow vs plain", base_scene, s1, 2, NULL, NULL);
    if (img) {
        const float *px = lc_render_image_pixels(img);
        int same = 0, bad = 0;
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++) {
                pixel_expect e, e0;
                if (expect_at(&m, x + 0.5, y + 0.5, &e) < 0 || e.shadowed)
                    continue;
                expect_at(&plain, x + 0.5, y + 0.5, &e0);
                for (int c = 0; c < 3; c++)
                    bad += fabs(px[4 * (y * W + x) + c] - e0.rgb[c]) > 2e-6;
                same++;
            }
        CHECK(same > 1500);
        CHECK(bad == 0);
        lc_render_image_destroy(img);
    }

    /* A strong only-shadow lamp drives the shadow below 0: clamped to the ambient. */
    const char *s2[] = {"render.layers=[0, 1, 5]", "objects.Lamp.lamp.shadow_method=NOSHADOW",
                        "objects.Lamp2.lamp.energy=4", "world.ambient_color=[0.1, 0.2, 0.3]"};
    m.lamp[1].energy = 4;
    m.world_amb[0] = 0.1, m.world_amb[1] = 0.2, m.world_amb[2] = 0.3;
    cc = run_hard("only shadow clamped", s2, 4, &m, NULL);
    CHECK(cc.clamped > 100);

    /* Negative: the signed energy makes the shadow brighter. */
    const char *s3[] = {"render.layers=[0, 1, 5]", "objects.Lamp.lamp.shadow_method=NOSHADOW",
                        "objects.Lamp2.lamp.use_negative=true"};
    m = default_model();
    m.lamp[0].ray_shadow = 0;
    m.lamp[1].on = 1;
    m.lamp[1].energy = -0.9;
    cc = run_hard("only shadow negative", s3, 3, &m, NULL);
    CHECK(cc.shadowed > 150);

    /* Both shadowed: the only-shadow lamp subtracts from Lamp's own shadowed light. */
    const char *s4[] = {"render.layers=[0, 1, 5]"};
    m = default_model();
    m.lamp[1].on = 1;
    run_hard("only shadow + shadowed lamp", s4, 1, &m, NULL);

    /* Raytracing off strips the shadow: the Only Shadow lamp lights like any lamp (§2 edge
     * case), and nothing is shadowed. */
    const char *s5[] = {"render.layers=[0, 1, 5]", "render.use_raytrace=false"};
    m = default_model();
    m.lamp[1].on = 1;
    m.use_raytrace = 0;
    lc_render_stats st;
    lc_render_stats_init(&st);
    cc = run_hard("only shadow, no raytrace", s5, 2, &m, &st);
    CHECK(cc.shadowed == 0);
    CHECK(st.shadow_rays == 0);
    lc_render_stats_free(&st);

    /* Shadow colour on a normal lamp: the shadow gets shadow_color · i_noshad · lacol · matcol. */
    const char *s6[] = {"objects.Lamp.lamp.shadow_color=[0.3, 0.6, 0.9]"};
    m = default_model();
    m.lamp[0].shdw[0] = 0.3, m.lamp[0].shdw[1] = 0.6, m.lamp[0].shdw[2] = 0.9;
    cc = run_hard("shadow colour", s6, 1, &m, NULL);
    CHECK(cc.shadowed > 150);
}

/* ---- 4. layers, cast/receive flags, render switches ---- */

static void test_restrictions(void)
{
    scene_model m = default_model();
    m.square_casts = 0;
    compare_counts cc;
    /* This Layer Only shadows: the square on layer 1 casts nothing for a layer-0 lamp. */
    const char *s1[] = {"objects.Square.layers=[1]", "objects.Lamp.lamp.use_shadow_layer=true"};
    cc = run_hard("shadow layer", s1, 2, &m, NULL);
    CHECK(cc.shadowed == 0 && cc.square > 150);
    /* Off: it does. */
    scene_model m1 = default_model();
    const char *s2[] = {"objects.Square.layers=[1]", "objects.Lamp.lamp.use_shadow_layer=false"};
    cc = run_hard("shadow layer off", s2, 2, &m1, NULL);
    CHECK(cc.shadowed > 150);
    /* The square on layers 0 and 1 shares the lamp's layer: it casts again. */
    const char *s3[] = {"objects.Square.layers=[0, 1]", "objects.Lamp.lamp.use_shadow_layer=true"};
    cc = run_hard("shadow layer shared", s3, 2, &m1, NULL);
    CHECK(cc.shadowed > 150);
    /* Layer lamp: neither lights nor shadows with the square on another layer. */
    scene_model m2 = m;
    m2.square_dark = 1;
    const char *s4[] = {"objects.Square.layers=[1]", "objects.Lamp.lamp.use_own_layer=true"};
    cc = run_hard("own layer", s4, 2, &m2, NULL);
    CHECK(cc.shadowed == 0 && cc.square > 150);
    /* Cast off on the square's material. */
    const char *s5[] = {"materials.ms.use_cast_shadows=false"};
    cc = run_hard("no cast", s5, 1, &m, NULL);
    CHECK(cc.shadowed == 0);
    /* Receive off on the floor's material. */
    scene_model m3 = default_model();
    m3.floor_receives = 0;
    const char *s6[] = {"materials.mf.use_shadows=false"};
    cc = run_hard("no receive", s6, 1, &m3, NULL);
    CHECK(cc.shadowed == 0);
    /* Scene switches: no shadow and no shadow ray at all. */
    static const char *const sw[2] = {"render.use_shadows=false", "render.use_raytrace=false"};
    for (int k = 0; k < 2; k++) {
        scene_model m4 = default_model();
        if (k == 0)
            m4.use_shadows = 0;
        else
            m4.use_raytrace = 0;
        const char *s7[] = {sw[k]};
        lc_render_stats st;
        lc_render_stats_init(&st);
        cc = run_hard(sw[k], s7, 1, &m4, &st);
        CHECK(cc.shadowed == 0 && cc.lit_floor > 1500);
        CHECK(st.shadow_rays == 0);
        CHECK(st.shading_points == (uint64_t)W * H);
        lc_render_stats_free(&st);
    }
}

/* ---- 5. no self-shadow acne: a smooth UV sphere, a grid of coplanar quads ---- */

enum { SW = 96, SH = 72 };

static const char sphere_scene[] =
    "format: lucerna/1\n"
    "render: {resolution_x: 96, resolution_y: 72, resolution_percentage: 100,\n"
    "         use_antialiasing: false, color_management: NONE}\n"
    "world: {horizon_color: [0, 0, 0], ambient_color: [0, 0, 0]}\n"
    "camera: {type: PERSP, lens: 60, location: [0.5, -6, 3], look_at: [0, 0, 1]}\n"
    "materials:\n"
    "  - {name: m, diffuse_color: [0.8, 0.8, 0.8], specular_intensity: 0}\n"
    "objects:\n"
    "  - {name: Floor, type: MESH, material: m, mesh: {primitive: PLANE, radius: 10}}\n"
    "  - {name: Ball, type: MESH, material: m, use_smooth: true, location: [0, 0, 1],\n"
    "     mesh: {primitive: UV_SPHERE}}\n"
    "  - {name: Lamp, type: LAMP, location: [3, -2, 4],\n"
    "     lamp: {energy: 1, distance: 10, shadow_method: RAY_SHADOW, shadow_ray_samples: 1}}\n";

static void v3_normalize(double v[3])
{
    double l = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (int c = 0; c < 3; c++)
        v[c] /= l;
}

static int cmp_float(const void *a, const void *b)
{
    float x = *(const float *)a, y = *(const float *)b;
    return (x > y) - (x < y);
}

/* Marks the pixels whose view ray meets the ideal unit sphere at (0, 0, 1) well inside its
 * outline (closest approach < 0.9) at a point where the sphere's normal has N·L > 0.3. */
static int sphere_lit_side(unsigned char lit[SH][SW])
{
    const double eye[3] = {0.5, -6, 3}, target[3] = {0, 0, 1}, lamp[3] = {3, -2, 4};
    /* look_at: −Z local toward the target, +Y local in the plane of it and world +Z. */
    double d[3] = {target[0] - eye[0], target[1] - eye[1], target[2] - eye[2]};
    v3_normalize(d);
    double up[3] = {-d[2] * d[0], -d[2] * d[1], 1 - d[2] * d[2]};
    v3_normalize(up);
    double zl[3] = {-d[0], -d[1], -d[2]};
    double xl[3] = {up[1] * zl[2] - up[2] * zl[1], up[2] * zl[0] - up[0] * zl[2],
                    up[0] * zl[1] - up[1] * zl[0]};
    double f = 60.0 * SW / 32.0; /* lens · viewfac / sensor_width, in pixels */
    int count = 0;
    for (int y = 0; y < SH; y++)
        for (int x = 0; x < SW; x++) {
            lit[y][x] = 0;
            double cx = (x + 0.5 - SW / 2.0) / f, cy = (SH / 2.0 - y - 0.5) / f, dir[3];
            for (int c = 0; c < 3; c++)
                dir[c] = cx * xl[c] + cy * up[c] + d[c];
            v3_normalize(dir);
            double oc[3] = {-eye[0], -eye[1], 1 - eye[2]};
            double tca = oc[0] * dir[0] + oc[1] * dir[1] + oc[2] * dir[2];
            double b2 = oc[0] * oc[0] + oc[1] * oc[1] + oc[2] * oc[2] - tca * tca;
            if (b2 >= 0.81)
                continue;
            double t = tca - sqrt(1 - b2), pt[3], l[3];
            for (int c = 0; c < 3; c++)
                pt[c] = eye[c] + t * dir[c], l[c] = lamp[c] - pt[c];
            v3_normalize(l);
            double nl = pt[0] * l[0] + pt[1] * l[1] + (pt[2] - 1) * l[2];
            if (nl > 0.3)
                lit[y][x] = 1, count++;
        }
    return count;
}

static void test_sphere_acne(void)
{
    static unsigned char lit[SH][SW];
    int n = sphere_lit_side(lit);
    CHECK(n > 800);
    lc_image *img = render("sphere", sphere_scene, NULL, 0, NULL, NULL);
    if (img) {
        CHECK(lc_render_image_width(img) == SW && lc_render_image_height(img) == SH);
        const float *px = lc_render_image_pixels(img);
        int dark = 0, tested = 0;
        for (int y = 1; y < SH - 1; y++)
            for (int x = 1; x < SW - 1; x++) {
                if (!lit[y][x])
                    continue;
                float nb[8];
                int k = 0;
                for (int j = -1; j <= 1; j++)
                    for (int i = -1; i <= 1; i++)
                        if ((i || j) && lit[y + j][x + i])
                            nb[k++] = px[4 * ((y + j) * SW + x + i)];
                if (k < 3)
                    continue;
                qsort(nb, (size_t)k, sizeof nb[0], cmp_float);
                float med = k % 2 ? nb[k / 2] : 0.5f * (nb[k / 2 - 1] + nb[k / 2]);
                float v = px[4 * (y * SW + x)];
                tested++;
                if (!(v > 0 && v >= 0.5f * med)) {
                    if (dark++ < 5)
                        fprintf(stderr, "sphere: pixel (%d, %d) = %g, neighbours' median %g\n", x,
                                y, (double)v, (double)med);
                }
            }
        CHECK(tested > 700);
        CHECK(dark == 0);
        lc_render_image_destroy(img);
    }
    /* Without the terminator correction the shadow changes nothing on the lit side: the same
     * bits as a render without the shadow (a ray leaving a convex mesh hits nothing). */
    const char *s1[] = {"materials.m.use_ray_shadow_bias=false"};
    const char *s2[] = {"materials.m.use_ray_shadow_bias=false",
                        "objects.Lamp.lamp.shadow_method=NOSHADOW"};
    lc_image *a = render("sphere no bias", sphere_scene, s1, 1, NULL, NULL);
    lc_image *b = render("sphere no shadow", sphere_scene, s2, 2, NULL, NULL);
    if (a && b) {
        const float *pa = lc_render_image_pixels(a), *pb = lc_render_image_pixels(b);
        int differ = 0;
        for (int y = 0; y < SH; y++)
            for (int x = 0; x < SW; x++)
                if (lit[y][x] && memcmp(pa + 4 * (y * SW + x), pb + 4 * (y * SW + x), 12) != 0) {
                    if (differ++ < 5)
                        fprintf(stderr, "sphere no bias: pixel (%d, %d) = %g, unshadowed %g\n",
                                x, y, (double)pa[4 * (y * SW + x)], (double)pb[4 * (y * SW + x)]);
                }
        CHECK(differ == 0);
    }
    lc_render_image_destroy(a);
    lc_render_image_destroy(b);
}

/* A 20 × 20 GRID of coplanar quads (0.5 BU), shifted by half a pixel so that its edges and
 * diagonals run through pixel centres, under a hard-shadow lamp and no occluder. */
static void grid_scene(char *buf, size_t size, const double lamp[3])
{
    snprintf(buf, size,
             "format: lucerna/1\n"
             "render: {resolution_x: 64, resolution_y: 48, resolution_percentage: 100,\n"
             "         use_antialiasing: false, color_management: NONE}\n"
             "world: {horizon_color: [0, 0, 0], ambient_color: [0, 0, 0]}\n"
             "camera: {type: ORTHO, ortho_scale: 8, location: [0, 0, 10], rotation_euler: [0, 0, 0]}\n"
             "materials:\n"
             "  - {name: mf, diffuse_color: [1, 0.5, 0.25], diffuse_intensity: 0.8,\n"
             "     specular_intensity: 0, ambient: 0.5}\n"
             "objects:\n"
             "  - {name: Floor, type: MESH, material: mf, location: [0.0625, 0.0625, 0],\n"
             "     mesh: {primitive: GRID, x_subdivisions: 21, y_subdivisions: 21, radius: 5}}\n"
             "  - {name: Lamp, type: LAMP, location: [%.9g, %.9g, %.9g],\n"
             "     lamp: {energy: 1.3, color: [1, 0.9, 0.8], distance: 6, shadow_method: RAY_SHADOW,\n"
             "            shadow_ray_samples: 1}}\n",
             lamp[0], lamp[1], lamp[2]);
}

static int images_identical(const lc_image *a, const lc_image *b, const char *label)
{
    int w = lc_render_image_width(a), h = lc_render_image_height(a), differ = 0;
    const float *pa = lc_render_image_pixels(a), *pb = lc_render_image_pixels(b);
    for (int i = 0; i < w * h; i++)
        if (memcmp(pa + 4 * i, pb + 4 * i, 16) != 0 && differ++ < 5)
            fprintf(stderr, "%s: pixel (%d, %d) = %.9g, without the shadow %.9g\n", label, i % w,
                    i / w, (double)pa[4 * i], (double)pb[4 * i]);
    return differ == 0;
}

static void test_grid_acne(void)
{
    static const double lamps[2][3] = {{0.9, -0.6, 4}, {2.3, 1.4, 0.15}}; /* high; grazing */
    static char text[4096];
    for (int k = 0; k < 2; k++) {
        grid_scene(text, sizeof text, lamps[k]);
        scene_model m = default_model();
        m.no_square = 1;
        m.square_casts = 0;
        memcpy(m.lamp[0].pos, lamps[k], sizeof m.lamp[0].pos);
        char label[64];
        snprintf(label, sizeof label, "grid, lamp %d", k);
        lc_render_stats st;
        lc_render_stats_init(&st);
        lc_image *img = render(label, text, NULL, 0, &st, NULL);
        if (img) {
            compare_counts cc = compare_image(label, lc_render_image_pixels(img), &m);
            CHECK(cc.compared == W * H && cc.lit_floor == W * H);
            CHECK(st.triangles == 800);
            CHECK(st.shadow_rays == (uint64_t)W * H);
        }
        lc_render_stats_free(&st);
        const char *noshadow[] = {"objects.Lamp.lamp.shadow_method=NOSHADOW"};
        lc_image *ref = render(label, text, noshadow, 1, NULL, NULL);
        if (img && ref)
            CHECK(images_identical(img, ref, label));
        lc_render_image_destroy(img);
        lc_render_image_destroy(ref);
        /* With OSA: bit for bit the OSA render without the shadow. */
        static const char *const osa[2] = {"render.antialiasing_samples=8",
                                           "render.antialiasing_samples=16"};
        for (int o = 0; o < 2; o++) {
            const char *s1[] = {"render.use_antialiasing=true", osa[o]};
            const char *s2[] = {"render.use_antialiasing=true", osa[o], noshadow[0]};
            snprintf(label, sizeof label, "grid, lamp %d, %s", k, osa[o]);
            lc_image *a = render(label, text, s1, 2, NULL, NULL);
            lc_image *b = render(label, text, s2, 3, NULL, NULL);
            if (a && b)
                CHECK(images_identical(a, b, label));
            lc_render_image_destroy(a);
            lc_render_image_destroy(b);
        }
    }
}

/* ---- 6. OSA anti-aliases a hard shadow edge through the jittered ray origins ---- */

/* BI's OSA 8 jitter (bi-lamp-model.md §8), x right, y up, from the pixel centre, and the
 * order in which ray_shadow_jittered_coords visits covered samples. */
static const double jit8[8][2] = {{0.476616, -0.481442}, {-0.155739, -0.352803},
    {0.219323, -0.238488}, {-0.393299, -0.110962}, {-0.024709, 0.013899},
    {0.336000, 0.147440}, {-0.272843, 0.269931}, {0.095888, 0.388695}};
static const int order8[8] = {0, 1, 5, 6, 2, 3, 4, 7};

/* The light fraction and ray count of pixel (x, y) with all 8 samples on the floor: origins
 * on the floor under the sub-samples, one ray each to the lamp; Adaptive QMC stops after
 * n > 8/3 rays when all so far agree. −1 if a sample is on or near the square or a shadow
 * edge, or the samples straddle the floor quad's diagonal y = x: its two triangles are
 * shaded apart, as BI's zbuffer gives the second half of a quad its own face index. */
static int osa_fraction(int x, int y, int adaptive, double *frac, int *rays)
{
    const double lamp[3] = {0.9, -0.6, 4};
    int b[8], above = 0;
    for (int k = 0; k < 8; k++) {
        int s = order8[k];
        double p[2];
        world_xy(x + 0.5 + jit8[s][0], y + 0.5 - jit8[s][1], p);
        if (in_square(p[0], p[1]) != 0 || fabs(p[1] - p[0]) < EDGE)
            return -1;
        above += p[1] > p[0];
        b[k] = blocked(p, lamp);
        if (b[k] < 0)
            return -1;
    }
    if (above != 0 && above != 8)
        return -1;
    int fac = 0, n = 0;
    while (n < 8) {
        fac += b[n++];
        if (adaptive && n > 8 / 3 && (fac == n || fac == 0))
            break;
    }
    *frac = 1.0 - (double)fac / n;
    *rays = n;
    return 0;
}

static void test_osa_edge(void)
{
    static const char *const methods[2] = {"CONSTANT_QMC", "ADAPTIVE_QMC"};
    /* Across the shadow's top edge (y = 1.8286, image row 9.371: three of pixel row 9's
     * samples lie above it, including the third visited), floor only. */
    static const int region[4] = {23, 8, 41, 11};
    for (int k = 0; k < 2; k++) {
        char set[96];
        snprintf(set, sizeof set, "objects.Lamp.lamp.shadow_ray_sample_method=%s", methods[k]);
        const char *s1[] = {"render.use_antialiasing=true", "render.antialiasing_samples=8",
                            "render.pixel_filter_type=BOX", set};
        const char *s2[] = {s1[0], s1[1], s1[2], set, "objects.Lamp.lamp.shadow_method=NOSHADOW"};
        lc_image *a = render(methods[k], base_scene, s1, 4, NULL, NULL);
        lc_image *b = render(methods[k], base_scene, s2, 5, NULL, NULL);
        if (a && b) {
            const float *pa = lc_render_image_pixels(a), *pb = lc_render_image_pixels(b);
            int tested = 0, partial = 0, bad = 0;
            for (int y = 0; y < H; y++)
                for (int x = 0; x < W; x++) {
                    double f;
                    int n;
                    if (osa_fraction(x, y, k, &f, &n) < 0)
                        continue;
                    tested++;
                    double got = pa[4 * (y * W + x)] / pb[4 * (y * W + x)];
                    if (f > 0 && f < 1) {
                        partial++;
                        if (!(got > 0 && got < 1))
                            bad++;
                    }
                    if (fabs(got - f) > 1e-5 && bad++ < 5)
                        fprintf(stderr, "OSA %s: pixel (%d, %d) light fraction %.7f, expected %g\n",
                                methods[k], x, y, got, f);
                }
            fprintf(stderr, "OSA %s: %d pixels, %d along the edge\n", methods[k], tested, partial);
            CHECK(tested > 2000);
            CHECK(partial > 40);
            CHECK(bad == 0);
        }
        lc_render_image_destroy(a);
        lc_render_image_destroy(b);

        /* The ray count over a region along the edge. */
        lc_render_stats st;
        lc_render_stats_init(&st);
        lc_image *r = render(methods[k], base_scene, s1, 4, &st, region);
        if (r) {
            uint64_t want = 0;
            int ok = 1;
            for (int y = region[1]; y < region[3]; y++)
                for (int x = region[0]; x < region[2]; x++) {
                    double f;
                    int n;
                    if (osa_fraction(x, y, k, &f, &n) < 0)
                        ok = 0;
                    want += (uint64_t)n;
                }
            uint64_t points = (uint64_t)(region[2] - region[0]) * (uint64_t)(region[3] - region[1]);
            fprintf(stderr, "OSA %s region: %llu shading points, %llu shadow rays (expected %llu)\n",
                    methods[k], (unsigned long long)st.shading_points,
                    (unsigned long long)st.shadow_rays, (unsigned long long)want);
            CHECK(ok);
            CHECK(st.shading_points == points);
            CHECK(st.shadow_rays == want);
            CHECK(st.shadow_rays > st.shading_points);
            /* Rows 8 and 10 stop after 3 rays (Adaptive), row 9 traces all 8. */
            CHECK(st.shadow_rays == (k ? 18u * (3 + 8 + 3) : 18u * 3 * 8));
        }
        lc_render_image_destroy(r);
        lc_render_stats_free(&st);
    }
}

int main(void)
{
    test_hard();
    test_soft();
    test_only_shadow();
    test_restrictions();
    test_sphere_acne();
    test_grid_acne();
    test_osa_edge();
    return lc_check_finish();
}
