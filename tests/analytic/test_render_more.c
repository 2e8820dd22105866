/* SPDX-License-Identifier: MIT */
/* End-to-end renders with values worked out by hand (scene-format.md §1–§3, §8;
 * bi-lamp-model.md §1–§3, §8): a lamp at the centre of a diffuse sphere, shadeless cubes at
 * pixels predicted from the viewplane formulas, constant images through every filter, box
 * filter coverage counted from the jitter table, thread/region determinism, and file round
 * trips against BI's quantisation. Nothing here calls the renderer's own camera, filter or
 * quantiser code to make an expectation. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "render_check.h"
#include "io/image.h"
#include "lucerna/render.h"
#include "lucerna/scene.h"

static lc_scene *load_text(const char *label, const char *text, const char *const *sets, int n)
{
    return lc_check_load(label, "more.yaml", text, sets, n);
}

/* Renders with `threads` threads, optionally a region; NULL on failure (counted). */
static lc_image *render(const char *label, const lc_scene *scene, int threads, const int *region)
{
    return lc_check_render(label, scene, threads, region, NULL);
}

/* ---- 1. a lamp at the centre of a diffuse sphere, seen from the centre ---- */

static const char sphere_scene[] =
    "format: lucerna/1\n"
    "render: {resolution_x: 40, resolution_y: 30, use_antialiasing: false, color_management: NONE}\n"
    "world: {horizon_color: [1, 0, 1], ambient_color: [0, 0, 0]}\n"
    "camera: {type: PERSP, lens: 20, location: [0, 0, 0], rotation_euler: [0.7, 0.2, 0.4]}\n"
    "materials:\n"
    "  - {name: m, diffuse_color: [0.9, 0.6, 0.3], diffuse_intensity: 0.7, specular_intensity: 0,\n"
    "     ambient: 1, emit: 0}\n"
    "objects:\n"
    "  - {name: Ball, type: MESH, material: m, use_smooth: false,\n"
    "     mesh: {primitive: ICO_SPHERE, subdivisions: 5, size: 2}}\n"
    "  - {name: Lamp, type: LAMP, location: [0, 0, 0],\n"
    "     lamp: {energy: 1.3, color: [1, 0.9, 0.8], distance: 2, falloff_type: CONSTANT}}\n";

static void sphere_case(const char *label, const char *const *sets, int n, double factor, double tol)
{
    lc_scene *scene = load_text(label, sphere_scene, sets, n);
    if (!scene)
        return;
    lc_image *img = render(label, scene, 2, NULL);
    if (img) {
        const double ref = 0.7, e = 1.3, lcol[3] = {1, 0.9, 0.8}, mcol[3] = {0.9, 0.6, 0.3};
        int w = lc_render_image_width(img), h = lc_render_image_height(img);
        CHECK(w == 40 && h == 30);
        const float *px = lc_render_image_pixels(img);
        double worst = 0;
        for (int i = 0; i < w * h; i++)
            for (int c = 0; c < 3; c++) {
                double want = ref * e * lcol[c] * mcol[c] * factor;
                double err = fabs(px[4 * i + c] - want) / want;
                if (err > worst)
                    worst = err;
            }
        if (worst > tol)
            fprintf(stderr, "%s: worst relative error %g > %g\n", label, worst, tol);
        CHECK(worst <= tol);
        lc_render_image_destroy(img);
    }
    lc_scene_destroy(scene);
}

