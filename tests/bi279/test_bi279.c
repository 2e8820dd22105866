/* SPDX-License-Identifier: MIT */
/* Reference tests against the real Blender 2.79 Internal renderer: every case folder
 * tests/bi279/cases/NAME holds scene.yaml (the scene, written by export.py inside Blender) and
 * bi279.exr (BI 2.79's float render of the same scene, made by regen.sh). Each scene is rendered
 * with the library and compared per RGB channel: mean |Δ| ≤ 1e-5 and 99.9th percentile of |Δ|
 * ≤ 1e-3, unless NAME/tolerance.txt gives other limits (with its reason). Cases with sampled
 * shadows cannot match BI's random numbers; their tolerance.txt sets `regions N`: the frame is cut
 * into N × N-pixel blocks whose means are compared (`region_mean`), and the noise level
 * (the RMS of each pixel about its block mean, over all blocks) must agree within `noise`.
 *
 *   test_bi279 [NAME...] [--dump DIR]    # DIR/NAME.exr and DIR/NAME-diff.pfm for inspection
 *
 * The numbers of every case are printed, one line per case. */
#include <dirent.h>
#include <stdlib.h>

#include "check.h"
#include "io/image.h"
#include "render_check.h"

typedef struct tolerance {
    double mean, p999, max; /* max < 0: not checked */
    int regions;            /* > 0: sampled shadows, compare block means and noise */
    double region_mean, noise;
} tolerance;

static void read_tolerance(const char *dir, tolerance *t)
{
    *t = (tolerance){1e-5, 1e-3, -1, 0, 0, 0};
    char path[4096];
    snprintf(path, sizeof path, "%s/tolerance.txt", dir);
    FILE *f = fopen(path, "r");
    if (!f) return;
    char key[64];
    double v;
    char line[1024];
    while (fgets(line, sizeof line, f)) {
        if (sscanf(line, "%63s %lf", key, &v) != 2) continue;
        if (!strcmp(key, "mean")) t->mean = v;
        else if (!strcmp(key, "p999")) t->p999 = v;
        else if (!strcmp(key, "max")) t->max = v;
        else if (!strcmp(key, "regions")) t->regions = (int)v;
        else if (!strcmp(key, "region_mean")) t->region_mean = v;
        else if (!strcmp(key, "noise")) t->noise = v;
    }
    fclose(f);
}

static int cmp_float(const void *a, const void *b)
{
    float x = *(const float *)a, y = *(const float *)b;
    return (x > y) - (x < y);
}

/* Block means of channel c, and the RMS of the pixels about them. */
static double region_stats(const lc_image *img, int c, int n, double *means)
{
    int bx = img->width / n, by = img->height / n;
    double sq = 0;
    long count = 0;
    for (int j = 0; j < by; j++)
        for (int i = 0; i < bx; i++) {
            double s = 0;
            for (int y = j * n; y < (j + 1) * n; y++)
                for (int x = i * n; x < (i + 1) * n; x++)
                    s += img->rgba[4 * ((size_t)y * img->width + x) + c];
            double m = s / (n * n);
            means[j * bx + i] = m;
            for (int y = j * n; y < (j + 1) * n; y++)
                for (int x = i * n; x < (i + 1) * n; x++) {
                    double d = img->rgba[4 * ((size_t)y * img->width + x) + c] - m;
                    sq += d * d;
                    count++;
                }
        }
    return sqrt(sq / (double)count);
}

