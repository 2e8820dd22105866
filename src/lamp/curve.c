/* SPDX-License-Identifier: MIT */
/* Blender's CurveMapping with one curve, as the lamp's Custom Curve falloff uses it
 * (bi-lamp-model.md §5). Matches `curvemap_make_table`, `calchandle_curvemap`,
 * `correct_bezpart`, `forward_diff_bezier`, `curvemap_calc_extend`, `curvemap_evaluateF` and
 * `curvemapping_evaluateF` of colortools.c (2.49 and 2.79), in single precision with the same
 * operation order, so the 257-entry table agrees with Blender's to the last bit or so.
 *
 * Unlike Blender this builds the table without allocating: the Bézier polyline
 * ((count − 1)·32 points) is generated one segment at a time while the equal-x resampling
 * walks over it, which visits the points in the same order as Blender's array walk. */
#include "lucerna/lamp.h"

#include <float.h>
#include <math.h>
#include <string.h>

enum {
    CM_RESOL = 32,  /* Bézier points per segment, t = 0 … 1 inclusive */
    CM_TABLE = 256  /* table intervals; LC_CURVE_TABLE_SIZE = CM_TABLE + 1 */
};
#define CM_TABLEDIV (1.0f / 256.0f)

/* BezTriple handle types, reduced to the three a curve point can have. */
typedef enum bez_type { BEZ_AUTO, BEZ_VECT, BEZ_AUTO_ANIM } bez_type;

/* One BezTriple: vec[0] = h1 (left handle), vec[1] = p, vec[2] = h2 (right handle). */
typedef struct bez_knot {
    float h1[2], p[2], h2[2];
    bez_type type;
} bez_knot;

static float len2f(float x, float y) { return sqrtf(x * x + y * y); }

/* Matches `calchandle_curvemap`. A missing neighbour is the mirror image of the other one;
 * AUTO handles follow the bisector of the two unit chords with Blender's 2.5614 length
 * divisor; AUTO_ANIM (AUTO_CLAMPED) additionally flattens interior extrema and keeps the
 * handles within the neighbours' y; VECTOR handles sit 1/3 along the chords. Handles that
 * are not computed stay where they are (Blender's calloc'ed zeros). */
static void calc_handle(bez_knot *k, const bez_knot *prev, const bez_knot *next, lc_compat compat)
{
    const float *p2 = k->p;
    float p1[2], p3[2];
    if (prev) {
        p1[0] = prev->p[0];
        p1[1] = prev->p[1];
    } else {
        p1[0] = 2.0f * p2[0] - next->p[0];
        p1[1] = 2.0f * p2[1] - next->p[1];
    }
    if (next) {
        p3[0] = next->p[0];
        p3[1] = next->p[1];
    } else {
        p3[0] = 2.0f * p2[0] - prev->p[0];
        p3[1] = 2.0f * p2[1] - prev->p[1];
    }

    const float da[2] = {p2[0] - p1[0], p2[1] - p1[1]};
    const float db[2] = {p3[0] - p2[0], p3[1] - p2[1]};
    float len_a = len2f(da[0], da[1]);
    float len_b = len2f(db[0], db[1]);
    if (len_a == 0.0f) len_a = 1.0f;
    if (len_b == 0.0f) len_b = 1.0f;

    if (k->type == BEZ_AUTO || k->type == BEZ_AUTO_ANIM) {
        const float t[2] = {db[0] / len_b + da[0] / len_a, db[1] / len_b + da[1] / len_a};
        const float len = len2f(t[0], t[1]) * 2.5614f;
        if (len != 0.0f) {
            const float fa = len_a / len, fb = len_b / len;
            k->h1[0] = p2[0] - t[0] * fa;
            k->h1[1] = p2[1] - t[1] * fa;
            k->h2[0] = p2[0] + t[0] * fb;
            k->h2[1] = p2[1] + t[1] * fb;
            if (k->type == BEZ_AUTO_ANIM && prev && next) {
                const float yd1 = prev->p[1] - p2[1];
                const float yd2 = next->p[1] - p2[1];
                if ((yd1 <= 0.0f && yd2 <= 0.0f) || (yd1 >= 0.0f && yd2 >= 0.0f)) {
                    /* local extremum: horizontal handles */
                    k->h1[1] = p2[1];
                    k->h2[1] = p2[1];
                } else if (yd1 <= 0.0f) { /* rising through p */
                    if (prev->p[1] > k->h1[1]) k->h1[1] = prev->p[1];
                    if (next->p[1] < k->h2[1]) k->h2[1] = next->p[1];
                } else {                  /* falling through p */
                    if (prev->p[1] < k->h1[1]) k->h1[1] = prev->p[1];
                    if (next->p[1] > k->h2[1]) k->h2[1] = next->p[1];
                }
            }
        }
    }

    if (k->type == BEZ_VECT) {
        if (compat == LC_COMPAT_279) { /* madd_v2_v2v2fl(h, p, d, ±1/3f) */
            const float third = 1.0f / 3.0f;
            k->h1[0] = p2[0] + da[0] * -third;
            k->h1[1] = p2[1] + da[1] * -third;
            k->h2[0] = p2[0] + db[0] * third;
            k->h2[1] = p2[1] + db[1] * third;
        } else { /* 2.49: d /= 3.0, then p ∓ d */
            k->h1[0] = p2[0] - da[0] / 3.0f;
            k->h1[1] = p2[1] - da[1] / 3.0f;
            k->h2[0] = p2[0] + db[0] / 3.0f;
            k->h2[1] = p2[1] + db[1] / 3.0f;
        }
    }
}

