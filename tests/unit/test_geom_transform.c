/* SPDX-License-Identifier: MIT */
/* Transforms: Euler XYZ, T·R·S, look_at, affine inverse, normal matrix — against matrices
 * written out by hand. */
#include <math.h>

#include "check.h"
#include "geom/transform.h"

#define PI 3.14159265358979323846

static void check_col(const lc_mat4 *m, int c, double x, double y, double z, double tol)
{
    CHECK_NEAR(m->m[c][0], x, tol);
    CHECK_NEAR(m->m[c][1], y, tol);
    CHECK_NEAR(m->m[c][2], z, tol);
}

/* Hand-written elementary rotations, row-major r[row][col]. */
static void rx(double a, double r[3][3])
{
    double c = cos(a), s = sin(a);
    double t[3][3] = {{1, 0, 0}, {0, c, -s}, {0, s, c}};
    for (int i = 0; i < 9; i++) r[i / 3][i % 3] = t[i / 3][i % 3];
}
static void ry(double a, double r[3][3])
{
    double c = cos(a), s = sin(a);
    double t[3][3] = {{c, 0, s}, {0, 1, 0}, {-s, 0, c}};
    for (int i = 0; i < 9; i++) r[i / 3][i % 3] = t[i / 3][i % 3];
}
static void rz(double a, double r[3][3])
{
    double c = cos(a), s = sin(a);
    double t[3][3] = {{c, -s, 0}, {s, c, 0}, {0, 0, 1}};
    for (int i = 0; i < 9; i++) r[i / 3][i % 3] = t[i / 3][i % 3];
}
static void mul3(double a[3][3], double b[3][3], double r[3][3])
{
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            r[i][j] = 0;
            for (int k = 0; k < 3; k++) r[i][j] += a[i][k] * b[k][j];
        }
}

static void test_euler(void)
{
    lc_mat4 m = lc_transform_euler_xyz(lc_v3((float)(PI / 2), 0, 0));
    check_col(&m, 0, 1, 0, 0, 1e-7); /* Rx(90°): X fixed, Y → Z, Z → −Y */
    check_col(&m, 1, 0, 0, 1, 1e-7);
    check_col(&m, 2, 0, -1, 0, 1e-7);
    m = lc_transform_euler_xyz(lc_v3(0, (float)(PI / 2), 0));
    check_col(&m, 0, 0, 0, -1, 1e-7); /* Ry(90°): X → −Z, Z → X */
    check_col(&m, 2, 1, 0, 0, 1e-7);
    m = lc_transform_euler_xyz(lc_v3(0, 0, (float)(PI / 2)));
    check_col(&m, 0, 0, 1, 0, 1e-7); /* Rz(90°): X → Y, Y → −X */
    check_col(&m, 1, -1, 0, 0, 1e-7);
    /* X applied first: Rz(90)·Rx(90) maps X → Y, Y → Z, Z → X (Rx·Rz would map X → Z). */
    m = lc_transform_euler_xyz(lc_v3((float)(PI / 2), 0, (float)(PI / 2)));
    check_col(&m, 0, 0, 1, 0, 1e-7);
    check_col(&m, 1, 0, 0, 1, 1e-7);
    check_col(&m, 2, 1, 0, 0, 1e-7);
    /* A general angle against the product of the elementary matrices. */
    float a = 0.3f, b = -0.5f, c = 1.2f;
    double X[3][3], Y[3][3], Z[3][3], ZY[3][3], R[3][3];
    rx(a, X), ry(b, Y), rz(c, Z);
    mul3(Z, Y, ZY);
    mul3(ZY, X, R);
    m = lc_transform_euler_xyz(lc_v3(a, b, c));
    for (int row = 0; row < 3; row++)
        for (int col = 0; col < 3; col++)
            CHECK_NEAR(m.m[col][row], R[row][col], 1e-6);
    CHECK_NEAR(m.m[3][3], 1.0, 0);
    CHECK_NEAR(m.m[0][3], 0.0, 0);
}

static void test_compose_inverse(void)
{
    lc_mat4 r = lc_transform_euler_xyz(lc_v3(0, 0, (float)(PI / 2)));
    lc_mat4 m = lc_transform_compose(lc_v3(10, 20, 30), &r, lc_v3(2, 3, 4));
    /* (1,1,1) → S (2,3,4) → Rz90 (−3,2,4) → T (7,22,34) */
    lc_vec3 p = lc_mat4_point(&m, lc_v3(1, 1, 1));
    CHECK_NEAR(p.x, 7, 1e-5);
    CHECK_NEAR(p.y, 22, 1e-5);
    CHECK_NEAR(p.z, 34, 1e-5);
    CHECK_NEAR(lc_transform_det3(&m), 24.0, 1e-5);
    lc_mat4 inv;
    CHECK(lc_transform_inverse(&m, &inv));
    lc_vec3 q = lc_mat4_point(&inv, lc_v3(7, 22, 34));
    CHECK_NEAR(q.x, 1, 1e-5);
    CHECK_NEAR(q.y, 1, 1e-5);
    CHECK_NEAR(q.z, 1, 1e-5);
    lc_mat4 id = lc_mat4_mul(m, inv);
    for (int c = 0; c < 4; c++)
        for (int k = 0; k < 4; k++)
            CHECK_NEAR(id.m[c][k], c == k ? 1.0 : 0.0, 1e-5);
    lc_mat4 ident = lc_mat4_identity();
    lc_mat4 singular = lc_transform_compose(lc_v3(0, 0, 0), &ident, lc_v3(1, 0, 1));
    CHECK(!lc_transform_inverse(&singular, &inv));
    CHECK(!lc_transform_normal_matrix(&singular, &inv));
}

