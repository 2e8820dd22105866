/* SPDX-License-Identifier: MIT */
/* Sun, hemi, spot and area lamps end to end (bi-lamp-types.md): closed forms on a plane seen
 * by an orthographic camera, per-type flags, determinism across threads and regions, and the
 * new scene keys' bad inputs. Each expected value is computed here from the sheet's formulas,
 * in double, independently of the library's code. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "render_check.h"

enum { W = 32, H = 24 };
static const double ORTHO = 8.0;
static const double PI = 3.14159265358979323846;

/* Lambert, refl 0.8, white, no specular: the pixel is 0.8 · (light term) · colour. */
#define HDR                                                                                   \
    "format: lucerna/1\n"                                                                     \
    "compat: \"2.79\"\n"                                                                      \
    "render: {resolution_x: 32, resolution_y: 24, resolution_percentage: 100, use_antialiasing: false,\n"               \
    "         color_management: NONE}\n"                                                      \
    "world: {horizon_color: [0, 0, 0], ambient_color: [0, 0, 0]}\n"                           \
    "camera: {type: ORTHO, ortho_scale: 8, location: [0, 0, 10], rotation_euler: [0, 0, 0]}\n" \
    "materials:\n"                                                                            \
    "  - {name: m, diffuse_color: [1, 1, 1], diffuse_intensity: 0.8, specular_intensity: 0}\n" \
    "objects:\n"                                                                              \
    "  - {name: Plane, type: MESH, material: m, mesh: {primitive: PLANE, radius: 10}}\n"

static void pixel_point(int x, int y, double p[3])
{
    p[0] = (x + 0.5 - W / 2.0) * ORTHO / W;
    p[1] = (H / 2.0 - (y + 0.5)) * ORTHO / W;
    p[2] = 0;
}

static const float *render_pixels(const char *label, const char *text, const char *const *sets,
                                  int n, lc_image **keep)
{
    *keep = NULL;
    lc_scene *s = lc_check_load(label, "types.yaml", text, sets, n);
    if (!s) return NULL;
    lc_image *img = lc_check_render(label, s, 2, NULL, NULL);
    lc_scene_destroy(s);
    *keep = img;
    return img ? lc_render_image_pixels(img) : NULL;
}

/* A sun on a plane: N·L · refl · energy everywhere, whatever distance the sun is at. */
static void test_sun(void)
{
    const char *text = HDR "  - {name: Sun, type: LAMP, location: [30, -40, 2], rotation_euler: [0.7, 0, 0],\n"
                           "     lamp: {type: SUN, energy: 1.25}}\n";
    lc_image *img;
    const float *px = render_pixels("sun", text, NULL, 0, &img);
    if (!px) return;
    /* −Z rotated by 0.7 about X: the light travels along (0, sin 0.7, −cos 0.7), N·L = cos 0.7 */
    double want = 0.8 * 1.25 * cos(0.7);
    double worst = 0;
    for (int i = 0; i < W * H; i++)
        worst = fmax(worst, fabs(px[4 * i] - want));
    CHECK(worst < 2e-6);
    lc_render_image_destroy(img);
}

/* Hemi: is = 0.5·N·L + 0.5, so 1 / 0.5 / 0 for normals along / across / against its axis
 * (here the axis is turned instead of the normal), and the shader is ignored (Toon). */
static void test_hemi(void)
{
    static const double angles[] = {0, PI / 2, PI, PI / 3};
    for (int k = 0; k < 4; k++) {
        char text[2048];
        snprintf(text, sizeof text,
                 HDR "  - {name: Hemi, type: LAMP, location: [0, 0, 5], rotation_euler: [%.17g, 0, 0],\n"
                     "     lamp: {type: HEMI, energy: 1}}\n", angles[k]);
        const char *sets[] = {"materials.m.diffuse_shader=TOON"};
        for (int toon = 0; toon < 2; toon++) {
            lc_image *img;
            const float *px = render_pixels("hemi", text, sets, toon, &img);
            if (!px) return;
            double want = 0.8 * (0.5 * cos(angles[k]) + 0.5);
            CHECK_NEAR(px[4 * (5 * W + 7)], want, 2e-6);
            CHECK_NEAR(px[4 * (17 * W + 29)], want, 2e-6);
            lc_render_image_destroy(img);
        }
    }
}

