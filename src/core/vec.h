/* SPDX-License-Identifier: MIT */
/* Small vector and matrix math, all inline. Single precision, as BI computed. */
#ifndef LC_CORE_VEC_H
#define LC_CORE_VEC_H

#include <math.h>

typedef struct lc_vec3 { float x, y, z; } lc_vec3;

/* Column-major 4×4 affine matrix: m[col][row]; points transform as m·(x, y, z, 1). */
typedef struct lc_mat4 { float m[4][4]; } lc_mat4;

static inline lc_vec3 lc_v3(float x, float y, float z) { lc_vec3 v = {x, y, z}; return v; }
static inline lc_vec3 lc_v3_add(lc_vec3 a, lc_vec3 b) { return lc_v3(a.x + b.x, a.y + b.y, a.z + b.z); }
static inline lc_vec3 lc_v3_sub(lc_vec3 a, lc_vec3 b) { return lc_v3(a.x - b.x, a.y - b.y, a.z - b.z); }
static inline lc_vec3 lc_v3_scale(lc_vec3 a, float s) { return lc_v3(a.x * s, a.y * s, a.z * s); }
static inline lc_vec3 lc_v3_mul(lc_vec3 a, lc_vec3 b) { return lc_v3(a.x * b.x, a.y * b.y, a.z * b.z); }
static inline lc_vec3 lc_v3_neg(lc_vec3 a) { return lc_v3(-a.x, -a.y, -a.z); }
static inline float lc_v3_dot(lc_vec3 a, lc_vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static inline lc_vec3 lc_v3_cross(lc_vec3 a, lc_vec3 b)
{
    return lc_v3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}
static inline float lc_v3_length(lc_vec3 a) { return sqrtf(lc_v3_dot(a, a)); }
/* Returns a unit vector, or the zero vector for a zero input. */
static inline lc_vec3 lc_v3_normalize(lc_vec3 a)
{
    float len = lc_v3_length(a);
    return len > 0.0f ? lc_v3_scale(a, 1.0f / len) : lc_v3(0.0f, 0.0f, 0.0f);
}
static inline float lc_v3_get(lc_vec3 a, int i) { return i == 0 ? a.x : (i == 1 ? a.y : a.z); }

static inline lc_mat4 lc_mat4_identity(void)
{
    lc_mat4 r = {{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}};
    return r;
}
static inline lc_mat4 lc_mat4_mul(lc_mat4 a, lc_mat4 b)
{
    lc_mat4 r;
    for (int c = 0; c < 4; c++)
        for (int k = 0; k < 4; k++)
            r.m[c][k] = a.m[0][k] * b.m[c][0] + a.m[1][k] * b.m[c][1] + a.m[2][k] * b.m[c][2] +
                        a.m[3][k] * b.m[c][3];
    return r;
}
static inline lc_vec3 lc_mat4_point(const lc_mat4 *a, lc_vec3 p)
{
    return lc_v3(a->m[0][0] * p.x + a->m[1][0] * p.y + a->m[2][0] * p.z + a->m[3][0],
                 a->m[0][1] * p.x + a->m[1][1] * p.y + a->m[2][1] * p.z + a->m[3][1],
                 a->m[0][2] * p.x + a->m[1][2] * p.y + a->m[2][2] * p.z + a->m[3][2]);
}
static inline lc_vec3 lc_mat4_dir(const lc_mat4 *a, lc_vec3 d)
{
    return lc_v3(a->m[0][0] * d.x + a->m[1][0] * d.y + a->m[2][0] * d.z,
                 a->m[0][1] * d.x + a->m[1][1] * d.y + a->m[2][1] * d.z,
                 a->m[0][2] * d.x + a->m[1][2] * d.y + a->m[2][2] * d.z);
}

#endif
