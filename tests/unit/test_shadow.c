/* SPDX-License-Identifier: MIT */
/* The ray-shadow estimator with fake occluders: closed-form fractions (always lit, never lit,
 * a half-plane through the disc centre, per-origin blocking), the counted rays of each
 * sampling rule, and the batched replay against a naive sequential reference written here. */
#include <stdbool.h>
#include <stdint.h>
#include <string.h>

#include "check.h"
#include "lamp/shadow.h"
#include "qmc/qmc.h"

enum fake_kind {
    FAKE_LIT,     /* nothing blocks */
    FAKE_DARK,    /* everything blocks */
    FAKE_HALF,    /* blocks when the end point has dx > 0 in the disc basis: dot(e, ru) > 0 */
    FAKE_ORIGIN,  /* blocks rays starting at x < 0 */
    FAKE_STRIPES  /* blocks when sin(a·e + b·start + c) > t, e = end − lamp */
};

enum { LOG_MAX = 600 };

typedef struct fake {
    enum fake_kind kind;
    lc_vec3 lamp;
    double ru[3];
    double a[3], b[3], c, t;
    bool log;
    uint32_t calls, lanes, max_count, bad;
    uint32_t nlog;
    lc_vec3 start[LOG_MAX], end[LOG_MAX];
} fake;

static bool fake_one(fake *f, lc_vec3 o, lc_vec3 d, float tfar)
{
    double e[3] = {o.x + (double)d.x * tfar - f->lamp.x, o.y + (double)d.y * tfar - f->lamp.y,
                   o.z + (double)d.z * tfar - f->lamp.z};
    switch (f->kind) {
    case FAKE_LIT: return false;
    case FAKE_DARK: return true;
    case FAKE_HALF: return e[0] * f->ru[0] + e[1] * f->ru[1] + e[2] * f->ru[2] > 0.0;
    case FAKE_ORIGIN: return o.x < 0.0f;
    case FAKE_STRIPES: {
        double s = f->c + f->a[0] * e[0] + f->a[1] * e[1] + f->a[2] * e[2] + f->b[0] * o.x +
                   f->b[1] * o.y + f->b[2] * o.z;
        return sin(s) > f->t;
    }
    }
    return false;
}

static uint32_t fake_occluded(void *ctx, uint32_t count, const lc_ray_batch *rays)
{
    fake *f = ctx;
    lc_vec3 origins[16], dirs[16];
    const float *tfar = rays->tfar;
    for (uint32_t i = 0; i < count && i < 16; i++) {
        origins[i] = lc_ray_batch_origin(rays, i);
        dirs[i] = lc_ray_batch_dir(rays, i);
    }
    f->calls++;
    f->lanes += count;
    if (count > f->max_count) f->max_count = count;
    if (count < 1 || count > 16) f->bad++;
    uint32_t mask = 0;
    for (uint32_t i = 0; i < count && i < 16; i++) {
        double len = sqrt((double)dirs[i].x * dirs[i].x + (double)dirs[i].y * dirs[i].y +
                          (double)dirs[i].z * dirs[i].z);
        if (fabs(len - 1.0) > 1e-5 || !(tfar[i] > 0.0f)) f->bad++;
        if (f->log && f->nlog < LOG_MAX) {
            f->start[f->nlog] = origins[i];
            f->end[f->nlog] = lc_v3_add(origins[i], lc_v3_scale(dirs[i], tfar[i]));
            f->nlog++;
        }
        if (fake_one(f, origins[i], dirs[i], tfar[i])) mask |= 1u << i;
    }
    return mask;
}

static void fake_init(fake *f, enum fake_kind kind, lc_vec3 lamp)
{
    memset(f, 0, sizeof *f);
    f->kind = kind;
    f->lamp = lamp;
    f->log = true;
}

/* ru of the disc basis for v = normalize(point − lamp), v off the Z axis, in double. */
static void half_basis(fake *f, lc_vec3 point)
{
    double v[3] = {point.x - f->lamp.x, point.y - f->lamp.y, point.z - f->lamp.z};
    double h = sqrt(v[0] * v[0] + v[1] * v[1]);
    f->ru[0] = v[1] / h;
    f->ru[1] = -v[0] / h;
    f->ru[2] = 0.0;
}