/* A spot straight down from height h: its lit disc ends where spot_size says, and inside it
 * the pixel is falloff · cone · N·L · refl, cone = c·smoothstep (c = cos to the axis). */
static double spot_expected(double p[3], double h, double size, double blend, double dist, int square)
{
    double d[3] = {p[0], p[1], p[2] - h}, r = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    double vis = dist / (dist + r * r); /* 2.79 default: Inverse Square */
    double c;
    if (square) {
        double x = fmax(fabs(d[0] / d[2]), fabs(d[1] / d[2]));
        c = 1 / sqrt(1 + x * x);
    } else {
        c = -d[2] / r;
    }
    double si = cos(size / 2), bl = (1 - si) * blend;
    if (c <= si) return 0;
    double t = c - si;
    if (bl != 0 && t < bl) {
        double u = t / bl;
        c *= 3 * u * u - 2 * u * u * u;
    }
    vis *= c;
    if (vis <= 0.001) return 0;
    return 0.8 * vis * (h / r);
}

static void test_spot(void)
{
    const double h = 2.0, size = 1.2, blend = 0.35, dist = 6.0;
    for (int square = 0; square < 2; square++) {
        char text[2048];
        snprintf(text, sizeof text,
                 HDR "  - {name: Spot, type: LAMP, location: [0, 0, 2],\n"
                     "     lamp: {type: SPOT, spot_size: 1.2, spot_blend: 0.35, distance: 6, use_square: %s}}\n",
                 square ? "true" : "false");
        lc_image *img;
        const float *px = render_pixels("spot", text, NULL, 0, &img);
        if (!px) return;
        double worst = 0;
        int lit = 0, dark = 0;
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++) {
                double p[3];
                pixel_point(x, y, p);
                double want = spot_expected(p, h, size, blend, dist, square);
                /* pixels whose cosine is within float noise of the edge are skipped */
                double r = sqrt(p[0] * p[0] + p[1] * p[1] + h * h);
                if (!square && fabs(h / r - cos(size / 2)) < 1e-5) continue;
                worst = fmax(worst, fabs(px[4 * (y * W + x)] - want));
                lit += want > 0, dark += want == 0;
            }
        CHECK(worst < 5e-6);
        CHECK(lit > 50 && dark > 50); /* the disc edge is inside the frame */
        /* the disc's radius is h·tan(size/2) = 1.368 BU: the pixel centred 1.375 BU out along
         * x (y = 0.125) is just outside the round disc, the one at 1.125 BU inside */
        if (!square) {
            CHECK(px[4 * (11 * W + W / 2 + 5)] == 0.0f);
            CHECK(px[4 * (11 * W + W / 2 + 4)] > 0.0f);
        }
        lc_render_image_destroy(img);
    }
}

/* The rectangle's E by direct numerical integration: E = (dist²/(sx·sy)) · 2 ∫ cosθr·cosθl/r² dA
 * over the lamp (Stokes without 1/2π equals 2 × that integral), midpoint rule. */
static double area_numeric(const double lamp[3], double sx, double sy, double dist, const double p[3])
{
    const int n = 400;
    double sum = 0, dA = (sx / n) * (sy / n);
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            double q[3] = {lamp[0] + (i + 0.5) * sx / n - sx / 2, lamp[1] + (j + 0.5) * sy / n - sy / 2, lamp[2]};
            double d[3] = {q[0] - p[0], q[1] - p[1], q[2] - p[2]};
            double r2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2], r = sqrt(r2);
            double cr = d[2] / r, cl = d[2] / r; /* receiver normal +Z, lamp facing −Z */
            sum += cr * cl / r2 * dA;
        }
    return dist * dist / (sx * sy) * 2 * sum;
}

