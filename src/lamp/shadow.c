/* SPDX-License-Identifier: MIT */
#include "lamp/shadow.h"

#include <math.h>
#include <string.h>

#include "qmc/qmc.h"

#define LC_SHADOW_PI 3.14159265358979323846
#define LC_SHADOW_SLICE (LC_SHADOW_MAX_ORIGINS + LC_SHADOW_BATCH - 1)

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
    /* Constant QMC: the disc angle of sample k is 2π·(k/max + offset.u) (the wrap into
     * [0, 1) changes neither cosine nor sine), so sample j + l is sample j turned by
     * 2π·l/max. rot is (cos, sin) of sample rot_next; turn[l] is (cos, sin)(2π·l/max) for
     * l = 0 … 16, made once per call by repeated turning in double. A batch then needs no
     * sincos and no serial chain: each lane is one complex product (error ~1e-15 after 256
     * samples, far below float). */
    uint32_t rot_next;
    double rot_c, rot_s;
    double turn_c[LC_SHADOW_BATCH + 1], turn_s[LC_SHADOW_BATCH + 1];
    /* The origins and their disc bases (ru, rv), repeated: entry m is origin
     * m % origin_count, for m < origin_count + 15, so rays j … j + 15 read one contiguous
     * slice starting at j % origin_count (straight loops again, whatever the count). */
    float sx[LC_SHADOW_SLICE], sy[LC_SHADOW_SLICE], sz[LC_SHADOW_SLICE];
    float ux[LC_SHADOW_SLICE], uy[LC_SHADOW_SLICE], uz[LC_SHADOW_SLICE];
    float vx[LC_SHADOW_SLICE], vy[LC_SHADOW_SLICE], vz[LC_SHADOW_SLICE];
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

/* tot of ray_shadow_qmc: samples², or the rectangle's total_samples. */
static uint32_t lc_shadow_total(const lc_shadow_query *q)
{
    if (q->rect) {
        uint32_t t = q->total_samples;
        const uint32_t cap = LC_SHADOW_MAX_SAMPLES * LC_SHADOW_MAX_SAMPLES;
        return t < 1 ? 1 : t > cap ? cap : t;
    }
    uint32_t s = lc_shadow_samples(q->lamp);
    return s * s;
}

