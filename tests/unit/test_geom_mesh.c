/* SPDX-License-Identifier: MIT */
/* World-space meshes: inline polygons, face and vertex normals, set_phong_threshold. */
#include <math.h>
#include <stdlib.h>

#include "check.h"
#include "geom/mesh.h"
#include "geom/primitive.h"
#include "geom/transform.h"

#define PI 3.14159265358979323846

static lc_status from(uint32_t nv, const float *p, uint32_t nf, const uint32_t *sizes,
                      const int64_t *idx, lc_mesh *m, uint32_t *bf, uint32_t *bc, lc_diag *d)
{
    lc_polygons in = {nv, p, nf, sizes, idx};
    lc_diag_init(d);
    return lc_mesh_from_polygons(&in, m, bf, bc, d);
}

static void test_polygons(void)
{
    /* a triangle, a quad and a pentagon (fanned into 3 triangles) */
    static const float p[] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 2, 0, 0, 3, 0, 0, 3, 1, 0};
    static const uint32_t sizes[] = {3, 4, 5};
    static const int64_t idx[] = {0, 1, 2, 0, 1, 2, 3, 0, 1, 4, 5, 6};
    lc_mesh m;
    lc_diag d;
    uint32_t bf = 7, bc = 7;
    CHECK(from(7, p, 3, sizes, idx, &m, &bf, &bc, &d) == LC_OK);
    CHECK(m.vertex_count == 7);
    CHECK(m.face_count == 5);
    static const uint32_t want[5][4] = {
        {0, 1, 2, 2}, {0, 1, 2, 3}, {0, 1, 4, 4}, {0, 4, 5, 5}, {0, 5, 6, 6}};
    for (int f = 0; f < 5; f++)
        for (int k = 0; k < 4; k++)
            CHECK(m.faces[4 * f + k] == want[f][k]);
    CHECK(lc_mesh_face_is_quad(&m, 1));
    CHECK(!lc_mesh_face_is_quad(&m, 0));
    lc_mesh_free(&m);

    static const int64_t bad[] = {0, 1, 2, 0, 1, 9, 3, 0, 1, 4, 5, 6};
    CHECK(from(7, p, 3, sizes, bad, &m, &bf, &bc, &d) == LC_ERROR_INVALID);
    CHECK(bf == 1 && bc == 2);
    CHECK_STR_CONTAINS(d.message, "face 1");
    CHECK_STR_CONTAINS(d.message, "9");
    CHECK(m.positions == NULL && m.faces == NULL);
    static const int64_t neg[] = {0, -1, 2};
    CHECK(from(7, p, 1, sizes, neg, &m, &bf, &bc, &d) == LC_ERROR_INVALID);
    CHECK(bf == 0 && bc == 1);
    static const uint32_t two[] = {2};
    CHECK(from(7, p, 1, two, idx, &m, &bf, &bc, &d) == LC_ERROR_INVALID);
    CHECK(bf == 0 && bc == UINT32_MAX);
    float pn[21];
    for (int i = 0; i < 21; i++) pn[i] = p[i];
    pn[4] = NAN;
    CHECK(from(7, pn, 3, sizes, idx, &m, &bf, &bc, &d) == LC_ERROR_INVALID);
    CHECK(bf == UINT32_MAX && bc == 1);
    /* no faces at all: an empty but valid mesh */
    CHECK(from(0, p, 0, sizes, idx, &m, NULL, NULL, &d) == LC_OK);
    CHECK(m.vertex_count == 0 && m.face_count == 0);
    lc_mat4 id = lc_mat4_identity();
    CHECK(lc_mesh_finalize(&m, &id, true, &d) == LC_OK);
    CHECK(m.smooth_threshold == 0.0f);
    lc_mesh_free(&m);
}

