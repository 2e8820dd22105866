/* SPDX-License-Identifier: MIT */
/* Area lamp: jitter table, sub-rectangle corners and the Stokes form factor
 * (bi-lamp-types.md §5.1–§5.3). */
#include "lamp/area.h"

#include <math.h>
#include <string.h>

/* The drand48 generator BI's RNG is built on (X ← 0x5DEECE66D·X + 0xB mod 2^48, int = X >> 17,
 * frand = int / 2^31). BI seeds it through three rounds of a hash table of its noise module;
 * Lucerna seeds it with rng_seed(S) = (S << 16) | 0x330E directly (docs/lamp-model.md
 * "Area lamp": the table positions therefore differ from BI's for S ≥ 2). */
typedef struct lc_area_rng { uint64_t x; } lc_area_rng;

static float lc_area_frand(lc_area_rng *r)
{
    r->x = (0x5DEECE66DULL * r->x + 0xBULL) & 0xFFFFFFFFFFFFULL;
    int32_t i = (int32_t)(r->x >> 17);
    return (float)i / 2147483648.0f;
}

/* DP_energy: one relaxation move of point `i` (in place), repelled by every table point in
 * the 3 × 3 periodic copies. */
static void lc_area_relax(float (*t)[2], int n, int i, float sx, float sy)
{
    float m = sx < sy ? sx : sy;
    m *= m;
    float fx = 0.0f, fy = 0.0f;
    for (int a = 0; a < n; a++) {
        for (int oy = -1; oy <= 1; oy++) {
            for (int ox = -1; ox <= 1; ox++) {
                float dx = t[i][0] - t[a][0] - (float)ox * sx;
                float dy = t[i][1] - t[a][1] - (float)oy * sy;
                float d2 = dx * dx + dy * dy;
                if (d2 > 0.0f && d2 < m) {
                    fx += dx / d2;
                    fy += dy / d2;
                }
            }
        }
    }
    float k = 0.1f * m / (float)n;
    float x = t[i][0] + k * fx, y = t[i][1] + k * fy;
    x -= sx * floorf(x / sx + 0.5f);
    y -= sy * floorf(y / sy + 0.5f);
    t[i][0] = x;
    t[i][1] = y;
}

void lc_area_jitter_table(int samples, float size_x, float size_y, float (*out)[2])
{
    memset(out, 0, sizeof(float) * 2 * (size_t)samples);
    if (samples <= 1 || !(size_x > 0.0f) || !(size_y > 0.0f))
        return;
    lc_area_rng r = {((uint64_t)(uint32_t)samples << 16) | 0x330EULL};
    for (int i = 0; i < samples; i++) {
        out[i][0] = (lc_area_frand(&r) - 0.5f) * size_x;
        out[i][1] = (lc_area_frand(&r) - 0.5f) * size_y;
    }
    for (int round = 0; round < 12; round++)
        for (int i = 0; i < samples; i++)
            lc_area_relax(out, samples, i, size_x, size_y);
}

/* jitter_plane_offset: shift, and subtract the full size once where it leaves +size/2. */
static void lc_area_shift(const float (*in)[2], int n, float ox, float oy, float sx, float sy,
                          float (*out)[2])
{
    for (int i = 0; i < n; i++) {
        float x = in[i][0] + ox, y = in[i][1] + oy;
        if (x > 0.5f * sx) x -= sx;
        if (y > 0.5f * sy) y -= sy;
        out[i][0] = x;
        out[i][1] = y;
    }
}

