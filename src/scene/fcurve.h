/* SPDX-License-Identifier: MIT */
/* F-Curves as Blender 2.5x–2.79 evaluates them (docs/animation.md): keyframes with a centre
 * `co` and two handles, the segment after a keyframe interpolated by that keyframe's
 * CONSTANT, LINEAR or BEZIER mode, CONSTANT or LINEAR extrapolation outside the keys. A
 * Bezier segment first gets Blender's handle correction (the handles are shortened
 * together, keeping their directions, until their x extents fit inside the segment), then x
 * → t is the first root in [0, 1] of the cubic x(t) = frame, found in closed form
 * (Cardano / trigonometric), and the value is y(t). All in float like Blender's keyframes,
 * the cubic's coefficients in double. */
#ifndef LC_SCENE_FCURVE_H
#define LC_SCENE_FCURVE_H

typedef enum lc_fcurve_interpolation {
    LC_FCURVE_CONSTANT = 0,
    LC_FCURVE_LINEAR = 1,
    LC_FCURVE_BEZIER = 2
} lc_fcurve_interpolation;

typedef enum lc_fcurve_extrapolation {
    LC_FCURVE_EXTRAPOLATE_CONSTANT = 0,
    LC_FCURVE_EXTRAPOLATE_LINEAR = 1
} lc_fcurve_extrapolation;

typedef struct lc_keyframe {
    float co[2];            /* (frame, value) */
    float handle_left[2];
    float handle_right[2];
    lc_fcurve_interpolation interpolation; /* of the segment from this key to the next */
} lc_keyframe;

typedef struct lc_fcurve {
    int count;              /* >= 1, keys sorted by strictly increasing co[0] */
    lc_keyframe *keys;
    lc_fcurve_extrapolation extrapolation;
} lc_fcurve;

/* The curve's value at `frame`. */
float lc_fcurve_evaluate(const lc_fcurve *curve, float frame);

/* Blender's correction of one Bezier segment from v1 (key centre) with handle v2 to v4 (next
 * centre) with handle v3: when the handles' x extents |v1-v2| + |v4-v3| exceed the segment's
 * v4-v1, both handle vectors are scaled by segment / (sum). Exposed for tests. */
void lc_fcurve_correct_segment(const float v1[2], float v2[2], float v3[2], const float v4[2]);

/* The roots t in [0, 1] (with Blender's tolerance: -1e-10 … 1.000001) of the Bezier cubic with
 * control values q0 … q3 equal to x, in Blender's order; returns their count (0 … 3). */
int lc_fcurve_solve_cubic(double x, double q0, double q1, double q2, double q3, float roots[3]);

#endif
