/* SPDX-License-Identifier: MIT */
/* OSA pattern, centLut quantisation and the BI pixel filters (bi-lamp-model.md §4, §8), against
 * kernel values worked out by hand and conservation laws of the normalised splat. */
#include "check.h"

#include "render/filter.h"

#include <math.h>

static const int counts[4] = {5, 8, 11, 16};
static const lc_pixel_filter types[7] = {LC_PIXEL_FILTER_BOX,        LC_PIXEL_FILTER_TENT,     LC_PIXEL_FILTER_QUADRATIC,
                                        LC_PIXEL_FILTER_CUBIC,      LC_PIXEL_FILTER_CATMULLROM, LC_PIXEL_FILTER_GAUSSIAN,
                                        LC_PIXEL_FILTER_MITCHELL};

static lc_osa_pattern pattern(int n)
{
    lc_osa_pattern p;
    CHECK(lc_osa_pattern_init(&p, n));
    return p;
}

static lc_filter_table table(const lc_osa_pattern *p, lc_pixel_filter t, float size)
{
    lc_filter_table tab;
    lc_diag d;
    lc_diag_init(&d);
    CHECK(lc_filter_table_init(&tab, p, t, size, &d) == LC_OK);
    return tab;
}

static void test_pattern(void)
{
    lc_osa_pattern p;
    CHECK(!lc_osa_pattern_init(&p, 4));
    CHECK(!lc_osa_pattern_init(&p, 0));
    CHECK(!lc_osa_pattern_init(&p, 32));
    for (int k = 0; k < 4; k++) {
        p = pattern(counts[k]);
        CHECK(p.count == counts[k]);
        int seen[LC_OSA_MAX] = {0};
        for (int s = 0; s < p.count; s++) {
            CHECK(p.jit[s][0] >= -0.5f && p.jit[s][0] < 0.5f);
            CHECK(p.jit[s][1] >= -0.5f && p.jit[s][1] < 0.5f);
            CHECK(p.shadow_order[s] >= 0 && p.shadow_order[s] < p.count);
            if (p.shadow_order[s] >= 0 && p.shadow_order[s] < p.count)
                seen[p.shadow_order[s]]++;
        }
        for (int s = 0; s < p.count; s++)
            CHECK(seen[s] == 1); /* a permutation */
    }
    /* Spot values of the listed tables (BI convention, y up, already − 0.5). */
    p = pattern(8);
    CHECK_NEAR(p.jit[0][0], 0.476616, 1e-7);
    CHECK_NEAR(p.jit[0][1], -0.481442, 1e-7);
    CHECK_NEAR(p.jit[7][1], 0.388695, 1e-7);
    p = pattern(5);
    CHECK_NEAR(p.jit[4][0], 0.163152, 1e-7);
    for (int s = 0; s < 5; s++)
        CHECK(p.shadow_order[s] == s);
    p = pattern(11);
    CHECK_NEAR(p.jit[10][1], -0.492169, 1e-7);
    p = pattern(16);
    CHECK_NEAR(p.jit[4][0], 0.498686, 1e-7);
    CHECK_NEAR(p.jit[15][1], -0.474453, 1e-7);

    const int o8[8] = {0, 1, 5, 6, 2, 3, 4, 7};
    const int o11[11] = {1, 3, 8, 10, 0, 2, 4, 5, 6, 7, 9};
    const int o16[16] = {1, 3, 9, 12, 0, 6, 7, 8, 13, 2, 4, 5, 10, 11, 14, 15};
    p = pattern(8);
    for (int s = 0; s < 8; s++)
        CHECK(p.shadow_order[s] == o8[s]);
    p = pattern(11);
    for (int s = 0; s < 11; s++)
        CHECK(p.shadow_order[s] == o11[s]);
    p = pattern(16);
    for (int s = 0; s < 16; s++)
        CHECK(p.shadow_order[s] == o16[s]);
}

