/* SPDX-License-Identifier: MIT */
/* The type-specific pieces of the lamp model (bi-lamp-types.md): the spot constants and cone
 * factor (§2, §9), the area form factor against the sheet's values (§9), the jitter table's
 * dither copies and the Constant Jittered estimator's OSA mask cycling (§5.3). */
#include <math.h>
#include <string.h>

#include "check.h"
#include "lamp/area.h"
#include "lamp/shadow.h"
#include "lucerna/lamp.h"

static const double PI = 3.14159265358979323846;

static void test_spot(void)
{
    lc_lamp l;
    lc_lamp_init(&l, LC_COMPAT_279);
    float si, bl;
    lc_lamp_spot_constants(&l, LC_COMPAT_279, &si, &bl);
    CHECK_NEAR(si, 0.9238795, 1e-7);
    CHECK_NEAR(bl, 0.0114181, 1e-7);
    lc_lamp_spot_constants(&l, LC_COMPAT_249, &si, &bl); /* 45 degrees, cos in double */
    CHECK_NEAR(si, 0.9238795, 1e-7);
    static const double deg[] = {0, 10, 20, 21, 22}, want[] = {1, 0.98481, 0.93969, 0.87659, 0.18801};
    for (int i = 0; i < 5; i++)
        CHECK_NEAR(lc_lamp_spot_cone(&l, LC_COMPAT_279, (float)cos(deg[i] * PI / 180)), want[i], 2e-5);
    /* strict: c == spotsi is dark; just inside is lit */
    lc_lamp_spot_constants(&l, LC_COMPAT_279, &si, &bl);
    CHECK(lc_lamp_spot_cone(&l, LC_COMPAT_279, si) == 0.0f);
    CHECK(lc_lamp_spot_cone(&l, LC_COMPAT_279, nextafterf(si, 2.0f)) > 0.0f);
    /* no blend: the cone factor is c itself */
    l.spot_blend = 0;
    CHECK_NEAR(lc_lamp_spot_cone(&l, LC_COMPAT_279, 0.95f), 0.95, 1e-7);
    /* halo clamps the angle to 170 degrees */
    l.spot_size = (float)PI;
    l.use_halo = true;
    lc_lamp_spot_constants(&l, LC_COMPAT_279, &si, &bl);
    CHECK_NEAR(si, cos(85 * PI / 180), 1e-6);
    /* square: the larger per-axis angle */
    CHECK_NEAR(lc_lamp_spot_square_cosine(0.3f, -0.1f, -1.0f), 1 / sqrt(1.09), 1e-7);
    CHECK(lc_lamp_spot_square_cosine(0.3f, 0.1f, 0.5f) == 0.0f);
}

static void area_at(lc_area *a, float size, float dist, int samples)
{
    lc_lamp l;
    lc_lamp_init(&l, LC_COMPAT_279);
    l.type = LC_LAMP_AREA;
    l.shadow_soft_size = size;
    l.distance = dist;
    l.shadow_ray_samples = samples;
    lc_mat4 m = lc_mat4_identity();
    lc_area_init(a, &l, &m);
}

static lc_area the_area;

static void test_area_energy(void)
{
    lc_area *a = &the_area;
    area_at(a, 0.1f, 25, 1);
    /* head-on below the lamp (it shines down −Z); n faces the lamp */
    CHECK_NEAR(lc_area_energy(a, lc_v3(0, 0, -25), lc_v3(0, 0, 1)), 1.99999, 2e-5);
    CHECK_NEAR(lc_area_energy(a, lc_v3(0, 0, -5), lc_v3(0, 0, 1)), 49.993, 2e-3);
    CHECK_NEAR(lc_area_energy(a, lc_v3(0, 0, -1), lc_v3(0, 0, 1)), 1245.85, 0.05);
    /* tilted 45 degrees at r = 5: 35.351 */
    float c = (float)(1 / sqrt(2.0));
    CHECK_NEAR(lc_area_energy(a, lc_v3(0, 0, -5), lc_v3(c, 0, c)), 35.351, 2e-3);
    /* behind the lamp plane: dark; facing away: 0 */
    CHECK(lc_area_energy(a, lc_v3(0, 0, 1), lc_v3(0, 0, -1)) == 0.0f);
    CHECK(lc_area_energy(a, lc_v3(0, 0, -5), lc_v3(0, 0, -1)) == 0.0f);
    area_at(a, 10, 25, 1);
    CHECK_NEAR(lc_area_energy(a, lc_v3(0, 0, -1), lc_v3(0, 0, 1)), 38.03, 0.01);
    /* size 0: BI's 0·inf is NaN; Lucerna gives 0 */
    area_at(a, 0, 25, 1);
    CHECK(lc_area_energy(a, lc_v3(0, 0, -1), lc_v3(0, 0, 1)) == 0.0f);
    /* S sub-rectangles of side size/sqrt(S): in the far field E does not depend on S */
    area_at(a, 0.1f, 25, 3);
    CHECK_NEAR(lc_area_energy(a, lc_v3(0, 0, -25), lc_v3(0, 0, 1)), 2.0, 1e-4);
}