static lc_lamp make_lamp(lc_shadow_sampling method, int samples, float soft, float thresh)
{
    lc_lamp l;
    lc_lamp_init(&l, LC_COMPAT_279);
    l.shadow_method = LC_SHADOW_RAY;
    l.shadow_ray_sample_method = method;
    l.shadow_ray_samples = samples;
    l.shadow_soft_size = soft;
    l.shadow_adaptive_threshold = thresh;
    return l;
}

static lc_shadow_query make_query(const lc_lamp *lamp, lc_vec3 lamp_pos, const lc_vec3 *origins,
                                  uint32_t count)
{
    lc_shadow_query q;
    memset(&q, 0, sizeof q);
    q.lamp_position = lamp_pos;
    q.lamp = lamp;
    q.compat = LC_COMPAT_279;
    q.origins = origins;
    q.origin_count = count;
    q.key = lc_rng_key_make(7, 1234, 0, 0);
    return q;
}

/* ray_shadow_qmc written straight from the fact sheet: one ray per loop iteration, traced
 * one at a time; the counted rays are the distinct (start, end) pairs among the first n. */
static float reference(const lc_shadow_query *q, fake *f, uint32_t *rays, uint32_t *n_out)
{
    int s = q->lamp->shadow_ray_samples < 1 ? 1 : q->lamp->shadow_ray_samples;
    uint32_t tot = (uint32_t)(s * s), max;
    bool do_soft = tot >= 2;
    if (q->face_full_osa && q->osa > 0) max = do_soft ? tot / q->osa + 1 : 1;
    else max = do_soft ? tot : (q->osa > 4 ? q->osa : 5);
    bool halton = q->lamp->shadow_ray_sample_method == LC_SHADOW_ADAPTIVE_QMC;
    float thresh = q->lamp->shadow_adaptive_threshold;
    lc_qmc_point offs = lc_qmc_hammersley_offset(&q->key);
    lc_qmc_halton_state hs;
    lc_qmc_halton_init(&hs, lc_qmc_halton_start(&q->key));

    static lc_vec3 seen_s[LOG_MAX], seen_e[LOG_MAX];
    uint32_t nseen = 0;
    bool was_log = f->log;
    f->log = false;
    float fac = 0.0f;
    uint32_t n = 0;
    while (n < max) {
        lc_vec3 start = q->origins[n % q->origin_count], end = q->lamp_position;
        if (do_soft) {
            lc_vec3 v = lc_v3_normalize(lc_v3_sub(start, q->lamp_position)), ru, rv;
            if (q->compat == LC_COMPAT_249) lc_qmc_ortho_basis_249(v, &ru, &rv);
            else lc_qmc_ortho_basis(v, &ru, &rv);
            lc_qmc_point p = halton ? lc_qmc_halton_next(&hs) : lc_qmc_hammersley_sample(n, max, offs);
            lc_qmc_disc d = lc_qmc_sample_disc(p, q->lamp->shadow_soft_size);
            lc_vec3 o = lc_v3(d.dx * ru.x + d.dy * rv.x, d.dx * ru.y + d.dy * rv.y,
                              d.dx * ru.z + d.dy * rv.z);
            end = lc_v3_add(q->lamp_position, o);
        }
        lc_vec3 dv = lc_v3_sub(end, start);
        float len2 = lc_v3_dot(dv, dv);
        bool hit = false;
        if (len2 > 1e-35f) {
            float len = sqrtf(len2);
            lc_vec3 dir = lc_v3_scale(dv, 1.0f / len);
            lc_ray_batch b;
            lc_ray_batch_set(&b, 0, start, dir, len);
            hit = fake_occluded(f, 1, &b) & 1u;
        }
        bool dup = false;
        for (uint32_t i = 0; i < nseen && !dup; i++)
            dup = seen_s[i].x == start.x && seen_s[i].y == start.y && seen_s[i].z == start.z &&
                  seen_e[i].x == end.x && seen_e[i].y == end.y && seen_e[i].z == end.z;
        if (!dup && nseen < LOG_MAX) {
            seen_s[nseen] = start;
            seen_e[nseen] = end;
            nseen++;
        }
        if (hit) fac += 1.0f;
        n++;
        if (halton && max > 4 && thresh > 0.0f && n > max / 3) {
            if (fac / (float)n > 1.0f - thresh || fac / (float)n < thresh) break;
        }
    }
    f->log = was_log;
    *rays = nseen;
    *n_out = n;
    return 1.0f - fac / (float)n;
}