void lc_area_init(lc_area *area, const lc_lamp *lamp, const lc_mat4 *m)
{
    memset(area, 0, sizeof *area);
    int sx = lamp->shadow_ray_samples < 1 ? 1 : lamp->shadow_ray_samples > 16 ? 16 : lamp->shadow_ray_samples;
    int sy = lamp->shadow_ray_samples_y < 1 ? 1 : lamp->shadow_ray_samples_y > 16 ? 16 : lamp->shadow_ray_samples_y;
    bool rect = lamp->shape == LC_AREA_RECTANGLE;
    area->samples = rect ? sx * sy : sx * sx;
    area->size_x = lamp->shadow_soft_size;
    area->size_y = rect ? lamp->size_y : lamp->shadow_soft_size;
    area->center = lc_v3(m->m[3][0], m->m[3][1], m->m[3][2]);
    area->axis_x = lc_v3(m->m[0][0], m->m[0][1], m->m[0][2]);
    area->axis_y = lc_v3(m->m[1][0], m->m[1][1], m->m[1][2]);
    area->axis = lc_v3_neg(lc_v3_normalize(lc_v3(m->m[2][0], m->m[2][1], m->m[2][2])));
    area->gamma = lamp->gamma;

    /* area_lamp_vectors: both half sizes are divided by sqrt(S), also for RECTANGLE. */
    float root = sqrtf((float)area->samples);
    float hx = 0.5f * area->size_x / root, hy = 0.5f * area->size_y / root;
    lc_vec3 X = lc_v3_scale(area->axis_x, hx), Y = lc_v3_scale(area->axis_y, hy);
    lc_vec3 c = area->center;
    area->corner[0] = lc_v3_sub(lc_v3_sub(c, X), Y);
    area->corner[1] = lc_v3_add(lc_v3_sub(c, X), Y);
    area->corner[2] = lc_v3_add(lc_v3_add(c, X), Y);
    area->corner[3] = lc_v3_sub(lc_v3_add(c, X), Y);
    /* 0·∞ in BI for a zero size (NaN); Lucerna gives E = 0 there (lc_area_energy). */
    area->areasize = lamp->distance * lamp->distance / (4.0f * hx * hy);

    lc_area_jitter_table(area->samples, area->size_x, area->size_y, area->table[0]);
    const float (*t0)[2] = (const float (*)[2])area->table[0];
    float hsx = 0.5f * area->size_x, hsy = 0.5f * area->size_y;
    lc_area_shift(t0, area->samples, hsx, 0.0f, area->size_x, area->size_y, area->table[1]);
    lc_area_shift(t0, area->samples, hsx, hsy, area->size_x, area->size_y, area->table[2]);
    lc_area_shift(t0, area->samples, 0.0f, hsy, area->size_x, area->size_y, area->table[3]);
}

static void lc_area_unit(double v[3])
{
    double len = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (len > 0.0) {
        v[0] /= len, v[1] /= len, v[2] /= len;
    }
}

double lc_area_stokes(const lc_vec3 c[4], lc_vec3 p, lc_vec3 vn)
{
    double u[4][3];
    for (int k = 0; k < 4; k++) {
        u[k][0] = (double)p.x - (double)c[k].x;
        u[k][1] = (double)p.y - (double)c[k].y;
        u[k][2] = (double)p.z - (double)c[k].z;
        lc_area_unit(u[k]);
    }
    double f = 0.0;
    for (int k = 0; k < 4; k++) {
        const double *a = u[k], *b = u[(k + 1) & 3];
        double n[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
        lc_area_unit(n);
        double d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
        d = d < -1.0 ? -1.0 : d > 1.0 ? 1.0 : d;
        f += acos(d) * ((double)vn.x * n[0] + (double)vn.y * n[1] + (double)vn.z * n[2]);
    }
    return f > 0.0 ? f : 0.0;
}

float lc_area_energy(const lc_area *area, lc_vec3 p, lc_vec3 n)
{
    if (lc_v3_dot(lc_v3_sub(p, area->center), area->axis) < 0.0f)
        return 0.0f;
    if (!(area->size_x > 0.0f) || !(area->size_y > 0.0f) || !isfinite(area->areasize))
        return 0.0f;
    lc_vec3 vn = lc_v3_neg(n);
    double acc = 0.0;
    for (int s = 0; s < area->samples; s++) {
        lc_vec3 o = lc_v3_add(lc_v3_scale(area->axis_x, area->table[0][s][0]),
                              lc_v3_scale(area->axis_y, area->table[0][s][1]));
        lc_vec3 c[4];
        for (int k = 0; k < 4; k++)
            c[k] = lc_v3_add(area->corner[k], o);
        acc += lc_area_stokes(c, p, vn);
    }
    float e = (float)(acc / (double)area->samples) * area->areasize;
    return area->gamma == 1.0f ? e : powf(e, area->gamma);
}

const float (*lc_area_shadow_table(const lc_area *area, const lc_lamp *lamp, int px, int py,
                                   const lc_rng_key *key, float (*scratch)[2]))[2]
{
    if (lamp->use_jitter) {
        float u = lc_rng_float(key, LC_RNG_DIM_AREA_NOISE_U), v = lc_rng_float(key, LC_RNG_DIM_AREA_NOISE_V);
        lc_area_shift((const float (*)[2])area->table[0], area->samples, u * area->size_x,
                      v * area->size_y, area->size_x, area->size_y, scratch);
        return (const float (*)[2])scratch;
    }
    if (lamp->use_dither)
        return (const float (*)[2])area->table[(px & 1) + 2 * (py & 1)];
    return (const float (*)[2])area->table[0];
}