static void test_normals_and_degenerate(void)
{
    /* triangle in the XY plane (CCW → +Z), a collinear (zero-area) triangle, a quad facing
     * −Y, and a triangle with two coincident vertices */
    static const float p[] = {0, 0, 0, 2, 0, 0, 0, 2, 0, 3, 0, 0, 4, 0, 0,
                              0, 0, 5, 0, 0, 6, 1, 0, 6, 1, 0, 5, 9, 9, 9};
    static const uint32_t sizes[] = {3, 3, 4, 3};
    static const int64_t idx[] = {0, 1, 2, 1, 3, 4, 5, 8, 7, 6, 9, 9, 0};
    lc_mesh m;
    lc_diag d;
    CHECK(from(10, p, 4, sizes, idx, &m, NULL, NULL, &d) == LC_OK);
    lc_mat4 id = lc_mat4_identity();
    CHECK(lc_mesh_finalize(&m, &id, true, &d) == LC_OK);
    const float *fn = m.face_normals;
    CHECK_NEAR(fn[0], 0, 0);
    CHECK_NEAR(fn[1], 0, 0);
    CHECK_NEAR(fn[2], 1, 1e-7);
    CHECK(fn[3] == 0 && fn[4] == 0 && fn[5] == 0);   /* zero area: zero normal */
    CHECK_NEAR(fn[7], -1, 1e-7);                     /* (0,0,5) (1,0,5) (1,0,6) (0,0,6) */
    CHECK(fn[9] == 0 && fn[10] == 0 && fn[11] == 0); /* coincident vertices */
    int finite = 1;
    for (uint32_t i = 0; i < 3 * m.vertex_count; i++)
        finite &= isfinite(m.normals[i]);
    for (uint32_t i = 0; i < 3 * m.face_count; i++)
        finite &= isfinite(m.face_normals[i]);
    CHECK(finite);
    CHECK(isfinite(m.smooth_threshold));
    /* vertex 3 only belongs to the degenerate face: the +Z fallback */
    CHECK_NEAR(m.normals[3 * 3 + 2], 1, 0);
    /* vertex 0 is only in the +Z triangle */
    CHECK_NEAR(m.normals[2], 1, 1e-7);
    lc_mesh_free(&m);

    /* huge coordinates must not overflow into NaN */
    static const float big[] = {-3e38f, -3e38f, 0, 3e38f, -3e38f, 0, 3e38f, 3e38f, 0};
    static const uint32_t s3[] = {3};
    static const int64_t i3[] = {0, 1, 2};
    CHECK(from(3, big, 1, s3, i3, &m, NULL, NULL, &d) == LC_OK);
    CHECK(lc_mesh_finalize(&m, &id, true, &d) == LC_OK);
    CHECK_NEAR(m.face_normals[2], 1, 1e-7);
    CHECK_NEAR(m.normals[2], 1, 1e-7);
    lc_mesh_free(&m);
}

static void test_smooth_cube_and_mirror(void)
{
    lc_primitive p = lc_primitive_default(LC_PRIMITIVE_CUBE);
    lc_mesh m;
    lc_diag d;
    lc_diag_init(&d);
    CHECK(lc_primitive_build(&p, &m, &d) == LC_OK);
    /* mirrored in X and moved: faces must stay outward */
    lc_mat4 r = lc_mat4_identity();
    lc_mat4 w = lc_transform_compose(lc_v3(10, 0, 0), &r, lc_v3(-1, 2, 1));
    CHECK(lc_mesh_finalize(&m, &w, true, &d) == LC_OK);
    int outward = 0;
    for (uint32_t f = 0; f < m.face_count; f++) {
        double c[3] = {0, 0, 0};
        for (int k = 0; k < 4; k++)
            for (int a = 0; a < 3; a++) c[a] += m.positions[3 * m.faces[4 * f + k] + a] / 4;
        c[0] -= 10;
        const float *n = m.face_normals + 3 * f;
        outward += n[0] * c[0] + n[1] * c[1] + n[2] * c[2] > 0;
    }
    CHECK(outward == 6);
    /* each corner weighs π/2 for its three faces: normal = (±1, ±1, ±1)/√3 in the
     * world box [9, 11]×[−2, 2]×[−1, 1] (right angles survive the axis-aligned scale) */
    for (uint32_t i = 0; i < m.vertex_count; i++) {
        const float *q = m.positions + 3 * i, *n = m.normals + 3 * i;
        CHECK_NEAR(n[0], (q[0] > 10 ? 1 : -1) / sqrt(3.0), 1e-6);
        CHECK_NEAR(n[1], (q[1] > 0 ? 1 : -1) / sqrt(3.0), 1e-6);
        CHECK_NEAR(n[2], (q[2] > 0 ? 1 : -1) / sqrt(3.0), 1e-6);
    }
    /* |dot| = 1/√3 < 0.9 everywhere: no corner qualifies */
    CHECK(m.smooth_threshold == 0.0f);
    lc_mesh_free(&m);

    /* flat shading: no vertex normals, threshold 0 */
    CHECK(lc_primitive_build(&p, &m, &d) == LC_OK);
    lc_mat4 id = lc_mat4_identity();
    CHECK(lc_mesh_finalize(&m, &id, false, &d) == LC_OK);
    CHECK(m.normals == NULL && !m.smooth && m.smooth_threshold == 0.0f);
    lc_mesh_free(&m);

    CHECK(lc_primitive_build(&p, &m, &d) == LC_OK);
    lc_mat4 flat = lc_transform_compose(lc_v3(0, 0, 0), &r, lc_v3(1, 1, 0));
    CHECK(lc_mesh_finalize(&m, &flat, true, &d) == LC_ERROR_INVALID);
    lc_mesh_free(&m);
}