static float run(const lc_shadow_query *q, fake *f, lc_shadow_stats *st)
{
    return lc_shadow_light_fraction(q, fake_occluded, f, st);
}

static void test_max_samples(void)
{
    lc_lamp l = make_lamp(LC_SHADOW_CONSTANT_QMC, 16, 1.0f, 0.001f);
    lc_vec3 o = lc_v3(0, 0, 0);
    lc_shadow_query q = make_query(&l, lc_v3(0, 0, 5), &o, 1);
    CHECK(lc_shadow_max_samples(&q) == 256);
    q.osa = 16;
    q.face_full_osa = true;
    CHECK(lc_shadow_max_samples(&q) == 17); /* 256/16 + 1 */
    l.shadow_ray_samples = 4;
    q.osa = 5;
    CHECK(lc_shadow_max_samples(&q) == 4); /* 16/5 + 1 */
    l.shadow_ray_samples = 1;
    CHECK(lc_shadow_max_samples(&q) == 1);
    q.osa = 0; /* Full OSA without OSA is not Full OSA */
    CHECK(lc_shadow_max_samples(&q) == 5);
    q.face_full_osa = false;
    const uint32_t osa[] = {0, 4, 5, 8, 11, 16}, expect[] = {5, 5, 5, 8, 11, 16};
    for (int i = 0; i < 6; i++) {
        q.osa = osa[i];
        CHECK(lc_shadow_max_samples(&q) == expect[i]);
    }
    l.shadow_ray_samples = 2;
    CHECK(lc_shadow_max_samples(&q) == 4);
}

static void test_lit_dark(void)
{
    lc_vec3 lamp = lc_v3(1, 2, 5), p = lc_v3(0.3f, -0.4f, -1.0f);
    const lc_shadow_sampling methods[] = {LC_SHADOW_ADAPTIVE_QMC, LC_SHADOW_CONSTANT_QMC};
    const int samples[] = {1, 2, 3, 16};
    for (int m = 0; m < 2; m++)
        for (int s = 0; s < 4; s++) {
            lc_lamp l = make_lamp(methods[m], samples[s], 0.5f, 0.001f);
            lc_shadow_query q = make_query(&l, lamp, &p, 1);
            fake f;
            lc_shadow_stats st;
            fake_init(&f, FAKE_LIT, lamp);
            CHECK(run(&q, &f, &st) == 1.0f);
            fake_init(&f, FAKE_DARK, lamp);
            CHECK(run(&q, &f, &st) == 0.0f);
            CHECK(f.bad == 0);
        }
}

static void test_half_plane(void)
{
    lc_vec3 lamp = lc_v3(1, 2, 5), p = lc_v3(0.3f, -0.4f, -1.0f);
    fake f;
    lc_shadow_stats st;

    lc_lamp l = make_lamp(LC_SHADOW_CONSTANT_QMC, 16, 1.0f, 0.001f);
    lc_shadow_query q = make_query(&l, lamp, &p, 1);
    fake_init(&f, FAKE_HALF, lamp);
    half_basis(&f, p);
    CHECK_NEAR(run(&q, &f, &st), 0.5, 0.02);
    CHECK(st.rays == 256 && st.rays_traced == 256 && st.bi_samples == 256 && !st.early_exit);
    CHECK(f.calls == 16 && f.max_count == 16 && f.bad == 0);

    l.shadow_ray_sample_method = LC_SHADOW_ADAPTIVE_QMC;
    fake_init(&f, FAKE_HALF, lamp);
    half_basis(&f, p);
    CHECK_NEAR(run(&q, &f, &st), 0.5, 0.03);
    /* mixed results: the exit never fires, all 256 rays count */
    CHECK(st.rays == 256 && !st.early_exit);
    /* batches: 86 = 5·16 + 6 before the first check, then 170 = 10·16 + 10 */
    CHECK(f.calls == 17 && f.lanes == 256 && f.max_count == 16);

    /* other keys and sizes: still half */
    for (uint64_t px = 0; px < 20; px++) {
        q.key.pixel = px;
        l.shadow_soft_size = 0.1f + 0.3f * (float)px;
        for (int m = 1; m <= 2; m++) {
            l.shadow_ray_sample_method = (lc_shadow_sampling)m;
            fake_init(&f, FAKE_HALF, lamp);
            half_basis(&f, p);
            CHECK_NEAR(run(&q, &f, &st), 0.5, m == LC_SHADOW_CONSTANT_QMC ? 0.02 : 0.03);
        }
    }
}

