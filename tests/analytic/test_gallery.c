/* SPDX-License-Identifier: MIT */
/* The gallery's example scenes say what the manual's Lamp page says. Each scene of examples/
 * is rendered through the library at 160 × 90 without anti-aliasing (one sample at each pixel
 * centre), with the figure's --set overrides. The test traces every pixel's view ray itself
 * (camera and object placement from scene-format.md §1 and §5, written out here from the
 * scene files) and computes what the pixel must be from bi-lamp-model.md §1–§3: Lambert
 * diffuse E·ref·colour·visibility(r)·N·L, nothing else (no specular on these materials, no
 * ambient, shadows off). Then it checks the manual's statements on the rendered pixels. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "lucerna/render.h"
#include "lucerna/scene.h"

enum { W = 160, H = 90, PANELS = 10 };

typedef struct v3 { double x, y, z; } v3;

static v3 v(double x, double y, double z) { v3 r = {x, y, z}; return r; }
static v3 add(v3 a, v3 b) { return v(a.x + b.x, a.y + b.y, a.z + b.z); }
static v3 sub(v3 a, v3 b) { return v(a.x - b.x, a.y - b.y, a.z - b.z); }
static v3 mul(v3 a, double s) { return v(a.x * s, a.y * s, a.z * s); }
static double dot(v3 a, v3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static v3 cross(v3 a, v3 b) { return v(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x); }
static double len(v3 a) { return sqrt(dot(a, a)); }
static v3 norm(v3 a) { return mul(a, 1 / len(a)); }

/* A look_at frame (scene-format.md §1): local −Z toward the target, local +Y in the plane of
 * that direction and world +Z, on the +Z side. */
typedef struct frame { v3 o, x, y, z; } frame;

static frame look_at(v3 from, v3 to)
{
    frame f;
    f.o = from;
    f.z = norm(sub(from, to));
    f.x = norm(cross(v(0, 0, 1), f.z));
    f.y = cross(f.z, f.x);
    return f;
}

/* A perspective camera, lens 35 mm, sensor 32 mm fitted to the width (W ≥ H). */
typedef struct camera { frame f; double scale; } camera;

static camera camera_make(v3 from, v3 to)
{
    camera c = {look_at(from, to), 32.0 / (35.0 * W)};
    return c;
}

/* The view ray through the centre of pixel (px, py), row 0 at the top. */
static v3 camera_ray(const camera *c, int px, int py)
{
    double u = (px + 0.5 - W / 2.0) * c->scale, w = (H / 2.0 - (py + 0.5)) * c->scale;
    return norm(sub(add(mul(c->f.x, u), mul(c->f.y, w)), c->f.z));
}

/* The pixel whose square holds world point p; 0 if p is outside the frame. */
static int camera_project(const camera *c, v3 p, int *px, int *py)
{
    v3 d = sub(p, c->f.o);
    double depth = -dot(d, c->f.z);
    if (depth <= 0) return 0;
    double x = W / 2.0 + dot(d, c->f.x) / depth / c->scale;
    double y = H / 2.0 - dot(d, c->f.y) / depth / c->scale;
    if (x < 0 || y < 0 || x >= W || y >= H) return 0;
    *px = (int)x;
    *py = (int)y;
    return 1;
}

/* A square of half-size r in the local XY plane of a frame (a PLANE primitive). */
typedef struct square { frame f; double r; v3 color; } square;

typedef struct hit {
    int id;          /* index into the squares; -1: sky; -2: ambiguous (an edge, the bulb) */
    v3 p, n;
    v3 color;
} hit;

/* The nearest square along the ray; a ray within 0.01 BU of a square's edge, or within 0.3 BU
 * of the bulb at `bulb`, is ambiguous (a faceted sphere, a rasterised edge) and not checked. */
