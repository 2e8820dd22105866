/* SPDX-License-Identifier: MIT */
/* The BI camera (bi-lamp-model.md §8) against hand-computed projections: at unit focal
 * distance the sensor half-width S/2 maps to the image edge, so x = z·(S/2)/lens lands there. */
#include "check.h"

#include "render/camera.h"

#include <math.h>

static lc_camera make(const lc_camera_params *p)
{
    lc_camera cam;
    lc_diag d;
    lc_diag_init(&d);
    CHECK(lc_camera_init(&cam, p, &d) == LC_OK);
    return cam;
}

static void project(const lc_camera *cam, lc_vec3 p, float *xs, float *ys)
{
    *xs = *ys = -1e9f;
    CHECK(lc_camera_project(cam, p, xs, ys, NULL));
}

static void test_default_perspective(void)
{
    lc_camera_params p;
    lc_camera_params_default(&p);
    lc_camera cam = make(&p);
    float xs, ys, x, y, depth;

    /* A point on the optical axis lands at the image centre, whatever its depth. */
    project(&cam, lc_v3(0, 0, -5), &xs, &ys);
    CHECK_NEAR(xs, 400.0, 1e-3);
    CHECK_NEAR(ys, 300.0, 1e-3);
    CHECK(lc_camera_project_image(&cam, lc_v3(0, 0, -50), &x, &y, &depth));
    CHECK_NEAR(x, 400.0, 1e-3);
    CHECK_NEAR(y, 300.0, 1e-3);
    CHECK_NEAR(depth, 50.0, 1e-4);

    /* Horizontal fit: x = z·16/35 is the right edge; y = z·(16/35)·(600/800) the top edge. */
    project(&cam, lc_v3(5.0f * 16.0f / 35.0f, 0, -5), &xs, &ys);
    CHECK_NEAR(xs, 800.0, 1e-3);
    CHECK_NEAR(ys, 300.0, 1e-3);
    project(&cam, lc_v3(-2.0f * 16.0f / 35.0f, 2.0f * 12.0f / 35.0f, -2), &xs, &ys);
    CHECK_NEAR(xs, 0.0, 1e-3);
    CHECK_NEAR(ys, 600.0, 1e-3);
    /* The top edge is row 0 of the output image. */
    CHECK(lc_camera_project_image(&cam, lc_v3(0, 2.0f * 12.0f / 35.0f, -2), &x, &y, NULL));
    CHECK_NEAR(y, 0.0, 1e-3);

    /* Behind the eye: no projection. */
    CHECK(!lc_camera_project(&cam, lc_v3(0, 0, 1), &xs, &ys, NULL));

    /* pixsize = 32·0.1/35/800; the viewplane is ±400 pixels wide. */
    CHECK_NEAR(cam.pixsize, 32.0 * 0.1 / 35.0 / 800.0, 1e-9);
    CHECK_NEAR(cam.viewplane_xmax, 400.0 * 32.0 * 0.1 / 35.0 / 800.0, 1e-7);
    CHECK_NEAR(cam.viewplane_ymin, -300.0 * 32.0 * 0.1 / 35.0 / 800.0, 1e-7);
}