static void test_roof_threshold(void)
{
    /* Two unit squares sharing the edge x = 0, tilted ±15° about Y: normals 30° apart. The
     * shared vertices have two right-angle corners, so their normal bisects: |dot| =
     * cos 15°; the outer ones have dot 1. avg = (4 + 4 cos 15°)/8, t = sqrt(1 − avg²). */
    double a = 15.0 * PI / 180.0, c = cos(a), s = sin(a);
    float p[] = {0, 0, 0, 0, 1, 0, (float)c, 0, (float)s, (float)c, 1, (float)s,
                 (float)-c, 0, (float)s, (float)-c, 1, (float)s};
    static const uint32_t sizes[] = {4, 4};
    static const int64_t idx[] = {0, 2, 3, 1, 4, 0, 1, 5};
    lc_mesh m;
    lc_diag d;
    CHECK(from(6, p, 2, sizes, idx, &m, NULL, NULL, &d) == LC_OK);
    lc_mat4 id = lc_mat4_identity();
    CHECK(lc_mesh_finalize(&m, &id, true, &d) == LC_OK);
    double avg = (4 + 4 * cos(a)) / 8;
    CHECK_NEAR(m.smooth_threshold, sqrt(1 - avg * avg), 2e-6);
    CHECK_NEAR(m.normals[2], 1, 1e-6); /* shared vertex 0: straight up */
    lc_mesh_free(&m);
}

/* An independent set_phong_threshold for the UV sphere: positions from the closed form,
 * face normals by Newell's method, vertex normals weighted by atan2(|a×b|, a·b). */