static void test_normal_matrix(void)
{
    /* The plane x + y = 1 has normal (1,1,0); scaling x by 2 gives x/2 + y = 1, normal
     * (1/2, 1, 0) normalised = (1, 2, 0)/√5. */
    lc_mat4 ident = lc_mat4_identity();
    lc_mat4 m = lc_transform_compose(lc_v3(5, 5, 5), &ident, lc_v3(2, 1, 1));
    lc_mat4 nm;
    CHECK(lc_transform_normal_matrix(&m, &nm));
    lc_vec3 n = lc_transform_normal(&nm, lc_v3(1, 1, 0));
    CHECK_NEAR(n.x, 1 / sqrt(5.0), 1e-6);
    CHECK_NEAR(n.y, 2 / sqrt(5.0), 1e-6);
    CHECK_NEAR(n.z, 0, 1e-7);
    /* For a rotation the normal matrix is the rotation itself. */
    lc_mat4 r = lc_transform_euler_xyz(lc_v3(0.4f, 0.1f, -0.7f));
    CHECK(lc_transform_normal_matrix(&r, &nm));
    for (int c = 0; c < 3; c++)
        for (int k = 0; k < 3; k++)
            CHECK_NEAR(nm.m[c][k], r.m[c][k], 1e-6);
}

static void test_look_at(void)
{
    lc_mat4 r;
    lc_diag d;
    lc_diag_init(&d);
    /* straight down = rotation [0, 0, 0] */
    CHECK(lc_transform_look_at(lc_v3(1, 2, 10), lc_v3(1, 2, 0), &r, &d) == LC_OK);
    for (int c = 0; c < 3; c++)
        check_col(&r, c, c == 0, c == 1, c == 2, 0);
    /* within 1e-6 of −Z still the identity */
    CHECK(lc_transform_look_at(lc_v3(0, 0, 10), lc_v3(1e-6f, 0, 0), &r, &d) == LC_OK);
    check_col(&r, 1, 0, 1, 0, 1e-6);
    check_col(&r, 2, 0, 0, 1, 1e-6);
    /* from (0, −10, 0) to the origin: −Z points +Y, +Y points +Z, +X stays +X */
    CHECK(lc_transform_look_at(lc_v3(0, -10, 0), lc_v3(0, 0, 0), &r, &d) == LC_OK);
    check_col(&r, 2, 0, -1, 0, 1e-7);
    check_col(&r, 1, 0, 0, 1, 1e-7);
    check_col(&r, 0, 1, 0, 0, 1e-7);
    /* straight up: −Z = world +Z, +Y = world +Y, so +X = −X */
    CHECK(lc_transform_look_at(lc_v3(0, 0, 0), lc_v3(0, 0, 5), &r, &d) == LC_OK);
    check_col(&r, 2, 0, 0, -1, 1e-7);
    check_col(&r, 1, 0, 1, 0, 1e-7);
    check_col(&r, 0, -1, 0, 0, 1e-7);
    /* general: from (3, −4, 5) to (0, 0, 1): d = (−3, 4, −4)/√41 */
    CHECK(lc_transform_look_at(lc_v3(3, -4, 5), lc_v3(0, 0, 1), &r, &d) == LC_OK);
    double s = sqrt(41.0);
    check_col(&r, 2, 3 / s, -4 / s, 4 / s, 1e-6);
    /* +Y = (Z − d_z d)/|…| with d_z = −4/√41: (−12, 16, 25)/41 scaled to unit length */
    double yl = sqrt(12.0 * 12 + 16 * 16 + 25 * 25);
    check_col(&r, 1, -12 / yl, 16 / yl, 25 / yl, 1e-6);
    /* +X horizontal (no Z component) and = Y × Z */
    CHECK_NEAR(r.m[0][2], 0, 1e-7);
    CHECK_NEAR(lc_transform_det3(&r), 1, 1e-6);
    /* same point: an error */
    CHECK(lc_transform_look_at(lc_v3(1, 1, 1), lc_v3(1, 1, 1), &r, &d) == LC_ERROR_INVALID);
    CHECK_STR_CONTAINS(d.message, "look_at");
}

int main(void)
{
    test_euler();
    test_compose_inverse();
    test_normal_matrix();
    test_look_at();
    return lc_check_finish();
}