static void test_counts(void)
{
    lc_vec3 lamp = lc_v3(1, 2, 5), p = lc_v3(0.3f, -0.4f, -1.0f);
    fake f;
    lc_shadow_stats st;

    /* Constant QMC always counts tot rays. */
    for (int s = 2; s <= 16; s++) {
        lc_lamp l = make_lamp(LC_SHADOW_CONSTANT_QMC, s, 1.0f, 0.5f);
        lc_shadow_query q = make_query(&l, lamp, &p, 1);
        fake_init(&f, FAKE_LIT, lamp);
        run(&q, &f, &st);
        CHECK(st.rays == (uint32_t)(s * s) && st.rays_traced == (uint32_t)(s * s));
        CHECK(!st.early_exit);
    }

    /* Adaptive, always lit, 16×16: exits at n = 256/3 + 1 = 86 and traces exactly those
     * (5 batches of 16 and one of 6). */
    lc_lamp l = make_lamp(LC_SHADOW_ADAPTIVE_QMC, 16, 1.0f, 0.001f);
    lc_shadow_query q = make_query(&l, lamp, &p, 1);
    fake_init(&f, FAKE_LIT, lamp);
    CHECK(run(&q, &f, &st) == 1.0f);
    CHECK(st.rays == 86 && st.bi_samples == 86 && st.early_exit && st.rays_traced == 86);
    CHECK(f.calls == 6 && f.lanes == 86);
    fake_init(&f, FAKE_DARK, lamp);
    CHECK(run(&q, &f, &st) == 0.0f);
    CHECK(st.rays == 86 && st.early_exit);

    /* 5×5: exit at 25/3 + 1 = 9 */
    l.shadow_ray_samples = 5;
    fake_init(&f, FAKE_LIT, lamp);
    run(&q, &f, &st);
    CHECK(st.rays == 9 && st.rays_traced == 9 && st.early_exit);

    /* threshold 0 disables the exit */
    l.shadow_ray_samples = 16;
    l.shadow_adaptive_threshold = 0.0f;
    fake_init(&f, FAKE_LIT, lamp);
    run(&q, &f, &st);
    CHECK(st.rays == 256 && !st.early_exit);

    /* max = 4 ≤ min_adapt_samples: never exits */
    l.shadow_adaptive_threshold = 0.001f;
    l.shadow_ray_samples = 2;
    fake_init(&f, FAKE_LIT, lamp);
    run(&q, &f, &st);
    CHECK(st.rays == 4 && st.rays_traced == 4 && !st.early_exit);
}

