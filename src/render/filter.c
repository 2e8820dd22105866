/* SPDX-License-Identifier: MIT */
/* OSA pattern, centroid quantisation and pixel filters: BI `initrender.c`
 * (`init_render_jit`, `make_sample_tables`, `calc_weight`, the `filt_*` kernels) and the
 * visit order of `ray_shadow_jittered_coords` (bi-lamp-model.md §4, §8). Single precision. */
#include "render/filter.h"

#include <math.h>
#include <stddef.h>

#include "core/diag.h"

/* BLI_initjit(jit, n) minus 0.5 (x right, y up), from a float32 port of the generator. */
static const float jit5[5][2] = {
    {-0.433188f, -0.482707f}, {-0.056167f, -0.292896f}, {0.334296f, -0.103912f},
    {-0.248470f, 0.089112f},  {0.163152f, 0.323312f},
};
static const float jit8[8][2] = {
    {0.476616f, -0.481442f}, {-0.155739f, -0.352803f}, {0.219323f, -0.238488f},
    {-0.393299f, -0.110962f}, {-0.024709f, 0.013899f}, {0.336000f, 0.147440f},
    {-0.272843f, 0.269931f}, {0.095888f, 0.388695f},
};
static const float jit11[11][2] = {
    {0.391225f, 0.486445f},   {-0.124128f, -0.282976f}, {0.172913f, -0.287075f},
    {0.484024f, -0.184141f},  {-0.298251f, -0.032528f}, {0.034629f, -0.002500f},
    {0.290978f, 0.060423f},   {-0.450151f, 0.249550f},  {-0.172223f, 0.264992f},
    {0.126426f, 0.348674f},   {-0.334906f, -0.492169f},
};
static const float jit16[16][2] = {
    {-0.437843f, 0.462782f},  {-0.195315f, -0.447720f}, {0.041677f, -0.363688f},
    {0.248374f, -0.191501f},  {0.498686f, -0.280190f},  {-0.263480f, -0.191346f},
    {-0.024553f, -0.130442f}, {0.187462f, 0.036617f},   {0.440127f, -0.033480f},
    {-0.298627f, 0.055712f},  {-0.048045f, 0.150034f},  {0.254061f, 0.279258f},
    {-0.475878f, 0.220384f},  {-0.236653f, 0.313059f},  {0.016613f, 0.382175f},
    {0.305132f, -0.474453f},
};

/* ray_shadow_jittered_coords: "reordering sample positions to give better results with
 * adaptive sampling, when it usually only takes 4 samples". */
static const int order8[8] = {0, 1, 5, 6, 2, 3, 4, 7};
static const int order11[11] = {1, 3, 8, 10, 0, 2, 4, 5, 6, 7, 9};
static const int order16[16] = {1, 3, 9, 12, 0, 6, 7, 8, 13, 2, 4, 5, 10, 11, 14, 15};

bool lc_osa_pattern_init(lc_osa_pattern *pattern, int count)
{
    const float (*jit)[2];
    const int *order;
    switch (count) {
    case 5: jit = jit5; order = NULL; break;
    case 8: jit = jit8; order = order8; break;
    case 11: jit = jit11; order = order11; break;
    case 16: jit = jit16; order = order16; break;
    default: return false;
    }
    pattern->count = count;
    for (int s = 0; s < LC_OSA_MAX; s++) {
        pattern->jit[s][0] = s < count ? jit[s][0] : 0.0f;
        pattern->jit[s][1] = s < count ? jit[s][1] : 0.0f;
        pattern->shadow_order[s] = s < count && order ? order[s] : s;
    }
    return true;
}

float lc_osa_cent_lut(int j)
{
    if (j < 0)
        j = 0;
    if (j > 15)
        j = 15;
    return -0.45f + (float)j / 16.0f;
}

int lc_osa_cent_index(float sum, int covered)
{
    if (covered < 1)
        return 8;
    /* make_sample_tables: i = 8 + (15.9f·sum / val), converted to int by truncation. */
    float f = 8.0f + 15.9f * sum / (float)covered;
    int j = f >= 0.0f ? (int)f : 0;
    return j > 15 ? 15 : j;
}

