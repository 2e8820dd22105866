/* SPDX-License-Identifier: MIT */
/* The Custom Curve falloff (Blender's CurveMapping, bi-lamp-model.md §5) against closed
 * forms and against an independent double-precision evaluation of the exact Bézier curve. */
#include "check.h"

#include "lucerna/lamp.h"

#include <math.h>
#include <stdint.h>

static const double SQRT1_2 = 0.70710678118654752440;

static lc_curve curve_of(int n, const double (*pts)[2], lc_handle h, lc_extend ext, bool clip)
{
    lc_curve c;
    lc_curve_init_default(&c);
    c.count = n;
    for (int i = 0; i < n; i++)
        c.points[i] = (lc_curve_point){(float)pts[i][0], (float)pts[i][1], h};
    c.extend = ext;
    c.use_clip = clip;
    return c;
}

/* ---- Independent reference: handles per §5, then the exact cubic, x(t) = x by bisection. */

typedef struct ref_knot { double h1[2], p[2], h2[2]; int type; } ref_knot; /* type: lc_handle */

static void ref_handles(ref_knot *k, int n)
{
    for (int i = 0; i < n; i++) {
        const double *p = k[i].p;
        double prev[2], next[2];
        for (int c = 0; c < 2; c++) {
            prev[c] = i > 0 ? k[i - 1].p[c] : 2 * p[c] - k[i + 1].p[c];
            next[c] = i < n - 1 ? k[i + 1].p[c] : 2 * p[c] - k[i - 1].p[c];
        }
        double da[2] = {p[0] - prev[0], p[1] - prev[1]}, db[2] = {next[0] - p[0], next[1] - p[1]};
        double la = hypot(da[0], da[1]), lb = hypot(db[0], db[1]);
        if (la == 0) la = 1;
        if (lb == 0) lb = 1;
        if (k[i].type == LC_HANDLE_VECTOR) {
            for (int c = 0; c < 2; c++) {
                k[i].h1[c] = p[c] - da[c] / 3;
                k[i].h2[c] = p[c] + db[c] / 3;
            }
            continue;
        }
        double t[2] = {da[0] / la + db[0] / lb, da[1] / la + db[1] / lb};
        double len = 2.5614 * hypot(t[0], t[1]);
        for (int c = 0; c < 2; c++) {
            k[i].h1[c] = p[c] - t[c] * la / len;
            k[i].h2[c] = p[c] + t[c] * lb / len;
        }
    }
    if (n > 2) { /* AUTO end handles aim at the neighbour's nearer handle, same length */
        ref_knot *a = &k[0], *b = &k[n - 1];
        if (a->type == LC_HANDLE_AUTO) {
            double L = hypot(a->h2[0] - a->p[0], a->h2[1] - a->p[1]);
            double v[2] = {fmax(k[1].h1[0], a->p[0]) - a->p[0], k[1].h1[1] - a->p[1]};
            double s = L / hypot(v[0], v[1]);
            for (int c = 0; c < 2; c++) { a->h2[c] = a->p[c] + s * v[c]; a->h1[c] = a->p[c] - s * v[c]; }
        }
        if (b->type == LC_HANDLE_AUTO) {
            double L = hypot(b->h1[0] - b->p[0], b->h1[1] - b->p[1]);
            double v[2] = {fmin(k[n - 2].h2[0], b->p[0]) - b->p[0], k[n - 2].h2[1] - b->p[1]};
            double s = L / hypot(v[0], v[1]);
            for (int c = 0; c < 2; c++) { b->h1[c] = b->p[c] + s * v[c]; b->h2[c] = b->p[c] - s * v[c]; }
        }
    }
}

static double cubic(double q0, double q1, double q2, double q3, double t)
{
    double u = 1 - t;
    return u * u * u * q0 + 3 * u * u * t * q1 + 3 * u * t * t * q2 + t * t * t * q3;
}

