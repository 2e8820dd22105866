/* SPDX-License-Identifier: MIT */
/* bi_compare A.exr B.exr: the mean and the largest absolute difference of the RGB channels
 * of two images of the same size, and the share of pixels differing by more than 1/255 —
 * the numbers of docs/blend.md's comparison with BI 2.79 (tests/blend/bi_compare.sh). */
#include <math.h>
#include <stdio.h>

#include "io/image.h"

int main(int argc, char **argv)
{
    if (argc != 3) {
        fprintf(stderr, "usage: bi_compare A B\n");
        return 2;
    }
    lc_image *a = NULL, *b = NULL;
    lc_diag d;
    lc_diag_init(&d);
    char buf[2048];
    if (lc_image_read(argv[1], &a, &d) != LC_OK || lc_image_read(argv[2], &b, &d) != LC_OK) {
        fprintf(stderr, "%s\n", lc_diag_format(&d, buf, sizeof buf));
        return 2;
    }
    if (a->width != b->width || a->height != b->height) {
        printf("size %dx%d vs %dx%d\n", a->width, a->height, b->width, b->height);
        return 1;
    }
    double sum = 0, max = 0;
    size_t over = 0, n = (size_t)a->width * (size_t)a->height;
    for (size_t i = 0; i < n; i++) {
        double m = 0;
        for (int c = 0; c < 3; c++) {
            double e = fabs((double)a->rgba[4 * i + c] - (double)b->rgba[4 * i + c]);
            sum += e;
            if (e > m)
                m = e;
        }
        if (m > max)
            max = m;
        if (m > 1.0 / 255)
            over++;
    }
    printf("mean %.5f  max %.4f  pixels > 1/255: %.2f %%\n", sum / (3.0 * (double)n), max,
           100.0 * (double)over / (double)n);
    lc_image_destroy(a);
    lc_image_destroy(b);
    return 0;
}