static void test_sphere(void)
{
    /* N·L ≥ cos(2.8°) ≈ 0.9988 on this sphere (a 16-cut icosahedron face step spans ≈ 4.7°
     * seen from the centre; the farthest point of a face is a corner, ≈ step/√3 away). */
    const char *flat[] = {"objects.Ball.use_smooth=false"};
    const char *smooth[] = {"objects.Ball.use_smooth=true"};
    sphere_case("sphere flat constant", flat, 1, 1.0, 0.003);
    sphere_case("sphere smooth constant", smooth, 1, 1.0, 0.003);
    const char *flat_osa[] = {"objects.Ball.use_smooth=false", "render.use_antialiasing=true"};
    const char *smooth_osa[] = {"objects.Ball.use_smooth=true", "render.use_antialiasing=true",
                                "render.pixel_filter_type=MITCHELL"};
    sphere_case("sphere flat constant OSA", flat_osa, 2, 1.0, 0.003);
    sphere_case("sphere smooth constant OSA", smooth_osa, 3, 1.0, 0.003);
    /* INVERSE_SQUARE, D = 2, r = R = 2 (within 0.12 %): D/(D + R²) = 1/3. */
    const char *flat_sq[] = {"objects.Ball.use_smooth=false", "objects.Lamp.lamp.falloff_type=INVERSE_SQUARE"};
    const char *smooth_sq[] = {"objects.Ball.use_smooth=true", "objects.Lamp.lamp.falloff_type=INVERSE_SQUARE"};
    sphere_case("sphere flat inverse square", flat_sq, 2, 2.0 / (2.0 + 4.0), 0.005);
    sphere_case("sphere smooth inverse square", smooth_sq, 2, 2.0 / (2.0 + 4.0), 0.005);
    /* The 2.79 defaults in the same scene (its 50 % resolution percentage aside). */
    const char *s279[] = {"compat=\"2.79\"", "render.color_management=NONE",
                          "render.resolution_percentage=100"};
    sphere_case("sphere 2.79 constant", s279, 3, 1.0, 0.003);
}

/* ---- 2. camera: shadeless cubes land on the pixel the viewplane formulas predict ---- */

enum { CW = 64, CH = 48, NCUBES = 5 };

typedef struct cam_case {
    const char *label;
    int ortho;
    int vertical;       /* sensor_fit VERTICAL, else AUTO (landscape: horizontal) */
    int compat279;
    double shift_x, shift_y;
    int rotated;        /* the camera at (1, −2, 0.5) looking down +Y instead of at the origin down −Z */
} cam_case;