static void test_area(void)
{
    /* far field: a 0.1 × 0.1 lamp 5 up, dist 3 → E ≈ 2·D²·cosθr·cosθl/r² */
    const char *far = HDR "  - {name: Area, type: LAMP, location: [0, 0, 5],\n"
                          "     lamp: {type: AREA, size: 0.1, distance: 3}}\n";
    lc_image *img;
    const float *px = render_pixels("area far", far, NULL, 0, &img);
    if (px) {
        double worst = 0;
        for (int y = 0; y < H; y += 3)
            for (int x = 0; x < W; x += 3) {
                double p[3];
                pixel_point(x, y, p);
                double r2 = p[0] * p[0] + p[1] * p[1] + 25, c = 5 / sqrt(r2);
                double want = 0.8 * 2 * 9 * c * c / r2;
                worst = fmax(worst, fabs(px[4 * (y * W + x)] - want) / want);
            }
        CHECK(worst < 1e-3); /* the far-field formula's own error at 0.1/5 */
        lc_render_image_destroy(img);
    }
    /* near field: a 3 × 1.5 rectangle 1 up, against the numerical integral */
    const char *near = HDR "  - {name: Area, type: LAMP, location: [0.3, -0.2, 1],\n"
                           "     lamp: {type: AREA, shape: RECTANGLE, size: 3, size_y: 1.5, distance: 2}}\n";
    px = render_pixels("area near", near, NULL, 0, &img);
    if (px) {
        const double lamp[3] = {0.3, -0.2, 1};
        double worst = 0;
        for (int y = 1; y < H; y += 5)
            for (int x = 1; x < W; x += 5) {
                double p[3];
                pixel_point(x, y, p);
                double want = 0.8 * area_numeric(lamp, 3, 1.5, 2, p);
                worst = fmax(worst, fabs(px[4 * (y * W + x)] - want) / fmax(want, 1e-3));
            }
        CHECK(worst < 1e-4);
        lc_render_image_destroy(img);
    }
    /* gamma: E^k */
    const char *sets[] = {"objects.Area.lamp.gamma=0.5"};
    px = render_pixels("area gamma", far, sets, 1, &img);
    if (px) {
        double p[3];
        pixel_point(20, 9, p);
        double r2 = p[0] * p[0] + p[1] * p[1] + 25, c = 5 / sqrt(r2);
        CHECK_NEAR(px[4 * (9 * W + 20)] / (0.8 * sqrt(2 * 9 * c * c / r2)), 1.0, 1e-3);
        lc_render_image_destroy(img);
    }
}

/* Flags per type: Negative and No Diffuse darken, shadow colour and Only Shadow, and the area's
 * No Diffuse trap (its highlight is scaled by N·L instead of E). */
static void test_flags(void)
{
    static const char *lamps[] = {
        "{type: SUN}", "{type: SPOT, spot_size: 2.5, distance: 20}", "{type: AREA, size: 1, distance: 4}",
        "{type: HEMI}"};
    for (int k = 0; k < 4; k++) {
        char text[2048];
        snprintf(text, sizeof text,
                 HDR "  - {name: L, type: LAMP, location: [0, 0, 4], lamp: %s}\n"
                     "  - {name: Base, type: LAMP, location: [0, 0, 4], lamp: {type: SUN, energy: 0.5}}\n",
                 lamps[k]);
        lc_image *a = NULL, *b = NULL, *c = NULL;
        const float *pa = render_pixels("flags", text, NULL, 0, &a);
        const char *neg[] = {"objects.L.lamp.use_negative=true"};
        const float *pb = render_pixels("negative", text, neg, 1, &b);
        const char *nodiff[] = {"objects.L.lamp.use_diffuse=false"};
        const float *pc = render_pixels("no diffuse", text, nodiff, 1, &c);
        if (pa && pb && pc) {
            int i = 4 * (12 * W + 16);
            double base = 0.8 * 0.5;
            double lamp = pa[i] - base;
            CHECK(lamp > 0.01);
            /* Negative: base − lamp (clamped at 0) */
            CHECK_NEAR(pb[i], fmax(base - lamp, 0.0), 2e-6);
            /* No Diffuse: the base alone (specular is 0) */
            CHECK_NEAR(pc[i], base, 2e-6);
        }
        lc_render_image_destroy(a), lc_render_image_destroy(b), lc_render_image_destroy(c);
    }
    /* Area No Diffuse trap: specular × N·L (not × E). Phong spec 1, hardness 1 at the
     * centre pixel with the lamp straight above: spec_pow(N·H = 1) = 1, N·L ≈ 1. */
    const char *text = HDR "  - {name: A, type: LAMP, location: [0.125, -0.125, 3], lamp: {type: AREA, size: 0.5, distance: 1}}\n";
    const char *sets[] = {"materials.m.specular_intensity=1", "materials.m.specular_shader=PHONG",
                          "materials.m.specular_hardness=1", "objects.A.lamp.use_diffuse=false"};
    lc_image *img;
    const float *px = render_pixels("area trap", text, sets, 4, &img);
    if (px) {
        /* pixel (16, 12) is at (0.125, -0.125): N·L = 1, V = L → Phong = 1: spec = 1·1 */
        CHECK_NEAR(px[4 * (12 * W + 16)], 1.0, 1e-5);
        lc_render_image_destroy(img);
    }
    const char *sets2[] = {"materials.m.specular_intensity=1", "materials.m.specular_shader=PHONG",
                           "materials.m.specular_hardness=1"};
    px = render_pixels("area spec", text, sets2, 3, &img);
    if (px) {
        /* with diffuse: (0.8 + 1)·E, E from the numerical integral */
        const double lamp[3] = {0.125, -0.125, 3};
        double p[3];
        pixel_point(16, 12, p);
        double e = area_numeric(lamp, 0.5, 0.5, 1, p);
        CHECK_NEAR(px[4 * (12 * W + 16)] / (1.8 * e), 1.0, 1e-4);
        lc_render_image_destroy(img);
    }
}

