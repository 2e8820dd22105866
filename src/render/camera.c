/* SPDX-License-Identifier: MIT */
/* The BI camera (bi-lamp-model.md §8): 2.79 `BKE_camera_params_compute_viewplane`,
 * 2.49 `RE_SetCamera`, and the primary ray of `calc_view_vector`. */
#include "render/camera.h"

#include <math.h>
#include <stddef.h>

#include "core/diag.h"

void lc_camera_params_default(lc_camera_params *params)
{
    params->type = LC_CAMERA_PERSP;
    params->lens = 35.0f;
    params->sensor_width = 32.0f;
    params->sensor_height = 18.0f;
    params->sensor_fit = LC_SENSOR_FIT_AUTO;
    params->ortho_scale = 6.0f;
    params->shift_x = 0.0f;
    params->shift_y = 0.0f;
    params->clip_start = 0.1f;
    params->clip_end = 100.0f;
    params->world_from_camera = lc_mat4_identity();
    params->width = 800;
    params->height = 600;
    params->shift_unit = LC_CAMERA_SHIFT_MAX_SIZE;
}

static lc_vec3 column(const lc_mat4 *m, int c) { return lc_v3(m->m[c][0], m->m[c][1], m->m[c][2]); }

static void set_column(lc_mat4 *m, int c, lc_vec3 v, float w)
{
    m->m[c][0] = v.x;
    m->m[c][1] = v.y;
    m->m[c][2] = v.z;
    m->m[c][3] = w;
}

/* Normalises the three axes (BI's `normalize_m4` / 2.49 `Mat4Ortho` on the camera matrix, so
 * an object scale never changes the view) and inverts the affine map. */
static bool rigid_pair(const lc_mat4 *in, lc_mat4 *fwd, lc_mat4 *inv)
{
    lc_vec3 a = lc_v3_normalize(column(in, 0));
    lc_vec3 b = lc_v3_normalize(column(in, 1));
    lc_vec3 c = lc_v3_normalize(column(in, 2));
    lc_vec3 t = column(in, 3);
    float det = lc_v3_dot(a, lc_v3_cross(b, c));
    if (!(fabsf(det) > 1e-6f))
        return false;
    *fwd = lc_mat4_identity();
    set_column(fwd, 0, a, 0.0f);
    set_column(fwd, 1, b, 0.0f);
    set_column(fwd, 2, c, 0.0f);
    set_column(fwd, 3, t, 1.0f);
    /* Rows of the inverse of [a b c] are (b×c, c×a, a×b) / det. */
    lc_vec3 r0 = lc_v3_scale(lc_v3_cross(b, c), 1.0f / det);
    lc_vec3 r1 = lc_v3_scale(lc_v3_cross(c, a), 1.0f / det);
    lc_vec3 r2 = lc_v3_scale(lc_v3_cross(a, b), 1.0f / det);
    *inv = lc_mat4_identity();
    set_column(inv, 0, lc_v3(r0.x, r1.x, r2.x), 0.0f);
    set_column(inv, 1, lc_v3(r0.y, r1.y, r2.y), 0.0f);
    set_column(inv, 2, lc_v3(r0.z, r1.z, r2.z), 0.0f);
    set_column(inv, 3, lc_v3(-lc_v3_dot(r0, t), -lc_v3_dot(r1, t), -lc_v3_dot(r2, t)), 1.0f);
    return true;
}

static bool finite_positive(float v) { return isfinite(v) && v > 0.0f; }

#define INVALID(path, ...) lc_diag_set(diag, LC_ERROR_INVALID, NULL, 0, 0, path, __VA_ARGS__)