static void test_centlut(void)
{
    CHECK_NEAR(lc_osa_cent_lut(0), -0.45, 1e-7);
    CHECK_NEAR(lc_osa_cent_lut(8), 0.05, 1e-7);
    CHECK_NEAR(lc_osa_cent_lut(15), 0.4875, 1e-7);
    CHECK_NEAR(lc_osa_cent_lut(99), 0.4875, 1e-7);

    /* j = trunc(8 + 15.9·mean), clamped. */
    CHECK(lc_osa_cent_index(0.0f, 3) == 8);
    CHECK(lc_osa_cent_index(0.3f, 1) == 12);   /* 8 + 4.77 */
    CHECK(lc_osa_cent_index(0.4f, 2) == 11);   /* 8 + 3.18 */
    CHECK(lc_osa_cent_index(-0.1f, 1) == 6);   /* 8 − 1.59 = 6.41, not 8 + trunc(−1.59) = 7 */
    CHECK(lc_osa_cent_index(0.499f, 1) == 15); /* 15.93 */
    CHECK(lc_osa_cent_index(-0.5f, 1) == 0);   /* 0.05 */
    CHECK(lc_osa_cent_index(3.0f, 1) == 15);   /* clamped */
    CHECK(lc_osa_cent_index(-3.0f, 1) == 0);

    lc_osa_pattern p = pattern(8);
    float dx, dy;
    /* Sample 0 alone at (0.476616, −0.481442): 8 + 7.578 → 15; 8 − 7.655 → 0. */
    lc_osa_centroid(&p, 1u << 0, &dx, &dy);
    CHECK_NEAR(dx, 0.4875, 1e-7);
    CHECK_NEAR(dy, -0.45, 1e-7);
    /* Samples 1 and 4: mean (−0.090224, −0.169452) → 6.565 → 6, 5.306 → 5. */
    lc_osa_centroid(&p, (1u << 1) | (1u << 4), &dx, &dy);
    CHECK_NEAR(dx, -0.45 + 6.0 / 16.0, 1e-7);
    CHECK_NEAR(dy, -0.45 + 5.0 / 16.0, 1e-7);
    /* All 8: mean (0.035155, −0.045466) → 8.559 → 8, 7.277 → 7. */
    lc_osa_centroid(&p, 0xffu, &dx, &dy);
    CHECK_NEAR(dx, 0.05, 1e-7);
    CHECK_NEAR(dy, -0.0125, 1e-7);
    lc_osa_centroid(&p, 0u, &dx, &dy);
    CHECK_NEAR(dx, 0.0, 0);
    CHECK_NEAR(dy, 0.0, 0);
    /* A 16-sample mask spanning both halves: samples 4 and 12, mean x (0.498686 − 0.475878)/2
     * = 0.011404 → 8.18 → 8; mean y (−0.280190 + 0.220384)/2 = −0.029903 → 7.52 → 7. */
    p = pattern(16);
    lc_osa_centroid(&p, (1u << 4) | (1u << 12), &dx, &dy);
    CHECK_NEAR(dx, 0.05, 1e-7);
    CHECK_NEAR(dy, -0.0125, 1e-7);
}