static void test_shift(void)
{
    lc_camera_params p;
    lc_camera_params_default(&p);
    float xs, ys;

    /* 2.49: shift × max(800, 600) = 80 px; the window moves right, the point left. */
    p.shift_x = 0.1f;
    lc_camera cam = make(&p);
    project(&cam, lc_v3(0, 0, -3), &xs, &ys);
    CHECK_NEAR(xs, 320.0, 1e-3);
    CHECK_NEAR(ys, 300.0, 1e-3);

    /* 2.79 at 800 × 600, horizontal fit: shift × 800 = 80 px as well. */
    p.shift_unit = LC_CAMERA_SHIFT_VIEWFAC;
    cam = make(&p);
    project(&cam, lc_v3(0, 0, -3), &xs, &ys);
    CHECK_NEAR(xs, 320.0, 1e-3);

    /* Vertical fit at 800 × 600: 2.79 shifts by 0.1 × 600 = 60 px, 2.49 still by 80. */
    p.sensor_fit = LC_SENSOR_FIT_VERTICAL;
    cam = make(&p);
    project(&cam, lc_v3(0, 0, -3), &xs, &ys);
    CHECK_NEAR(xs, 340.0, 1e-3);
    p.shift_unit = LC_CAMERA_SHIFT_MAX_SIZE;
    cam = make(&p);
    project(&cam, lc_v3(0, 0, -3), &xs, &ys);
    CHECK_NEAR(xs, 320.0, 1e-3);

    /* shift_y moves the point down (ys smaller): 0.1 × 800 = 80 px in 2.49. */
    p.sensor_fit = LC_SENSOR_FIT_AUTO;
    p.shift_x = 0.0f;
    p.shift_y = 0.1f;
    cam = make(&p);
    project(&cam, lc_v3(0, 0, -3), &xs, &ys);
    CHECK_NEAR(xs, 400.0, 1e-3);
    CHECK_NEAR(ys, 220.0, 1e-3);

    /* Shift keeps the scale: the right-edge point moves by the same 80 px. */
    p.shift_y = 0.0f;
    p.shift_x = -0.25f;
    cam = make(&p);
    project(&cam, lc_v3(4.0f * 16.0f / 35.0f, 0, -4), &xs, &ys);
    CHECK_NEAR(xs, 1000.0, 1e-3);
}

static void test_vertical_fit(void)
{
    lc_camera_params p;
    lc_camera_params_default(&p);
    float xs, ys;

    /* VERTICAL uses sensor_height (18 mm) across the 600 px height. */
    p.sensor_fit = LC_SENSOR_FIT_VERTICAL;
    lc_camera cam = make(&p);
    CHECK(cam.fit_vertical);
    project(&cam, lc_v3(0, 3.0f * 9.0f / 35.0f, -3), &xs, &ys);
    CHECK_NEAR(xs, 400.0, 1e-3);
    CHECK_NEAR(ys, 600.0, 1e-3);
    project(&cam, lc_v3(3.0f * 9.0f / 35.0f * 800.0f / 600.0f, 0, -3), &xs, &ys);
    CHECK_NEAR(xs, 800.0, 1e-3);

    /* AUTO on a portrait frame fits the height, but with sensor_width (BKE_camera_sensor_size). */
    p.sensor_fit = LC_SENSOR_FIT_AUTO;
    p.width = 600;
    p.height = 800;
    cam = make(&p);
    CHECK(cam.fit_vertical);
    project(&cam, lc_v3(0, 2.0f * 16.0f / 35.0f, -2), &xs, &ys);
    CHECK_NEAR(ys, 800.0, 1e-3);
    project(&cam, lc_v3(2.0f * 12.0f / 35.0f, 0, -2), &xs, &ys);
    CHECK_NEAR(xs, 600.0, 1e-3);

    /* HORIZONTAL on the portrait frame: sensor_width across the 600 px width. */
    p.sensor_fit = LC_SENSOR_FIT_HORIZONTAL;
    cam = make(&p);
    CHECK(!cam.fit_vertical);
    project(&cam, lc_v3(2.0f * 16.0f / 35.0f, 0, -2), &xs, &ys);
    CHECK_NEAR(xs, 600.0, 1e-3);
    /* … and the 2.79 shift unit is then the width: 0.1 × 600 = 60 px; 2.49 uses 800. */
    p.shift_x = 0.1f;
    p.shift_unit = LC_CAMERA_SHIFT_VIEWFAC;
    cam = make(&p);
    project(&cam, lc_v3(0, 0, -2), &xs, &ys);
    CHECK_NEAR(xs, 240.0, 1e-3);
    p.shift_unit = LC_CAMERA_SHIFT_MAX_SIZE;
    cam = make(&p);
    project(&cam, lc_v3(0, 0, -2), &xs, &ys);
    CHECK_NEAR(xs, 220.0, 1e-3);
}