static void test_jitter_table(void)
{
    lc_area *a = &the_area;
    area_at(a, 1, 25, 1);
    CHECK(a->table[0][0][0] == 0.0f && a->table[0][0][1] == 0.0f);
    area_at(a, 2, 25, 4);
    CHECK(a->samples == 16);
    for (int s = 0; s < 16; s++) {
        float x = a->table[0][s][0], y = a->table[0][s][1];
        CHECK(x >= -1 && x < 1 && y >= -1 && y < 1);
        /* dither copies: shifted by (1, 0), (1, 1), (0, 1) with one wrap */
        float xs = x + 1, ys = y + 1; /* shift, then subtract the size once past +size/2 */
        if (xs > 1) xs -= 2;
        if (ys > 1) ys -= 2;
        CHECK(a->table[1][s][0] == xs && a->table[1][s][1] == y);
        CHECK(a->table[2][s][0] == xs && a->table[2][s][1] == ys);
        CHECK(a->table[3][s][0] == x && a->table[3][s][1] == ys);
    }
    /* the relaxation spreads the points: no two closer than a fifth of the spacing 2/4 */
    float dmin = 1e9f;
    for (int i = 0; i < 16; i++)
        for (int j = 0; j < i; j++) {
            float dx = a->table[0][i][0] - a->table[0][j][0], dy = a->table[0][i][1] - a->table[0][j][1];
            dmin = fminf(dmin, sqrtf(dx * dx + dy * dy));
        }
    CHECK(dmin > 0.1f);
}

/* A fake scene: a ray is blocked when its end point has x < 0. */
typedef struct fake { int calls, rays; } fake;
static uint32_t fake_occluded(void *ctx, uint32_t count, const lc_ray_batch *b)
{
    fake *f = ctx;
    f->calls++;
    f->rays += (int)count;
    uint32_t m = 0;
    for (uint32_t i = 0; i < count; i++)
        if (b->org_x[i] + b->dir_x[i] * b->tfar[i] < 0.0f) m |= 1u << i;
    return m;
}