static void test_kernels(void)
{
    /* Box: the centre pixel only. */
    CHECK_NEAR(lc_filter_weight(LC_PIXEL_FILTER_BOX, 1.0f, 0.7f, true), 1.0, 0);
    CHECK_NEAR(lc_filter_weight(LC_PIXEL_FILTER_BOX, 1.0f, 0.3f, false), 0.0, 0);
    /* Tent: size − d inside size. */
    CHECK_NEAR(lc_filter_weight(LC_PIXEL_FILTER_TENT, 1.5f, 0.5f, true), 1.0, 1e-7);
    CHECK_NEAR(lc_filter_weight(LC_PIXEL_FILTER_TENT, 1.5f, 1.6f, false), 0.0, 0);
    /* Gaussian: exp(−(d·s)²) − exp(−2.25·s²). */
    CHECK_NEAR(lc_filter_weight(LC_PIXEL_FILTER_GAUSSIAN, 1.0f, 0.0f, true), 1.0 - 0.105399737, 1e-6);
    CHECK_NEAR(lc_filter_weight(LC_PIXEL_FILTER_GAUSSIAN, 1.0f, 1.5f, false), 0.0, 1e-6);
    CHECK_NEAR(lc_filter_weight(LC_PIXEL_FILTER_GAUSSIAN, 0.5f, 1.0f, false), 0.778800783 - 0.569782825, 1e-6);
    /* Quadratic B-spline: 0.75 − x², then (x − 1.5)²/2. */
    CHECK_NEAR(lc_filter_weight(LC_PIXEL_FILTER_QUADRATIC, 1.0f, 0.0f, true), 0.75, 1e-7);
    CHECK_NEAR(lc_filter_weight(LC_PIXEL_FILTER_QUADRATIC, 1.0f, 0.5f, true), 0.5, 1e-7);
    CHECK_NEAR(lc_filter_weight(LC_PIXEL_FILTER_QUADRATIC, 1.0f, 1.0f, false), 0.125, 1e-7);
    CHECK_NEAR(lc_filter_weight(LC_PIXEL_FILTER_QUADRATIC, 2.0f, 0.25f, true), 0.5, 1e-7); /* kernel(d·size) */
    CHECK_NEAR(lc_filter_weight(LC_PIXEL_FILTER_QUADRATIC, 1.0f, 1.5f, false), 0.0, 0);
    /* Cubic B-spline: 2/3 at 0, 1/6 at 1, (2 − x)³/6. */
    CHECK_NEAR(lc_filter_weight(LC_PIXEL_FILTER_CUBIC, 1.0f, 0.0f, true), 2.0 / 3.0, 1e-7);
    CHECK_NEAR(lc_filter_weight(LC_PIXEL_FILTER_CUBIC, 1.0f, 1.0f, false), 1.0 / 6.0, 1e-7);
    CHECK_NEAR(lc_filter_weight(LC_PIXEL_FILTER_CUBIC, 1.0f, 1.5f, false), 0.125 / 6.0, 1e-7);
    CHECK_NEAR(lc_filter_weight(LC_PIXEL_FILTER_CUBIC, 1.0f, 2.0f, false), 0.0, 0);
    /* Catmull-Rom: 1 at 0, 0 at 1, −1/16 at 1.5. */
    CHECK_NEAR(lc_filter_weight(LC_PIXEL_FILTER_CATMULLROM, 1.0f, 0.0f, true), 1.0, 1e-7);
    CHECK_NEAR(lc_filter_weight(LC_PIXEL_FILTER_CATMULLROM, 1.0f, 1.0f, false), 0.0, 1e-6);
    CHECK_NEAR(lc_filter_weight(LC_PIXEL_FILTER_CATMULLROM, 1.0f, 1.5f, false), -0.0625, 1e-6);
    /* Mitchell B = C = 1/3: 16/18 at 0, 1/18 at 1, 0 at 2; at 0.5
     * (1/6)(7·0.125 − 12·0.25 + 16/3) = 0.534722; at 1.5
     * (1/6)(−(7/3)·3.375 + 12·2.25 − 20·1.5 + 32/3) = −0.034722. */
    CHECK_NEAR(lc_filter_weight(LC_PIXEL_FILTER_MITCHELL, 1.0f, 0.0f, true), 16.0 / 18.0, 1e-6);
    CHECK_NEAR(lc_filter_weight(LC_PIXEL_FILTER_MITCHELL, 1.0f, 1.0f, false), 1.0 / 18.0, 1e-6);
    CHECK_NEAR(lc_filter_weight(LC_PIXEL_FILTER_MITCHELL, 1.0f, 0.5f, true), (0.875 - 3.0 + 16.0 / 3.0) / 6.0, 1e-6);
    CHECK_NEAR(lc_filter_weight(LC_PIXEL_FILTER_MITCHELL, 1.0f, 1.5f, false),
               (-7.0 / 3.0 * 3.375 + 27.0 - 30.0 + 32.0 / 3.0) / 6.0, 1e-6);
    CHECK_NEAR(lc_filter_weight(LC_PIXEL_FILTER_MITCHELL, 1.0f, 2.0f, false), 0.0, 0);
}