static void camera_case(const cam_case *cc)
{
    static const int target[NCUBES][2] = {{10, 7}, {50, 40}, {32, 24}, {3, 44}, {60, 2}};
    static const double depth[NCUBES] = {10, 6, 14, 9, 11};
    const double lens = 35, sensor_w = 32, sensor_h = 18, ortho_scale = 8;
    /* bi-lamp-model.md §8: viewfac = the fitted dimension in pixels (ycor = 1); the sensor
     * is sensor_y only for an explicit VERTICAL fit; shift in pixels = shift × max(w, h)
     * (2.49) or × viewfac (2.79). Perspective: xs = w/2 − shift_px + (X/−Z)·lens·viewfac/S;
     * ortho: xs = w/2 − shift_px + X·viewfac/ortho_scale; the same for ys with Y and h;
     * ys = 0 at the bottom, so the image row is floor(h − ys). */
    double viewfac = cc->vertical ? CH : CW;
    double sensor = cc->vertical ? sensor_h : sensor_w;
    double unit = cc->compat279 ? viewfac : (CW > CH ? CW : CH);
    double sx = cc->shift_x * unit, sy = cc->shift_y * unit;

    char text[8192];
    int len = snprintf(text, sizeof text,
        "format: lucerna/1\n"
        "compat: \"%s\"\n"
        "render: {resolution_x: %d, resolution_y: %d, resolution_percentage: 100,\n"
        "         use_antialiasing: false, color_management: NONE}\n"
        "world: {horizon_color: [0, 0, 0]}\n"
        "camera: {type: %s, lens: %g, sensor_width: %g, sensor_height: %g, sensor_fit: %s,\n"
        "         ortho_scale: %g, shift_x: %.9g, shift_y: %.9g, %s}\n"
        "materials:\n",
        cc->compat279 ? "2.79" : "2.49", CW, CH, cc->ortho ? "ORTHO" : "PERSP", lens, sensor_w,
        sensor_h, cc->vertical ? "VERTICAL" : "AUTO", ortho_scale, cc->shift_x, cc->shift_y,
        cc->rotated ? "location: [1, -2, 0.5], rotation_euler: [1.57079633, 0, 0]"
                    : "location: [0, 0, 0], rotation_euler: [0, 0, 0]");
    for (int k = 0; k < NCUBES; k++)
        len += snprintf(text + len, sizeof text - (size_t)len,
                        "  - {name: c%d, use_shadeless: true, diffuse_color: [%g, 1, 0.5]}\n", k,
                        0.125 * (k + 1));
    len += snprintf(text + len, sizeof text - (size_t)len, "objects:\n");
    for (int k = 0; k < NCUBES; k++) {
        double xs = target[k][0] + 0.5, ys = CH - target[k][1] - 0.5, z = depth[k];
        double X, Y, half; /* the cube's half size: 0.3 px on the image */
        if (cc->ortho) {
            X = (xs - CW / 2.0 + sx) * ortho_scale / viewfac;
            Y = (ys - CH / 2.0 + sy) * ortho_scale / viewfac;
            half = 0.3 * ortho_scale / viewfac;
        } else {
            double f = lens * viewfac / sensor;
            X = (xs - CW / 2.0 + sx) * z / f;
            Y = (ys - CH / 2.0 + sy) * z / f;
            half = 0.3 * z / f;
        }
        /* Camera space (X, Y, −z); rotated: Rx(π/2) takes camera x, y, −z to world X, Z, +Y. */
        double loc[3] = {X, Y, -z}, scale[3] = {half, half, half * 0.01};
        if (cc->rotated) {
            loc[0] = 1 + X, loc[1] = -2 + z, loc[2] = 0.5 + Y;
            scale[1] = half * 0.01, scale[2] = half;
        }
        len += snprintf(text + len, sizeof text - (size_t)len,
                        "  - {name: Cube%d, type: MESH, material: c%d, location: [%.9g, %.9g, %.9g],\n"
                        "     scale: [%.9g, %.9g, %.9g], mesh: {primitive: CUBE, radius: 1}}\n",
                        k, k, loc[0], loc[1], loc[2], scale[0], scale[1], scale[2]);
    }
    lc_scene *scene = load_text(cc->label, text, NULL, 0);
    if (!scene)
        return;
    lc_image *img = render(cc->label, scene, 2, NULL);
    if (img) {
        const float *px = lc_render_image_pixels(img);
        int hits[NCUBES] = {0}, stray = 0;
        for (int y = 0; y < CH; y++)
            for (int x = 0; x < CW; x++) {
                const float *p = px + 4 * (y * CW + x);
                if (p[0] == 0 && p[1] == 0 && p[2] == 0)
                    continue;
                int k = (int)lround(p[0] / 0.125) - 1;
                if (k >= 0 && k < NCUBES && p[0] == (float)(0.125 * (k + 1)) && p[1] == 1.0f &&
                    p[2] == 0.5f && x == target[k][0] && y == target[k][1]) {
                    hits[k]++;
                } else {
                    stray++;
                    fprintf(stderr, "%s: pixel (%d, %d) = (%g, %g, %g) expected black\n", cc->label,
                            x, y, p[0], p[1], p[2]);
                }
            }
        for (int k = 0; k < NCUBES; k++) {
            if (hits[k] != 1)
                fprintf(stderr, "%s: cube %d not at pixel (%d, %d)\n", cc->label, k, target[k][0],
                        target[k][1]);
            CHECK(hits[k] == 1);
        }
        CHECK(stray == 0);
        lc_render_image_destroy(img);
    }
    lc_scene_destroy(scene);
}