void lc_osa_centroid(const lc_osa_pattern *pattern, uint32_t mask, float *dx, float *dy)
{
    /* BI adds two 8-sample partial sums (fpx1[mask & 255] + fpx2[mask >> 8]). */
    float sx[2] = {0.0f, 0.0f}, sy[2] = {0.0f, 0.0f};
    int covered = 0;
    for (int s = 0; s < pattern->count; s++) {
        if (mask & (1u << s)) {
            sx[s >> 3] += pattern->jit[s][0];
            sy[s >> 3] += pattern->jit[s][1];
            covered++;
        }
    }
    if (covered == 0) {
        *dx = *dy = 0.0f;
        return;
    }
    *dx = lc_osa_cent_lut(lc_osa_cent_index(sx[0] + sx[1], covered));
    *dy = lc_osa_cent_lut(lc_osa_cent_index(sy[0] + sy[1], covered));
}

static float filt_quadratic(float x)
{
    x = fabsf(x);
    if (x < 0.5f)
        return 0.75f - x * x;
    if (x < 1.5f)
        return 0.5f * (x - 1.5f) * (x - 1.5f);
    return 0.0f;
}

/* Cubic B-spline. */
static float filt_cubic(float x)
{
    x = fabsf(x);
    float x2 = x * x;
    if (x < 1.0f)
        return 0.5f * x * x2 - x2 + 2.0f / 3.0f;
    if (x < 2.0f)
        return (2.0f - x) * (2.0f - x) * (2.0f - x) / 6.0f;
    return 0.0f;
}

static float filt_catmullrom(float x)
{
    x = fabsf(x);
    float x2 = x * x;
    if (x < 1.0f)
        return 1.5f * x2 * x - 2.5f * x2 + 1.0f;
    if (x < 2.0f)
        return -0.5f * x2 * x + 2.5f * x2 - 4.0f * x + 2.0f;
    return 0.0f;
}

/* Mitchell–Netravali with B = C = 1/3: (1/6)·((12−9B−6C)|x|³ + (−18+12B+6C)x² + (6−2B)) inside
 * |x| < 1, (1/6)·((−B−6C)|x|³ + (6B+30C)x² + (−12B−48C)|x| + (8B+24C)) for 1 ≤ |x| < 2. */
static float filt_mitchell(float x)
{
    const float b = 1.0f / 3.0f, c = 1.0f / 3.0f;
    const float p0 = (6.0f - 2.0f * b) / 6.0f;
    const float p2 = (-18.0f + 12.0f * b + 6.0f * c) / 6.0f;
    const float p3 = (12.0f - 9.0f * b - 6.0f * c) / 6.0f;
    const float q0 = (8.0f * b + 24.0f * c) / 6.0f;
    const float q1 = (-12.0f * b - 48.0f * c) / 6.0f;
    const float q2 = (6.0f * b + 30.0f * c) / 6.0f;
    const float q3 = (-b - 6.0f * c) / 6.0f;
    x = fabsf(x);
    if (x < 1.0f)
        return p0 + x * x * (p2 + x * p3);
    if (x < 2.0f)
        return q0 + x * (q1 + x * (q2 + x * q3));
    return 0.0f;
}

float lc_filter_weight(lc_pixel_filter type, float size, float dist, bool centre)
{
    switch (type) {
    case LC_PIXEL_FILTER_BOX: return centre ? 1.0f : 0.0f;
    case LC_PIXEL_FILTER_TENT: return dist < size ? size - dist : 0.0f;
    case LC_PIXEL_FILTER_GAUSSIAN: {
        float x = dist * size;
        return 1.0f / expf(x * x) - 1.0f / expf(size * size * 2.25f);
    }
    case LC_PIXEL_FILTER_QUADRATIC: return filt_quadratic(dist * size);
    case LC_PIXEL_FILTER_CUBIC: return filt_cubic(dist * size);
    case LC_PIXEL_FILTER_CATMULLROM: return filt_catmullrom(dist * size);
    case LC_PIXEL_FILTER_MITCHELL: return filt_mitchell(dist * size);
    }
    return 0.0f;
}

