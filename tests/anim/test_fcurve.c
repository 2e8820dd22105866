/* SPDX-License-Identifier: MIT */
/* The F-Curve evaluator (src/scene/fcurve.c) against two independent sources:
 * 1. Blender 2.79's own FCurve.evaluate() at 401 frames of 9 curves (fcurve_reference.txt,
 *    made by make_fcurve_reference.py with the real Blender 2.79 build; see README.md);
 * 2. a different algorithm written here: the segment's handles corrected by the rule of the
 *    F-Curve docs, then de Casteljau subdivision for x(t) and y(t) and bisection on the
 *    monotone x(t) for t, in double. */
#include <stdbool.h>
#include <stdlib.h>

#include "check.h"
#include "scene/fcurve.h"

static void lerp2(const double a[2], const double b[2], double t, double out[2])
{
    out[0] = a[0] + (b[0] - a[0]) * t;
    out[1] = a[1] + (b[1] - a[1]) * t;
}

/* The point at t of the cubic Bezier p0 … p3 by de Casteljau's construction. */
static void casteljau(const double p[4][2], double t, double out[2])
{
    double a[2], b[2], c[2], d[2], e[2];
    lerp2(p[0], p[1], t, a);
    lerp2(p[1], p[2], t, b);
    lerp2(p[2], p[3], t, c);
    lerp2(a, b, t, d);
    lerp2(b, c, t, e);
    lerp2(d, e, t, out);
}

/* Independent value of a Bezier segment at frame x. */
static double reference_bezier(const lc_keyframe *a, const lc_keyframe *b, double x)
{
    double p[4][2] = {{a->co[0], a->co[1]}, {a->handle_right[0], a->handle_right[1]},
                      {b->handle_left[0], b->handle_left[1]}, {b->co[0], b->co[1]}};
    /* Handle correction: the handles' x extents may add up to at most the segment's length. */
    double l1 = fabs(p[0][0] - p[1][0]), l2 = fabs(p[3][0] - p[2][0]), len = p[3][0] - p[0][0];
    if (l1 + l2 > len) {
        double f = len / (l1 + l2);
        for (int k = 0; k < 2; k++) {
            p[1][k] = p[0][k] + (p[1][k] - p[0][k]) * f;
            p[2][k] = p[3][k] + (p[2][k] - p[3][k]) * f;
        }
    }
    double lo = 0, hi = 1, pt[2];
    for (int i = 0; i < 80; i++) {
        double mid = 0.5 * (lo + hi);
        casteljau(p, mid, pt);
        if (pt[0] < x)
            lo = mid;
        else
            hi = mid;
    }
    casteljau(p, 0.5 * (lo + hi), pt);
    return pt[1];
}

static double reference_value(const lc_fcurve *c, double x)
{
    const lc_keyframe *k = c->keys, *first = &k[0], *last = &k[c->count - 1];
    bool lin = c->extrapolation == LC_FCURVE_EXTRAPOLATE_LINEAR;
    if (x <= first->co[0] || x >= last->co[0]) {
        const lc_keyframe *e = x <= first->co[0] ? first : last;
        if (!lin || e->interpolation == LC_FCURVE_CONSTANT)
            return e->co[1];
        double slope;
        if (e->interpolation == LC_FCURVE_BEZIER) {
            const float *h = e == first ? e->handle_left : e->handle_right;
            if (h[0] == e->co[0])
                return e->co[1];
            slope = ((double)h[1] - e->co[1]) / ((double)h[0] - e->co[0]);
        } else if (c->count == 1) {
            return e->co[1];
        } else {
            const lc_keyframe *o = e == first ? first + 1 : last - 1;
            slope = ((double)o->co[1] - e->co[1]) / ((double)o->co[0] - e->co[0]);
        }
        return e->co[1] + slope * (x - e->co[0]);
    }
    int i = 0;
    while (k[i + 1].co[0] <= x)
        i++;
    if (k[i].interpolation == LC_FCURVE_CONSTANT)
        return k[i].co[1];
    if (k[i].interpolation == LC_FCURVE_LINEAR)
        return k[i].co[1] + ((double)k[i + 1].co[1] - k[i].co[1]) * (x - k[i].co[0]) /
                                ((double)k[i + 1].co[0] - k[i].co[0]);
    return reference_bezier(&k[i], &k[i + 1], x);
}