static void test_hard(void)
{
    lc_vec3 lamp = lc_v3(1, 2, 5), p = lc_v3(0.3f, -0.4f, -1.0f);
    fake f;
    lc_shadow_stats st;

    /* One origin, no disc: BI's 5 identical rays are one ray. Adaptive stops at n = 2. */
    for (int m = 1; m <= 2; m++) {
        lc_lamp l = make_lamp((lc_shadow_sampling)m, 1, 1.0f, 0.001f);
        lc_shadow_query q = make_query(&l, lamp, &p, 1);
        fake_init(&f, FAKE_DARK, lamp);
        CHECK(run(&q, &f, &st) == 0.0f);
        CHECK(st.rays == 1 && st.rays_traced == 1 && f.calls == 1);
        CHECK(st.bi_samples == (m == LC_SHADOW_ADAPTIVE_QMC ? 2u : 5u));
        fake_init(&f, FAKE_LIT, lamp);
        CHECK(run(&q, &f, &st) == 1.0f);
        CHECK(st.rays == 1 && f.calls == 1);
        /* the ray goes to the lamp centre */
        CHECK_NEAR(f.end[0].x, lamp.x, 1e-5);
        CHECK_NEAR(f.end[0].y, lamp.y, 1e-5);
        CHECK_NEAR(f.end[0].z, lamp.z, 1e-5);
    }

    /* 8 jittered origins, OSA 8: one ray per origin; origins at x < 0 are blocked, 4 of 8. */
    lc_vec3 org[8];
    for (int i = 0; i < 8; i++) org[i] = lc_v3(-3.5f + (float)((i * 5) % 8), 0.1f * (float)i, -1.0f);
    lc_lamp l = make_lamp(LC_SHADOW_CONSTANT_QMC, 1, 1.0f, 0.001f);
    lc_shadow_query q = make_query(&l, lamp, org, 8);
    q.osa = 8;
    fake_init(&f, FAKE_ORIGIN, lamp);
    CHECK(run(&q, &f, &st) == 0.5f);
    CHECK(st.rays == 8 && st.rays_traced == 8 && f.nlog == 8);
    int each_once = 1;
    for (int i = 0; i < 8; i++) {
        int seen = 0;
        for (uint32_t k = 0; k < f.nlog; k++)
            seen += f.start[k].x == org[i].x && f.start[k].y == org[i].y;
        each_once &= seen == 1;
    }
    CHECK(each_once);
    /* Adaptive with mixed origins among the first 8/3 + 1 = 3: all 8 */
    l.shadow_ray_sample_method = LC_SHADOW_ADAPTIVE_QMC;
    fake_init(&f, FAKE_ORIGIN, lamp);
    CHECK(run(&q, &f, &st) == 0.5f);
    CHECK(st.rays == 8 && !st.early_exit);
    /* Adaptive, all lit: stops after 3 */
    fake_init(&f, FAKE_LIT, lamp);
    CHECK(run(&q, &f, &st) == 1.0f);
    CHECK(st.rays == 3 && st.early_exit);

    /* 3 origins, OSA 8: 8 BI rays visit origins 0,1,2,0,1,2,0,1; origin 0 blocked →
     * fac = 3, shadfac = 1 − 3/8; three distinct rays traced and counted. */
    lc_vec3 three[3] = {lc_v3(-1, 0, -1), lc_v3(1, 0, -1), lc_v3(2, 0.5f, -1)};
    for (int m = 1; m <= 2; m++) {
        l.shadow_ray_sample_method = (lc_shadow_sampling)m;
        q = make_query(&l, lamp, three, 3);
        q.osa = 8;
        fake_init(&f, FAKE_ORIGIN, lamp);
        CHECK(run(&q, &f, &st) == 0.625f);
        CHECK(st.rays == 3 && st.rays_traced == 3 && st.bi_samples == 8);
    }
}

static void test_soft_zero(void)
{
    lc_vec3 lamp = lc_v3(1, 2, 5), p = lc_v3(0.3f, -0.4f, -1.0f);
    fake f;
    lc_shadow_stats st;
    lc_lamp l = make_lamp(LC_SHADOW_CONSTANT_QMC, 4, 0.0f, 0.001f);
    lc_shadow_query q = make_query(&l, lamp, &p, 1);
    fake_init(&f, FAKE_LIT, lamp);
    CHECK(run(&q, &f, &st) == 1.0f);
    CHECK(st.rays == 1 && st.bi_samples == 16 && f.nlog == 1);

    /* 3 origins: 16 rays visit origin 0 six times and 1, 2 five times each. */
    lc_vec3 three[3] = {lc_v3(-1, 0, -1), lc_v3(1, 0, -1), lc_v3(2, 0.5f, -1)};
    q = make_query(&l, lamp, three, 3);
    fake_init(&f, FAKE_ORIGIN, lamp);
    CHECK(run(&q, &f, &st) == 1.0f - 6.0f / 16.0f);
    CHECK(st.rays == 3 && st.rays_traced == 3 && st.bi_samples == 16);
    int at_centre = 1;
    for (uint32_t k = 0; k < f.nlog; k++)
        at_centre &= fabsf(f.end[k].x - lamp.x) < 1e-5f && fabsf(f.end[k].y - lamp.y) < 1e-5f &&
                     fabsf(f.end[k].z - lamp.z) < 1e-5f;
    CHECK(at_centre && f.nlog == 3);
}