/* The end-handle correction of `curvemap_make_table` (curves with more than 2 points, plain
 * AUTO ends only): aim the end handle at the neighbour's nearer handle, with its x clipped
 * so the handle cannot point backwards, keeping the handle's length. `toward` is the
 * neighbour's handle; `sign` is +1 for the first point (x clipped from below), −1 for the
 * last. `out` is the handle on the curve side, `back` its opposite. */
static void reaim_end(bez_knot *k, const float toward[2], float sign, float *out, float *back)
{
    const float hlen = len2f(k->p[0] - out[0], k->p[1] - out[1]);
    float v[2] = {toward[0], toward[1]};
    if (sign > 0.0f ? v[0] < k->p[0] : v[0] > k->p[0])
        v[0] = k->p[0];
    v[0] -= k->p[0];
    v[1] -= k->p[1];
    const float nlen = len2f(v[0], v[1]);
    if (nlen > FLT_EPSILON) {
        const float s = hlen / nlen;
        v[0] *= s;
        v[1] *= s;
        out[0] = v[0] + k->p[0];
        out[1] = v[1] + k->p[1];
        back[0] = k->p[0] - v[0];
        back[1] = k->p[1] - v[1];
    }
}

/* Matches `correct_bezpart`: the two handles' x extents may not exceed the segment's x span
 * (that would make the curve loop back); if they do, both are scaled by span / sum. */
static void correct_bezpart(const float v1[2], float v2[2], float v3[2], const float v4[2])
{
    const float h1[2] = {v1[0] - v2[0], v1[1] - v2[1]};
    const float h2[2] = {v4[0] - v3[0], v4[1] - v3[1]};
    const float len = v4[0] - v1[0];
    const float len1 = fabsf(h1[0]);
    const float len2 = fabsf(h2[0]);
    if (len1 + len2 == 0.0f)
        return;
    if (len1 + len2 > len) {
        const float fac = len / (len1 + len2);
        v2[0] = v1[0] - fac * h1[0];
        v2[1] = v1[1] - fac * h1[1];
        v3[0] = v4[0] - fac * h2[0];
        v3[1] = v4[1] - fac * h2[1];
    }
}

/* Matches `forward_diff_bezier`: the cubic Bézier q0…q3 at t = a/it, a = 0 … it, by forward
 * differences (the accumulated rounding is part of Blender's table). */
static void forward_diff_bezier(float q0, float q1, float q2, float q3, float *p, int it, int stride)
{
    float f = (float)it;
    const float rt0 = q0;
    const float rt1 = 3.0f * (q1 - q0) / f;
    f *= f;
    const float rt2 = 3.0f * (q0 - 2.0f * q1 + q2) / f;
    f *= (float)it;
    const float rt3 = (q3 - q0 + 3.0f * (q1 - q2)) / f;

    float d0 = rt0, d1 = rt1 + rt2 + rt3, d2 = 2.0f * rt2 + 6.0f * rt3;
    const float d3 = 6.0f * rt3;
    for (int a = 0; a <= it; a++) {
        *p = d0;
        p += stride;
        d0 += d1;
        d1 += d2;
        d2 += d3;
    }
}

/* Sequential access to the Bézier polyline, point k = segment k / 32, sample k % 32. */
typedef struct bez_walk {
    bez_knot *knots;
    int total;                 /* (count − 1)·CM_RESOL points */
    int k;                     /* index of cur */
    float seg[CM_RESOL][2];    /* the segment holding point k */
    float cur[2], prev[2];     /* points k and k − 1 */
} bez_walk;