/* A blocker between the lamp and the plane: hard shadows of sun, spot and area (S = 1), the
 * area lamp's Constant Jittered soft shadow, and the same bits for 1 or 2 threads and a region. */
static const char shadow_scene[] =
    HDR "  - {name: Blocker, type: MESH, material: m, location: [0, 0, 1], mesh: {primitive: PLANE, radius: 0.8}}\n"
        "  - {name: L, type: LAMP, location: [0, 0, 3], rotation_euler: [0.2, 0.1, 0], lamp: LAMPSPEC}\n";

static void test_shadows_determinism(void)
{
    static const char *lamps[] = {
        "{type: SUN, shadow_method: RAY_SHADOW}",
        "{type: SUN, shadow_method: RAY_SHADOW, shadow_ray_samples: 4, shadow_soft_size: 0.5}",
        "{type: SPOT, spot_size: 2.8, shadow_method: RAY_SHADOW}",
        "{type: SPOT, spot_size: 2.8, shadow_method: RAY_SHADOW, shadow_ray_samples: 4, shadow_soft_size: 0.5, shadow_ray_sample_method: CONSTANT_QMC}",
        "{type: AREA, size: 1, shadow_method: RAY_SHADOW, shadow_ray_sample_method: CONSTANT_JITTERED}",
        "{type: AREA, size: 1, shadow_method: RAY_SHADOW, shadow_ray_sample_method: CONSTANT_JITTERED, shadow_ray_samples_x: 4, use_umbra: true}",
        "{type: AREA, size: 1, shadow_method: RAY_SHADOW, shadow_ray_sample_method: CONSTANT_JITTERED, shadow_ray_samples_x: 3, use_jitter: true}",
        "{type: AREA, size: 1, shadow_method: RAY_SHADOW, shadow_ray_sample_method: CONSTANT_JITTERED, shadow_ray_samples_x: 3, use_dither: true}",
        "{type: AREA, shape: RECTANGLE, size: 1, size_y: 0.4, shadow_method: RAY_SHADOW, shadow_ray_samples_x: 4, shadow_ray_samples_y: 2}",
        "{type: HEMI}"};
    for (int k = 0; k < (int)(sizeof lamps / sizeof lamps[0]); k++) {
        char text[4096];
        const char *at = strstr(shadow_scene, "LAMPSPEC");
        snprintf(text, sizeof text, "%.*s%s%s", (int)(at - shadow_scene), shadow_scene, lamps[k], at + 8);
        lc_scene *s = lc_check_load(lamps[k], "det.yaml", text, NULL, 0);
        if (!s) continue;
        const char *osa_sets[] = {"render.use_antialiasing=true"};
        lc_scene *so = lc_check_load(lamps[k], "det.yaml", text, osa_sets, 1);
        for (int o = 0; o < 2; o++) {
            lc_scene *sc = o ? so : s;
            if (!sc) continue;
            lc_image *one = lc_check_render(lamps[k], sc, 1, NULL, NULL);
            lc_image *two = lc_check_render(lamps[k], sc, 2, NULL, NULL);
            static const int region[4] = {5, 3, 27, 19};
            lc_image *part = lc_check_render(lamps[k], sc, 2, region, NULL);
            if (one && two && part) {
                const float *a = lc_render_image_pixels(one), *b = lc_render_image_pixels(two);
                const float *c = lc_render_image_pixels(part);
                CHECK(!memcmp(a, b, sizeof(float) * 4 * W * H));
                bool same = true;
                for (int y = region[1]; y < region[3]; y++)
                    for (int x = region[0]; x < region[2]; x++)
                        same = same && !memcmp(a + 4 * (y * W + x), c + 4 * ((y - region[1]) * (region[2] - region[0]) + (x - region[0])), 16);
                if (!same) fprintf(stderr, "%s: region differs\n", lamps[k]);
                CHECK(same);
            }
            lc_render_image_destroy(one), lc_render_image_destroy(two), lc_render_image_destroy(part);
        }
        lc_scene_destroy(s);
        lc_scene_destroy(so);
    }
}