lc_status lc_camera_init(lc_camera *cam, const lc_camera_params *p, lc_diag *diag)
{
    if (p->type != LC_CAMERA_PERSP && p->type != LC_CAMERA_ORTHO)
        return INVALID("camera.type", "unknown camera type %d", (int)p->type);
    if (p->sensor_fit != LC_SENSOR_FIT_AUTO && p->sensor_fit != LC_SENSOR_FIT_HORIZONTAL &&
        p->sensor_fit != LC_SENSOR_FIT_VERTICAL)
        return INVALID("camera.sensor_fit", "unknown sensor fit %d",
                       (int)p->sensor_fit);
    if (p->width < 1 || p->height < 1)
        return INVALID("render.resolution_x",
                       "expected an output size of at least 1 × 1; got %d × %d", p->width, p->height);
    if (!finite_positive(p->lens))
        return INVALID("camera.lens", "expected a lens > 0; got %g", (double)p->lens);
    if (!finite_positive(p->sensor_width))
        return INVALID("camera.sensor_width", "expected a value > 0; got %g",
                       (double)p->sensor_width);
    if (!finite_positive(p->sensor_height))
        return INVALID("camera.sensor_height", "expected a value > 0; got %g",
                       (double)p->sensor_height);
    if (!finite_positive(p->ortho_scale))
        return INVALID("camera.ortho_scale", "expected a value > 0; got %g",
                       (double)p->ortho_scale);
    if (!isfinite(p->shift_x) || !isfinite(p->shift_y))
        return INVALID(isfinite(p->shift_x) ? "camera.shift_y" : "camera.shift_x",
                       "expected a finite shift");
    if (!finite_positive(p->clip_start))
        return INVALID("camera.clip_start", "expected a value > 0; got %g",
                       (double)p->clip_start);
    if (!isfinite(p->clip_end) || !(p->clip_end > p->clip_start))
        return INVALID("camera.clip_end",
                       "expected a value > clip_start (%g); got %g", (double)p->clip_start,
                       (double)p->clip_end);
    for (int c = 0; c < 4; c++)
        for (int r = 0; r < 4; r++)
            if (!isfinite(p->world_from_camera.m[c][r]))
                return INVALID("camera", "camera matrix is not finite");
    if (!rigid_pair(&p->world_from_camera, &cam->world_from_camera, &cam->camera_from_world))
        return INVALID("camera", "camera matrix is singular");

    float winx = (float)p->width, winy = (float)p->height;
    cam->type = p->type;
    cam->width = p->width;
    cam->height = p->height;
    cam->clip_start = p->clip_start;
    cam->clip_end = p->clip_end;

    /* BKE_camera_sensor_fit: AUTO fits the width when xasp·winx ≥ yasp·winy. The sensor
     * dimension follows the *requested* fit (BKE_camera_sensor_size): AUTO uses the width
     * even when it resolves to a vertical fit. */
    cam->fit_vertical = p->sensor_fit == LC_SENSOR_FIT_VERTICAL ||
                        (p->sensor_fit == LC_SENSOR_FIT_AUTO && winx < winy);
    cam->viewfac = cam->fit_vertical ? winy : winx;
    float pixsize;
    if (p->type == LC_CAMERA_ORTHO) {
        pixsize = p->ortho_scale;
    } else {
        float sensor = p->sensor_fit == LC_SENSOR_FIT_VERTICAL ? p->sensor_height : p->sensor_width;
        pixsize = sensor * p->clip_start / p->lens;
    }
    pixsize /= cam->viewfac;
    cam->pixsize = pixsize;

    /* Centred viewplane in pixels, then the lens shift, then scaled to camera units. */
    float unit = p->shift_unit == LC_CAMERA_SHIFT_VIEWFAC ? cam->viewfac : fmaxf(winx, winy);
    float dx = p->shift_x * unit, dy = p->shift_y * unit;
    cam->viewplane_xmin = pixsize * (-0.5f * winx + dx);
    cam->viewplane_xmax = pixsize * (0.5f * winx + dx);
    cam->viewplane_ymin = pixsize * (-0.5f * winy + dy);
    cam->viewplane_ymax = pixsize * (0.5f * winy + dy);
    return LC_OK;
}

void lc_camera_sample_position(const lc_camera *cam, int px, int py, float jx, float jy,
                               float *xs, float *ys)
{
    *xs = (float)px + 0.5f + jx;
    *ys = (float)(cam->height - 1 - py) + 0.5f + jy;
}

void lc_camera_ray_at(const lc_camera *cam, float xs, float ys, lc_camera_ray *ray_camera,
                      lc_camera_ray *ray_world)
{
    /* calc_view_vector: the viewplane point under (xs, ys). */
    float vx = cam->viewplane_xmin + (xs / (float)cam->width) * (cam->viewplane_xmax - cam->viewplane_xmin);
    float vy = cam->viewplane_ymin + (ys / (float)cam->height) * (cam->viewplane_ymax - cam->viewplane_ymin);
    lc_camera_ray r;
    if (cam->type == LC_CAMERA_ORTHO) {
        r.origin = lc_v3(vx, vy, 0.0f);
        r.dir = lc_v3(0.0f, 0.0f, -1.0f);
        r.t_min = cam->clip_start;
        r.t_max = cam->clip_end;
    } else {
        r.origin = lc_v3(0.0f, 0.0f, 0.0f);
        r.dir = lc_v3_normalize(lc_v3(vx, vy, -cam->clip_start));
        /* The clip planes are z = −clip_start, −clip_end: t = z_dist / cos θ. */
        float cos_theta = -r.dir.z;
        r.t_min = cam->clip_start / cos_theta;
        r.t_max = cam->clip_end / cos_theta;
    }
    if (ray_camera)
        *ray_camera = r;
    if (ray_world) {
        ray_world->origin = lc_mat4_point(&cam->world_from_camera, r.origin);
        ray_world->dir = lc_v3_normalize(lc_mat4_dir(&cam->world_from_camera, r.dir));
        ray_world->t_min = r.t_min;
        ray_world->t_max = r.t_max;
    }
}

bool lc_camera_project(const lc_camera *cam, lc_vec3 p_world, float *xs, float *ys, float *depth)
{
    lc_vec3 pc = lc_mat4_point(&cam->camera_from_world, p_world);
    float d = -pc.z;
    float vx = pc.x, vy = pc.y;
    if (cam->type == LC_CAMERA_PERSP) {
        if (!(d > 0.0f))
            return false;
        /* Onto the viewplane at z = −clip_start. */
        vx *= cam->clip_start / d;
        vy *= cam->clip_start / d;
    }
    *xs = (vx - cam->viewplane_xmin) / (cam->viewplane_xmax - cam->viewplane_xmin) * (float)cam->width;
    *ys = (vy - cam->viewplane_ymin) / (cam->viewplane_ymax - cam->viewplane_ymin) * (float)cam->height;
    if (depth)
        *depth = d;
    return true;
}

bool lc_camera_project_image(const lc_camera *cam, lc_vec3 p_world, float *x, float *y, float *depth)
{
    float xs, ys;
    if (!lc_camera_project(cam, p_world, &xs, &ys, depth))
        return false;
    *x = xs;
    *y = (float)cam->height - ys;
    return true;
}