static void test_ortho(void)
{
    lc_camera_params p;
    lc_camera_params_default(&p);
    p.type = LC_CAMERA_ORTHO;
    lc_camera cam = make(&p);
    float xs, ys;

    /* ortho_scale 6 spans the 800 px width: x = 3 is the right edge at any depth; the height
     * spans 6·600/800 = 4.5 BU. */
    project(&cam, lc_v3(3, 0, -7), &xs, &ys);
    CHECK_NEAR(xs, 800.0, 1e-3);
    CHECK_NEAR(ys, 300.0, 1e-3);
    project(&cam, lc_v3(-1.5f, 2.25f, -70), &xs, &ys);
    CHECK_NEAR(xs, 200.0, 1e-3);
    CHECK_NEAR(ys, 600.0, 1e-3);
    CHECK_NEAR(cam.pixsize, 6.0 / 800.0, 1e-9);

    /* The ortho ray starts on z = 0 under the viewplane point and runs down −Z over the clip
     * range. */
    lc_camera_ray r;
    lc_camera_ray_at(&cam, 600.0f, 450.0f, &r, NULL);
    CHECK_NEAR(r.origin.x, 1.5, 1e-5);
    CHECK_NEAR(r.origin.y, 1.125, 1e-5);
    CHECK_NEAR(r.origin.z, 0.0, 0);
    CHECK_NEAR(r.dir.x, 0.0, 0);
    CHECK_NEAR(r.dir.y, 0.0, 0);
    CHECK_NEAR(r.dir.z, -1.0, 0);
    CHECK_NEAR(r.t_min, 0.1, 1e-7);
    CHECK_NEAR(r.t_max, 100.0, 1e-5);

    /* Vertical ortho fit: the scale spans the height. */
    p.sensor_fit = LC_SENSOR_FIT_VERTICAL;
    cam = make(&p);
    project(&cam, lc_v3(4.0f, 3.0f, -1), &xs, &ys);
    CHECK_NEAR(xs, 800.0, 1e-3);
    CHECK_NEAR(ys, 600.0, 1e-3);
}

static void test_rays(void)
{
    lc_camera_params p;
    lc_camera_params_default(&p);
    lc_camera cam = make(&p);
    lc_camera_ray r;

    /* Through the centre: straight down −Z from the eye, t interval = the clip range. */
    lc_camera_ray_at(&cam, 400.0f, 300.0f, &r, NULL);
    CHECK_NEAR(r.origin.x, 0.0, 0);
    CHECK_NEAR(r.dir.x, 0.0, 1e-7);
    CHECK_NEAR(r.dir.y, 0.0, 1e-7);
    CHECK_NEAR(r.dir.z, -1.0, 1e-7);
    CHECK_NEAR(r.t_min, 0.1, 1e-7);
    CHECK_NEAR(r.t_max, 100.0, 1e-4);

    /* Through the right edge: dir ∝ (16/35, 0, −1), t = z / cos θ = z·sqrt(1 + (16/35)²). */
    lc_camera_ray_at(&cam, 800.0f, 300.0f, &r, NULL);
    double k = 16.0 / 35.0, n = sqrt(1.0 + k * k);
    CHECK_NEAR(r.dir.x, k / n, 1e-6);
    CHECK_NEAR(r.dir.z, -1.0 / n, 1e-6);
    CHECK_NEAR(r.t_min, 0.1 * n, 1e-6);
    CHECK_NEAR(r.t_max, 100.0 * n, 1e-4);

    /* Top-left corner (xs 0, ys 600): dir ∝ (−16/35, 12/35, −1). */
    lc_camera_ray_at(&cam, 0.0f, 600.0f, &r, NULL);
    n = sqrt(1.0 + (16.0 * 16.0 + 12.0 * 12.0) / (35.0 * 35.0));
    CHECK_NEAR(r.dir.x, -16.0 / 35.0 / n, 1e-6);
    CHECK_NEAR(r.dir.y, 12.0 / 35.0 / n, 1e-6);
    CHECK_NEAR(lc_v3_length(r.dir), 1.0, 1e-6);

    /* Output pixel (0, 0) is the top-left one; its centre is xs 0.5, ys 599.5. */
    float xs, ys;
    lc_camera_sample_position(&cam, 0, 0, 0.0f, 0.0f, &xs, &ys);
    CHECK_NEAR(xs, 0.5, 0);
    CHECK_NEAR(ys, 599.5, 0);
    /* A jitter with positive y moves the sample up the image (larger ys). */
    lc_camera_sample_position(&cam, 10, 20, 0.25f, 0.25f, &xs, &ys);
    CHECK_NEAR(xs, 10.75, 0);
    CHECK_NEAR(ys, 579.75, 0);
    lc_camera_sample_position(&cam, 799, 599, 0.0f, 0.0f, &xs, &ys);
    CHECK_NEAR(xs, 799.5, 0);
    CHECK_NEAR(ys, 0.5, 0);
}