static void test_camera(void)
{
    static const cam_case cases[] = {
        {"persp 2.49", 0, 0, 0, 0, 0, 0},
        {"persp 2.49 shift", 0, 0, 0, 0.05, -0.1, 0},
        {"persp 2.49 vertical shift", 0, 1, 0, 0.05, -0.1, 0},
        {"persp 2.79", 0, 0, 1, 0, 0, 0},
        {"persp 2.79 shift", 0, 0, 1, 0.05, -0.1, 0},
        {"persp 2.79 vertical", 0, 1, 1, 0, 0, 0},
        {"persp 2.79 vertical shift", 0, 1, 1, 0.05, -0.1, 0},
        {"ortho 2.49", 1, 0, 0, 0, 0, 0},
        {"ortho 2.49 shift", 1, 0, 0, -0.07, 0.06, 0},
        {"ortho 2.49 vertical shift", 1, 1, 0, -0.07, 0.06, 0},
        {"ortho 2.79 shift", 1, 0, 1, -0.07, 0.06, 0},
        {"ortho 2.79 vertical", 1, 1, 1, 0, 0, 0},
        {"ortho 2.79 vertical shift", 1, 1, 1, -0.07, 0.06, 0},
        {"persp 2.49 shift rotated", 0, 0, 0, 0.05, -0.1, 1},
        {"persp 2.79 vertical shift rotated", 0, 1, 1, 0.05, -0.1, 1},
        {"ortho 2.49 vertical shift rotated", 1, 1, 0, -0.07, 0.06, 1},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++)
        camera_case(&cases[i]);
}

/* ---- 3. filters ---- */

static const char *const filter_names[] = {"BOX", "TENT", "QUADRATIC", "CUBIC", "CATMULLROM",
                                           "GAUSSIAN", "MITCHELL"};
static const int osa_counts[] = {5, 8, 11, 16};

static const char plane_scene[] =
    "format: lucerna/1\n"
    "render: {resolution_x: 16, resolution_y: 12, use_antialiasing: true, color_management: NONE}\n"
    "world: {horizon_color: [0, 0, 0]}\n"
    "camera: {type: ORTHO, ortho_scale: 5, location: [0.3, -0.2, 10], rotation_euler: [0, 0, 0.3]}\n"
    "materials:\n"
    "  - {name: m, use_shadeless: true, diffuse_color: [0.7, 0.35, 0.2]}\n"
    "objects:\n"
    "  - {name: Plane, type: MESH, material: m, mesh: {primitive: PLANE, radius: 100}}\n";

static void test_filters_constant(void)
{
    static const char *sizes[] = {"0.5", "1.0", "1.5"};
    for (int f = 0; f < 7; f++)
        for (int o = 0; o < 4; o++)
            for (int s = 0; s < 3; s++) {
                char a[64], b[64], c[64], label[128];
                snprintf(a, sizeof a, "render.pixel_filter_type=%s", filter_names[f]);
                snprintf(b, sizeof b, "render.antialiasing_samples=%d", osa_counts[o]);
                snprintf(c, sizeof c, "render.filter_size=%s", sizes[s]);
                snprintf(label, sizeof label, "constant %s osa %d size %s", filter_names[f],
                         osa_counts[o], sizes[s]);
                const char *sets[] = {a, b, c};
                lc_scene *scene = load_text(label, plane_scene, sets, 3);
                if (!scene)
                    continue;
                lc_image *img = render(label, scene, 1, NULL);
                if (img) {
                    const float *px = lc_render_image_pixels(img);
                    const double col[4] = {0.7, 0.35, 0.2, 1.0};
                    double worst = 0;
                    for (int i = 0; i < 16 * 12; i++)
                        for (int ch = 0; ch < 4; ch++)
                            worst = fmax(worst, fabs(px[4 * i + ch] - col[ch]));
                    if (worst > 1e-5)
                        fprintf(stderr, "%s: worst error %g\n", label, worst);
                    CHECK(worst <= 1e-5);
                    lc_render_image_destroy(img);
                }
                lc_scene_destroy(scene);
            }
}

