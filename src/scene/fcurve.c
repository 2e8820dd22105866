/* SPDX-License-Identifier: MIT */
/* F-Curve evaluation (fcurve.h). */
#include "scene/fcurve.h"

#include <float.h>
#include <stdbool.h>
#include <math.h>

void lc_fcurve_correct_segment(const float v1[2], float v2[2], float v3[2], const float v4[2])
{
    float h1[2] = {v1[0] - v2[0], v1[1] - v2[1]};
    float h2[2] = {v4[0] - v3[0], v4[1] - v3[1]};
    float len = v4[0] - v1[0];
    float len1 = fabsf(h1[0]), len2 = fabsf(h2[0]);
    if (len1 + len2 == 0.0f)
        return;
    if (len1 + len2 > len) {
        float fac = len / (len1 + len2);
        v2[0] = v1[0] - fac * h1[0];
        v2[1] = v1[1] - fac * h1[1];
        v3[0] = v4[0] - fac * h2[0];
        v3[1] = v4[1] - fac * h2[1];
    }
}

/* A real cube root that keeps the sign. */
static double cube_root(double d)
{
    if (d == 0.0)
        return 0.0;
    return d < 0.0 ? -exp(log(-d) / 3.0) : exp(log(d) / 3.0);
}

static int keep(float *roots, int n, double t)
{
    roots[n] = (float)t;
    return roots[n] >= -1.0e-10 && roots[n] <= 1.000001f ? n + 1 : n;
}

int lc_fcurve_solve_cubic(double x, double q0, double q1, double q2, double q3, float roots[3])
{
    double c0 = q0 - x;
    double c1 = 3.0 * (q1 - q0);
    double c2 = 3.0 * (q0 - 2.0 * q1 + q2);
    double c3 = q3 - q0 + 3.0 * (q1 - q2);
    int n = 0;
    if (c3 != 0.0) {
        /* Depressed cubic t = u - a: u^3 + 3 p u + 2 q = 0. */
        double a = c2 / c3 / 3.0, b = c1 / c3, c = c0 / c3;
        double p = b / 3.0 - a * a;
        double q = (2.0 * a * a * a - a * b + c) / 2.0;
        double d = q * q + p * p * p;
        if (d > 0.0) {
            double s = sqrt(d);
            return keep(roots, 0, cube_root(-q + s) + cube_root(-q - s) - a);
        }
        if (d == 0.0) {
            double s = cube_root(-q);
            n = keep(roots, n, 2.0 * s - a);
            return keep(roots, n, -s - a);
        }
        double phi = acos(-q / sqrt(-(p * p * p)));
        double s = sqrt(-p), cp = cos(phi / 3.0), sq = sqrt(3.0 - 3.0 * cp * cp);
        n = keep(roots, n, 2.0 * s * cp - a);
        n = keep(roots, n, -s * (cp + sq) - a);
        return keep(roots, n, -s * (cp - sq) - a);
    }
    if (c2 != 0.0) {
        double disc = c1 * c1 - 4.0 * c2 * c0;
        if (disc > 0.0) {
            disc = sqrt(disc);
            n = keep(roots, n, (-c1 - disc) / (2.0 * c2));
            return keep(roots, n, (-c1 + disc) / (2.0 * c2));
        }
        if (disc == 0.0)
            return keep(roots, 0, -c1 / (2.0 * c2));
        return 0;
    }
    if (c1 != 0.0)
        return keep(roots, 0, -c0 / c1);
    if (c0 == 0.0) {
        roots[0] = 0.0f;
        return 1;
    }
    return 0;
}

/* y(t) of the Bezier cubic with control values f1 … f4, in float. */
static float bezier_value(float f1, float f2, float f3, float f4, float t)
{
    float c0 = f1, c1 = 3.0f * (f2 - f1), c2 = 3.0f * (f1 - 2.0f * f2 + f3);
    float c3 = f4 - f1 + 3.0f * (f2 - f3);
    return c0 + t * c1 + t * t * c2 + t * t * t * c3;
}

/* The straight line through a key with slope (dy / dx), or the key's value when dx is 0. */
static float along(const float key[2], float dx, float dy, float offset)
{
    return dx != 0.0f ? key[1] + (dy / dx) * offset : key[1];
}

static float segment(const lc_keyframe *a, const lc_keyframe *b, float frame)
{
    switch (a->interpolation) {
    case LC_FCURVE_CONSTANT:
        return a->co[1];
    case LC_FCURVE_LINEAR:
        return a->co[1] + (b->co[1] - a->co[1]) * ((frame - a->co[0]) / (b->co[0] - a->co[0]));
    case LC_FCURVE_BEZIER:
    default:
        break;
    }
    float v1[2] = {a->co[0], a->co[1]}, v2[2] = {a->handle_right[0], a->handle_right[1]};
    float v3[2] = {b->handle_left[0], b->handle_left[1]}, v4[2] = {b->co[0], b->co[1]};
    if (fabsf(v1[1] - v4[1]) < FLT_EPSILON && fabsf(v2[1] - v3[1]) < FLT_EPSILON &&
        fabsf(v3[1] - v4[1]) < FLT_EPSILON)
        return v1[1];
    lc_fcurve_correct_segment(v1, v2, v3, v4);
    float t[3];
    if (lc_fcurve_solve_cubic(frame, v1[0], v2[0], v3[0], v4[0], t) == 0)
        return 0.0f; /* Blender's value when the solve finds no root */
    return bezier_value(v1[1], v2[1], v3[1], v4[1], t[0]);
}

float lc_fcurve_evaluate(const lc_fcurve *curve, float frame)
{
    const lc_keyframe *first = &curve->keys[0], *last = &curve->keys[curve->count - 1];
    bool linear = curve->extrapolation == LC_FCURVE_EXTRAPOLATE_LINEAR;
    if (frame <= first->co[0]) {
        if (!linear || first->interpolation == LC_FCURVE_CONSTANT)
            return first->co[1];
        float offset = frame - first->co[0];
        if (first->interpolation == LC_FCURVE_BEZIER)
            return along(first->co, first->co[0] - first->handle_left[0],
                         first->co[1] - first->handle_left[1], offset);
        if (curve->count == 1)
            return first->co[1];
        return along(first->co, first[1].co[0] - first->co[0], first[1].co[1] - first->co[1], offset);
    }
    if (frame >= last->co[0]) {
        if (!linear || last->interpolation == LC_FCURVE_CONSTANT)
            return last->co[1];
        float offset = frame - last->co[0];
        if (last->interpolation == LC_FCURVE_BEZIER)
            return along(last->co, last->handle_right[0] - last->co[0],
                         last->handle_right[1] - last->co[1], offset);
        if (curve->count == 1)
            return last->co[1];
        return along(last->co, last->co[0] - last[-1].co[0], last->co[1] - last[-1].co[1], offset);
    }
    /* first < frame < last: the key a with a.x <= frame < next.x (binary search). */
    int lo = 0, hi = curve->count - 1;
    while (hi - lo > 1) {
        int mid = lo + (hi - lo) / 2;
        if (curve->keys[mid].co[0] <= frame)
            lo = mid;
        else
            hi = mid;
    }
    return segment(&curve->keys[lo], &curve->keys[hi], frame);
}