/* y of the reference curve at x inside [p0.x, pn.x]. */
static double ref_eval(const ref_knot *k, int n, double x)
{
    int s = 0;
    while (s < n - 2 && x > k[s + 1].p[0])
        s++;
    double v1[2] = {k[s].p[0], k[s].p[1]}, v2[2] = {k[s].h2[0], k[s].h2[1]};
    double v3[2] = {k[s + 1].h1[0], k[s + 1].h1[1]}, v4[2] = {k[s + 1].p[0], k[s + 1].p[1]};
    /* handles' x extents limited to the segment's x span */
    double e1 = fabs(v1[0] - v2[0]), e2 = fabs(v4[0] - v3[0]), span = v4[0] - v1[0];
    if (e1 + e2 > span) {
        double f = span / (e1 + e2);
        for (int c = 0; c < 2; c++) {
            v2[c] = v1[c] - f * (v1[c] - v2[c]);
            v3[c] = v4[c] - f * (v4[c] - v3[c]);
        }
    }
    double lo = 0, hi = 1;
    for (int it = 0; it < 80; it++) {
        double mid = 0.5 * (lo + hi);
        if (cubic(v1[0], v2[0], v3[0], v4[0], mid) < x) lo = mid;
        else hi = mid;
    }
    return cubic(v1[1], v2[1], v3[1], v4[1], 0.5 * (lo + hi));
}

/* ---- Tests */

static void test_default_curve(void)
{
    lc_curve c;
    lc_curve_init_default(&c);
    CHECK(c.count == 2);
    CHECK(c.extend == LC_EXTEND_EXTRAPOLATED);
    CHECK(c.use_clip);
    CHECK_NEAR(c.table_min, 0.0, 0);
    CHECK_NEAR(c.table_max, 1.0, 0);
    /* handles along the line y = 1 − x: both end directions are (−1, 1)/√2 */
    CHECK_NEAR(c.ext_in[0], -SQRT1_2, 1e-6);
    CHECK_NEAR(c.ext_in[1], SQRT1_2, 1e-6);
    CHECK_NEAR(c.ext_out[0], -SQRT1_2, 1e-6);
    CHECK_NEAR(c.ext_out[1], SQRT1_2, 1e-6);
    for (int i = 0; i <= 256; i++)
        CHECK_NEAR(c.table[i], 1.0 - i / 256.0, 1e-5);

    static const double xs[] = {0.0, 0.1, 0.25, 0.5, 0.7, 0.9, 0.999, 1.0};
    for (int i = 0; i < 8; i++) {
        CHECK_NEAR(lc_curve_evaluate(&c, LC_COMPAT_249, (float)xs[i]), 1.0 - xs[i], 1e-3);
        CHECK_NEAR(lc_curve_evaluate(&c, LC_COMPAT_279, (float)xs[i]), 1.0 - xs[i], 1e-3);
        CHECK_NEAR(lc_curve_evaluate(&c, LC_COMPAT_249, (float)xs[i]), 1.0 - xs[i], 1e-5);
    }
    CHECK_NEAR(lc_curve_evaluate(&c, LC_COMPAT_249, 0.1f), 0.9, 1e-5);
    CHECK_NEAR(lc_curve_evaluate(&c, LC_COMPAT_249, 0.5f), 0.5, 1e-6);

    /* beyond the table: 2.49 extrapolates 1 − x, 2.79 with clip clamps to [0, 1] */
    CHECK_NEAR(lc_curve_evaluate(&c, LC_COMPAT_249, 1.5f), -0.5, 1e-5);
    CHECK_NEAR(lc_curve_evaluate(&c, LC_COMPAT_249, 3.0f), -2.0, 1e-5);
    CHECK_NEAR(lc_curve_evaluate(&c, LC_COMPAT_249, -0.5f), 1.5, 1e-5);
    CHECK_NEAR(lc_curve_evaluate(&c, LC_COMPAT_279, 1.5f), 0.0, 0);
    CHECK_NEAR(lc_curve_evaluate(&c, LC_COMPAT_279, 3.0f), 0.0, 0);
    CHECK_NEAR(lc_curve_evaluate(&c, LC_COMPAT_279, -0.5f), 1.0, 0);
    CHECK(isinf(lc_curve_evaluate(&c, LC_COMPAT_249, INFINITY)));
    CHECK(lc_curve_evaluate(&c, LC_COMPAT_249, INFINITY) < 0);
    CHECK_NEAR(lc_curve_evaluate(&c, LC_COMPAT_279, INFINITY), 0.0, 0);
    c.use_clip = false;
    CHECK_NEAR(lc_curve_evaluate(&c, LC_COMPAT_279, 1.5f), -0.5, 1e-5);

    /* NaN reads table[0] (what Blender does on x86) */
    CHECK_NEAR(lc_curve_evaluate(&c, LC_COMPAT_249, NAN), 1.0, 0);
}