static void walk_make_segment(bez_walk *w, int s)
{
    bez_knot *a = &w->knots[s], *b = &w->knots[s + 1];
    correct_bezpart(a->p, a->h2, b->h1, b->p);
    forward_diff_bezier(a->p[0], a->h2[0], b->h1[0], b->p[0], &w->seg[0][0], CM_RESOL - 1, 2);
    forward_diff_bezier(a->p[1], a->h2[1], b->h1[1], b->p[1], &w->seg[0][1], CM_RESOL - 1, 2);
}

static void walk_advance(bez_walk *w)
{
    w->prev[0] = w->cur[0];
    w->prev[1] = w->cur[1];
    w->k++;
    const int j = w->k % CM_RESOL;
    if (j == 0)
        walk_make_segment(w, w->k / CM_RESOL);
    w->cur[0] = w->seg[j][0];
    w->cur[1] = w->seg[j][1];
}

/* Matches `curvemap_calc_extend`: y for an x presumed outside [first.x, last.x]. Horizontal
 * extension returns the end value; extrapolation follows the unit end direction (a vertical
 * direction gives ±10000). Blender returns 0 for an x that is inside after all. */
static float calc_extend(const lc_curve *c, float x, const float first[2], const float last[2])
{
    if (x <= first[0]) {
        if (c->extend != LC_EXTEND_EXTRAPOLATED)
            return first[1];
        if (c->ext_in[0] == 0.0f)
            return first[1] + c->ext_in[1] * 10000.0f;
        return first[1] + c->ext_in[1] * (x - first[0]) / c->ext_in[0];
    }
    if (x >= last[0]) {
        if (c->extend != LC_EXTEND_EXTRAPOLATED)
            return last[1];
        if (c->ext_out[0] == 0.0f)
            return last[1] - c->ext_out[1] * 10000.0f;
        return last[1] + c->ext_out[1] * (x - last[0]) / c->ext_out[0];
    }
    return 0.0f;
}

static void set_unusable(lc_curve *c)
{
    c->table_min = 0.0f;
    c->table_max = 1.0f;
    for (int i = 0; i < LC_CURVE_TABLE_SIZE; i++)
        c->table[i] = 0.0f;
    /* horizontal end directions, so extrapolation keeps the constant 0 */
    c->ext_in[0] = -1.0f;
    c->ext_in[1] = 0.0f;
    c->ext_out[0] = -1.0f;
    c->ext_out[1] = 0.0f;
}

static bool curve_valid(const lc_curve *c)
{
    if (c->count < 2 || c->count > LC_CURVE_MAX_POINTS)
        return false;
    if (c->extend != LC_EXTEND_EXTRAPOLATED && c->extend != LC_EXTEND_HORIZONTAL)
        return false;
    for (int i = 0; i < c->count; i++) {
        const lc_curve_point *pt = &c->points[i];
        if (!isfinite(pt->x) || !isfinite(pt->y))
            return false;
        if (pt->handle != LC_HANDLE_AUTO && pt->handle != LC_HANDLE_VECTOR &&
            pt->handle != LC_HANDLE_AUTO_CLAMPED)
            return false;
        if (i > 0 && pt->x < c->points[i - 1].x)
            return false;
    }
    return true;
}

/* The table step and its inverse (`cuma->range`), computed the same way for build and
 * evaluation. */
static float table_step(const lc_curve *c) { return CM_TABLEDIV * (c->table_max - c->table_min); }