/* calc_weight for BI neighbour (i, j) (y up): sample s at jit[s] + (i, j) from that pixel. */
static float calc_weight(const lc_osa_pattern *p, lc_pixel_filter type, float size, int i, int j,
                         float weight[LC_OSA_MAX])
{
    float total = 0.0f;
    for (int s = 0; s < p->count; s++) {
        float x = p->jit[s][0] + (float)i;
        float y = p->jit[s][1] + (float)j;
        float dist = (float)sqrt((double)(x * x + y * y));
        weight[s] = lc_filter_weight(type, size, dist, i == 0 && j == 0);
        total += weight[s];
    }
    return total;
}

lc_status lc_filter_table_init(lc_filter_table *table, const lc_osa_pattern *pattern,
                               lc_pixel_filter type, float size, lc_diag *diag)
{
    if (type < LC_PIXEL_FILTER_BOX || type > LC_PIXEL_FILTER_MITCHELL)
        return lc_diag_set(diag, LC_ERROR_INVALID, NULL, 0, 0, "render.pixel_filter_type",
                           "unknown filter type %d", (int)type);
    if (!isfinite(size) || !(size > 0.0f))
        return lc_diag_set(diag, LC_ERROR_INVALID, NULL, 0, 0, "render.filter_size",
                           "expected a filter size > 0; got %g", (double)size);
    if (pattern->count < 1 || pattern->count > LC_OSA_MAX)
        return lc_diag_set(diag, LC_ERROR_INVALID, NULL, 0, 0, "render.antialiasing_samples",
                           "expected 1…%d samples; got %d", LC_OSA_MAX, pattern->count);

    /* make_sample_tables: the total over the 9 neighbours (j outer, i inner) first. */
    float w[LC_OSA_MAX];
    float total = 0.0f;
    for (int j = -1; j <= 1; j++)
        for (int i = -1; i <= 1; i++)
            total += calc_weight(pattern, type, size, i, j, w);
    if (!isfinite(total) || !(total > 0.0f))
        return lc_diag_set(diag, LC_ERROR_INVALID, NULL, 0, 0, "render.filter_size",
                           "filter weights sum to %g at size %g", (double)total, (double)size);
    float inv = 1.0f / total;

    table->count = pattern->count;
    for (int s = 0; s < LC_OSA_MAX; s++)
        for (int r = 0; r < 3; r++)
            for (int c = 0; c < 3; c++)
                table->weight[s][r][c] = 0.0f;
    /* BI's weight for neighbour (i, j) is splatted (add_filt_fmask) to the pixel at offset
     * (−i, −j), y up: it is the filter at the distance from the sample to that pixel's
     * centre. In output rows (y down) that pixel is at (dx, dy) = (−i, +j). */
    for (int j = -1; j <= 1; j++) {
        for (int i = -1; i <= 1; i++) {
            calc_weight(pattern, type, size, i, j, w);
            for (int s = 0; s < pattern->count; s++)
                table->weight[s][1 + j][1 - i] = w[s] * inv;
        }
    }
    return LC_OK;
}

void lc_filter_mask_weights(const lc_filter_table *table, uint32_t mask, float out[3][3])
{
    for (int r = 0; r < 3; r++) {
        for (int c = 0; c < 3; c++) {
            float part[2] = {0.0f, 0.0f};
            for (int s = 0; s < table->count; s++)
                if (mask & (1u << s))
                    part[s >> 3] += table->weight[s][r][c];
            out[r][c] = part[0] + part[1];
        }
    }
}

void lc_filter_splat(const float weights[3][3], const float *value, int channels, float *buf,
                     int width, int height, int x, int y)
{
    for (int dy = -1; dy <= 1; dy++) {
        int yy = y + dy;
        if (yy < 0 || yy >= height)
            continue;
        for (int dx = -1; dx <= 1; dx++) {
            int xx = x + dx;
            float w = weights[1 + dy][1 + dx];
            if (xx < 0 || xx >= width || w == 0.0f)
                continue;
            float *px = buf + ((size_t)yy * (size_t)width + (size_t)xx) * (size_t)channels;
            for (int k = 0; k < channels; k++)
                px[k] += w * value[k];
        }
    }
}