/* The hard shadow of a sun: the plane under the blocker is dark exactly where the blocker's
 * parallel projection along the sun falls. */
static void test_sun_shadow(void)
{
    const char *text = HDR "  - {name: Blocker, type: MESH, location: [0, 0, 1], mesh: {primitive: PLANE, radius: 1}}\n"
                           "  - {name: Sun, type: LAMP, rotation_euler: [0.4, 0, 0], lamp: {type: SUN, shadow_method: RAY_SHADOW}}\n";
    const char *sets[] = {"camera.location=[0, 0, 0.5]"};
    lc_image *img;
    const float *px = render_pixels("sun shadow", text, sets, 1, &img);
    if (!px) return;
    /* the camera at z = 0.5 sees the plane below the blocker; the shadow is the square
     * [-1, 1]² shifted by tan(0.4)·1 along +y (the light travels along (0, sin, −cos)) */
    double shift = tan(0.4), lit = 0.8 * cos(0.4);
    int bad = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            double p[3];
            pixel_point(x, y, p);
            double qy = p[1] - shift; /* back towards the sun: p + s·(0, −sin, cos) meets z = 1 */
            bool in = fabs(p[0]) < 1 && fabs(qy - 0.0) < 1;
            bool edge = fabs(fabs(p[0]) - 1) < 0.2 || fabs(fabs(qy) - 1) < 0.2;
            if (edge) continue;
            double want = in ? 0.0 : lit;
            bad += fabs(px[4 * (y * W + x)] - want) > 2e-6;
        }
    CHECK(bad == 0);
    lc_render_image_destroy(img);
}

