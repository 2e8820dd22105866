/* SPDX-License-Identifier: MIT */
/* The BI camera: viewplane, pixel size, primary rays and the inverse projection.
 *
 * Reproduces 2.79 `BKE_camera_params_compute_viewplane` (2.49 `RE_SetCamera`) and
 * `calc_view_vector` / `shade_input_calc_viewco` (bi-lamp-model.md §8). Pure functions over
 * plain structs; single precision, as BI computed. Square pixels (BI's ycor = yasp/xasp = 1).
 *
 * Pixel positions come in two conventions:
 *   BI (xs, ys):     continuous, x right, ys = 0 at the BOTTOM edge, ys = height at the top.
 *   image (x, y):    continuous, x right, y = 0 at the TOP edge (output rows, row 0 on top).
 * They are related by xs = x, ys = height − y. Pixel (px, py) of the output image covers
 * [px, px+1) × [py, py+1); its sub-sample with BI jitter (jx, jy) (y up) sits at
 * xs = px + 0.5 + jx, ys = (height − 1 − py) + 0.5 + jy (lc_camera_sample_position). */
#ifndef LC_RENDER_CAMERA_H
#define LC_RENDER_CAMERA_H

#include <stdbool.h>

#include "core/vec.h"
#include "lucerna/status.h"
#include "scene/scene.h"

/* Projection and sensor fit are the scene's lc_camera_type and lc_sensor_fit (values are
 * Blender's DNA). */

/* What one unit of lens shift is worth, in pixels. */
typedef enum lc_camera_shift_unit {
    LC_CAMERA_SHIFT_MAX_SIZE = 0, /* 2.49 RE_SetCamera: shift × max(width, height) */
    LC_CAMERA_SHIFT_VIEWFAC = 1   /* 2.79: shift × the fitted dimension (viewfac) */
} lc_camera_shift_unit;

/* Inputs, as the scene gives them. */
typedef struct lc_camera_params {
    lc_camera_type type;
    float lens;                          /* mm, perspective */
    float sensor_width, sensor_height;   /* mm */
    lc_sensor_fit sensor_fit;
    float ortho_scale;                   /* BU across the fitted dimension */
    float shift_x, shift_y;
    float clip_start, clip_end;          /* distances along the camera's −Z */
    lc_mat4 world_from_camera;           /* camera object matrix; scale is removed (BI normalises it) */
    int width, height;                   /* output size in pixels (after the percentage) */
    lc_camera_shift_unit shift_unit;
} lc_camera_params;

/* Derived state. Camera space: eye at the origin, looking down −Z, +Y up. */
typedef struct lc_camera {
    lc_camera_type type;
    int width, height;
    bool fit_vertical;        /* the resolved sensor fit */
    float viewfac;            /* pixels across the fitted dimension: width or height (ycor = 1) */
    float pixsize;            /* camera-space size of one pixel: on the plane z = −clip_start
                                 (perspective) or anywhere (ortho) */
    float viewplane_xmin, viewplane_xmax, viewplane_ymin, viewplane_ymax; /* pixsize units applied */
    float clip_start, clip_end;
    lc_mat4 world_from_camera; /* rigid: axes normalised */
    lc_mat4 camera_from_world;
} lc_camera;

/* A ray origin + t·dir with t in [t_min, t_max]; dir is unit length. For perspective rays
 * the interval is the clip range converted to t (t = z_dist / cos θ, cos θ = −dir.z). */
typedef struct lc_camera_ray {
    lc_vec3 origin;
    lc_vec3 dir;
    float t_min, t_max;
} lc_camera_ray;

/* Fills `params` with the code defaults of a new camera (BKE_camera_init): PERSP, lens 35,
 * sensor 32 × 18, AUTO fit, ortho_scale 6, no shift, clip 0.1 … 100, identity placement,
 * 800 × 600, the 2.49 shift unit. */
void lc_camera_params_default(lc_camera_params *params);

/* Computes the viewplane and pixel size. Returns LC_ERROR_INVALID (diag path "camera.<key>")
 * for a non-finite or out-of-range value, a size < 1 or a singular matrix; `cam` is then
 * unspecified. Thread safety: pure. */
lc_status lc_camera_init(lc_camera *cam, const lc_camera_params *params, lc_diag *diag);

/* The BI position (xs, ys) of the output pixel (px, py) (row 0 on top) displaced by the
 * sub-sample offset (jx, jy) in BI's convention (y up), e.g. an OSA jitter or a centLut
 * value; (0, 0) is the pixel centre. */
void lc_camera_sample_position(const lc_camera *cam, int px, int py, float jx, float jy,
                               float *xs, float *ys);

/* The primary ray through BI position (xs, ys), matching `calc_view_vector`:
 * perspective: origin at the eye, dir ∝ (vp.xmin + xs/width·vp.w, vp.ymin + ys/height·vp.h,
 *              −clip_start);
 * ortho:       origin on the camera plane z = 0 under the viewplane point (BI takes the
 *              ortho shading point from the view plane, `shade_input_calc_viewco`), dir −Z,
 *              t in [clip_start, clip_end].
 * Either output may be NULL. The world ray has the same t interval (the matrix is rigid). */
void lc_camera_ray_at(const lc_camera *cam, float xs, float ys, lc_camera_ray *ray_camera,
                      lc_camera_ray *ray_world);

/* Projects a world point to BI position (xs, ys); `depth` (may be NULL) receives its distance
 * in front of the camera along −Z. Returns false, leaving the outputs untouched, when a
 * perspective point is not in front of the eye (depth ≤ 0). Clipping is not applied. */
bool lc_camera_project(const lc_camera *cam, lc_vec3 p_world, float *xs, float *ys,
                       float *depth);

/* As lc_camera_project, in image coordinates (y down): the point lies in output pixel
 * (floor(x), floor(y)) when that is inside [0, width) × [0, height). */
bool lc_camera_project_image(const lc_camera *cam, lc_vec3 p_world, float *x, float *y,
                             float *depth);

#endif