/* A bound on |dy/dt| in the Bezier segment that holds x (0 elsewhere): 3 × the largest spread
 * of its control values (the corrected handles stay inside the original control hull). The
 * value's float rounding is then a few ulps of t (6e-8 below 1) times this bound. */
static double dy_dt_bound(const lc_fcurve *c, double x)
{
    const lc_keyframe *k = c->keys;
    if (x <= k[0].co[0] || x >= k[c->count - 1].co[0])
        return 0;
    int i = 0;
    while (k[i + 1].co[0] <= x)
        i++;
    if (k[i].interpolation != LC_FCURVE_BEZIER)
        return 0;
    double y[4] = {k[i].co[1], k[i].handle_right[1], k[i + 1].handle_left[1], k[i + 1].co[1]};
    double lo = y[0], hi = y[0];
    for (int j = 1; j < 4; j++) {
        lo = y[j] < lo ? y[j] : lo;
        hi = y[j] > hi ? y[j] : hi;
    }
    return 3 * (hi - lo);
}

static lc_fcurve_interpolation parse_interp(const char *s)
{
    return !strcmp(s, "CONSTANT") ? LC_FCURVE_CONSTANT : !strcmp(s, "LINEAR") ? LC_FCURVE_LINEAR
                                                                             : LC_FCURVE_BEZIER;
}

static void test_blender_reference(void)
{
    const char *dir = getenv("LC_SOURCE_DIR");
    char file[4096];
    snprintf(file, sizeof file, "%s/tests/anim/fcurve_reference.txt", dir ? dir : "..");
    FILE *f = fopen(file, "r");
    CHECK(f != NULL);
    if (!f)
        return;
    char line[512], name[64] = "", word[32];
    lc_keyframe keys[16];
    lc_fcurve c = {0, keys, LC_FCURVE_EXTRAPOLATE_CONSTANT};
    int curves = 0, samples = 0;
    double worst_blender = 0, worst_reference = 0;
    while (fgets(line, sizeof line, f)) {
        double x, y;
        lc_keyframe *k = &keys[c.count];
        if (sscanf(line, "curve %63s %31s", name, word) == 2) {
            c.count = 0;
            c.extrapolation = strcmp(word, "LINEAR") ? LC_FCURVE_EXTRAPOLATE_CONSTANT
                                                     : LC_FCURVE_EXTRAPOLATE_LINEAR;
            curves++;
        } else if (sscanf(line, "key %f %f %f %f %f %f %31s", &k->co[0], &k->co[1],
                          &k->handle_left[0], &k->handle_left[1], &k->handle_right[0],
                          &k->handle_right[1], word) == 7) {
            k->interpolation = parse_interp(word);
            c.count++;
        } else if (sscanf(line, "sample %lf %lf", &x, &y) == 2) {
            float v = lc_fcurve_evaluate(&c, (float)x);
            double r = reference_value(&c, (float)x);
            double scale = fabs(y) > 1 ? fabs(y) : 1;
            if (fabs(v - y) / scale > worst_blender)
                worst_blender = fabs(v - y) / scale;
            if (fabs(v - r) / scale > worst_reference)
                worst_reference = fabs(v - r) / scale;
            /* Blender's value: float rounding only, of the value and of t. */
            double tol = 2e-6 * scale + 4 * 6e-8 * dy_dt_bound(&c, (float)x);
            CHECK_NEAR(v, y, tol);
            CHECK_NEAR(v, r, 2e-4 * scale);   /* the de Casteljau reference in double */
            if (fabs(v - y) > tol || fabs(v - r) > 2e-4 * scale)
                fprintf(stderr, "  curve %s at frame %.9g: %.9g, Blender %.9g, reference %.9g\n",
                        name, x, v, y, r);
            samples++;
        }
    }
    fclose(f);
    CHECK(curves == 9);
    CHECK(samples == 9 * 401);
    printf("Blender reference: %d curves, %d frames; worst |diff| vs Blender %.3g, vs de Casteljau %.3g\n",
           curves, samples, worst_blender, worst_reference);
}