/* BI's jitter tables (bi-lamp-model.md §8), x right and y UP, relative to the pixel centre. */
static const float jit5[5][2] = {{-0.433188f, -0.482707f}, {-0.056167f, -0.292896f},
    {0.334296f, -0.103912f}, {-0.248470f, 0.089112f}, {0.163152f, 0.323312f}};
static const float jit8[8][2] = {{0.476616f, -0.481442f}, {-0.155739f, -0.352803f},
    {0.219323f, -0.238488f}, {-0.393299f, -0.110962f}, {-0.024709f, 0.013899f},
    {0.336000f, 0.147440f}, {-0.272843f, 0.269931f}, {0.095888f, 0.388695f}};
static const float jit11[11][2] = {{0.391225f, 0.486445f}, {-0.124128f, -0.282976f},
    {0.172913f, -0.287075f}, {0.484024f, -0.184141f}, {-0.298251f, -0.032528f},
    {0.034629f, -0.002500f}, {0.290978f, 0.060423f}, {-0.450151f, 0.249550f},
    {-0.172223f, 0.264992f}, {0.126426f, 0.348674f}, {-0.334906f, -0.492169f}};
static const float jit16[16][2] = {{-0.437843f, 0.462782f}, {-0.195315f, -0.447720f},
    {0.041677f, -0.363688f}, {0.248374f, -0.191501f}, {0.498686f, -0.280190f},
    {-0.263480f, -0.191346f}, {-0.024553f, -0.130442f}, {0.187462f, 0.036617f},
    {0.440127f, -0.033480f}, {-0.298627f, 0.055712f}, {-0.048045f, 0.150034f},
    {0.254061f, 0.279258f}, {-0.475878f, 0.220384f}, {-0.236653f, 0.313059f},
    {0.016613f, 0.382175f}, {0.305132f, -0.474453f}};

static const char square_scene[] =
    "format: lucerna/1\n"
    "render: {resolution_x: 16, resolution_y: 16, use_antialiasing: true, pixel_filter_type: BOX,\n"
    "         color_management: NONE}\n"
    "world: {horizon_color: [0, 0, 0]}\n"
    "camera: {type: ORTHO, ortho_scale: 16, location: [0, 0, 10], rotation_euler: [0, 0, 0]}\n"
    "materials:\n"
    "  - {name: white, use_shadeless: true, diffuse_color: [1, 1, 1]}\n"
    "objects:\n"
    "  - {name: Square, type: MESH, material: white, mesh: {primitive: PLANE, radius: 3.5}}\n";

