#include "lamp/shadow.h"

#include "qmc/qmc.h"

/* Generates the distinct rays of one call in order 0, 1, 2, …: the Halton iterator can only
 * step forward, so rays are always produced sequentially. */
typedef struct lc_shadow_gen {
    const lc_shadow_query *q;
    uint32_t max;
    bool disc;        /* rays end on the disc (do_soft and soft size ≠ 0) */
    bool halton;
    float soft_size;
    lc_qmc_point offset;
    lc_qmc_halton_state halton_state;
    /* Constant QMC: the disc angle of sample k is 2π·frac(k/max + offset.u), so its cosine
     * and sine follow by rotating (cos, sin)(2π·offset.u) by 2π/max per sample, in double
     * (no sincos per ray; the error after 256 steps is ~1e-14, far below float). */
    uint32_t rot_next;          /* the sample index (rot_c, rot_s) belong to */
    double rot_c, rot_s, step_c, step_s;
    uint32_t basis_count; /* origins whose (ru, rv) are cached below */
    lc_vec3 ru[LC_SHADOW_BATCH], rv[LC_SHADOW_BATCH];
    uint32_t traced;  /* lanes handed to the callback */
} lc_shadow_gen;

static uint32_t lc_shadow_samples(const lc_lamp *lamp)
{
    int s = lamp->shadow_ray_samples;
    if (s < 1) return 1;
    if (s > LC_SHADOW_MAX_SAMPLES) return LC_SHADOW_MAX_SAMPLES;
    return (uint32_t)s;
}

/* BI caps OSA at 16; the cap also bounds max by LC_SHADOW_MAX_RAYS. */
static uint32_t lc_shadow_osa(const lc_shadow_query *q)
{
    return q->osa > 16 ? 16 : q->osa;
}

uint32_t lc_shadow_max_samples(const lc_shadow_query *query)
{
    uint32_t s = lc_shadow_samples(query->lamp);
    uint32_t tot = s * s, osa = lc_shadow_osa(query);
    bool do_soft = tot >= 2;
    if (query->face_full_osa && osa > 0) return do_soft ? tot / osa + 1 : 1;
    return do_soft ? tot : (osa > 4 ? osa : 5);
}

/* ortho_basis of v = normalize(start − lamp), per origin (2.79 ortho_basis_v3v3_v3, 2.49
 * VecOrthoBasisf). */
static void lc_shadow_basis(const lc_shadow_query *q, lc_vec3 start, lc_vec3 *ru, lc_vec3 *rv)
{
    lc_vec3 v = lc_v3_normalize(lc_v3_sub(start, q->lamp_position));
    if (q->compat == LC_COMPAT_249) lc_qmc_ortho_basis_249(v, ru, rv);
    else lc_qmc_ortho_basis(v, ru, rv);
}

/* Ray j of the sequence: start and end point as ray_shadow_qmc builds them. */
static void lc_shadow_ray(lc_shadow_gen *g, uint32_t j, lc_vec3 *start, lc_vec3 *end)
{
    const lc_shadow_query *q = g->q;
    uint32_t o = q->origin_count == 1 ? 0 : j % q->origin_count;
    *start = q->origins[o];
    *end = q->lamp_position;
    if (!g->disc) return;

    lc_qmc_disc d;
    if (g->halton) {
        d = lc_qmc_sample_disc(lc_qmc_halton_next(&g->halton_state), g->soft_size);
    } else {
        lc_qmc_point p = lc_qmc_hammersley_sample(j, g->max, g->offset);
        if (j != g->rot_next) { /* out of sequence: start the rotation at this sample */
            double a = 2.0 * 3.14159265358979323846 * p.u;
            g->rot_c = cos(a), g->rot_s = sin(a);
        }
        float scale = (float)sqrt(p.v) * g->soft_size * 0.5f;
        d.dx = (float)g->rot_c * scale;
        d.dy = (float)g->rot_s * scale;
        double c = g->rot_c * g->step_c - g->rot_s * g->step_s;
        g->rot_s = g->rot_s * g->step_c + g->rot_c * g->step_s;
        g->rot_c = c;
        g->rot_next = j + 1;
    }
    lc_vec3 ru, rv;
    if (o < g->basis_count) {
        ru = g->ru[o];
        rv = g->rv[o];
    } else {
        lc_shadow_basis(q, *start, &ru, &rv);
    }
    /* BI forms the tangent-plane offset first, then adds it to the lamp position. */
    lc_vec3 off = lc_v3(d.dx * ru.x + d.dy * rv.x, d.dx * ru.y + d.dy * rv.y,
                        d.dx * ru.z + d.dy * rv.z);
    *end = lc_v3_add(q->lamp_position, off);
}

/* Traces distinct rays [from, to) in batches of at most 16 lanes and stores 0/1 per ray.
 * A ray whose length normalize_v3 reports as 0 (|d|² ≤ 1e-35) has dist 0 in BI, so nothing
 * can hit it: it is stored as lit without a lane. */