static hit trace(const square *sq, int n, v3 o, v3 d, v3 bulb)
{
    hit h = {-1, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    double best = INFINITY;
    int edge = 0;
    for (int i = 0; i < n; i++) {
        double dn = dot(d, sq[i].f.z);
        if (fabs(dn) < 1e-12) continue;
        double t = dot(sub(sq[i].f.o, o), sq[i].f.z) / dn;
        if (t <= 0) continue;
        v3 p = add(o, mul(d, t)), q = sub(p, sq[i].f.o);
        double a = fabs(dot(q, sq[i].f.x)), b = fabs(dot(q, sq[i].f.y));
        double m = (a > b ? a : b) - sq[i].r;
        if (m > 0.01) continue;
        if (t < best) {
            best = t;
            edge = m > -0.01;
            h.id = i;
            h.p = p;
            h.n = sq[i].f.z;
            h.color = sq[i].color;
        }
    }
    v3 oc = sub(o, bulb);
    double b = dot(oc, d), disc = b * b - (dot(oc, oc) - 0.09);
    if (edge || (disc >= 0 && -b + sqrt(disc) > 0)) h.id = -2;
    return h;
}

/* Falloffs (bi-lamp-model.md §1), with the Sphere clip and the 0.001 cut-off. */
enum falloff { INVLINEAR, LINQUAD, CURVE_REVERSED };

static double visibility(enum falloff f, double D, int sphere, double r)
{
    double vis = 1;
    switch (f) {
    case INVLINEAR: vis = D / (D + r); break;
    case LINQUAD: vis = D * D / (D * D + r * r); break;   /* Quad 1, Linear 0 */
    case CURVE_REVERSED: vis = r / D; break;              /* points [[0, 0], [1, 1]], AUTO */
    }
    if (sphere) vis = r < D ? vis * (D - r) / D : 0;
    return vis <= 0.001 ? 0 : vis;
}

static char source_dir[4096];

/* Renders examples/<name> at W × H without OSA, with `extra` --set overrides after the size. */
static float *render_example(const char *name, const char *const *extra, int nextra)
{
    char path[4352], buf[1024];
    snprintf(path, sizeof path, "%s/examples/%s", source_dir, name);
    const char *sets[16] = {"render.resolution_x=160", "render.resolution_y=90",
                            "render.resolution_percentage=100", "render.use_antialiasing=false"};
    int n = 4;
    for (int i = 0; i < nextra && n < 16; i++) sets[n++] = extra[i];
    lc_diag diag;
    lc_diag_init(&diag);
    lc_scene *scene = NULL;
    if (lc_scene_load(path, sets, n, &scene, &diag) != LC_OK) {
        fprintf(stderr, "%s: %s\n", name, lc_diag_format(&diag, buf, sizeof buf));
        return NULL;
    }
    lc_render_options opt;
    lc_render_options_init(&opt);
    lc_image *img = NULL;
    float *px = NULL;
    if (lc_render(scene, &opt, &img, NULL, &diag) != LC_OK) {
        fprintf(stderr, "%s: %s\n", name, lc_diag_format(&diag, buf, sizeof buf));
    } else if (lc_render_image_width(img) == W && lc_render_image_height(img) == H) {
        px = malloc(sizeof(float) * 4 * W * H);
        if (px) memcpy(px, lc_render_image_pixels(img), sizeof(float) * 4 * W * H);
    }
    lc_render_image_destroy(img);
    lc_scene_destroy(scene);
    return px;
}

/* ---- examples/distance-planes.yaml ---- */

static const v3 *planes_lamp(void)
{
    static const v3 lamp = {0, 0, 2.5};
    return &lamp;
}

/* Squares 0..9 are Panel.0..Panel.9, square 10 the floor. */
static int planes_squares(square *sq)
{
    for (int k = 0; k < PANELS; k++) {
        v3 c = v(k % 2 ? 2.5 : -2.5, 4.0 * (k + 1), 1.25);
        sq[k].f = look_at(c, *planes_lamp());
        sq[k].r = 1.25;
        sq[k].color = v(0.8, 0.8, 0.8);
    }
    sq[PANELS].f.o = v(0, 20, 0);
    sq[PANELS].f.x = v(1, 0, 0);
    sq[PANELS].f.y = v(0, 1, 0);
    sq[PANELS].f.z = v(0, 0, 1);
    sq[PANELS].r = 40;
    sq[PANELS].color = v(0.55, 0.55, 0.6);
    return PANELS + 1;
}

static camera planes_camera(void) { return camera_make(v(3, -12, 12), v(0, 15, 0)); }

/* Checks every unambiguous pixel of a render against the closed form; returns how many
 * pixels were checked, and counts in *beyond those that see a surface farther than `clip`
 * from the lamp. */
static int check_planes(const char *label, const float *img, enum falloff f, double D, int sphere,
                        double clip, int *beyond)
{
    square sq[PANELS + 1];
    int n = planes_squares(sq), checked = 0, bad = 0;
    camera cam = planes_camera();
    *beyond = 0;
    for (int y = 0; y < H; y++) {
        for (int x = 0; x < W; x++) {
            hit h = trace(sq, n, cam.f.o, camera_ray(&cam, x, y), *planes_lamp());
            const float *p = img + 4 * (y * W + x);
            double want[3];
            if (h.id == -2) continue;
            if (h.id == -1) {
                want[0] = 0.02, want[1] = 0.02, want[2] = 0.03; /* the horizon colour */
            } else {
                v3 l = sub(*planes_lamp(), h.p);
                double r = len(l), nl = fabs(dot(h.n, l)) / r;
                if (fabs(r - clip) < 0.05) continue;
                if (r > clip) (*beyond)++;
                double i = 1.0 * 0.8 * visibility(f, D, sphere, r) * nl;
                want[0] = i * h.color.x, want[1] = i * h.color.y, want[2] = i * h.color.z;
            }
            checked++;
            for (int c = 0; c < 3; c++) {
                if (fabs(p[c] - want[c]) > 5e-4 + 1e-3 * want[c]) {
                    if (bad++ < 5)
                        fprintf(stderr, "%s: pixel (%d, %d)[%d] = %.6f, expected %.6f (object %d)\n",
                                label, x, y, c, p[c], want[c], h.id);
                }
            }
        }
    }
    CHECK(bad == 0);
    return checked;
}

/* The value at the centre pixel of panel k (the pixel holding the panel's centre). */
static double panel_value(const float *img, int k)
{
    square sq[PANELS + 1];
    planes_squares(sq);
    camera cam = planes_camera();
    int x = 0, y = 0;
    CHECK(camera_project(&cam, sq[k].f.o, &x, &y));
    hit h = trace(sq, PANELS + 1, cam.f.o, camera_ray(&cam, x, y), *planes_lamp());
    CHECK(h.id == k); /* the centre pixel sees that panel and nothing in front of it */
    return img[4 * (y * W + x)];
}

/* The distance from the lamp of the point the centre pixel of panel k sees. */
static double panel_distance(int k)
{
    square sq[PANELS + 1];
    planes_squares(sq);
    camera cam = planes_camera();
    int x = 0, y = 0;
    camera_project(&cam, sq[k].f.o, &x, &y);
    hit h = trace(sq, PANELS + 1, cam.f.o, camera_ray(&cam, x, y), *planes_lamp());
    return len(sub(h.p, *planes_lamp()));
}

static float *render_planes(const char *const *sets, int n)
{
    return render_example("distance-planes.yaml", sets, n);
}

static void test_distance(void)
{
    const char *d10[] = {"objects.Lamp.lamp.distance=10"};
    const char *d100[] = {"objects.Lamp.lamp.distance=100"};
    const char *d1000[] = {"objects.Lamp.lamp.distance=1000"};
    float *a = render_planes(d10, 1), *b = render_planes(d100, 1), *c = render_planes(d1000, 1);
    CHECK(a && b && c);
    if (a && b && c) {
        int beyond;
        CHECK(check_planes("Dist 10", a, INVLINEAR, 10, 0, INFINITY, &beyond) > W * H / 2);
        CHECK(check_planes("Dist 100", b, INVLINEAR, 100, 0, INFINITY, &beyond) > W * H / 2);
        CHECK(check_planes("Dist 1000", c, INVLINEAR, 1000, 0, INFINITY, &beyond) > W * H / 2);
        /* The farthest planes, 36–40 BU away: D/(D + r) is about 10/50 = 0.2 with Dist 10 and
         * 1000/1040 = 0.96 with Dist 1000, so they are "much darker" with Dist 10. */
        for (int k = 8; k < PANELS; k++) {
            double near10 = panel_value(a, k), far1000 = panel_value(c, k), r = panel_distance(k);
            CHECK(r > 36 && r < 41);
            CHECK_NEAR(near10, 0.64 * 10 / (10 + r), 1e-3);
            CHECK_NEAR(far1000, 0.64 * 1000 / (1000 + r), 1e-3);
            CHECK(near10 < 0.25 * far1000);
        }
        /* The nearest panel (4.9 BU) keeps two thirds of its light even with Dist 10. */
        CHECK(panel_value(a, 0) > 0.6 * panel_value(c, 0));
    }
    free(a), free(b), free(c);
}

static void test_quad(void)
{
    const char *q10[] = {"objects.Lamp.lamp.falloff_type=LINEAR_QUADRATIC_WEIGHTED",
                         "objects.Lamp.lamp.linear_attenuation=0",
                         "objects.Lamp.lamp.quadratic_attenuation=1", "objects.Lamp.lamp.distance=10"};
    float *img[3];
    const char *dist[3] = {"objects.Lamp.lamp.distance=10", "objects.Lamp.lamp.distance=100",
                           "objects.Lamp.lamp.distance=1000"};
    const double D[3] = {10, 100, 1000};
    for (int i = 0; i < 3; i++) {
        q10[3] = dist[i];
        img[i] = render_planes(q10, 4);
        CHECK(img[i] != NULL);
    }
    if (img[0] && img[1] && img[2]) {
        int beyond;
        for (int i = 0; i < 3; i++)
            CHECK(check_planes("Quad", img[i], LINQUAD, D[i], 0, INFINITY, &beyond) > W * H / 2);
        /* Within 40 BU Quad 100 and Quad 1000 differ little: D²/(D² + r²) ≥ 10⁴/(10⁴ + 40.1²)
         * = 0.86 with Dist 100 and ≥ 0.998 with Dist 1000. */
        for (int k = 0; k < PANELS; k++) {
            double q100 = panel_value(img[1], k), q1000 = panel_value(img[2], k);
            CHECK(q1000 > 0.6);
            CHECK(fabs(q100 - q1000) < 0.15 * q1000);
        }
        /* Quad 10 leaves the far objects dark: 100/(100 + 40.1²) = 0.059 of the light. */
        for (int k = 7; k < PANELS; k++) {
            double q10v = panel_value(img[0], k), r = panel_distance(k);
            CHECK_NEAR(q10v, 0.64 * 100 / (100 + r * r), 1e-3);
            CHECK(q10v < 0.1 * panel_value(img[2], k));
        }
    }
    for (int i = 0; i < 3; i++) free(img[i]);
}

static void test_sphere(void)
{
    const double D[3] = {10, 20, 40};
    const char *dist[3] = {"objects.Lamp.lamp.distance=10", "objects.Lamp.lamp.distance=20",
                           "objects.Lamp.lamp.distance=40"};
    for (int i = 0; i < 3; i++) {
        const char *sets[] = {"objects.Lamp.lamp.use_sphere=true", dist[i]};
        float *img = render_planes(sets, 2);
        CHECK(img != NULL);
        if (!img) continue;
        int beyond = 0;
        /* check_planes also asserts that every pixel seeing a point beyond D is exactly the
         * unlit black (the visibility is 0 there). */
        CHECK(check_planes("Sphere", img, INVLINEAR, D[i], 1, D[i], &beyond) > W * H / 2);
        if (D[i] == 20) {
            CHECK(beyond > 1000); /* the floor and panels 5..9 lie beyond 20 BU */
            for (int k = 5; k < PANELS; k++) CHECK(panel_value(img, k) == 0);
            for (int k = 0; k < 4; k++) CHECK(panel_value(img, k) > 0.01);
            int bx = 0, by = 0, lit_far = 0;
            square sq[PANELS + 1];
            planes_squares(sq);
            camera cam = planes_camera();
            for (int y = 0; y < H; y++)
                for (int x = 0; x < W; x++) {
                    hit h = trace(sq, PANELS + 1, cam.f.o, camera_ray(&cam, x, y), *planes_lamp());
                    if (h.id < 0 || len(sub(h.p, *planes_lamp())) < 20.05) continue;
                    const float *p = img + 4 * (y * W + x);
                    if (p[0] != 0 || p[1] != 0 || p[2] != 0) lit_far++, bx = x, by = y;
                }
            if (lit_far) fprintf(stderr, "Sphere 20: %d pixels lit beyond 20 BU, e.g. (%d, %d)\n", lit_far, bx, by);
            CHECK(lit_far == 0);
        }
        free(img);
    }
}

static void test_reversed_curve(void)
{
    const char *sets[] = {"objects.Lamp.lamp.falloff_type=CUSTOM_CURVE", "objects.Lamp.lamp.distance=40",
                          "objects.Lamp.lamp.falloff_curve={points: [[0, 0], [1, 1]]}"};
    float *img = render_planes(sets, 3);
    CHECK(img != NULL);
    if (!img) return;
    int beyond;
    CHECK(check_planes("reversed curve", img, CURVE_REVERSED, 40, 0, INFINITY, &beyond) > W * H / 2);
    /* Brighter with distance: 0.64·r/40 grows from 0.078 at 4.9 BU to 0.64 at 40.1 BU. */
    for (int k = 1; k < PANELS; k++) CHECK(panel_value(img, k) > panel_value(img, k - 1));
    CHECK_NEAR(panel_value(img, 0), 0.64 * panel_distance(0) / 40, 1e-3);
    CHECK_NEAR(panel_value(img, 9), 0.64 * panel_distance(9) / 40, 1e-3);
    CHECK(panel_value(img, 9) > 5 * panel_value(img, 0));
    free(img);
}

/* ---- examples/lamp-options.yaml: Negative ---- */

static void test_negative(void)
{
    const char *off[] = {"objects.Lamp.lamp.energy=0"};
    const char *neg[] = {"objects.Lamp.lamp.use_negative=true"};
    float *plain = render_example("lamp-options.yaml", NULL, 0);
    float *dark = render_example("lamp-options.yaml", off, 1);
    float *minus = render_example("lamp-options.yaml", neg, 1);
    CHECK(plain && dark && minus);
    if (plain && dark && minus) {
        /* A floor point just in front of the red ball, in the lamp's light (the segment to the lamp
         * at (−3, −4, 4) passes no ball) and under the Constant fill lamp at (0, −2, 12). */
        camera cam = camera_make(v(0, -10, 5), v(0, 0, 0.8));
        int x = 0, y = 0;
        CHECK(camera_project(&cam, v(-3.5, -1.5, 0), &x, &y));
        v3 d = camera_ray(&cam, x, y);
        v3 p = add(cam.f.o, mul(d, -cam.f.o.z / d.z));
        v3 fl = sub(v(0, -2, 12), p), la = sub(v(-3, -4, 4), p);
        double fill = 0.7 * 0.8 * 0.8 * fl.z / len(fl);
        double lamp = 0.6 * 0.8 * 0.8 * (10 / (10 + len(la))) * la.z / len(la);
        const float *a = plain + 4 * (y * W + x), *b = dark + 4 * (y * W + x), *c = minus + 4 * (y * W + x);
        for (int ch = 0; ch < 3; ch++) {
            CHECK_NEAR(b[ch], fill, 5e-4);
            CHECK_NEAR(a[ch], fill + lamp, 5e-4);
            CHECK_NEAR(c[ch], fill - lamp, 5e-4); /* about 0.42 − 0.26: darker, still > 0 */
        }
        /* Everywhere the plain lamp adds light, the negative lamp takes light away (down to 0,
         * the clamp after the lamp loop), and it never brightens anything. */
        int lit = 0, darker = 0, brighter = 0;
        for (int i = 0; i < W * H; i++) {
            for (int ch = 0; ch < 3; ch++) {
                float pl = plain[4 * i + ch], of = dark[4 * i + ch], mi = minus[4 * i + ch];
                if (mi > of + 1e-6f) brighter++;
                if (pl > of + 0.01f && of > 0.01f) {
                    lit++;
                    if (mi < of - 0.005f) darker++;
                }
            }
        }
        CHECK(lit > W * H / 4);
        CHECK(darker == lit);
        CHECK(brighter == 0);
    }
    free(plain), free(dark), free(minus);
}

int main(void)
{
    const char *src = getenv("LC_SOURCE_DIR");
    snprintf(source_dir, sizeof source_dir, "%s", src ? src : "..");
    test_distance();
    test_quad();
    test_sphere();
    test_reversed_curve();
    test_negative();
    return lc_check_finish();
}
