/* SPDX-License-Identifier: MIT */
/* The falloff plot (tools/lucerna/plot.c): extension dispatch, the axis mapping of plot.h,
 * failed writes, and curve (a) of `lucerna falloff --preset light-decays` in a PNG, found
 * at the pixels the documented layout puts it. Expected positions are worked out by hand
 * from the layout in plot.h and the falloff formulas (bi-lamp-model.md §3). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "check.h"
#include "io/image.h"
#include "plot.h"

static char g_dir[] = "/tmp/lc_test_plot.XXXXXX";

static void test_format_of(void)
{
    lc_plot_format f = LC_PLOT_FORMAT_PNG;
    CHECK(lc_plot_format_of("a.svg", &f) && f == LC_PLOT_FORMAT_SVG);
    CHECK(lc_plot_format_of("dir/A.PNG", &f) && f == LC_PLOT_FORMAT_PNG);
    CHECK(lc_plot_format_of("x.SvG", &f) && f == LC_PLOT_FORMAT_SVG);
    CHECK(!lc_plot_format_of("a.jpg", &f));
    CHECK(!lc_plot_format_of("a.svgz", &f));
    CHECK(!lc_plot_format_of(".svg", &f));
    CHECK(!lc_plot_format_of("dir/.png", &f));
    CHECK(!lc_plot_format_of("png", &f));
}

static void test_axes(void)
{
    /* 800 × 500: s = 1, rectangle [72, 776] × [44, 444]. y from −2 to 1: lo = −2, hi = 1,
     * 5 % of 3 = 0.15 on both sides. */
    const double x[3] = {2.0, 3.0, 6.0}, y[3] = {1.0, -2.0, 0.5};
    lc_plot_curve c = {"c", x, y, 3, 0, false};
    lc_plot p = {"t", "x", "y", 800, 500, &c, 1};
    lc_plot_axes a;
    lc_plot_axes_of(&p, &a);
    CHECK_NEAR(a.scale, 1.0, 0.0);
    CHECK_NEAR(a.left, 72.0, 0.0);
    CHECK_NEAR(a.right, 776.0, 0.0);
    CHECK_NEAR(a.top, 44.0, 0.0);
    CHECK_NEAR(a.bottom, 444.0, 0.0);
    CHECK_NEAR(a.x_min, 2.0, 0.0);
    CHECK_NEAR(a.x_max, 6.0, 0.0);
    CHECK_NEAR(a.y_min, -2.15, 1e-12);
    CHECK_NEAR(a.y_max, 1.15, 1e-12);

    /* 1600 × 500: s = min(2, 1) = 1, so only the right edge moves: 1600 − 24. One x, all
     * y > 0: x spans [5, 6]; y spans [0, 4 + 0.2]. */
    const double x1[2] = {5.0, 5.0}, y1[2] = {4.0, 1.0};
    lc_plot_curve c1 = {"c", x1, y1, 2, 0, false};
    lc_plot p1 = {"t", "x", "y", 1600, 500, &c1, 1};
    lc_plot_axes_of(&p1, &a);
    CHECK_NEAR(a.right, 1576.0, 0.0);
    CHECK_NEAR(a.x_min, 5.0, 0.0);
    CHECK_NEAR(a.x_max, 6.0, 0.0);
    CHECK_NEAR(a.y_min, 0.0, 0.0);
    CHECK_NEAR(a.y_max, 4.2, 1e-12);

    /* All zero: y spans [0, 1 + 0.05]. 400 × 400: s = min(0.5, 0.8) = 0.5. */
    const double z[2] = {0.0, 0.0};
    lc_plot_curve c2 = {"c", x, z, 2, 0, false};
    lc_plot p2 = {"t", "x", "y", 400, 400, &c2, 1};
    lc_plot_axes_of(&p2, &a);
    CHECK_NEAR(a.scale, 0.5, 0.0);
    CHECK_NEAR(a.left, 36.0, 0.0);
    CHECK_NEAR(a.bottom, 400.0 - 28.0, 0.0);
    CHECK_NEAR(a.y_max, 1.05, 1e-12);
}

static int dir_entries(const char *dir)
{
    char cmd[512];
    snprintf(cmd, sizeof cmd, "ls -A '%s' | wc -l", dir);
    FILE *p = popen(cmd, "r");
    int n = -1;
    if (p) {
        if (fscanf(p, "%d", &n) != 1)
            n = -1;
        pclose(p);
    }
    return n;
}