static void test_box_coverage(void)
{
    /* 1 BU per pixel: image x = X + 8, image y = 8 − Y; the square covers [4.5, 11.5]² of the
     * image. A sample of pixel (px, py) is at image (px + 0.5 + jx, py + 0.5 − jy) (jy up).
     * Left edge pixel (4, 7): covered iff jx > 0; right (11, 7): jx < 0; top (7, 4): jy < 0;
     * bottom (7, 11): jy > 0; top-left corner (4, 4): jx > 0 and jy < 0. The counts below
     * were read off the tables by hand: {left, right, top, bottom, corner}. */
    static const int counts[4][5] = {{2, 3, 3, 2, 1}, {4, 4, 4, 4, 2}, {6, 5, 6, 5, 3},
                                     {8, 8, 8, 8, 5}};
    static const int pix[5][2] = {{4, 7}, {11, 7}, {7, 4}, {7, 11}, {4, 4}};
    const float (*tables[4])[2] = {jit5, jit8, jit11, jit16};
    for (int o = 0; o < 4; o++) {
        int n = osa_counts[o], c[5] = {0};
        for (int s = 0; s < n; s++) {
            float jx = tables[o][s][0], jy = tables[o][s][1];
            c[0] += jx > 0, c[1] += jx < 0, c[2] += jy < 0, c[3] += jy > 0, c[4] += jx > 0 && jy < 0;
        }
        for (int k = 0; k < 5; k++)
            CHECK(c[k] == counts[o][k]); /* the hand count agrees with the table */

        char a[64], label[64];
        snprintf(a, sizeof a, "render.antialiasing_samples=%d", n);
        snprintf(label, sizeof label, "box coverage osa %d", n);
        const char *sets[] = {a};
        lc_scene *scene = load_text(label, square_scene, sets, 1);
        if (!scene)
            continue;
        lc_image *img = render(label, scene, 2, NULL);
        if (img) {
            const float *px = lc_render_image_pixels(img);
            for (int k = 0; k < 5; k++) {
                const float *p = px + 4 * (pix[k][1] * 16 + pix[k][0]);
                double want = (double)counts[o][k] / n;
                for (int ch = 0; ch < 3; ch++)
                    CHECK_NEAR(p[ch], want, 1e-6);
                CHECK_NEAR(p[3], 1.0, 1e-6);
            }
            /* inside: white; outside (and the pixel just off each edge): black */
            CHECK_NEAR(px[4 * (7 * 16 + 7)], 1.0, 1e-6);
            CHECK_NEAR(px[4 * (5 * 16 + 5)], 1.0, 1e-6);
            CHECK_NEAR(px[4 * (7 * 16 + 3)], 0.0, 0);
            CHECK_NEAR(px[4 * (7 * 16 + 12)], 0.0, 0);
            CHECK_NEAR(px[4 * (3 * 16 + 7)], 0.0, 0);
            CHECK_NEAR(px[4 * (12 * 16 + 7)], 0.0, 0);
            lc_render_image_destroy(img);
        }
        lc_scene_destroy(scene);
    }
}

/* ---- 4. determinism: threads and regions ---- */

static lc_scene *load_example(const char *const *sets, int n)
{
    const char *root = getenv("LC_SOURCE_DIR");
    char path[4096];
    snprintf(path, sizeof path, "%s/examples/receding-spheres.yaml", root ? root : "..");
    lc_scene *scene = NULL;
    lc_diag diag;
    lc_diag_init(&diag);
    char buf[2048];
    if (lc_scene_load(path, sets, n, &scene, &diag) != LC_OK) {
        fprintf(stderr, "%s: %s\n", path, lc_diag_format(&diag, buf, sizeof buf));
        CHECK(0);
        return NULL;
    }
    return scene;
}

