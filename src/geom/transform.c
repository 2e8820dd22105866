/* SPDX-License-Identifier: MIT */
#include "geom/transform.h"

#include <math.h>
#include <stddef.h>

#include "core/diag.h"

lc_mat4 lc_transform_euler_xyz(lc_vec3 e)
{
    /* Rz(c)·Ry(b)·Rx(a) written out (Blender `eulO_to_mat3`, XYZ); computed in double so the
     * entries are correctly rounded floats. */
    double ci = cos(e.x), cj = cos(e.y), ch = cos(e.z);
    double si = sin(e.x), sj = sin(e.y), sh = sin(e.z);
    double cc = ci * ch, cs = ci * sh, sc = si * ch, ss = si * sh;
    lc_mat4 r = lc_mat4_identity();
    /* column 0 = image of local X */
    r.m[0][0] = (float)(cj * ch);
    r.m[0][1] = (float)(cj * sh);
    r.m[0][2] = (float)(-sj);
    /* column 1 = image of local Y */
    r.m[1][0] = (float)(sj * sc - cs);
    r.m[1][1] = (float)(sj * ss + cc);
    r.m[1][2] = (float)(cj * si);
    /* column 2 = image of local Z */
    r.m[2][0] = (float)(sj * cc + ss);
    r.m[2][1] = (float)(sj * cs - sc);
    r.m[2][2] = (float)(cj * ci);
    return r;
}

lc_mat4 lc_transform_compose(lc_vec3 location, const lc_mat4 *rotation, lc_vec3 scale)
{
    lc_mat4 r = lc_mat4_identity();
    float s[3] = {scale.x, scale.y, scale.z};
    for (int c = 0; c < 3; c++)
        for (int k = 0; k < 3; k++)
            r.m[c][k] = rotation->m[c][k] * s[c];
    r.m[3][0] = location.x;
    r.m[3][1] = location.y;
    r.m[3][2] = location.z;
    return r;
}

lc_status lc_transform_look_at(lc_vec3 location, lc_vec3 target, lc_mat4 *rotation,
                               lc_diag *diag)
{
    double d[3] = {(double)target.x - location.x, (double)target.y - location.y,
                   (double)target.z - location.z};
    double len = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (!(len > 0.0) || !isfinite(len))
        return lc_diag_set(diag, LC_ERROR_INVALID, NULL, 0, 0, NULL,
                           "look_at target must differ from the location and be finite");
    for (int i = 0; i < 3; i++)
        d[i] /= len;
    double z[3] = {-d[0], -d[1], -d[2]}; /* local +Z is opposite the view direction */
    double y[3];
    double horizontal = sqrt(d[0] * d[0] + d[1] * d[1]);
    if (horizontal <= LC_TRANSFORM_LOOK_AT_POLE_EPS) {
        y[0] = 0.0, y[1] = 1.0, y[2] = 0.0;
        /* Re-orthogonalise against z so the basis stays orthonormal near the pole. */
        double k = y[0] * z[0] + y[1] * z[1] + y[2] * z[2];
        for (int i = 0; i < 3; i++)
            y[i] -= k * z[i];
    } else {
        /* World +Z minus its component along d: in the plane of d and +Z, with y.z > 0. */
        for (int i = 0; i < 3; i++)
            y[i] = (i == 2 ? 1.0 : 0.0) - d[2] * d[i];
    }
    double yl = sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2]);
    for (int i = 0; i < 3; i++)
        y[i] /= yl;
    double x[3] = {y[1] * z[2] - y[2] * z[1], y[2] * z[0] - y[0] * z[2],
                   y[0] * z[1] - y[1] * z[0]};
    lc_mat4 r = lc_mat4_identity();
    for (int i = 0; i < 3; i++) {
        r.m[0][i] = (float)x[i];
        r.m[1][i] = (float)y[i];
        r.m[2][i] = (float)z[i];
    }
    *rotation = r;
    return LC_OK;
}

double lc_transform_det3(const lc_mat4 *m)
{
    const float(*a)[4] = m->m;
    return (double)a[0][0] * ((double)a[1][1] * a[2][2] - (double)a[2][1] * a[1][2]) -
           (double)a[1][0] * ((double)a[0][1] * a[2][2] - (double)a[2][1] * a[0][2]) +
           (double)a[2][0] * ((double)a[0][1] * a[1][2] - (double)a[1][1] * a[0][2]);
}

/* inv3[c][r] = inverse of the 3×3 part (column-major), by cofactors. */
static bool invert3(const lc_mat4 *m, double inv3[3][3])
{
    double det = lc_transform_det3(m);
    if (det == 0.0 || !isfinite(det))
        return false;
    /* Element (row r, col c) is m->m[c][r]. */
#define A(r, c) ((double)m->m[c][r])
    double adj[3][3]; /* adj[r][c] in row-major */
    adj[0][0] = A(1, 1) * A(2, 2) - A(1, 2) * A(2, 1);
    adj[0][1] = A(0, 2) * A(2, 1) - A(0, 1) * A(2, 2);
    adj[0][2] = A(0, 1) * A(1, 2) - A(0, 2) * A(1, 1);
    adj[1][0] = A(1, 2) * A(2, 0) - A(1, 0) * A(2, 2);
    adj[1][1] = A(0, 0) * A(2, 2) - A(0, 2) * A(2, 0);
    adj[1][2] = A(0, 2) * A(1, 0) - A(0, 0) * A(1, 2);
    adj[2][0] = A(1, 0) * A(2, 1) - A(1, 1) * A(2, 0);
    adj[2][1] = A(0, 1) * A(2, 0) - A(0, 0) * A(2, 1);
    adj[2][2] = A(0, 0) * A(1, 1) - A(0, 1) * A(1, 0);
#undef A
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++) {
            inv3[c][r] = adj[r][c] / det;
            if (!isfinite(inv3[c][r]))
                return false;
        }
    return true;
}

bool lc_transform_inverse(const lc_mat4 *m, lc_mat4 *out)
{
    double inv3[3][3];
    if (!invert3(m, inv3))
        return false;
    lc_mat4 r = lc_mat4_identity();
    double t[3] = {m->m[3][0], m->m[3][1], m->m[3][2]};
    for (int row = 0; row < 3; row++) {
        double tr = 0.0;
        for (int c = 0; c < 3; c++) {
            r.m[c][row] = (float)inv3[c][row];
            tr -= inv3[c][row] * t[c];
        }
        r.m[3][row] = (float)tr;
    }
    *out = r;
    return true;
}

bool lc_transform_normal_matrix(const lc_mat4 *m, lc_mat4 *out)
{
    double inv3[3][3];
    if (!invert3(m, inv3))
        return false;
    lc_mat4 r = lc_mat4_identity();
    for (int c = 0; c < 3; c++)
        for (int row = 0; row < 3; row++)
            r.m[c][row] = (float)inv3[row][c]; /* transpose */
    *out = r;
    return true;
}

lc_vec3 lc_transform_normal(const lc_mat4 *normal_matrix, lc_vec3 n)
{
    double v[3];
    for (int row = 0; row < 3; row++)
        v[row] = (double)normal_matrix->m[0][row] * n.x + (double)normal_matrix->m[1][row] * n.y +
                 (double)normal_matrix->m[2][row] * n.z;
    double len = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (!(len > 0.0) || !isfinite(len))
        return lc_v3(0.0f, 0.0f, 0.0f);
    return lc_v3((float)(v[0] / len), (float)(v[1] / len), (float)(v[2] / len));
}