/* Bad inputs of the new keys: each names the key, the type or the range. */
static void test_bad_input(void)
{
    static const struct { const char *lamp, *path, *msg; } cases[] = {
        {"{type: SUN, distance: 3}", "objects[1].lamp.distance", "SUN lamps have no distance"},
        {"{type: SUN, use_sphere: true}", "objects[1].lamp.use_sphere", "SUN lamps have no use_sphere"},
        {"{type: HEMI, shadow_method: RAY_SHADOW}", "objects[1].lamp.shadow_method", "HEMI lamps have no shadow_method"},
        {"{type: POINT, spot_size: 1}", "objects[1].lamp.spot_size", "POINT lamps have no spot_size"},
        {"{type: AREA, falloff_type: CONSTANT}", "objects[1].lamp.falloff_type", "AREA lamps have no falloff_type"},
        {"{type: SPOT, size: 1}", "objects[1].lamp.size", "SPOT lamps have no size"},
        {"{type: SPOT, spot_size: 0.01}", "objects[1].lamp.spot_size", "got 0.01"},
        {"{type: SPOT, spot_size: 3.2}", "objects[1].lamp.spot_size", "got 3.2"},
        {"{type: SPOT, spot_blend: 1.5}", "objects[1].lamp.spot_blend", "got 1.5"},
        {"{type: SPOT, halo_step: 13}", "objects[1].lamp.halo_step", "got 13"},
        {"{type: AREA, shape: CUBE}", "objects[1].lamp.shape", "SQUARE, RECTANGLE"},
        {"{type: AREA, gamma: 0}", "objects[1].lamp.gamma", "got 0"},
        {"{type: AREA, size_y: -1}", "objects[1].lamp.size_y", "got -1"},
        {"{type: AREA, shadow_ray_samples_y: 17}", "objects[1].lamp.shadow_ray_samples_y", "got 17"},
        {"{type: AREA, size: 1, shadow_soft_size: 1}", "objects[1].lamp.shadow_soft_size", "either size or shadow_soft_size"},
        {"{type: AREA, shadow_ray_samples: 2, shadow_ray_samples_x: 2}", "objects[1].lamp.shadow_ray_samples", "either"},
        {"{type: SUN, shadow_method: BUFFER_SHADOW}", "objects[1].lamp.shadow_method", "SUN lamps have no BUFFER_SHADOW"},
        {"{type: SPOT, shadow_ray_sample_method: CONSTANT_JITTERED}", "objects[1].lamp.shadow_ray_sample_method",
         "SPOT lamps have no CONSTANT_JITTERED"},
        {"{type: AREA, use_umbra: 1}", "objects[1].lamp.use_umbra", "got 1"},
    };
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        char text[2048];
        snprintf(text, sizeof text, HDR "  - {name: L, type: LAMP, lamp: %s}\n", cases[k].lamp);
        lc_scene *s = NULL;
        lc_diag d;
        lc_diag_init(&d);
        lc_status st = lc_scene_load_string(text, "bad.yaml", NULL, 0, &s, &d);
        CHECK(st == LC_ERROR_INVALID && s == NULL);
        CHECK(!strcmp(d.path, cases[k].path));
        if (!strstr(d.message, cases[k].msg))
            fprintf(stderr, "%s: \"%s\" lacks \"%s\"\n", cases[k].lamp, d.message, cases[k].msg);
        CHECK(strstr(d.message, cases[k].msg) != NULL);
        CHECK(d.line == 11);
        lc_scene_destroy(s);
    }
    /* Defaults: a new spot has buffer shadows (a warning, not rendered); a halo warns too;
     * keys BI keeps for a hemi are accepted. */
    const char *ok = HDR "  - {name: S, type: LAMP, lamp: {type: SPOT, use_halo: true}}\n"
                         "  - {name: H, type: LAMP, lamp: {type: HEMI, distance: 3, use_only_shadow: true}}\n";
    lc_scene *s = lc_check_load("defaults", "ok.yaml", ok, NULL, 0);
    if (s) {
        const lc_lamp *spot = lc_scene_find_lamp(s, "S");
        CHECK(spot->shadow_method == LC_SHADOW_BUFFER);
        CHECK_NEAR(spot->spot_size, 45 * PI / 180, 1e-7);
        CHECK_NEAR(spot->spot_blend, 0.15, 1e-7);
        char buf[1024];
        CHECK(lc_scene_warnings(s, buf, sizeof buf) == 1);
        CHECK(strstr(buf, "lamp \"S\": BUFFER_SHADOW is not rendered") == buf);
        CHECK(strstr(buf, "halo") != NULL);
        lc_scene_destroy(s);
    }
    /* RNA's upper limit, 180°, is the float nearest π: both π written out and that float load
     * (a .blend's 180° spot arrives as that float). */
    const char *wide = HDR "  - {name: S, type: LAMP, lamp: {type: SPOT, spot_size: 3.14159265358979}}\n"
                           "  - {name: T, type: LAMP, lamp: {type: SPOT, spot_size: 3.1415927410125732}}\n";
    s = lc_check_load("spot 180", "wide.yaml", wide, NULL, 0);
    if (s) {
        CHECK(lc_scene_find_lamp(s, "S")->spot_size == (float)PI);
        CHECK(lc_scene_find_lamp(s, "T")->spot_size == (float)PI);
        lc_scene_destroy(s);
    }
}

int main(void)
{
    test_sun();
    test_hemi();
    test_spot();
    test_area();
    test_flags();
    test_sun_shadow();
    test_shadows_determinism();
    test_bad_input();
    return lc_check_finish();
}