static void test_determinism(void)
{
    for (int osa = 0; osa < 2; osa++) {
        /* 160 × 90: three tile columns and two rows of 64-pixel tiles. */
        const char *sets[] = {"render.resolution_percentage=25",
                              osa ? "render.use_antialiasing=true" : "render.use_antialiasing=false"};
        lc_scene *scene = load_example(sets, 2);
        if (!scene)
            return;
        int w, h;
        lc_scene_output_size(scene, &w, &h);
        CHECK(w == 160 && h == 90);
        lc_image *one = render("threads 1", scene, 1, NULL);
        lc_image *two = render("threads 2", scene, 2, NULL);
        lc_image *three = render("threads 3", scene, 3, NULL);
        if (one && two && three) {
            size_t bytes = (size_t)w * (size_t)h * 4 * sizeof(float);
            CHECK(memcmp(lc_render_image_pixels(one), lc_render_image_pixels(two), bytes) == 0);
            CHECK(memcmp(lc_render_image_pixels(one), lc_render_image_pixels(three), bytes) == 0);
            /* the scene is not trivially uniform: the lit spheres and the floor differ */
            const float *f = lc_render_image_pixels(one);
            float lo = f[0], hi = f[0];
            for (int i = 0; i < w * h; i++) {
                lo = fminf(lo, f[4 * i]);
                hi = fmaxf(hi, f[4 * i]);
            }
            CHECK(hi - lo > 0.2f);

            static const int regions[][4] = {
                {0, 0, 160, 90},   {0, 0, 50, 30},    {100, 60, 160, 90}, {33, 17, 97, 81},
                {159, 0, 160, 90}, {0, 89, 160, 90},  {63, 63, 65, 65},   {70, 5, 71, 6},
                {120, 0, 160, 12},
            };
            for (size_t r = 0; r < sizeof regions / sizeof regions[0]; r++) {
                const int *rg = regions[r];
                char label[96];
                snprintf(label, sizeof label, "region %d %d %d %d osa %d", rg[0], rg[1], rg[2], rg[3], osa);
                lc_image *crop = render(label, scene, 2, rg);
                if (!crop)
                    continue;
                int cw = rg[2] - rg[0], chh = rg[3] - rg[1];
                CHECK(lc_render_image_width(crop) == cw && lc_render_image_height(crop) == chh);
                int same = 1;
                const float *c = lc_render_image_pixels(crop);
                for (int y = 0; y < chh && same; y++)
                    same = memcmp(c + 4 * (size_t)y * cw,
                                  f + 4 * ((size_t)(y + rg[1]) * w + rg[0]),
                                  (size_t)cw * 4 * sizeof(float)) == 0;
                if (!same)
                    fprintf(stderr, "%s: not the crop of the full frame\n", label);
                CHECK(same);
                lc_render_image_destroy(crop);
            }
        }
        lc_render_image_destroy(one);
        lc_render_image_destroy(two);
        lc_render_image_destroy(three);
        lc_scene_destroy(scene);
    }
}

/* ---- 5. round trips through files ---- */

/* FTOCHAR and its 16-bit twin (bi-lamp-model.md §3) as BI evaluates them, in float:
 * v ≤ 0 → 0; v > 1 − 0.5/max → max; else (unsigned)(max·v + 0.5f). */
static unsigned ftoint(float v, int depth)
{
    float max = depth == 16 ? 65535.0f : 255.0f;
    if (v <= 0.0f)
        return 0;
    if (v > 1.0f - 0.5f / max)
        return (unsigned)max;
    return (unsigned)(max * v + 0.5f);
}

/* The stored value of v: the sRGB OETF first (12.92·v up to 0.0031308, else
 * 1.055·v^(1/2.4) − 0.055, here in double) with colour management, then the quantiser.
 * The OETF's last float bit may differ from the library's pow; *exact is 0 when one ulp
 * either way changes the stored value. */
static unsigned quantise(float v, int srgb, int depth, int *exact)
{
    *exact = 1;
    if (!srgb)
        return ftoint(v, depth);
    double d = v <= 0.0031308f ? 12.92 * v : 1.055 * pow(v, 1.0 / 2.4) - 0.055;
    float e = (float)d;
    unsigned q = ftoint(e, depth);
    *exact = ftoint(nextafterf(e, -INFINITY), depth) == q && ftoint(nextafterf(e, INFINITY), depth) == q;
    return q;
}

static void check_png(const char *label, const char *path, const lc_image *img, int srgb, int depth)
{
    lc_image *back = NULL;
    lc_diag diag;
    lc_diag_init(&diag);
    CHECK(lc_image_read(path, &back, &diag) == LC_OK);
    if (!back)
        return;
    int w = lc_render_image_width(img), h = lc_render_image_height(img);
    CHECK(back->width == w && back->height == h);
    if (back->width != w || back->height != h) {
        lc_image_destroy(back);
        return;
    }
    double max = depth == 16 ? 65535.0 : 255.0;
    const float *src = lc_render_image_pixels(img);
    int bad = 0, loose = 0, low = 0, high = 0;
    for (int i = 0; i < w * h; i++)
        for (int c = 0; c < 3; c++) {
            int exact;
            unsigned want = quantise(src[4 * i + c], srgb, depth, &exact);
            unsigned got = (unsigned)lround(back->rgba[4 * i + c] * max);
            low += want == 0;
            high += want == (unsigned)max;
            if (exact ? got != want : (got + 1 < want || got > want + 1)) {
                if (bad++ < 5)
                    fprintf(stderr, "%s: pixel %d channel %d: value %.9g stored %u, expected %u\n",
                            label, i, c, (double)src[4 * i + c], got, want);
            }
            loose += !exact;
        }
    CHECK(bad == 0);
    CHECK(loose < 3 * w * h / 20); /* most values are unambiguous */
    CHECK(low + high < 3 * w * h); /* not all clamped */
    lc_image_destroy(back);
}