static void test_jitter_estimator(void)
{
    float table[16][2];
    for (int i = 0; i < 16; i++) table[i][0] = (float)i - 7.5f, table[i][1] = 0; /* 8 of 16 at x < 0 */
    lc_jitter_query q;
    memset(&q, 0, sizeof q);
    q.lamp_position = lc_v3(0, 0, 5);
    q.origin = lc_v3(0, 0, 0);
    q.rect_x = lc_v3(1, 0, 0), q.rect_y = lc_v3(0, 1, 0);
    q.table = (const float (*)[2])table;
    q.samples = 16;
    fake f = {0, 0};
    lc_shadow_stats st;
    bool undef = true;
    CHECK_NEAR(lc_shadow_jitter_fraction(&q, fake_occluded, &f, &st, &undef), 0.5, 0);
    CHECK(!undef && st.rays == 16 && f.calls == 1 && f.rays == 16);
    q.umbra = true;
    CHECK_NEAR(lc_shadow_jitter_fraction(&q, fake_occluded, &f, &st, &undef), sqrt(0.5), 1e-7);
    q.umbra = false;
    /* OSA 8, mask = sub-sample 1 only: samples 1 and 9 (x = -6.5 blocked, 1.5 lit) */
    q.osa = 8, q.mask = 1u << 1;
    CHECK_NEAR(lc_shadow_jitter_fraction(&q, fake_occluded, &f, &st, &undef), 0.5, 0);
    CHECK(st.rays == 2);
    /* S = 4 with OSA 16 and a mask of sub-sample 13: BI's 0/0; Lucerna returns 1, flagged */
    q.samples = 4, q.osa = 16, q.mask = 1u << 13;
    CHECK(lc_shadow_jitter_fraction(&q, fake_occluded, &f, &st, &undef) == 1.0f);
    CHECK(undef && st.rays == 0);
    /* ... but sub-sample 5 reaches sample 1 through mask >> 4 */
    q.mask = 1u << 5;
    lc_shadow_jitter_fraction(&q, fake_occluded, &f, &st, &undef);
    CHECK(!undef && st.rays == 1);
    CHECK(lc_shadow_jitter_can_be_undefined(4, 16));
    CHECK(!lc_shadow_jitter_can_be_undefined(4, 8));
    CHECK(!lc_shadow_jitter_can_be_undefined(9, 16));
    CHECK(lc_shadow_jitter_can_be_undefined(2, 5));
    CHECK(!lc_shadow_jitter_can_be_undefined(2, 0));
    /* S = 1: one ray to the centre, no mask */
    q.samples = 1, q.osa = 16, q.mask = 0;
    CHECK(lc_shadow_jitter_fraction(&q, fake_occluded, &f, &st, &undef) == 1.0f && st.rays == 1);
}

/* The rectangle source of spot, sun and area QMC shadows: every ray ends in the lamp plane
 * inside lamp ± M·(size/2). */
static lc_vec3 g_lo, g_hi;
static int g_outside;
static uint32_t rect_check(void *ctx, uint32_t count, const lc_ray_batch *b)
{
    (void)ctx;
    for (uint32_t i = 0; i < count; i++) {
        float x = b->org_x[i] + b->dir_x[i] * b->tfar[i], y = b->org_y[i] + b->dir_y[i] * b->tfar[i];
        float z = b->org_z[i] + b->dir_z[i] * b->tfar[i];
        g_outside += x < g_lo.x || x > g_hi.x || y < g_lo.y || y > g_hi.y || fabsf(z - 5) > 1e-4f;
    }
    return 0;
}

static void test_rect_source(void)
{
    lc_lamp l;
    lc_lamp_init(&l, LC_COMPAT_279);
    l.type = LC_LAMP_SPOT;
    l.shadow_ray_samples = 4;
    for (int m = 0; m < 2; m++) {
        l.shadow_ray_sample_method = m ? LC_SHADOW_CONSTANT_QMC : LC_SHADOW_ADAPTIVE_QMC;
        lc_vec3 o = lc_v3(0.3f, 0.1f, 0);
        lc_shadow_query q;
        memset(&q, 0, sizeof q);
        q.lamp_position = lc_v3(1, 2, 5);
        q.lamp = &l;
        q.origins = &o;
        q.origin_count = 1;
        q.rect = true;
        q.rect_x = lc_v3(2, 0, 0), q.rect_y = lc_v3(0, 1, 0); /* scale 2 × 1 */
        q.size_x = 0.5f, q.size_y = 0.25f;
        q.total_samples = 16;
        g_lo = lc_v3(1 - 0.5f, 2 - 0.125f, 5), g_hi = lc_v3(1 + 0.5f, 2 + 0.125f, 5);
        g_outside = 0;
        lc_shadow_stats st;
        CHECK(lc_shadow_light_fraction(&q, rect_check, NULL, &st) == 1.0f);
        CHECK(st.rays == 16 || (m == 0 && st.early_exit));
        CHECK(g_outside == 0);
        CHECK(lc_shadow_max_samples(&q) == 16);
    }
}

int main(void)
{
    test_spot();
    test_area_energy();
    test_jitter_table();
    test_jitter_estimator();
    test_rect_source();
    return lc_check_finish();
}