static void lc_shadow_trace(lc_shadow_gen *g, uint32_t from, uint32_t to, uint8_t *blocked,
                            lc_shadow_occluded_fn occluded, void *ctx)
{
    lc_vec3 start[LC_SHADOW_BATCH], end[LC_SHADOW_BATCH], org[LC_SHADOW_BATCH], dir[LC_SHADOW_BATCH];
    float len2[LC_SHADOW_BATCH], len[LC_SHADOW_BATCH], tfar[LC_SHADOW_BATCH];
    uint32_t idx[LC_SHADOW_BATCH];
    for (uint32_t j = from; j < to;) {
        uint32_t n = to - j < LC_SHADOW_BATCH ? to - j : LC_SHADOW_BATCH;
        /* Generate the batch first, then normalise it in straight loops the compiler can
         * vectorise (sqrt and divide were the latency of the whole estimator). */
        for (uint32_t l = 0; l < n; l++)
            lc_shadow_ray(g, j + l, &start[l], &end[l]);
        for (uint32_t l = 0; l < n; l++) {
            lc_vec3 d = lc_v3_sub(end[l], start[l]);
            dir[l] = d;
            len2[l] = lc_v3_dot(d, d);
        }
        for (uint32_t l = 0; l < n; l++)
            len[l] = sqrtf(len2[l]);
        uint32_t lanes = 0;
        for (uint32_t l = 0; l < n; l++) {
            if (!(len2[l] > 1e-35f)) { /* the origin is the sample point: nothing between */
                blocked[j + l] = 0;
                continue;
            }
            org[lanes] = start[l];
            dir[lanes] = lc_v3_scale(dir[l], 1.0f / len[l]);
            tfar[lanes] = len[l];
            idx[lanes++] = j + l;
        }
        j += n;
        if (lanes == 0) continue;
        uint32_t mask = occluded(ctx, lanes, org, dir, tfar);
        for (uint32_t l = 0; l < lanes; l++) blocked[idx[l]] = (uint8_t)((mask >> l) & 1u);
        g->traced += lanes;
    }
}

float lc_shadow_light_fraction(const lc_shadow_query *query, lc_shadow_occluded_fn occluded,
                               void *ctx, lc_shadow_stats *stats)
{
    if (stats) {
        stats->rays = 0;
        stats->rays_traced = 0;
        stats->bi_samples = 0;
        stats->early_exit = false;
    }
    if (!query || !query->lamp || !query->origins || query->origin_count == 0 || !occluded)
        return 1.0f;

    const lc_lamp *lamp = query->lamp;
    uint32_t samples = lc_shadow_samples(lamp);
    bool do_soft = samples * samples >= 2;

    lc_shadow_gen g;
    g.q = query;
    g.max = lc_shadow_max_samples(query);
    g.soft_size = lamp->shadow_soft_size;
    g.disc = do_soft && g.soft_size != 0.0f;
    g.halton = lamp->shadow_ray_sample_method != LC_SHADOW_CONSTANT_QMC;
    g.traced = 0;
    g.basis_count = 0;
    if (g.disc) {
        if (g.halton) lc_qmc_halton_init(&g.halton_state, lc_qmc_halton_start(&query->key));
        else {
            g.offset = lc_qmc_hammersley_offset(&query->key);
            double a = 2.0 * 3.14159265358979323846 * g.offset.u, step = 2.0 * 3.14159265358979323846 / g.max;
            g.rot_next = 0, g.rot_c = cos(a), g.rot_s = sin(a), g.step_c = cos(step), g.step_s = sin(step);
        }
        uint32_t nb = query->origin_count < g.max ? query->origin_count : g.max;
        if (nb > LC_SHADOW_BATCH) nb = LC_SHADOW_BATCH;
        for (uint32_t o = 0; o < nb; o++)
            lc_shadow_basis(query, query->origins[o], &g.ru[o], &g.rv[o]);
        g.basis_count = nb;
    }

    /* Without the disc, ray n is ray n mod origin_count (same start, end at the lamp):
     * only the first `distinct` rays exist. */
    bool periodic = !g.disc;
    uint32_t distinct = periodic && query->origin_count < g.max ? query->origin_count : g.max;

    /* min_adapt_samples = 4: the rule needs max > 4 and a positive threshold; it is first
     * checked after ray max/3 + 1. */
    float thresh = lamp->shadow_adaptive_threshold;
    bool adaptive = g.halton && g.max > 4 && thresh > 0.0f;
    uint32_t first = adaptive ? g.max / 3 + 1 : g.max;
    if (first > distinct) first = distinct;

    uint8_t blocked[LC_SHADOW_MAX_RAYS];
    lc_shadow_trace(&g, 0, first, blocked, occluded, ctx);
    uint32_t have = first;

    /* Replay ray_shadow_qmc's loop over the traced results. */
    float fac = 0.0f;
    uint32_t n = 0;
    while (n < g.max) {
        uint32_t j = periodic ? n % query->origin_count : n;
        if (j >= have) {
            uint32_t next = have + LC_SHADOW_BATCH < distinct ? have + LC_SHADOW_BATCH : distinct;
            lc_shadow_trace(&g, have, next, blocked, occluded, ctx);
            have = next;
        }
        if (blocked[j]) fac += 1.0f;
        n++;
        if (adaptive && n > g.max / 3) {
            float f = fac / (float)n;
            if (f > 1.0f - thresh || f < thresh) break;
        }
    }

    if (stats) {
        stats->rays = periodic && query->origin_count < n ? query->origin_count : n;
        stats->rays_traced = g.traced;
        stats->bi_samples = n;
        stats->early_exit = n < g.max;
    }
    return 1.0f - fac / (float)n;
}