static double reference_uv_threshold(int S, int T, double R)
{
    int nv = S * (T + 1);
    double *P = malloc(sizeof(double) * 3 * nv), *N = calloc(3 * nv, sizeof(double));
#define ID(s, r) (((s) % S) * (T + 1) + (r))
    for (int s = 0; s < S; s++)
        for (int r = 0; r <= T; r++) {
            double th = 2 * PI * s / S, ph = PI * r / T;
            double *q = P + 3 * ID(s, r);
            q[0] = R * sin(ph) * sin(th), q[1] = R * sin(ph) * cos(th), q[2] = R * cos(ph);
            if (r == 0 || r == T) q[0] = q[1] = 0, q[2] = r == 0 ? R : -R;
        }
    /* poles: use one shared pole index per end */
    int nf = S * T, k = 0;
    int (*F)[4] = malloc(sizeof(int[4]) * nf);
    int *n = malloc(sizeof(int) * nf);
    for (int s = 0; s < S; s++)
        for (int r = 0; r < T; r++, k++) {
            int a = ID(s, r), b = ID(s + 1, r), c = ID(s + 1, r + 1), e = ID(s, r + 1);
            if (r == 0) F[k][0] = ID(0, 0), F[k][1] = c, F[k][2] = e, n[k] = 3;
            else if (r == T - 1) F[k][0] = a, F[k][1] = b, F[k][2] = ID(0, T), n[k] = 3;
            else F[k][0] = a, F[k][1] = b, F[k][2] = c, F[k][3] = e, n[k] = 4;
        }
    double (*FN)[3] = malloc(sizeof(double[3]) * nf);
    for (k = 0; k < nf; k++) {
        double fn[3] = {0, 0, 0};
        for (int i = 0; i < n[k]; i++) {
            double *u = P + 3 * F[k][i], *v = P + 3 * F[k][(i + 1) % n[k]];
            fn[0] += (u[1] - v[1]) * (u[2] + v[2]);
            fn[1] += (u[2] - v[2]) * (u[0] + v[0]);
            fn[2] += (u[0] - v[0]) * (u[1] + v[1]);
        }
        double l = sqrt(fn[0] * fn[0] + fn[1] * fn[1] + fn[2] * fn[2]);
        for (int i = 0; i < 3; i++) FN[k][i] = fn[i] / l;
        for (int i = 0; i < n[k]; i++) {
            double *o = P + 3 * F[k][i], *pv = P + 3 * F[k][(i + n[k] - 1) % n[k]],
                   *nx = P + 3 * F[k][(i + 1) % n[k]];
            double e1[3], e2[3], cr[3];
            for (int j = 0; j < 3; j++) e1[j] = nx[j] - o[j], e2[j] = pv[j] - o[j];
            cr[0] = e1[1] * e2[2] - e1[2] * e2[1];
            cr[1] = e1[2] * e2[0] - e1[0] * e2[2];
            cr[2] = e1[0] * e2[1] - e1[1] * e2[0];
            double ang = atan2(sqrt(cr[0] * cr[0] + cr[1] * cr[1] + cr[2] * cr[2]),
                               e1[0] * e2[0] + e1[1] * e2[1] + e1[2] * e2[2]);
            for (int j = 0; j < 3; j++) N[3 * F[k][i] + j] += ang * FN[k][j];
        }
    }
    double sum = 0;
    int tot = 0;
    for (k = 0; k < nf; k++)
        for (int i = 0; i < n[k]; i++) {
            double *vn = N + 3 * F[k][i];
            double l = sqrt(vn[0] * vn[0] + vn[1] * vn[1] + vn[2] * vn[2]);
            double dt = fabs(FN[k][0] * vn[0] + FN[k][1] * vn[1] + FN[k][2] * vn[2]) / l;
            if (dt > 0.9) sum += dt, tot++;
        }
#undef ID
    free(P), free(N), free(F), free(n), free(FN);
    double avg = sum / tot;
    return sqrt(1 - avg * avg);
}

static void test_uv_sphere_threshold(void)
{
    int cases[3][2] = {{32, 16}, {8, 6}, {64, 32}};
    for (int c = 0; c < 3; c++) {
        lc_primitive p = lc_primitive_default(LC_PRIMITIVE_UV_SPHERE);
        p.segments = cases[c][0], p.ring_count = cases[c][1], p.size = 2;
        lc_mesh m;
        lc_diag d;
        lc_diag_init(&d);
        CHECK(lc_primitive_build(&p, &m, &d) == LC_OK);
        lc_mat4 r = lc_transform_euler_xyz(lc_v3(0.3f, 0.2f, 0.1f));
        lc_mat4 w = lc_transform_compose(lc_v3(1, 2, 3), &r, lc_v3(1.5f, 1.5f, 1.5f));
        CHECK(lc_mesh_finalize(&m, &w, true, &d) == LC_OK);
        double want = reference_uv_threshold(cases[c][0], cases[c][1], 2.0);
        CHECK(want > 0.01 && want < 0.5);
        CHECK_NEAR(m.smooth_threshold, want, 2e-5 * want);
        lc_mesh_free(&m);
    }
}

int main(void)
{
    test_polygons();
    test_normals_and_degenerate();
    test_smooth_cube_and_mirror();
    test_roof_threshold();
    test_uv_sphere_threshold();
    return lc_check_finish();
}