/* Blender's XYZ Euler: world_from_local = T·Rz(c)·Ry(b)·Rx(a). */
static lc_mat4 placement(lc_vec3 loc, float a, float b, float c, float scale)
{
    lc_mat4 rx = lc_mat4_identity(), ry = lc_mat4_identity(), rz = lc_mat4_identity();
    rx.m[1][1] = cosf(a); rx.m[1][2] = sinf(a); rx.m[2][1] = -sinf(a); rx.m[2][2] = cosf(a);
    ry.m[0][0] = cosf(b); ry.m[0][2] = -sinf(b); ry.m[2][0] = sinf(b); ry.m[2][2] = cosf(b);
    rz.m[0][0] = cosf(c); rz.m[0][1] = sinf(c); rz.m[1][0] = -sinf(c); rz.m[1][1] = cosf(c);
    lc_mat4 m = lc_mat4_mul(rz, lc_mat4_mul(ry, rx));
    for (int col = 0; col < 3; col++)
        for (int row = 0; row < 3; row++)
            m.m[col][row] *= scale;
    m.m[3][0] = loc.x;
    m.m[3][1] = loc.y;
    m.m[3][2] = loc.z;
    return m;
}

static void test_round_trip(void)
{
    lc_camera_params p;
    lc_camera_params_default(&p);
    p.world_from_camera = placement(lc_v3(7.4811f, -6.5076f, 5.3437f), 1.1093f, 0.0108f, 0.8149f, 1.0f);
    p.shift_x = 0.07f;
    p.shift_y = -0.03f;
    lc_camera cam = make(&p);

    /* The world ray starts at the camera location. */
    lc_camera_ray rw;
    lc_camera_ray_at(&cam, 123.25f, 456.5f, NULL, &rw);
    CHECK_NEAR(rw.origin.x, 7.4811, 1e-5);
    CHECK_NEAR(rw.origin.y, -6.5076, 1e-5);
    CHECK_NEAR(rw.origin.z, 5.3437, 1e-5);
    CHECK_NEAR(lc_v3_length(rw.dir), 1.0, 1e-6);

    /* The camera's −Z axis is the central ray: camera-space (0, 0, −1) mapped by R. */
    lc_camera_ray_at(&cam, 400.0f - 0.07f * 800.0f, 300.0f + 0.03f * 800.0f, NULL, &rw);
    CHECK_NEAR(rw.dir.x, -p.world_from_camera.m[2][0], 1e-5);
    CHECK_NEAR(rw.dir.y, -p.world_from_camera.m[2][1], 1e-5);
    CHECK_NEAR(rw.dir.z, -p.world_from_camera.m[2][2], 1e-5);

    const float pix[4][2] = {{0.5f, 0.5f}, {123.25f, 456.5f}, {799.9f, 10.1f}, {400.0f, 300.0f}};
    const float ts[4] = {0.5f, 3.0f, 9.7f, 40.0f};
    for (int i = 0; i < 4; i++) {
        float xs, ys, depth;
        lc_camera_ray_at(&cam, pix[i][0], pix[i][1], NULL, &rw);
        lc_vec3 q = lc_v3_add(rw.origin, lc_v3_scale(rw.dir, ts[i]));
        CHECK(lc_camera_project(&cam, q, &xs, &ys, &depth));
        CHECK_NEAR(xs, pix[i][0], 2e-3);
        CHECK_NEAR(ys, pix[i][1], 2e-3);
        /* Depth along −Z is t·cos θ, and cos θ = clip_start / t_min. */
        CHECK_NEAR(depth, ts[i] * 0.1f / rw.t_min, 1e-4 * ts[i]);
    }

    /* The ray through a projected world point passes through that point. */
    const lc_vec3 pts[3] = {{0, 0, 0}, {1, 1, 1}, {-1, 0.5f, 0.25f}};
    for (int i = 0; i < 3; i++) {
        float xs, ys;
        CHECK(lc_camera_project(&cam, pts[i], &xs, &ys, NULL));
        lc_camera_ray_at(&cam, xs, ys, NULL, &rw);
        lc_vec3 v = lc_v3_sub(pts[i], rw.origin);
        float along = lc_v3_dot(v, rw.dir);
        lc_vec3 miss = lc_v3_sub(v, lc_v3_scale(rw.dir, along));
        CHECK(along > 0.0f);
        CHECK_NEAR(lc_v3_length(miss), 0.0, 1e-4 * lc_v3_length(v));
    }

    /* The same round trip through output-image coordinates: a point lands in the pixel whose
     * centre ray it lies on. */
    float xs, ys, x, y;
    lc_camera_sample_position(&cam, 37, 451, 0.0f, 0.0f, &xs, &ys);
    lc_camera_ray_at(&cam, xs, ys, NULL, &rw);
    CHECK(lc_camera_project_image(&cam, lc_v3_add(rw.origin, lc_v3_scale(rw.dir, 6.0f)), &x, &y, NULL));
    CHECK((int)floorf(x) == 37);
    CHECK((int)floorf(y) == 451);
    CHECK_NEAR(x, 37.5, 2e-3);
    CHECK_NEAR(y, 451.5, 2e-3);

    /* Ortho round trip with the same placement. */
    p.type = LC_CAMERA_ORTHO;
    cam = make(&p);
    lc_camera_ray_at(&cam, 654.5f, 77.25f, NULL, &rw);
    CHECK(lc_camera_project(&cam, lc_v3_add(rw.origin, lc_v3_scale(rw.dir, 12.0f)), &xs, &ys, NULL));
    CHECK_NEAR(xs, 654.5, 2e-3);
    CHECK_NEAR(ys, 77.25, 2e-3);
}