static void run_case(const char *root, const char *name, const char *dump)
{
    char dir[4096], path[4096 + 32], label[4200];
    snprintf(dir, sizeof dir, "%s/%s", root, name);
    snprintf(label, sizeof label, "bi279 %s", name);
    tolerance tol;
    read_tolerance(dir, &tol);

    lc_diag diag;
    lc_diag_init(&diag);
    char buf[2048];
    lc_scene *scene = NULL;
    snprintf(path, sizeof path, "%s/scene.yaml", dir);
    if (lc_scene_load(path, NULL, 0, &scene, &diag) != LC_OK) {
        fprintf(stderr, "%s: %s\n", label, lc_diag_format(&diag, buf, sizeof buf));
        CHECK(0);
        return;
    }
    lc_image *ref = NULL;
    snprintf(path, sizeof path, "%s/bi279.exr", dir);
    if (lc_image_read_exr(path, &ref, &diag) != LC_OK) {
        fprintf(stderr, "%s: %s\n", label, lc_diag_format(&diag, buf, sizeof buf));
        CHECK(0);
        lc_scene_destroy(scene);
        return;
    }
    lc_image *img = lc_check_render(label, scene, 0, NULL, NULL);
    lc_scene_destroy(scene);
    if (!img) {
        lc_image_destroy(ref);
        return;
    }
    CHECK(img->width == ref->width && img->height == ref->height);
    if (img->width != ref->width || img->height != ref->height) {
        fprintf(stderr, "%s: %dx%d, BI %dx%d\n", label, img->width, img->height, ref->width,
                ref->height);
        lc_image_destroy(img);
        lc_image_destroy(ref);
        return;
    }
    size_t n = (size_t)img->width * (size_t)img->height;
    float *d = malloc(n * sizeof *d);
    CHECK(d != NULL);
    if (!d) return;
    printf("%-28s", name);
    static const char chan[] = "RGB";
    for (int c = 0; c < 3; c++) {
        double sum = 0, mx = 0;
        for (size_t i = 0; i < n; i++) {
            d[i] = fabsf(img->rgba[4 * i + c] - ref->rgba[4 * i + c]);
            sum += d[i];
            if (d[i] > mx) mx = d[i];
        }
        double mean = sum / (double)n;
        qsort(d, n, sizeof *d, cmp_float);
        double p999 = d[(size_t)ceil(0.999 * (double)n) - 1];
        printf("  %c mean %.2e p99.9 %.2e max %.2e", chan[c], mean, p999, mx);
        if (tol.regions > 0) {
            int bx = img->width / tol.regions, by = img->height / tol.regions;
            double *ma = malloc(sizeof(double) * (size_t)(bx * by));
            double *mb = malloc(sizeof(double) * (size_t)(bx * by));
            CHECK(ma && mb);
            if (ma && mb) {
                double na = region_stats(img, c, tol.regions, ma);
                double nb = region_stats(ref, c, tol.regions, mb);
                double worst = 0;
                for (int k = 0; k < bx * by; k++)
                    if (fabs(ma[k] - mb[k]) > worst) worst = fabs(ma[k] - mb[k]);
                printf(" | blocks %d: max |Δmean| %.2e, noise %.3e vs BI %.3e", bx * by, worst, na,
                       nb);
                CHECK(worst <= tol.region_mean);
                CHECK(fabs(na - nb) <= tol.noise);
            }
            free(ma);
            free(mb);
        } else {
            if (mean > tol.mean || p999 > tol.p999 || (tol.max >= 0 && mx > tol.max))
                fprintf(stderr, "%s: channel %c beyond the tolerance (mean %g, p99.9 %g%s)\n",
                        label, chan[c], tol.mean, tol.p999, tol.max >= 0 ? ", max" : "");
            CHECK(mean <= tol.mean);
            CHECK(p999 <= tol.p999);
            if (tol.max >= 0) CHECK(mx <= tol.max);
        }
    }
    printf("\n");
    fflush(stdout);
    if (dump) {
        lc_image_output_options o;
        lc_image_output_options_init(&o);
        snprintf(path, sizeof path, "%s/%s.exr", dump, name);
        if (lc_image_write_exr(path, img, &o, &diag) != LC_OK)
            fprintf(stderr, "%s: %s\n", label, lc_diag_format(&diag, buf, sizeof buf));
        for (size_t i = 0; i < 4 * n; i++) img->rgba[i] -= ref->rgba[i];
        snprintf(path, sizeof path, "%s/%s-diff.pfm", dump, name);
        if (lc_image_write_pfm(path, img, &diag) != LC_OK)
            fprintf(stderr, "%s: %s\n", label, lc_diag_format(&diag, buf, sizeof buf));
    }
    free(d);
    lc_image_destroy(img);
    lc_image_destroy(ref);
}

static int by_name(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

int main(int argc, char **argv)
{
    const char *src = getenv("LC_SOURCE_DIR");
    char root[4096];
    snprintf(root, sizeof root, "%s/tests/bi279/cases", src ? src : "..");
    const char *dump = NULL;
    char *names[1024];
    int count = 0, owned = 0;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--dump") && i + 1 < argc) dump = argv[++i];
        else if (count < 1024) names[count++] = argv[i];
    }
    if (count == 0) {
        DIR *dir = opendir(root);
        CHECK(dir != NULL);
        if (!dir) return lc_check_finish();
        struct dirent *e;
        while ((e = readdir(dir)) && count < 1024) {
            if (e->d_name[0] == '.') continue;
            char p[4400];
            snprintf(p, sizeof p, "%s/%s/scene.yaml", root, e->d_name);
            FILE *f = fopen(p, "r");
            if (!f) continue;
            fclose(f);
            names[count++] = strdup(e->d_name);
        }
        closedir(dir);
        CHECK(count > 0);
        owned = 1;
    }
    qsort(names, (size_t)count, sizeof names[0], by_name);
    for (int i = 0; i < count; i++) run_case(root, names[i], dump);
    if (owned)
        for (int i = 0; i < count; i++) free(names[i]);
    return lc_check_finish();
}
