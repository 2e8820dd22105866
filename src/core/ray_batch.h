/* SPDX-License-Identifier: MIT */
/* A batch of up to 16 rays as a structure of arrays: row i of each array is ray i. The rows
 * are in the order and alignment of Embree's RTCRay16 (org, then dir, then tfar), so the
 * accelerator copies whole rows into its packet; the shadow estimator writes them in
 * straight loops the compiler vectorises. Plain data; no layer owns it. */
#ifndef LC_CORE_RAY_BATCH_H
#define LC_CORE_RAY_BATCH_H

#include <stdint.h>

#include "core/vec.h"

enum { LC_RAY_BATCH_MAX = 16 };

typedef struct lc_ray_batch {
    _Alignas(64) float org_x[LC_RAY_BATCH_MAX];
    _Alignas(64) float org_y[LC_RAY_BATCH_MAX];
    _Alignas(64) float org_z[LC_RAY_BATCH_MAX];
    _Alignas(64) float dir_x[LC_RAY_BATCH_MAX];
    _Alignas(64) float dir_y[LC_RAY_BATCH_MAX];
    _Alignas(64) float dir_z[LC_RAY_BATCH_MAX];
    _Alignas(64) float tfar[LC_RAY_BATCH_MAX];
} lc_ray_batch;

static inline lc_vec3 lc_ray_batch_origin(const lc_ray_batch *b, uint32_t i)
{
    return lc_v3(b->org_x[i], b->org_y[i], b->org_z[i]);
}

static inline lc_vec3 lc_ray_batch_dir(const lc_ray_batch *b, uint32_t i)
{
    return lc_v3(b->dir_x[i], b->dir_y[i], b->dir_z[i]);
}

static inline void lc_ray_batch_set(lc_ray_batch *b, uint32_t i, lc_vec3 org, lc_vec3 dir, float tfar)
{
    b->org_x[i] = org.x;
    b->org_y[i] = org.y;
    b->org_z[i] = org.z;
    b->dir_x[i] = dir.x;
    b->dir_y[i] = dir.y;
    b->dir_z[i] = dir.z;
    b->tfar[i] = tfar;
}

#endif