static void test_round_trips(void)
{
    char dir[] = "/tmp/lc_more_XXXXXX";
    if (!mkdtemp(dir)) {
        CHECK(0);
        return;
    }
    for (int cm = 0; cm < 2; cm++) {
        /* 80 × 45, Mitchell (negative lobes at edges) and a bright lamp (values above 1). */
        const char *sets[] = {"render.resolution_percentage=12", "render.use_antialiasing=true",
                              "render.pixel_filter_type=MITCHELL", "objects.Lamp.lamp.energy=4",
                              cm ? "compat=\"2.79\"" : "compat=\"2.49\"",
                              cm ? "render.color_management=SRGB" : "render.color_management=NONE"};
        lc_scene *scene = load_example(sets, 6);
        if (!scene)
            continue;
        lc_image *img = render("round trip", scene, 2, NULL);
        if (!img) {
            lc_scene_destroy(scene);
            continue;
        }
        int w = lc_render_image_width(img), h = lc_render_image_height(img);
        CHECK(w == 76 && h == 43);
        const float *src = lc_render_image_pixels(img);
        int above = 0;
        for (int i = 0; i < w * h; i++)
            above += src[4 * i] > 1.0f;
        CHECK(above > 0);

        char path[4200];
        lc_diag diag;
        lc_diag_init(&diag);
        lc_image *back = NULL;

        snprintf(path, sizeof path, "%s/out.exr", dir);
        CHECK(lc_render_write(scene, img, path, 8, 0, 0, &diag) == LC_OK);
        if (lc_image_read(path, &back, &diag) == LC_OK) {
            CHECK(back->width == w && back->height == h);
            if (back->width == w && back->height == h)
                CHECK(memcmp(back->rgba, src, (size_t)w * h * 4 * sizeof(float)) == 0);
            lc_image_destroy(back);
        } else {
            CHECK(0);
        }
        remove(path);

        snprintf(path, sizeof path, "%s/out.pfm", dir);
        CHECK(lc_render_write(scene, img, path, 8, 0, 0, &diag) == LC_OK);
        back = NULL;
        if (lc_image_read(path, &back, &diag) == LC_OK) {
            CHECK(back->width == w && back->height == h);
            if (back->width == w && back->height == h) {
                int same = 1;
                for (int i = 0; i < w * h && same; i++)
                    same = memcmp(back->rgba + 4 * i, src + 4 * i, 3 * sizeof(float)) == 0 &&
                           back->rgba[4 * i + 3] == 1.0f;
                CHECK(same);
            }
            lc_image_destroy(back);
        } else {
            CHECK(0);
        }
        remove(path);

        for (int depth = 8; depth <= 16; depth += 8) {
            snprintf(path, sizeof path, "%s/out%d.png", dir, depth);
            CHECK(lc_render_write(scene, img, path, depth, 0, 0, &diag) == LC_OK);
            check_png(cm ? "png 2.79" : "png 2.49", path, img, cm, depth);
            remove(path);
        }
        lc_render_image_destroy(img);
        lc_scene_destroy(scene);
    }
    CHECK(rmdir(dir) == 0);
}

int main(void)
{
    test_sphere();
    test_camera();
    test_filters_constant();
    test_box_coverage();
    test_determinism();
    test_round_trips();
    return lc_check_finish();
}