static void test_disc_geometry(void)
{
    lc_vec3 lamp = lc_v3(1, 2, 5), p = lc_v3(0.3f, -0.4f, -1.0f);
    double v[3] = {p.x - lamp.x, p.y - lamp.y, p.z - lamp.z};
    double vl = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (int i = 0; i < 3; i++) v[i] /= vl;
    for (int m = 1; m <= 2; m++) {
        lc_lamp l = make_lamp((lc_shadow_sampling)m, 16, 2.0f, 0.001f); /* radius 1 */
        lc_shadow_query q = make_query(&l, lamp, &p, 1);
        fake f;
        lc_shadow_stats st;
        fake_init(&f, FAKE_LIT, lamp);
        run(&q, &f, &st);
        l.shadow_adaptive_threshold = 0.0f; /* all 256 for the spread check */
        fake_init(&f, FAKE_LIT, lamp);
        run(&q, &f, &st);
        CHECK(f.nlog == 256);
        double rmax = 0.0, mean[3] = {0, 0, 0};
        int inside = 1, planar = 1;
        for (uint32_t k = 0; k < f.nlog; k++) {
            double e[3] = {(double)f.end[k].x - lamp.x, (double)f.end[k].y - lamp.y,
                           (double)f.end[k].z - lamp.z};
            double r = sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
            inside &= r <= 1.0 + 1e-4;
            planar &= fabs(e[0] * v[0] + e[1] * v[1] + e[2] * v[2]) <= 1e-4;
            if (r > rmax) rmax = r;
            for (int i = 0; i < 3; i++) mean[i] += e[i] / f.nlog;
        }
        CHECK(inside);
        CHECK(planar);
        CHECK(rmax > 0.95);
        /* a uniform disc has its centroid at the centre */
        CHECK_NEAR(sqrt(mean[0] * mean[0] + mean[1] * mean[1] + mean[2] * mean[2]), 0.0, 0.03);
    }
}

static void test_determinism(void)
{
    lc_vec3 lamp = lc_v3(1, 2, 5), p = lc_v3(0.3f, -0.4f, -1.0f);
    for (int m = 1; m <= 2; m++) {
        lc_lamp l = make_lamp((lc_shadow_sampling)m, 4, 1.0f, 0.0f); /* no exit: 16 rays */
        lc_shadow_query q = make_query(&l, lamp, &p, 1);
        static fake f1, f2;
        lc_shadow_stats s1, s2;
        fake_init(&f1, FAKE_LIT, lamp);
        fake_init(&f2, FAKE_LIT, lamp);
        run(&q, &f1, &s1);
        run(&q, &f2, &s2);
        CHECK(f1.nlog == 16 && f2.nlog == 16);
        CHECK(memcmp(f1.end, f2.end, sizeof(lc_vec3) * 16) == 0);
        lc_shadow_query q2 = q;
        q2.key.pixel = 1235;
        fake_init(&f2, FAKE_LIT, lamp);
        run(&q2, &f2, &s2);
        CHECK(memcmp(f1.end, f2.end, sizeof(lc_vec3) * 16) != 0);
        if (m == LC_SHADOW_CONSTANT_QMC) {
            lc_qmc_point a = lc_qmc_hammersley_offset(&q.key), b = lc_qmc_hammersley_offset(&q2.key);
            CHECK(a.u != b.u || a.v != b.v);
        }
    }
}

static uint32_t lcg_state = 12345u;
static double lcg(void)
{
    lcg_state = lcg_state * 1664525u + 1013904223u;
    return (double)(lcg_state >> 8) / 16777216.0;
}

/* The batched replay against the sequential reference over many configurations and random
 * stripe occluders, with thresholds large enough that the exit fires at varied n. */