/* Hand-worked values. */
static void test_closed_forms(void)
{
    /* Linear 0 → 10 over frames 1 … 11: 1 a frame; CONSTANT extrapolation holds the ends. */
    lc_keyframe k[2] = {{{1, 0}, {0, 0}, {2, 0}, LC_FCURVE_LINEAR},
                        {{11, 10}, {10, 10}, {12, 10}, LC_FCURVE_LINEAR}};
    lc_fcurve c = {2, k, LC_FCURVE_EXTRAPOLATE_CONSTANT};
    CHECK_NEAR(lc_fcurve_evaluate(&c, 4), 3, 1e-6);
    CHECK_NEAR(lc_fcurve_evaluate(&c, -5), 0, 0);
    CHECK_NEAR(lc_fcurve_evaluate(&c, 20), 10, 0);
    c.extrapolation = LC_FCURVE_EXTRAPOLATE_LINEAR;
    CHECK_NEAR(lc_fcurve_evaluate(&c, -5), -6, 1e-6);
    CHECK_NEAR(lc_fcurve_evaluate(&c, 20), 19, 1e-6);
    /* Bezier with handles at thirds on the straight line: x(t) and y(t) are both linear. */
    lc_keyframe b[2] = {{{0, 0}, {-1, 0}, {1, 2}, LC_FCURVE_BEZIER},
                        {{3, 6}, {2, 4}, {4, 8}, LC_FCURVE_BEZIER}};
    lc_fcurve cb = {2, b, LC_FCURVE_EXTRAPOLATE_CONSTANT};
    CHECK_NEAR(lc_fcurve_evaluate(&cb, 1.5f), 3, 1e-5);
    /* Flat handles (ease in / out): y = 3t² − 2t³ with x = 3t² − 2t³ too when the handles sit
     * at the key's x, so the value at x is x·(6/3)... here x(t) = 3·(3t²−2t³) and y = 6(3t²−2t³):
     * y = 2x exactly. */
    lc_keyframe e[2] = {{{0, 0}, {0, 0}, {0, 0}, LC_FCURVE_BEZIER},
                        {{3, 6}, {3, 6}, {3, 6}, LC_FCURVE_BEZIER}};
    lc_fcurve ce = {2, e, LC_FCURVE_EXTRAPOLATE_CONSTANT};
    CHECK_NEAR(lc_fcurve_evaluate(&ce, 1.0f), 2, 1e-5);
    CHECK_NEAR(lc_fcurve_evaluate(&ce, 2.5f), 5, 1e-5);
    /* The correction: handles 10 and 10 frames long over a 10-frame segment are halved. */
    float v1[2] = {0, 0}, v2[2] = {10, 4}, v3[2] = {0, 2}, v4[2] = {10, 6};
    lc_fcurve_correct_segment(v1, v2, v3, v4);
    CHECK_NEAR(v2[0], 5, 1e-6);
    CHECK_NEAR(v2[1], 2, 1e-6);
    CHECK_NEAR(v3[0], 5, 1e-6);
    CHECK_NEAR(v3[1], 4, 1e-6);
    /* The cubic solve: x(t) = t for controls 0, 1/3, 2/3, 1 → t = x. */
    float t[3];
    CHECK(lc_fcurve_solve_cubic(0.25, 0, 1.0 / 3, 2.0 / 3, 1, t) >= 1);
    CHECK_NEAR(t[0], 0.25, 1e-6);
    /* A single key is a constant, whatever the extrapolation, unless Bezier with LINEAR. */
    lc_keyframe s = {{5, 2}, {4, 1}, {6, 3}, LC_FCURVE_BEZIER};
    lc_fcurve cs = {1, &s, LC_FCURVE_EXTRAPOLATE_LINEAR};
    CHECK_NEAR(lc_fcurve_evaluate(&cs, 8), 5, 1e-6);
    CHECK_NEAR(lc_fcurve_evaluate(&cs, 5), 2, 0);
    cs.extrapolation = LC_FCURVE_EXTRAPOLATE_CONSTANT;
    CHECK_NEAR(lc_fcurve_evaluate(&cs, 8), 2, 0);
}

int main(void)
{
    test_closed_forms();
    test_blender_reference();
    return lc_check_finish();
}