static void test_auto_matches_reference(void)
{
    static const double pts[4][2] = {{0.0, 0.2}, {0.3, 0.6}, {0.65, 0.4}, {1.0, 0.9}};
    lc_curve c = curve_of(4, pts, LC_HANDLE_AUTO, LC_EXTEND_EXTRAPOLATED, false);
    CHECK(lc_curve_update(&c, LC_COMPAT_249));

    ref_knot k[4];
    for (int i = 0; i < 4; i++) {
        k[i] = (ref_knot){{0, 0}, {pts[i][0], pts[i][1]}, {0, 0}, LC_HANDLE_AUTO};
    }
    ref_handles(k, 4);

    double worst = 0;
    for (int i = 0; i <= 400; i++) {
        double x = i / 400.0;
        double want = ref_eval(k, 4, x);
        double got = lc_curve_evaluate(&c, LC_COMPAT_249, (float)x);
        worst = fmax(worst, fabs(got - want));
        CHECK_NEAR(lc_curve_evaluate(&c, LC_COMPAT_279, (float)x), got, 0);
    }
    CHECK(worst < 1e-3);
    /* the curve is really curved: it passes through the knots, not along the chords */
    CHECK_NEAR(lc_curve_evaluate(&c, LC_COMPAT_249, 0.3f), 0.6, 1e-3);
    CHECK_NEAR(lc_curve_evaluate(&c, LC_COMPAT_249, 0.65f), 0.4, 1e-3);
    CHECK(fabs(ref_eval(k, 4, 0.15) - 0.4) > 0.05);

    /* extrapolation along the end handles' directions */
    double sin_ = (k[0].h1[1] - k[0].p[1]) / (k[0].h1[0] - k[0].p[0]);
    double sout = (k[3].p[1] - k[3].h2[1]) / (k[3].p[0] - k[3].h2[0]);
    CHECK_NEAR(lc_curve_evaluate(&c, LC_COMPAT_249, -0.2f), 0.2 - 0.2 * sin_, 1e-3);
    CHECK_NEAR(lc_curve_evaluate(&c, LC_COMPAT_249, 1.3f), 0.9 + 0.3 * sout, 1e-3);
    double dir = hypot(k[3].p[0] - k[3].h2[0], k[3].p[1] - k[3].h2[1]);
    CHECK_NEAR(c.ext_out[0], (k[3].p[0] - k[3].h2[0]) / dir, 1e-5);
    CHECK_NEAR(c.ext_out[1], (k[3].p[1] - k[3].h2[1]) / dir, 1e-5);
}

/* A steep segment whose auto handles overlap in x, so correct_bezpart has to shorten them.
 * The table's linear interpolation of the steep part costs ~1.2e-3 here. */
static void test_auto_steep_reference(void)
{
    static const double pts[5][2] = {{0.0, 0.0}, {0.45, 0.05}, {0.55, 0.95}, {0.7, 1.0}, {1.0, 0.8}};
    lc_curve c = curve_of(5, pts, LC_HANDLE_AUTO, LC_EXTEND_HORIZONTAL, false);
    CHECK(lc_curve_update(&c, LC_COMPAT_279));
    ref_knot k[5];
    for (int i = 0; i < 5; i++)
        k[i] = (ref_knot){{0, 0}, {pts[i][0], pts[i][1]}, {0, 0}, LC_HANDLE_AUTO};
    ref_handles(k, 5);
    CHECK(fabs(k[1].h2[0] - k[1].p[0]) + fabs(k[2].p[0] - k[2].h1[0]) > 0.1); /* overlap */
    double worst = 0;
    for (int i = 0; i <= 500; i++) {
        double x = i / 500.0;
        worst = fmax(worst, fabs(lc_curve_evaluate(&c, LC_COMPAT_279, (float)x) - ref_eval(k, 5, x)));
    }
    CHECK(worst < 2e-3);
}