static void test_scale_ignored(void)
{
    /* BI normalises the camera matrix: a scaled camera sees exactly what the unscaled one does. */
    lc_camera_params p;
    lc_camera_params_default(&p);
    p.world_from_camera = placement(lc_v3(1, 2, 3), 0.3f, -0.2f, 1.0f, 1.0f);
    lc_camera a = make(&p);
    p.world_from_camera = placement(lc_v3(1, 2, 3), 0.3f, -0.2f, 1.0f, 2.5f);
    lc_camera b = make(&p);
    float xa, ya, xb, yb;
    lc_vec3 q = lc_v3(-2, 1, -4);
    CHECK(lc_camera_project(&a, q, &xa, &ya, NULL) == lc_camera_project(&b, q, &xb, &yb, NULL));
    CHECK_NEAR(xa, xb, 1e-3);
    CHECK_NEAR(ya, yb, 1e-3);
}

static void test_invalid(void)
{
    lc_camera_params p;
    lc_camera cam;
    lc_diag d;

    lc_camera_params_default(&p);
    p.lens = 0.0f;
    lc_diag_init(&d);
    CHECK(lc_camera_init(&cam, &p, &d) == LC_ERROR_INVALID);
    CHECK_STR_CONTAINS(d.path, "camera.lens");

    lc_camera_params_default(&p);
    p.clip_end = 0.05f;
    lc_diag_init(&d);
    CHECK(lc_camera_init(&cam, &p, &d) == LC_ERROR_INVALID);
    CHECK_STR_CONTAINS(d.path, "camera.clip_end");

    lc_camera_params_default(&p);
    p.ortho_scale = NAN;
    lc_diag_init(&d);
    CHECK(lc_camera_init(&cam, &p, &d) == LC_ERROR_INVALID);
    CHECK_STR_CONTAINS(d.path, "camera.ortho_scale");

    lc_camera_params_default(&p);
    p.world_from_camera.m[2][2] = 0.0f;
    lc_diag_init(&d);
    CHECK(lc_camera_init(&cam, &p, &d) == LC_ERROR_INVALID);
    CHECK_STR_CONTAINS(d.message, "singular");

    /* A NULL diag is allowed. */
    lc_camera_params_default(&p);
    p.width = 0;
    CHECK(lc_camera_init(&cam, &p, NULL) == LC_ERROR_INVALID);
}

int main(void)
{
    test_default_perspective();
    test_shift();
    test_vertical_fit();
    test_ortho();
    test_rays();
    test_round_trip();
    test_scale_ignored();
    test_invalid();
    return lc_check_finish();
}