static void test_normalisation(void)
{
    const float sizes[3] = {0.5f, 1.0f, 1.5f};
    for (int k = 0; k < 4; k++) {
        lc_osa_pattern p = pattern(counts[k]);
        for (int t = 0; t < 7; t++) {
            for (int z = 0; z < 3; z++) {
                lc_filter_table tab = table(&p, types[t], sizes[z]);
                double total = 0.0;
                for (int s = 0; s < p.count; s++)
                    for (int r = 0; r < 3; r++)
                        for (int c = 0; c < 3; c++)
                            total += tab.weight[s][r][c];
                CHECK_NEAR(total, 1.0, 1e-5);
                /* The all-covered mask carries the same total. */
                float m[3][3];
                lc_filter_mask_weights(&tab, (1u << p.count) - 1u, m);
                double mt = 0.0;
                for (int r = 0; r < 3; r++)
                    for (int c = 0; c < 3; c++)
                        mt += m[r][c];
                CHECK_NEAR(mt, 1.0, 1e-5);
            }
        }
    }
}

static void test_box(void)
{
    for (int k = 0; k < 4; k++) {
        lc_osa_pattern p = pattern(counts[k]);
        lc_filter_table tab = table(&p, LC_PIXEL_FILTER_BOX, 1.0f);
        for (int s = 0; s < p.count; s++)
            for (int r = 0; r < 3; r++)
                for (int c = 0; c < 3; c++)
                    CHECK_NEAR(tab.weight[s][r][c], (r == 1 && c == 1) ? 1.0 / p.count : 0.0, 1e-7);
    }
}

/* Tent of size 1 with 8 samples, by hand: sample s sits at (jx, −jy) from the pixel centre in
 * output orientation; its weight to neighbour (dx, dy) is max(0, 1 − |(jx − dx, −jy − dy)|)
 * over the total of those over all samples and neighbours. */
static void test_orientation(void)
{
    lc_osa_pattern p = pattern(8);
    lc_filter_table tab = table(&p, LC_PIXEL_FILTER_TENT, 1.0f);
    double w[8][3][3], total = 0.0;
    for (int s = 0; s < 8; s++)
        for (int dy = -1; dy <= 1; dy++)
            for (int dx = -1; dx <= 1; dx++) {
                double x = p.jit[s][0] - dx, y = -p.jit[s][1] - dy;
                double d = sqrt(x * x + y * y);
                w[s][dy + 1][dx + 1] = d < 1.0 ? 1.0 - d : 0.0;
                total += w[s][dy + 1][dx + 1];
            }
    for (int s = 0; s < 8; s++)
        for (int r = 0; r < 3; r++)
            for (int c = 0; c < 3; c++)
                CHECK_NEAR(tab.weight[s][r][c], w[s][r][c] / total, 1e-6);
    /* Sample 0 lies right of and below the centre (its BI y is negative): it reaches the
     * lower-right neighbour and not the upper-left one. */
    CHECK(tab.weight[0][2][2] > 0.0f);
    CHECK(tab.weight[0][0][0] == 0.0f);
    CHECK(tab.weight[0][1][2] > tab.weight[0][1][0]);
    CHECK(tab.weight[0][2][1] > tab.weight[0][0][1]);
}

static void test_mask_weights(void)
{
    lc_osa_pattern p = pattern(16);
    lc_filter_table tab = table(&p, LC_PIXEL_FILTER_MITCHELL, 1.0f);
    float m[3][3];
    uint32_t mask = (1u << 0) | (1u << 9) | (1u << 15);
    lc_filter_mask_weights(&tab, mask, m);
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++)
            CHECK_NEAR(m[r][c], (double)tab.weight[0][r][c] + tab.weight[9][r][c] + tab.weight[15][r][c], 1e-7);
    lc_filter_mask_weights(&tab, 0u, m);
    CHECK_NEAR(m[1][1], 0.0, 0);
}