static void test_vector_piecewise_linear(void)
{
    /* knots on the table grid (multiples of 1/256) so the table has no corner to cut */
    static const double pts[5][2] = {{0.0, 0.2}, {0.25, 0.9}, {0.5, 0.4}, {0.75, 0.6}, {1.0, 0.0}};
    lc_curve c = curve_of(5, pts, LC_HANDLE_VECTOR, LC_EXTEND_EXTRAPOLATED, true);
    lc_curve d = c;
    CHECK(lc_curve_update(&c, LC_COMPAT_249));
    CHECK(lc_curve_update(&d, LC_COMPAT_279));
    for (int s = 0; s < 4; s++) {
        for (int j = 0; j <= 20; j++) {
            double f = j / 20.0;
            double x = pts[s][0] + f * (pts[s + 1][0] - pts[s][0]);
            double want = pts[s][1] + f * (pts[s + 1][1] - pts[s][1]);
            CHECK_NEAR(lc_curve_evaluate(&c, LC_COMPAT_249, (float)x), want, 1e-4);
            CHECK_NEAR(lc_curve_evaluate(&d, LC_COMPAT_279, (float)x), want, 1e-4);
        }
    }
    for (int i = 0; i < 5; i++)
        CHECK_NEAR(lc_curve_evaluate(&c, LC_COMPAT_249, (float)pts[i][0]), pts[i][1], 1e-5);
    /* the ends extrapolate along the first and last segments */
    CHECK_NEAR(lc_curve_evaluate(&c, LC_COMPAT_249, -0.1f), 0.2 - 0.1 * 0.7 / 0.25, 1e-4);
    CHECK_NEAR(lc_curve_evaluate(&c, LC_COMPAT_249, 1.1f), 0.0 - 0.1 * 0.6 / 0.25, 1e-4);
    CHECK_NEAR(lc_curve_evaluate(&d, LC_COMPAT_279, 1.1f), 0.0, 0);
}

static void test_horizontal_and_inner_points(void)
{
    /* two AUTO points make the straight line y = x + 0.1 between them */
    static const double pts[2][2] = {{0.2, 0.3}, {0.8, 0.9}};
    lc_curve h = curve_of(2, pts, LC_HANDLE_AUTO, LC_EXTEND_HORIZONTAL, true);
    CHECK(lc_curve_update(&h, LC_COMPAT_249));
    CHECK_NEAR(h.table_min, 0.0, 0);
    CHECK_NEAR(h.table_max, 1.0, 0);
    CHECK_NEAR(lc_curve_evaluate(&h, LC_COMPAT_249, 0.5f), 0.6, 1e-4);
    CHECK_NEAR(lc_curve_evaluate(&h, LC_COMPAT_249, 0.1f), 0.3, 1e-5);
    CHECK_NEAR(lc_curve_evaluate(&h, LC_COMPAT_249, 0.0f), 0.3, 1e-5);
    CHECK_NEAR(lc_curve_evaluate(&h, LC_COMPAT_249, -2.0f), 0.3, 1e-5);
    CHECK_NEAR(lc_curve_evaluate(&h, LC_COMPAT_249, 0.9f), 0.9, 1e-5);
    CHECK_NEAR(lc_curve_evaluate(&h, LC_COMPAT_249, 1.0f), 0.9, 1e-5);
    CHECK_NEAR(lc_curve_evaluate(&h, LC_COMPAT_249, 7.0f), 0.9, 1e-5);
    CHECK_NEAR(lc_curve_evaluate(&h, LC_COMPAT_279, 7.0f), 0.9, 1e-5);

    lc_curve e = curve_of(2, pts, LC_HANDLE_AUTO, LC_EXTEND_EXTRAPOLATED, true);
    CHECK(lc_curve_update(&e, LC_COMPAT_249));
    CHECK_NEAR(lc_curve_evaluate(&e, LC_COMPAT_249, 0.1f), 0.2, 1e-4);
    CHECK_NEAR(lc_curve_evaluate(&e, LC_COMPAT_249, 0.0f), 0.1, 1e-4);
    CHECK_NEAR(lc_curve_evaluate(&e, LC_COMPAT_249, -1.0f), -0.9, 1e-4);
    CHECK_NEAR(lc_curve_evaluate(&e, LC_COMPAT_249, 1.0f), 1.1, 1e-4);
    CHECK_NEAR(lc_curve_evaluate(&e, LC_COMPAT_279, 1.0f), 1.0, 0);
    CHECK_NEAR(lc_curve_evaluate(&e, LC_COMPAT_279, -1.0f), 0.0, 0);

    /* points outside 0 … 1 widen the table */
    static const double wide[3][2] = {{-1.0, 0.0}, {0.5, 1.0}, {2.0, 0.0}};
    lc_curve w = curve_of(3, wide, LC_HANDLE_VECTOR, LC_EXTEND_HORIZONTAL, false);
    CHECK(lc_curve_update(&w, LC_COMPAT_249));
    CHECK_NEAR(w.table_min, -1.0, 0);
    CHECK_NEAR(w.table_max, 2.0, 0);
    CHECK_NEAR(lc_curve_evaluate(&w, LC_COMPAT_249, -0.25f), 0.5, 1e-4);
    CHECK_NEAR(lc_curve_evaluate(&w, LC_COMPAT_249, 1.25f), 0.5, 1e-4);
    CHECK_NEAR(lc_curve_evaluate(&w, LC_COMPAT_249, 5.0f), 0.0, 1e-5);
}