bool lc_curve_update(lc_curve *curve, lc_compat compat)
{
    if (!curve_valid(curve)) {
        set_unusable(curve);
        return false;
    }
    const int n = curve->count;
    bez_knot knots[LC_CURVE_MAX_POINTS];
    memset(knots, 0, sizeof(bez_knot) * (size_t)n);

    /* The table spans the clip rect's x range (0 … 1), widened to all points. */
    float tmin = 0.0f, tmax = 1.0f;
    for (int a = 0; a < n; a++) {
        const lc_curve_point *pt = &curve->points[a];
        tmin = pt->x < tmin ? pt->x : tmin;
        tmax = pt->x > tmax ? pt->x : tmax;
        knots[a].p[0] = pt->x;
        knots[a].p[1] = pt->y;
        if (pt->handle == LC_HANDLE_VECTOR)
            knots[a].type = BEZ_VECT;
        else if (pt->handle == LC_HANDLE_AUTO_CLAMPED && compat == LC_COMPAT_279)
            knots[a].type = BEZ_AUTO_ANIM;
        else /* 2.49 has no AUTO_CLAMPED: it reads as AUTO */
            knots[a].type = BEZ_AUTO;
    }
    curve->table_min = tmin;
    curve->table_max = tmax;

    for (int a = 0; a < n; a++)
        calc_handle(&knots[a], a > 0 ? &knots[a - 1] : NULL, a < n - 1 ? &knots[a + 1] : NULL, compat);

    /* Instead of pointing at the neighbouring point, the end handles point at the nearer
     * handle of the neighbour. */
    if (n > 2) {
        if (knots[0].type == BEZ_AUTO)
            reaim_end(&knots[0], knots[1].h1, 1.0f, knots[0].h2, knots[0].h1);
        if (knots[n - 1].type == BEZ_AUTO)
            reaim_end(&knots[n - 1], knots[n - 2].h2, -1.0f, knots[n - 1].h1, knots[n - 1].h2);
    }

    /* Unit extrapolation directions: ext_in along the first left handle, ext_out from the
     * last right handle back to the point (correct_bezpart touches neither handle). */
    float e0 = knots[0].h1[0] - knots[0].p[0], e1 = knots[0].h1[1] - knots[0].p[1];
    float r = len2f(e0, e1);
    curve->ext_in[0] = e0 / r;
    curve->ext_in[1] = e1 / r;
    e0 = knots[n - 1].p[0] - knots[n - 1].h2[0];
    e1 = knots[n - 1].p[1] - knots[n - 1].h2[1];
    r = len2f(e0, e1);
    curve->ext_out[0] = e0 / r;
    curve->ext_out[1] = e1 / r;

    /* Resample to CM_TABLE + 1 equal x steps: for each x take the first polyline point with
     * a larger x and interpolate linearly from its predecessor; x before the first or from
     * the last point on is extended. */
    bez_walk w;
    w.knots = knots;
    w.total = (n - 1) * CM_RESOL;
    w.k = 0;
    walk_make_segment(&w, 0);
    w.cur[0] = w.seg[0][0];
    w.cur[1] = w.seg[0][1];
    w.prev[0] = w.cur[0];
    w.prev[1] = w.cur[1];
    const float first[2] = {w.cur[0], w.cur[1]};

    const float step = table_step(curve);
    for (int a = 0; a <= CM_TABLE; a++) {
        const float x = tmin + step * (float)a;
        while (x >= w.cur[0] && w.k != w.total - 1)
            walk_advance(&w);
        if (w.k == 0 || (w.k == w.total - 1 && x >= w.cur[0])) {
            /* at k == 0 only `first` can be used; at the end `cur` is the last point */
            curve->table[a] = calc_extend(curve, x, first, w.cur);
        } else {
            float fac1 = w.cur[0] - w.prev[0];
            const float fac2 = w.cur[0] - x;
            fac1 = fac1 > FLT_EPSILON ? fac2 / fac1 : 0.0f;
            curve->table[a] = fac1 * w.prev[1] + (1.0f - fac1) * w.cur[1];
        }
    }
    return true;
}

/* Matches `curvemap_evaluateF` (table lookup, extension outside it) and, for 2.79, the clip of
 * `curvemapping_evaluateF` to curr.y = [0, 1]. A NaN x reads table[0], which is what Blender
 * does on x86, where (int)NaN is INT_MIN. */
float lc_curve_evaluate(const lc_curve *curve, lc_compat compat, float x)
{
    const float step = table_step(curve);
    const float range = 1.0f / step;
    float fi = (x - curve->table_min) * range;
    float v;
    if (fi < 0.0f || fi > (float)CM_TABLE) {
        const float first[2] = {curve->table_min + step * 0.0f, curve->table[0]};
        const float last[2] = {curve->table_min + step * (float)CM_TABLE, curve->table[CM_TABLE]};
        v = calc_extend(curve, x, first, last);
    } else if (isnan(fi)) {
        v = curve->table[0];
    } else {
        const int i = (int)fi;
        if (i >= CM_TABLE) {
            v = curve->table[CM_TABLE];
        } else {
            fi -= (float)i;
            v = (1.0f - fi) * curve->table[i] + fi * curve->table[i + 1];
        }
    }
    if (compat == LC_COMPAT_279 && curve->use_clip) {
        if (v < 0.0f)
            v = 0.0f;
        else if (v > 1.0f)
            v = 1.0f;
    }
    return v;
}

void lc_curve_init_default(lc_curve *curve)
{
    memset(curve, 0, sizeof *curve);
    curve->count = 2;
    curve->points[0] = (lc_curve_point){0.0f, 1.0f, LC_HANDLE_AUTO};
    curve->points[1] = (lc_curve_point){1.0f, 0.0f, LC_HANDLE_AUTO};
    curve->extend = LC_EXTEND_EXTRAPOLATED;
    curve->use_clip = true;
    /* AUTO handles only: the table is the same for either release. */
    lc_curve_update(curve, LC_COMPAT_249);
}