static void test_write_errors(void)
{
    const double x[2] = {0.0, 1.0}, y[2] = {1.0, 0.5};
    lc_plot_curve c = {"c", x, y, 2, 0, false};
    lc_plot p = {"t", "x", "y", 300, 200, &c, 1};
    char path[700], sub[80];
    snprintf(sub, sizeof sub, "%s/errors", g_dir);
    CHECK(mkdir(sub, 0755) == 0);

    lc_diag d;
    lc_diag_init(&d);
    snprintf(path, sizeof path, "%s/p.gif", sub);
    CHECK(lc_plot_write(&p, path, &d) == LC_ERROR_INVALID);
    CHECK_STR_CONTAINS(d.message, ".svg or .png");

    lc_diag_init(&d);
    p.width = LC_PLOT_SIZE_MIN - 1;
    snprintf(path, sizeof path, "%s/p.png", sub);
    CHECK(lc_plot_write(&p, path, &d) == LC_ERROR_INVALID);
    p.width = 300;

    lc_diag_init(&d);
    snprintf(path, sizeof path, "%s/missing/p.svg", sub);
    CHECK(lc_plot_write(&p, path, &d) == LC_ERROR_IO);
    CHECK_STR_CONTAINS(d.message, "missing/p.svg");
    CHECK(dir_entries(sub) == 0); /* nothing written, no temporary file left */

    /* Success leaves exactly the file, and replacing it keeps a single file. */
    lc_diag_init(&d);
    snprintf(path, sizeof path, "%s/p.svg", sub);
    CHECK(lc_plot_write(&p, path, &d) == LC_OK);
    CHECK(lc_plot_write(&p, path, &d) == LC_OK);
    CHECK(dir_entries(sub) == 1);
}

/* The pixel containing the point (x, y) or one within `r` of it is blue-dominated, as curve
 * colour 0 (31, 119, 180) at least half covered over white is: blue − red ≥ 0.5·149 and
 * blue − green ≥ 0.5·61 rounded down; the other colours, the grid and the text all have
 * blue − red ≤ 0. */
static int near_blue(const lc_image *im, double x, double y, int r)
{
    int cx = (int)x, cy = (int)y;
    for (int j = cy - r; j <= cy + r; j++) {
        for (int i = cx - r; i <= cx + r; i++) {
            if (i < 0 || j < 0 || i >= im->width || j >= im->height)
                continue;
            const float *px = im->rgba + 4 * ((size_t)j * (size_t)im->width + (size_t)i);
            double red = px[0] * 255.0, green = px[1] * 255.0, blue = px[2] * 255.0;
            if (blue - red >= 74.0 && blue - green >= 30.0)
                return 1;
        }
    }
    return 0;
}

static int is_white(const lc_image *im, double x, double y)
{
    const float *px = im->rgba + 4 * ((size_t)(int)y * (size_t)im->width + (size_t)(int)x);
    return px[0] == 1.0f && px[1] == 1.0f && px[2] == 1.0f;
}

static void test_preset_png(void)
{
    const char *cli = getenv("LC_CLI");
    CHECK(cli != NULL);
    if (!cli)
        return;
    char png[600], cmd[2048];
    snprintf(png, sizeof png, "%s/decays.png", g_dir);
    snprintf(cmd, sizeof cmd, "'%s' falloff --preset light-decays --plot '%s' --plot-size 640x400 >/dev/null", cli,
             png);
    CHECK(system(cmd) == 0);
    lc_image *im = NULL;
    CHECK(lc_image_read_png(png, &im, NULL) == LC_OK);
    if (!im)
        return;
    CHECK(im->width == 640 && im->height == 400);

    /* s = min(640/800, 400/500) = 0.8: rectangle x 57.6 … 620.8, y 35.2 … 355.2. The 2.49
     * lamp has D = 20, so x spans 0 … 2D = 40; intensities lie in [0, 1] (energy 1), so y
     * spans 0 … 1.05. px = 57.6 + r/40·563.2, py = 355.2 − I/1.05·320. */
    /* (a) Inverse Linear I = D/(D + r): r = 10 → 2/3 at (198.4, 152.03); r = 30 → 0.4 at
     * (480.0, 233.30). The nearest other curves there are 13 px away (c at 0.711 for r = 10;
     * b at 0.308 for r = 30). */
    CHECK(near_blue(im, 198.4, 355.2 - (2.0 / 3.0) / 1.05 * 320.0, 1));
    CHECK(near_blue(im, 480.0, 355.2 - 0.4 / 1.05 * 320.0, 1));
    /* Between the curves at r = 32.5, I = 0.15 (the curves there are at 0 and ≥ 0.26, the
     * grid lines at r = 30, 35 and I = 0.1, 0.2 are ≥ 15 px away): plain background. */
    CHECK(is_white(im, 57.6 + 32.5 / 40.0 * 563.2, 355.2 - 0.15 / 1.05 * 320.0));
    /* (a) with Sphere is dashed: I = D/(D + r)·(D − r)/D = (D − r)/(D + r); along r = 6 … 9
     * (where the nearest other curve, (c) with Sphere, is ≥ 6 px away) some samples fall in
     * dashes and some in gaps: dashes 7·s long, gaps 4·s, so about 7/11 of the samples
     * are on, give or take antialiasing at the dash ends. */
    int on = 0, total = 0;
    for (double r = 6.0; r <= 9.0 + 1e-9; r += 0.05, total++) {
        double i = (20.0 - r) / (20.0 + r);
        on += near_blue(im, 57.6 + r / 40.0 * 563.2, 355.2 - i / 1.05 * 320.0, 0);
    }
    CHECK(on > total * 3 / 10);
    CHECK(on < total * 9 / 10);
    lc_image_destroy(im);
}

int main(void)
{
    if (!mkdtemp(g_dir)) {
        perror("mkdtemp");
        return 1;
    }
    test_format_of();
    test_axes();
    test_write_errors();
    test_preset_png();
    char cmd[600];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", g_dir);
    if (system(cmd) != 0)
        fprintf(stderr, "could not remove %s\n", g_dir);
    return lc_check_finish();
}