static void test_replay(void)
{
    const int samples[] = {1, 2, 3, 5, 8, 16};
    const float softs[] = {0.0f, 0.5f, 3.0f};
    const float threshs[] = {0.0f, 0.001f, 0.1f, 0.25f, 0.4f};
    const uint32_t osas[] = {0, 5, 8, 16};
    lc_vec3 lamp = lc_v3(0.5f, 1.0f, 4.0f);
    lc_vec3 org[16];
    for (int i = 0; i < 16; i++)
        org[i] = lc_v3((float)(lcg() - 0.5), (float)(lcg() - 0.5), -1.0f + 0.1f * (float)lcg());
    lc_vec3 above = lc_v3(0.5f, 1.0f, -2.0f); /* v along −Z: the degenerate basis */
    uint32_t mism_frac = 0, mism_rays = 0, mism_n = 0, exits = 0, partial = 0, total = 0;
    static fake f;
    for (int m = 1; m <= 2; m++)
        for (int si = 0; si < 6; si++)
            for (int so = 0; so < 3; so++)
                for (int ti = 0; ti < 5; ti++)
                    for (int oi = 0; oi < 4; oi++)
                        for (int full = 0; full < 2; full++)
                            for (int rep = 0; rep < 3; rep++) {
                                lc_lamp l = make_lamp((lc_shadow_sampling)m, samples[si], softs[so],
                                                      threshs[ti]);
                                uint32_t count = rep == 0 ? 1 : (rep == 1 ? 3 : (osas[oi] ? osas[oi] : 4));
                                const lc_vec3 *o = (rep == 0 && oi == 3) ? &above : org;
                                lc_shadow_query q = make_query(&l, lamp, o, count);
                                q.osa = osas[oi];
                                q.face_full_osa = full;
                                q.compat = (rep + oi) % 2 ? LC_COMPAT_249 : LC_COMPAT_279;
                                q.key = lc_rng_key_make(3, (uint64_t)(total * 7919u), 1, 2);
                                fake_init(&f, FAKE_STRIPES, lamp);
                                f.log = false;
                                double k = softs[so] > 0 ? 6.0 / softs[so] : 0.0;
                                for (int i = 0; i < 3; i++) {
                                    f.a[i] = k * (lcg() * 2 - 1);
                                    f.b[i] = 8.0 * (lcg() * 2 - 1);
                                }
                                f.c = lcg() * 6.283;
                                f.t = lcg() * 1.6 - 0.8;
                                lc_shadow_stats st;
                                float got = run(&q, &f, &st);
                                uint32_t rr, rn;
                                float want = reference(&q, &f, &rr, &rn);
                                mism_frac += got != want;
                                mism_rays += st.rays != rr;
                                mism_n += st.bi_samples != rn;
                                exits += st.early_exit;
                                partial += st.early_exit && rn > lc_shadow_max_samples(&q) / 3 + 1;
                                CHECK(st.rays_traced >= st.rays || (rr == 1 && st.rays_traced == 0));
                                CHECK(st.early_exit == (rn < lc_shadow_max_samples(&q)));
                                CHECK(f.bad == 0 && f.max_count <= 16);
                                total++;
                            }
    CHECK(mism_frac == 0);
    CHECK(mism_rays == 0);
    CHECK(mism_n == 0);
    /* the set exercises exits, including ones after the first check */
    CHECK(exits > 100);
    CHECK(partial > 20);
}

static void test_bad_input(void)
{
    lc_vec3 lamp = lc_v3(1, 2, 5), p = lc_v3(1, 2, 5);
    fake f;
    lc_shadow_stats st;
    lc_lamp l = make_lamp(LC_SHADOW_ADAPTIVE_QMC, 1, 1.0f, 0.001f);
    lc_shadow_query q = make_query(&l, lamp, &p, 0);
    fake_init(&f, FAKE_DARK, lamp);
    CHECK(run(&q, &f, &st) == 1.0f);
    CHECK(f.calls == 0 && st.rays == 0);
    CHECK(lc_shadow_light_fraction(NULL, fake_occluded, &f, NULL) == 1.0f);
    /* origin at the lamp: BI's ray has length 0 and nothing can hit it */
    q.origin_count = 1;
    CHECK(run(&q, &f, &st) == 1.0f);
    CHECK(f.calls == 0);
    /* more origins than OSA samples can exist (16) is refused like no origin at all */
    lc_vec3 many[LC_SHADOW_MAX_ORIGINS + 1];
    for (int i = 0; i <= LC_SHADOW_MAX_ORIGINS; i++) many[i] = lc_v3((float)i, 0, 0);
    q.origins = many;
    q.origin_count = LC_SHADOW_MAX_ORIGINS + 1;
    CHECK(run(&q, &f, &st) == 1.0f);
    CHECK(f.calls == 0 && st.rays == 0 && st.rays_traced == 0);
    q.origin_count = LC_SHADOW_MAX_ORIGINS;
    run(&q, &f, &st);
    CHECK(f.calls > 0 && st.rays > 0);
}

int main(void)
{
    test_max_samples();
    test_lit_dark();
    test_half_plane();
    test_counts();
    test_hard();
    test_soft_zero();
    test_disc_geometry();
    test_determinism();
    test_replay();
    test_bad_input();
    return lc_check_finish();
}