static double sampled_max(const lc_curve *c, lc_compat compat)
{
    double m = -HUGE_VAL;
    for (int i = 0; i <= 1000; i++)
        m = fmax(m, lc_curve_evaluate(c, compat, (float)(i / 1000.0)));
    return m;
}

static void test_auto_clamped(void)
{
    static const double pts[3][2] = {{0.0, 0.0}, {0.3, 1.0}, {1.0, 0.5}};
    lc_curve a = curve_of(3, pts, LC_HANDLE_AUTO, LC_EXTEND_EXTRAPOLATED, false);
    lc_curve k = curve_of(3, pts, LC_HANDLE_AUTO, LC_EXTEND_EXTRAPOLATED, false);
    k.points[1].handle = LC_HANDLE_AUTO_CLAMPED;
    lc_curve k49 = k;
    CHECK(lc_curve_update(&a, LC_COMPAT_279));
    CHECK(lc_curve_update(&k, LC_COMPAT_279));
    CHECK(lc_curve_update(&k49, LC_COMPAT_249));

    /* AUTO: the right handle at (0.3, 1) rises (direction (1.10, 0.38)), so the curve
     * overshoots the peak; AUTO_CLAMPED keeps the peak flat. */
    CHECK(sampled_max(&a, LC_COMPAT_279) > 1.01);
    CHECK(sampled_max(&k, LC_COMPAT_279) <= 1.0 + 1e-5);
    CHECK_NEAR(lc_curve_evaluate(&k, LC_COMPAT_279, 0.3f), 1.0, 1e-4);
    /* flat top: the slope vanishes at the peak */
    double dl = lc_curve_evaluate(&k, LC_COMPAT_279, 0.3f) - lc_curve_evaluate(&k, LC_COMPAT_279, 0.29f);
    double dr = lc_curve_evaluate(&k, LC_COMPAT_279, 0.31f) - lc_curve_evaluate(&k, LC_COMPAT_279, 0.3f);
    CHECK(fabs(dl) < 1e-3 && fabs(dr) < 1e-3);

    /* 2.49 has no AUTO_CLAMPED: it reads as AUTO */
    int same = 1;
    for (int i = 0; i < LC_CURVE_TABLE_SIZE; i++)
        same &= k49.table[i] == a.table[i];
    CHECK(same);
}

static void check_rejected(lc_curve *c, const char *what)
{
    bool ok = lc_curve_update(c, LC_COMPAT_279);
    if (ok) fprintf(stderr, "accepted: %s\n", what);
    CHECK(!ok);
    int zero = 1;
    for (int i = 0; i < LC_CURVE_TABLE_SIZE; i++)
        zero &= c->table[i] == 0.0f;
    CHECK(zero);
    CHECK_NEAR(lc_curve_evaluate(c, LC_COMPAT_249, 0.5f), 0.0, 0);
    CHECK_NEAR(lc_curve_evaluate(c, LC_COMPAT_249, 3.0f), 0.0, 0);
    CHECK_NEAR(lc_curve_evaluate(c, LC_COMPAT_249, -3.0f), 0.0, 0);
}