uint32_t lc_shadow_max_samples(const lc_shadow_query *query)
{
    uint32_t tot = lc_shadow_total(query), osa = lc_shadow_osa(query);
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

static void lc_shadow_turn_init(lc_shadow_gen *g)
{
    double a = 2.0 * LC_SHADOW_PI * g->offset.u, step = 2.0 * LC_SHADOW_PI / g->max;
    g->rot_next = 0, g->rot_c = cos(a), g->rot_s = sin(a);
    double sc = cos(step), ss = sin(step);
    g->turn_c[0] = 1.0, g->turn_s[0] = 0.0;
    for (uint32_t l = 0; l < LC_SHADOW_BATCH; l++) {
        g->turn_c[l + 1] = g->turn_c[l] * sc - g->turn_s[l] * ss;
        g->turn_s[l + 1] = g->turn_s[l] * sc + g->turn_c[l] * ss;
    }
}

/* The disc offsets (dx[l], dy[l]) of rays j … j + n − 1 (QMC_sampleDisc of QMC_getSample). */
static void lc_shadow_disc(lc_shadow_gen *g, uint32_t j, uint32_t n, float *dx, float *dy)
{
    if (g->halton) {
        for (uint32_t l = 0; l < n; l++) {
            lc_qmc_disc d = lc_qmc_sample_disc(lc_qmc_halton_next(&g->halton_state), g->soft_size);
            dx[l] = d.dx;
            dy[l] = d.dy;
        }
        return;
    }
    if (j != g->rot_next) { /* out of sequence: start the turning at this sample */
        double a = 2.0 * LC_SHADOW_PI * lc_qmc_hammersley_sample(j, g->max, g->offset).u;
        g->rot_c = cos(a), g->rot_s = sin(a);
    }
    /* The bit reversal stays scalar (GCC turns it into bswap, which SSE2 cannot do on
     * vectors); the rest of the batch runs as one vectorised loop over these. */
    double ri[LC_SHADOW_BATCH];
    for (uint32_t l = 0; l < n; l++) ri[l] = lc_qmc_radical_inverse_2(j + l);
    double bc = g->rot_c, bs = g->rot_s, ov = g->offset.v;
    const double *tc = g->turn_c, *ts = g->turn_s;
    float soft = g->soft_size;
    for (uint32_t l = 0; l < n; l++) {
        /* The radius as lc_qmc_sample_disc computes it from lc_qmc_hammersley_sample's v. */
        double v = ri[l] + ov;
        v = v >= 1.0 ? v - 1.0 : v;
        float scale = (float)sqrt(v) * soft * 0.5f;
        double c = bc * tc[l] - bs * ts[l];
        double sn = bs * tc[l] + bc * ts[l];
        dx[l] = (float)c * scale;
        dy[l] = (float)sn * scale;
    }
    g->rot_c = bc * g->turn_c[n] - bs * g->turn_s[n];
    g->rot_s = bs * g->turn_c[n] + bc * g->turn_s[n];
    g->rot_next = j + n;
}

/* Fills the slice tables: origin o and its disc basis (when the rays end on the disc). */
static void lc_shadow_origins_init(lc_shadow_gen *g)
{
    const lc_shadow_query *q = g->q;
    uint32_t oc = q->origin_count;
    for (uint32_t o = 0; o < oc; o++) {
        lc_vec3 s = q->origins[o], ru = lc_v3(0, 0, 0), rv = lc_v3(0, 0, 0);
        if (g->disc && !q->rect) lc_shadow_basis(q, s, &ru, &rv);
        for (uint32_t m = o; m < oc + LC_SHADOW_BATCH - 1; m += oc) {
            g->sx[m] = s.x, g->sy[m] = s.y, g->sz[m] = s.z;
            g->ux[m] = ru.x, g->uy[m] = ru.y, g->uz[m] = ru.z;
            g->vx[m] = rv.x, g->vy[m] = rv.y, g->vz[m] = rv.z;
        }
    }
}

/* Rays j … j + n − 1 as ray_shadow_qmc builds them: row l of b gets the start of ray j + l
 * (origins[(j + l) % origin_count]); (ex, ey, ez)[l] its end, the lamp position plus the
 * disc offset along that origin's (ru, rv). BI forms the tangent-plane offset first, then
 * adds it to the lamp position. */
static void lc_shadow_ends(lc_shadow_gen *g, uint32_t j, uint32_t n, lc_ray_batch *b, float *ex,
                           float *ey, float *ez)
{
    const lc_shadow_query *q = g->q;
    lc_vec3 lamp = q->lamp_position;
    uint32_t o = q->origin_count == 1 ? 0 : j % q->origin_count;
    const float *sx = g->sx + o, *sy = g->sy + o, *sz = g->sz + o;
    for (uint32_t l = 0; l < n; l++) {
        b->org_x[l] = sx[l];
        b->org_y[l] = sy[l];
        b->org_z[l] = sz[l];
    }
    if (!g->disc) {
        for (uint32_t l = 0; l < n; l++) ex[l] = lamp.x, ey[l] = lamp.y, ez[l] = lamp.z;
        return;
    }
    if (q->rect) {
        /* QMC_sampleRect, then M·s added to the lamp position (ray_shadow_qmc's area branch,
         * taken by spot, sun and area lamps). */
        lc_vec3 X = q->rect_x, Y = q->rect_y;
        for (uint32_t l = 0; l < n; l++) {
            lc_qmc_point s = g->halton ? lc_qmc_halton_next(&g->halton_state)
                                       : lc_qmc_hammersley_sample(j + l, g->max, g->offset);
            float su = (float)(s.u - 0.5) * q->size_x, sv = (float)(s.v - 0.5) * q->size_y;
            ex[l] = lamp.x + (X.x * su + Y.x * sv);
            ey[l] = lamp.y + (X.y * su + Y.y * sv);
            ez[l] = lamp.z + (X.z * su + Y.z * sv);
        }
        return;
    }
    float dx[LC_SHADOW_BATCH], dy[LC_SHADOW_BATCH];
    lc_shadow_disc(g, j, n, dx, dy);
    const float *ux = g->ux + o, *uy = g->uy + o, *uz = g->uz + o;
    const float *vx = g->vx + o, *vy = g->vy + o, *vz = g->vz + o;
    for (uint32_t l = 0; l < n; l++) {
        ex[l] = lamp.x + (dx[l] * ux[l] + dy[l] * vx[l]);
        ey[l] = lamp.y + (dx[l] * uy[l] + dy[l] * vy[l]);
        ez[l] = lamp.z + (dx[l] * uz[l] + dy[l] * vz[l]);
    }
}

/* blocked[l] = bit l of mask for l < n. */
static void lc_shadow_store_bits(uint8_t *blocked, uint32_t mask, uint32_t n)
{
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
    if (n == LC_SHADOW_BATCH) {
        /* Four bits at a time: nibble · 0x00204081 moves bit b to bit 8b (the other
         * products land on distinct bits that the mask drops, so nothing carries). */
        for (uint32_t k = 0; k < LC_SHADOW_BATCH / 4; k++) {
            uint32_t bytes = (((mask >> (4 * k)) & 0xFu) * 0x00204081u) & 0x01010101u;
            memcpy(blocked + 4 * k, &bytes, sizeof bytes);
        }
        return;
    }
#endif
    for (uint32_t l = 0; l < n; l++) blocked[l] = (uint8_t)((mask >> l) & 1u);
}

/* Traces distinct rays [from, to) in batches of at most 16 lanes and stores 0/1 per ray.
 * A ray whose length normalize_v3 reports as 0 (|d|² ≤ 1e-35) has dist 0 in BI, so nothing
 * can hit it: it is stored as lit without a lane. */
static void lc_shadow_trace(lc_shadow_gen *g, uint32_t from, uint32_t to, uint8_t *blocked,
                            lc_shadow_occluded_fn occluded, void *ctx)
{
    lc_ray_batch b;
    float ex[LC_SHADOW_BATCH], ey[LC_SHADOW_BATCH], ez[LC_SHADOW_BATCH];
    int empty[LC_SHADOW_BATCH];
    for (uint32_t j = from; j < to;) {
        uint32_t n = to - j < LC_SHADOW_BATCH ? to - j : LC_SHADOW_BATCH;
        /* Generate the batch, then normalise it in straight loops the compiler vectorises
         * (sqrt and divide were the latency of the whole estimator). */
        lc_shadow_ends(g, j, n, &b, ex, ey, ez);
        int any_empty = 0;
        for (uint32_t l = 0; l < n; l++) {
            float x = ex[l] - b.org_x[l], y = ey[l] - b.org_y[l], z = ez[l] - b.org_z[l];
            float len2 = x * x + y * y + z * z, len = sqrtf(len2), inv = 1.0f / len;
            int e = !(len2 > 1e-35f);
            any_empty |= e;
            empty[l] = e;
            b.tfar[l] = len;
            b.dir_x[l] = x * inv, b.dir_y[l] = y * inv, b.dir_z[l] = z * inv;
        }
        uint32_t lanes = n;
        uint8_t idx[LC_SHADOW_BATCH];
        if (any_empty) { /* the origin is the sample point: nothing between; drop those lanes */
            lanes = 0;
            for (uint32_t l = 0; l < n; l++) {
                if (empty[l]) {
                    blocked[j + l] = 0;
                    continue;
                }
                lc_ray_batch_set(&b, lanes, lc_ray_batch_origin(&b, l), lc_ray_batch_dir(&b, l), b.tfar[l]);
                idx[lanes++] = (uint8_t)l;
            }
        }
        if (lanes > 0) {
            uint32_t mask = occluded(ctx, lanes, &b);
            if (any_empty)
                for (uint32_t l = 0; l < lanes; l++) blocked[j + idx[l]] = (uint8_t)((mask >> l) & 1u);
            else
                lc_shadow_store_bits(blocked + j, mask, n);
            g->traced += lanes;
        }
        j += n;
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
    if (!query || !query->lamp || !query->origins || query->origin_count == 0 ||
        query->origin_count > LC_SHADOW_MAX_ORIGINS || !occluded)
        return 1.0f;

    const lc_lamp *lamp = query->lamp;
    bool do_soft = lc_shadow_total(query) >= 2;

    lc_shadow_gen g;
    g.q = query;
    g.max = lc_shadow_max_samples(query);
    g.soft_size = lamp->shadow_soft_size;
    /* "disc": the rays end on the soft source (the point lamp's disc or the rectangle). */
    g.disc = do_soft && (query->rect ? (query->size_x != 0.0f || query->size_y != 0.0f)
                                     : g.soft_size != 0.0f);
    g.halton = lamp->shadow_ray_sample_method != LC_SHADOW_CONSTANT_QMC;
    g.traced = 0;
    lc_shadow_origins_init(&g);
    if (g.disc && query->rect) {
        if (g.halton) lc_qmc_halton_init(&g.halton_state, lc_qmc_halton_start(&query->key));
        else g.offset = lc_qmc_hammersley_offset(&query->key);
    } else if (g.disc) {
        if (g.halton) {
            lc_qmc_halton_init(&g.halton_state, lc_qmc_halton_start(&query->key));
        } else {
            g.offset = lc_qmc_hammersley_offset(&query->key);
            lc_shadow_turn_init(&g);
        }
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

    /* Replay ray_shadow_qmc's loop over the traced results. Without the exit rule and with
     * every ray distinct (all traced above), the loop's float sum of ones is the count,
     * exactly (below 2^24). */
    float fac = 0.0f;
    uint32_t n = 0;
    if (!adaptive && !periodic) {
        uint32_t count = 0;
        for (uint32_t k = 0; k < g.max; k++) count += blocked[k];
        fac = (float)count;
        n = g.max;
    }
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

uint32_t lc_shadow_rect_region(lc_vec3 lamp, lc_vec3 x, lc_vec3 y, double x0, double x1, double y0,
                               double y1, lc_vec3 *out)
{
    /* grown by 1e-6 of the larger half-extent on each side, corners in double */
    double gx = 1e-6 * fmax(fabs(x0), fabs(x1)), gy = 1e-6 * fmax(fabs(y0), fabs(y1));
    x0 -= gx, x1 += gx, y0 -= gy, y1 += gy;
    if (!(x1 > x0) || !(y1 > y0) || !isfinite(x1 - x0) || !isfinite(y1 - y0))
        return 0;
    const double cu[4] = {x0, x1, x1, x0}, cv[4] = {y0, y0, y1, y1};
    for (int k = 0; k < 4; k++)
        out[k] = lc_v3((float)(lamp.x + cu[k] * x.x + cv[k] * y.x), (float)(lamp.y + cu[k] * x.y + cv[k] * y.y),
                       (float)(lamp.z + cu[k] * x.z + cv[k] * y.z));
    return 4;
}

uint32_t lc_shadow_region(const lc_shadow_query *query, uint32_t origin, lc_vec3 *out)
{
    if (!query || !query->lamp || !query->origins || origin >= query->origin_count ||
        query->origin_count > LC_SHADOW_MAX_ORIGINS)
        return 0;
    if (query->rect) {
        /* Spot, sun and area (Constant and Adaptive QMC): ray ends lamp + X·su + Y·sv with
         * su = (float)(u − ½)·size_x, u in [0, 1] (Hammersley wraps into [0, 1); Halton's
         * float rounding can reach 1), so |su| ≤ |size_x|/2 up to one rounding; likewise sv.
         * The region is that rectangle, grown by 1e-6; the sun's lamp_position is already
         * maxdist up-sun of the shading point. No region without do_soft or with a zero or
         * non-finite side (the rays then end on a point or a segment). */
        float sx = query->size_x, sy = query->size_y;
        if (lc_shadow_total(query) < 2 || sx == 0.0f || sy == 0.0f || !isfinite(sx) || !isfinite(sy))
            return 0;
        return lc_shadow_rect_region(query->lamp_position, query->rect_x, query->rect_y, -0.5 * sx,
                                     0.5 * sx, -0.5 * sy, 0.5 * sy, out);
    }
    uint32_t samples = lc_shadow_samples(query->lamp);
    float soft = query->lamp->shadow_soft_size;
    if (samples * samples < 2 || soft == 0.0f || !isfinite(soft))
        return 0;
    lc_vec3 ru, rv, lamp = query->lamp_position;
    lc_shadow_basis(query, query->origins[origin], &ru, &rv);
    /* (cos, sin) of 2πk/8, and 1/cos(π/8) = sqrt(4 − 2·sqrt(2)) for the circumscribed radius */
    static const double h = 0.70710678118654752440;
    static const double cs[8][2] = {{1, 0}, {h, h}, {0, 1}, {-h, h}, {-1, 0}, {-h, -h}, {0, -1}, {h, -h}};
    _Static_assert(LC_SHADOW_REGION_SIDES == 8, "the table is an octagon");
    double radius = 0.5 * fabs((double)soft) * (1.0 + 1e-6) * 1.0823922002923939688;
    for (uint32_t k = 0; k < LC_SHADOW_REGION_SIDES; k++) {
        double c = radius * cs[k][0], s = radius * cs[k][1];
        out[k] = lc_v3((float)(lamp.x + c * ru.x + s * rv.x), (float)(lamp.y + c * ru.y + s * rv.y),
                       (float)(lamp.z + c * ru.z + s * rv.z));
    }
    return LC_SHADOW_REGION_SIDES;
}