/* A constant colour covering every sample of every pixel of a tiled buffer comes out as that
 * constant in every pixel whose 3 × 3 neighbourhood lies inside the buffer. */
static void test_constant_image(void)
{
    enum { W = 12, H = 9, C = 3 };
    const float value[C] = {0.7f, 0.25f, 1.5f};
    const float sizes[3] = {0.5f, 1.0f, 1.5f};
    for (int k = 0; k < 4; k++) {
        lc_osa_pattern p = pattern(counts[k]);
        for (int t = 0; t < 7; t++) {
            for (int z = 0; z < 3; z++) {
                lc_filter_table tab = table(&p, types[t], sizes[z]);
                float mask_buf[W * H * C] = {0}, sample_buf[W * H * C] = {0};
                float m[3][3];
                lc_filter_mask_weights(&tab, (1u << p.count) - 1u, m);
                for (int y = 0; y < H; y++)
                    for (int x = 0; x < W; x++) {
                        /* Shaded once per pixel (centroid) and splatted by mask … */
                        lc_filter_splat(m, value, C, mask_buf, W, H, x, y);
                        /* … or per sample (Full OSA). */
                        for (int s = 0; s < p.count; s++)
                            lc_filter_splat(tab.weight[s], value, C, sample_buf, W, H, x, y);
                    }
                double worst = 0.0;
                for (int y = 1; y < H - 1; y++)
                    for (int x = 1; x < W - 1; x++)
                        for (int c = 0; c < C; c++) {
                            double e1 = fabs(mask_buf[(y * W + x) * C + c] - value[c]);
                            double e2 = fabs(sample_buf[(y * W + x) * C + c] - value[c]);
                            worst = fmax(worst, fmax(e1, e2));
                        }
                CHECK_NEAR(worst, 0.0, 1e-6);
            }
        }
    }
}

static void test_splat_bounds(void)
{
    /* Neighbours outside the buffer are skipped; inside ones get weight × value. */
    float buf[2 * 2] = {0};
    const float w[3][3] = {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}};
    const float v = 0.5f;
    lc_filter_splat(w, &v, 1, buf, 2, 2, 0, 0);
    CHECK_NEAR(buf[0], 2.5, 0); /* centre */
    CHECK_NEAR(buf[1], 3.0, 0); /* right */
    CHECK_NEAR(buf[2], 4.0, 0); /* below */
    CHECK_NEAR(buf[3], 4.5, 0); /* below right */
}

static void test_invalid(void)
{
    lc_osa_pattern p = pattern(8);
    lc_filter_table tab;
    lc_diag d;
    lc_diag_init(&d);
    CHECK(lc_filter_table_init(&tab, &p, LC_PIXEL_FILTER_GAUSSIAN, 0.0f, &d) == LC_ERROR_INVALID);
    CHECK_STR_CONTAINS(d.path, "render.filter_size");
    lc_diag_init(&d);
    CHECK(lc_filter_table_init(&tab, &p, LC_PIXEL_FILTER_TENT, NAN, &d) == LC_ERROR_INVALID);
    lc_diag_init(&d);
    CHECK(lc_filter_table_init(&tab, &p, (lc_pixel_filter)9, 1.0f, &d) == LC_ERROR_INVALID);
    CHECK_STR_CONTAINS(d.path, "render.pixel_filter_type");
    CHECK(lc_filter_table_init(&tab, &p, LC_PIXEL_FILTER_GAUSSIAN, 1.0f, NULL) == LC_OK);
}

int main(void)
{
    test_pattern();
    test_centlut();
    test_kernels();
    test_normalisation();
    test_box();
    test_orientation();
    test_mask_weights();
    test_constant_image();
    test_splat_bounds();
    test_invalid();
    return lc_check_finish();
}