static void test_invalid(void)
{
    lc_curve c;
    static const int counts[] = {1, 0, -3, LC_CURVE_MAX_POINTS + 1, 1 << 30};
    for (int i = 0; i < 5; i++) {
        lc_curve_init_default(&c);
        c.count = counts[i];
        check_rejected(&c, "count");
    }
    lc_curve_init_default(&c);
    c.points[0].x = 1.0f;
    c.points[1].x = 0.0f;
    check_rejected(&c, "decreasing x");
    lc_curve_init_default(&c);
    c.points[1].x = NAN;
    check_rejected(&c, "NaN x");
    lc_curve_init_default(&c);
    c.points[0].y = INFINITY;
    check_rejected(&c, "infinite y");
    lc_curve_init_default(&c);
    c.points[0].x = -INFINITY;
    check_rejected(&c, "infinite x");
    lc_curve_init_default(&c);
    c.points[0].handle = (lc_handle)7;
    check_rejected(&c, "handle type");
    lc_curve_init_default(&c);
    c.extend = (lc_extend)5;
    check_rejected(&c, "extend");

    /* equal x is allowed (a vertical step) */
    static const double step[4][2] = {{0.0, 1.0}, {0.5, 1.0}, {0.5, 0.0}, {1.0, 0.0}};
    lc_curve s = curve_of(4, step, LC_HANDLE_VECTOR, LC_EXTEND_EXTRAPOLATED, true);
    CHECK(lc_curve_update(&s, LC_COMPAT_249));
    CHECK_NEAR(lc_curve_evaluate(&s, LC_COMPAT_249, 0.25f), 1.0, 1e-5);
    CHECK_NEAR(lc_curve_evaluate(&s, LC_COMPAT_249, 0.75f), 0.0, 1e-5);

    /* the maximum point count works */
    lc_curve m;
    lc_curve_init_default(&m);
    m.count = LC_CURVE_MAX_POINTS;
    for (int i = 0; i < m.count; i++)
        m.points[i] = (lc_curve_point){i / (float)(m.count - 1), 1.0f - i / (float)(m.count - 1), LC_HANDLE_AUTO};
    CHECK(lc_curve_update(&m, LC_COMPAT_279));
    CHECK_NEAR(lc_curve_evaluate(&m, LC_COMPAT_249, 0.3f), 0.7, 1e-4);
}

static uint32_t rng_state = 12345u;
static double rnd(void) /* uniform in [0, 1) */
{
    rng_state = rng_state * 1664525u + 1013904223u;
    return (rng_state >> 8) / 16777216.0;
}

/* Random curves, moderate and extreme: accepted, never crash (run under ASan/UBSan); the
 * moderate ones with distinct x have finite tables. */
static void test_random(void)
{
    static const float probes[] = {-1e30f, -5.0f, -0.01f, 0.0f, 0.3f, 1.0f, 1.5f, 1e30f,
                                   INFINITY, -INFINITY, NAN};
    int finite_ok = 1;
    for (int iter = 0; iter < 300; iter++) {
        lc_curve c;
        lc_curve_init_default(&c);
        const bool extreme = iter % 5 == 4;
        c.count = 2 + (int)(rnd() * (iter % 10 == 0 ? 255 : 8));
        double scale = extreme ? 1e37 : 4.0;
        double x = -scale * rnd();
        for (int i = 0; i < c.count; i++) {
            x += extreme && rnd() < 0.3 ? 0.0 : scale * rnd() / c.count + 1e-3;
            c.points[i].x = (float)x;
            c.points[i].y = (float)(scale * (2 * rnd() - 1));
            c.points[i].handle = (lc_handle)(int)(rnd() * 3);
        }
        c.extend = rnd() < 0.5 ? LC_EXTEND_EXTRAPOLATED : LC_EXTEND_HORIZONTAL;
        c.use_clip = rnd() < 0.5;
        for (int cp = 0; cp < 2; cp++) {
            lc_compat compat = cp ? LC_COMPAT_279 : LC_COMPAT_249;
            if (!lc_curve_update(&c, compat)) {
                CHECK(extreme); /* only extreme x may overflow to non-finite float */
                continue;
            }
            if (!extreme)
                for (int i = 0; i < LC_CURVE_TABLE_SIZE; i++)
                    finite_ok &= isfinite(c.table[i]) != 0;
            for (int p = 0; p < (int)(sizeof probes / sizeof probes[0]); p++)
                (void)lc_curve_evaluate(&c, compat, probes[p]);
        }
    }
    CHECK(finite_ok);
}

int main(void)
{
    test_default_curve();
    test_auto_matches_reference();
    test_auto_steep_reference();
    test_vector_piecewise_linear();
    test_horizontal_and_inner_points();
    test_auto_clamped();
    test_invalid();
    test_random();
    return lc_check_finish();
}
