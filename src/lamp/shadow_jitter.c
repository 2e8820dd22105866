/* SPDX-License-Identifier: MIT */
/* Constant Jittered area shadows (rayshade.c ray_shadow_jitter, bi-lamp-types.md §5.3),
 * through the same 16-ray batches as the QMC estimator. */
#include "lamp/shadow.h"

#include <math.h>

static uint32_t lc_jitter_mask(uint32_t samples, uint32_t mask)
{
    if (samples == 4) mask |= (mask >> 4) | (mask >> 8);
    else if (samples == 9) mask |= mask >> 9;
    return mask;
}

bool lc_shadow_jitter_can_be_undefined(uint32_t samples, uint32_t osa)
{
    if (samples < 2 || osa == 0)
        return false;
    if (osa > 16) osa = 16;
    for (uint32_t b = 0; b < osa; b++) {
        uint32_t mask = lc_jitter_mask(samples, 1u << b);
        bool any = false;
        for (uint32_t s = 0; s < samples && !any; s++)
            any = (mask >> (s % osa)) & 1u;
        if (!any)
            return true;
    }
    return false;
}

float lc_shadow_jitter_fraction(const lc_jitter_query *q, lc_shadow_occluded_fn occluded,
                                void *ctx, lc_shadow_stats *stats, bool *undefined)
{
    if (stats) {
        stats->rays = stats->rays_traced = stats->bi_samples = 0;
        stats->early_exit = false;
    }
    if (undefined)
        *undefined = false;
    if (!q || !occluded || (q->samples >= 2 && !q->table))
        return 1.0f;
    uint32_t S = q->samples > LC_SHADOW_MAX_SAMPLES * LC_SHADOW_MAX_SAMPLES
                     ? LC_SHADOW_MAX_SAMPLES * LC_SHADOW_MAX_SAMPLES
                     : q->samples;
    uint32_t osa = q->osa > 16 ? 16 : q->osa;
    uint32_t mask = lc_jitter_mask(S, q->mask);
    lc_ray_batch b;
    uint32_t lanes = 0, blocked = 0, div = 0;
    lc_vec3 o = q->origin;
    for (uint32_t s = 0, j = 0; s < (S < 2 ? 1u : S); s++) {
        lc_vec3 end = q->lamp_position;
        if (S >= 2) {
            if (osa) {
                uint32_t bit = j;
                j = j + 1 == osa ? 0 : j + 1;
                if (!((mask >> bit) & 1u))
                    continue;
            }
            float x = q->table[s][0], y = q->table[s][1];
            end = lc_v3_add(q->lamp_position, lc_v3_add(lc_v3_scale(q->rect_x, x), lc_v3_scale(q->rect_y, y)));
        }
        div++;
        lc_vec3 d = lc_v3_sub(end, o);
        float len2 = lc_v3_dot(d, d);
        if (!(len2 > 1e-35f)) /* the origin is the target: nothing in between */
            continue;
        float len = sqrtf(len2);
        lc_ray_batch_set(&b, lanes++, o, lc_v3_scale(d, 1.0f / len), len);
        if (lanes == LC_SHADOW_BATCH) {
            uint32_t m = occluded(ctx, lanes, &b);
            blocked += (uint32_t)__builtin_popcount(m & 0xFFFFu);
            if (stats) stats->rays_traced += lanes;
            lanes = 0;
        }
    }
    if (lanes) {
        uint32_t m = occluded(ctx, lanes, &b) & ((1u << lanes) - 1u);
        blocked += (uint32_t)__builtin_popcount(m);
        if (stats) stats->rays_traced += lanes;
    }
    if (stats) {
        stats->rays = div;
        stats->bi_samples = div;
    }
    if (div == 0) {
        if (undefined)
            *undefined = true;
        return 1.0f;
    }
    float f = 1.0f - (float)blocked / (float)div;
    return q->umbra ? sqrtf(f) : f;
}

uint32_t lc_shadow_jitter_region(const lc_jitter_query *q, lc_vec3 *out)
{
    if (!q || q->samples < 2 || !q->table)
        return 0;
    uint32_t S = q->samples > LC_SHADOW_MAX_SAMPLES * LC_SHADOW_MAX_SAMPLES
                     ? LC_SHADOW_MAX_SAMPLES * LC_SHADOW_MAX_SAMPLES
                     : q->samples;
    double x0 = HUGE_VAL, x1 = -HUGE_VAL, y0 = HUGE_VAL, y1 = -HUGE_VAL;
    for (uint32_t s = 0; s < S; s++) {
        double x = q->table[s][0], y = q->table[s][1];
        if (!isfinite(x) || !isfinite(y))
            return 0;
        x0 = fmin(x0, x), x1 = fmax(x1, x), y0 = fmin(y0, y), y1 = fmax(y1, y);
    }
    return lc_shadow_rect_region(q->lamp_position, q->rect_x, q->rect_y, x0, x1, y0, y1, out);
}
