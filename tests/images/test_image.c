/* SPDX-License-Identifier: MIT */
/* Image files: the output transform (FTOCHAR, sRGB OETF, dither), PNG/EXR/PFM round trips,
 * the PFM layout byte by byte, and failed writes that leave nothing behind. */
#define _XOPEN_SOURCE 700

#include "check.h"
#include "io/image.h"

#include <dirent.h>
#include <errno.h>
#include <ftw.h>
#include <signal.h>
#include <stdint.h>
#include <stdlib.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

static char g_dir[512];

static const char *in_dir(const char *name)
{
    static char buf[8][1024];
    static int next;
    char *p = buf[next++ % 8];
    snprintf(p, sizeof buf[0], "%s/%s", g_dir, name);
    return p;
}

static int rm_entry(const char *path, const struct stat *st, int flag, struct FTW *ftw)
{
    (void)st;
    (void)flag;
    (void)ftw;
    chmod(path, 0700);
    return remove(path);
}

/* Files in `dir` whose name starts with `prefix`. */
static int count_prefixed(const char *dir, const char *prefix)
{
    DIR *d = opendir(dir);
    if (!d)
        return -1;
    int n = 0;
    struct dirent *e;
    while ((e = readdir(d)) != NULL)
        if (strncmp(e->d_name, prefix, strlen(prefix)) == 0)
            n++;
    closedir(d);
    return n;
}

static void write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "wb");
    if (f) {
        fputs(text, f);
        fclose(f);
    }
}

/* The whole file, NUL-terminated; *size its length. */
static unsigned char *slurp(const char *path, size_t *size)
{
    *size = 0;
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    unsigned char *buf = malloc((size_t)n + 1);
    if (buf && fread(buf, 1, (size_t)n, f) == (size_t)n) {
        buf[n] = 0;
        *size = (size_t)n;
    }
    fclose(f);
    return buf;
}

static lc_image *make_image(int w, int h)
{
    lc_image *img = NULL;
    lc_diag d;
    lc_diag_init(&d);
    CHECK(lc_image_create(w, h, &img, &d) == LC_OK);
    return img;
}

static void test_create(void)
{
    lc_image *img = NULL;
    lc_diag d;
    lc_diag_init(&d);
    CHECK(lc_image_create(0, 5, &img, &d) == LC_ERROR_INVALID && img == NULL);
    lc_diag_init(&d);
    CHECK(lc_image_create(65537, 1, &img, &d) == LC_ERROR_INVALID);
    lc_diag_init(&d);
    CHECK(lc_image_create(65536, 65536, &img, &d) == LC_ERROR_INVALID); /* > 2^28 pixels */
    img = make_image(3, 2);
    CHECK(img && img->width == 3 && img->height == 2);
    CHECK(img && img->rgba[0] == 0.0f && img->rgba[23] == 0.0f);
    CHECK(img && lc_image_pixel(img, 2, 1) == img->rgba + 20);
    lc_image_destroy(img);
    lc_image_destroy(NULL);
}

static void test_ftochar(void)
{
    CHECK(lc_image_ftochar(0.0f) == 0);
    CHECK(lc_image_ftochar(-1.0f) == 0);
    CHECK(lc_image_ftochar(-0.0f) == 0);
    CHECK(lc_image_ftochar(NAN) == 0);
    CHECK(lc_image_ftochar(INFINITY) == 255);
    CHECK(lc_image_ftochar(-INFINITY) == 0);
    CHECK(lc_image_ftochar(1.5f) == 255);
    CHECK(lc_image_ftochar(1.0f) == 255);
    /* 255·(1/255) + 0.5 = 1.5 → 1. */
    CHECK(lc_image_ftochar(1.0f / 255.0f) == 1);
    /* 0.5 → 128: halves round up. */
    CHECK(lc_image_ftochar(0.5f) == 128);
    /* 0.998 < 1 − 0.5/255 = 0.99803921…: 255·0.998 + 0.5 = 254.99 → 254. */
    CHECK(lc_image_ftochar(0.998f) == 254);
    /* Exactly the threshold is not above it: 255·(1 − 0.5/255) + 0.5 = 255. In float,
     * 1 − 0.5f/255 lies 127/4278190080 below the real value, 255 times that (7.57e-6) is
     * under half an ulp of 254.5 (7.63e-6), so the product is 254.5 and the sum 255. */
    float t = 1.0f - 0.5f / 255.0f;
    CHECK(lc_image_ftochar(t) == 255);
    CHECK(lc_image_ftochar(nextafterf(t, 2.0f)) == 255);
    /* Just below: 255·(0.998039 − 6e-8) + 0.5 = 254.99998… → 254. */
    CHECK(lc_image_ftochar(nextafterf(t, 0.0f)) == 254);
    /* 16 bits: the same rule with 65535. */
    CHECK(lc_image_ftoushort(0.0f) == 0);
    CHECK(lc_image_ftoushort(NAN) == 0);
    CHECK(lc_image_ftoushort(-2.0f) == 0);
    CHECK(lc_image_ftoushort(2.0f) == 65535);
    CHECK(lc_image_ftoushort(1.0f) == 65535);
    CHECK(lc_image_ftoushort(0.5f) == 32768); /* 32767.5 + 0.5 */
    CHECK(lc_image_ftoushort(1.0f / 65535.0f) == 1);
    CHECK(lc_image_ftoushort(0.998f) == 65404); /* 65535·0.998 + 0.5 = 65404.43 */
    CHECK(lc_image_ftoushort(1.0f - 0.5f / 65535.0f) == 65535);
}

static void test_srgb(void)
{
    CHECK(lc_image_srgb_oetf(0.0f) == 0.0f);
    CHECK_NEAR(lc_image_srgb_oetf(1.0f), 1.0, 1e-6); /* 1.055 − 0.055 */
    CHECK_NEAR(lc_image_srgb_oetf(0.002f), 12.92 * 0.002, 1e-7);
    CHECK_NEAR(lc_image_srgb_oetf(0.0031308f), 0.04044994, 1e-6);
    /* Just above the knee the power branch continues the line: 1.055·0.0031309^(1/2.4)
     * − 0.055 ≈ 0.0404512. */
    CHECK_NEAR(lc_image_srgb_oetf(0.0031309f), 0.0404512, 2e-6);
    /* 0.5^(1/2.4) = e^(−0.693147/2.4) = e^(−0.288811) = 0.749154; ·1.055 − 0.055 = 0.735357. */
    CHECK_NEAR(lc_image_srgb_oetf(0.5f), 0.735357, 1e-5);
    /* BI 2.79's horizon 0.0509: ln 0.0509 = −2.977892; /2.4 = −1.240788;
     * e^that = 0.289156; ·1.055 − 0.055 = 0.250060; 255·0.250060 + 0.5 = 64.27 → 64.
     * Without colour management: 255·0.0509 + 0.5 = 13.48 → 13. */
    CHECK_NEAR(lc_image_srgb_oetf(0.0509f), 0.250060, 2e-5);
    CHECK(lc_image_encode_value(0.0509f, LC_IMAGE_CM_SRGB, 0.0f, 8) == 64);
    CHECK(lc_image_encode_value(0.0509f, LC_IMAGE_CM_NONE, 0.0f, 8) == 13);
    /* 16 bits: 65535·0.250060 + 0.5 = 16388.3 ± 1.3 (the OETF tolerance above). */
    unsigned q = lc_image_encode_value(0.0509f, LC_IMAGE_CM_SRGB, 0.0f, 16);
    CHECK(q >= 16387 && q <= 16390);
    CHECK(lc_image_encode_value(0.8f, LC_IMAGE_CM_NONE, 0.0f, 8) == 204); /* 204.5 */
}

static void test_dither_offset(void)
{
    CHECK(lc_image_dither_offset(7, 12345, 0.0f) == 0.0f);
    CHECK(lc_image_dither_offset(7, 12345, 1.0f) == lc_image_dither_offset(7, 12345, 1.0f));
    /* (r − 0.5)·intensity/255 with r in [0, 1); mean ≈ 0, and r spread over [0, 1). */
    double sum = 0.0;
    int low = 0, high = 0, n = 20000, in_range = 1, seeds_differ = 0;
    for (int i = 0; i < n; i++) {
        float o = lc_image_dither_offset(3, (uint64_t)i, 2.0f);
        in_range &= o >= -1.0f / 255.0f && o < 1.0f / 255.0f;
        double r = o * 255.0 / 2.0 + 0.5;
        low += r < 0.1;
        high += r >= 0.9;
        sum += r;
        seeds_differ += o != lc_image_dither_offset(4, (uint64_t)i, 2.0f);
    }
    CHECK(in_range);
    CHECK_NEAR(sum / n, 0.5, 0.01); /* σ of the mean = 0.289/√20000 = 0.002 */
    CHECK_NEAR(low / (double)n, 0.1, 0.01);
    CHECK_NEAR(high / (double)n, 0.1, 0.01);
    CHECK(seeds_differ > n * 9 / 10);
}

/* Reads a PNG back and returns its samples as integers (value · maximum, rounded). */
static int sample(const lc_image *img, int x, int y, int c, int maximum)
{
    return (int)lrintf(img->rgba[4 * ((size_t)y * (size_t)img->width + (size_t)x) + (size_t)c] *
                       (float)maximum);
}

static void test_png_8(void)
{
    lc_image *img = make_image(256, 2);
    if (!img)
        return;
    for (int y = 0; y < 2; y++)
        for (int x = 0; x < 256; x++) {
            float *p = lc_image_pixel(img, x, y);
            p[0] = (float)x / 255.0f;                 /* → x */
            p[1] = (float)(255 - x) / 255.0f;         /* → 255 − x */
            p[2] = ((float)x + 0.25f) / 255.0f;       /* 255v + 0.5 = x + 0.75 → x */
            p[3] = 0.3f;                              /* alpha is not written */
            if (y == 1) {
                p[0] = ((float)x - 0.49f) / 255.0f;   /* x + 0.01 → x (x = 0: negative → 0) */
                p[1] = 4.0f;                          /* → 255 */
                p[2] = -(float)x;                     /* → 0 */
            }
        }
    lc_diag d;
    lc_diag_init(&d);
    const char *path = in_dir("grad8.png");
    CHECK(lc_image_write(path, img, NULL, &d) == LC_OK);
    lc_image *back = NULL;
    CHECK(lc_image_read(path, &back, &d) == LC_OK);
    CHECK(back && back->width == 256 && back->height == 2);
    if (back && back->width == 256 && back->height == 2) {
        int bad = 0;
        for (int x = 0; x < 256; x++) {
            bad += sample(back, x, 0, 0, 255) != x;
            bad += sample(back, x, 0, 1, 255) != 255 - x;
            bad += sample(back, x, 0, 2, 255) != x;
            bad += back->rgba[4 * x + 3] != 1.0f;
            bad += sample(back, x, 1, 0, 255) != x;
            bad += sample(back, x, 1, 1, 255) != 255;
            bad += sample(back, x, 1, 2, 255) != 0;
        }
        CHECK(bad == 0);
    }
    lc_image_destroy(back);
    /* The file is 8-bit RGB: IHDR bit depth 8, colour type 2. */
    size_t size;
    unsigned char *raw = slurp(path, &size);
    CHECK(raw && size > 33 && raw[24] == 8 && raw[25] == 2);
    free(raw);
    lc_image_destroy(img);
}

static void test_png_16(void)
{
    lc_image *img = make_image(256, 1);
    if (!img)
        return;
    for (int x = 0; x < 256; x++) {
        float *p = lc_image_pixel(img, x, 0);
        p[0] = (float)x / 255.0f;                          /* 65535/255 = 257 → 257·x */
        p[1] = ((float)x * 200.0f + 0.3f) / 65535.0f;      /* → 200·x */
        p[2] = 1.0f - (float)x / 65535.0f;                 /* → 65535 − x */
    }
    lc_image_output_options o;
    lc_image_output_options_init(&o);
    o.depth = 16;
    lc_diag d;
    lc_diag_init(&d);
    const char *path = in_dir("grad16.PNG"); /* the extension is case-insensitive */
    CHECK(lc_image_write(path, img, &o, &d) == LC_OK);
    lc_image *back = NULL;
    CHECK(lc_image_read_png(path, &back, &d) == LC_OK);
    if (back && back->width == 256 && back->height == 1) {
        int bad = 0;
        for (int x = 0; x < 256; x++) {
            bad += sample(back, x, 0, 0, 65535) != 257 * x;
            bad += sample(back, x, 0, 1, 65535) != 200 * x;
            bad += sample(back, x, 0, 2, 65535) != 65535 - x;
            bad += back->rgba[4 * x + 3] != 1.0f;
        }
        CHECK(bad == 0);
    } else {
        CHECK(!"16-bit PNG read back");
    }
    lc_image_destroy(back);
    size_t size;
    unsigned char *raw = slurp(path, &size);
    CHECK(raw && size > 33 && raw[24] == 16 && raw[25] == 2);
    free(raw);
    o.depth = 12;
    lc_diag_init(&d);
    CHECK(lc_image_write(in_dir("bad-depth.png"), img, &o, &d) == LC_ERROR_INVALID);
    lc_image_destroy(img);
}

static void test_png_srgb(void)
{
    lc_image *img = make_image(2, 1);
    if (!img)
        return;
    for (int c = 0; c < 3; c++) {
        img->rgba[c] = 0.0509f;
        img->rgba[4 + c] = 0.002f; /* 12.92·0.002 = 0.02584; 255·that + 0.5 = 7.09 → 7 */
    }
    lc_image_output_options o;
    lc_image_output_options_init(&o);
    o.color_management = LC_IMAGE_CM_SRGB;
    lc_diag d;
    lc_diag_init(&d);
    const char *path = in_dir("srgb.png");
    CHECK(lc_image_write(path, img, &o, &d) == LC_OK);
    lc_image *back = NULL;
    CHECK(lc_image_read(path, &back, &d) == LC_OK);
    if (back) {
        CHECK(sample(back, 0, 0, 0, 255) == 64 && sample(back, 0, 0, 2, 255) == 64);
        CHECK(sample(back, 1, 0, 1, 255) == 7);
    }
    lc_image_destroy(back);
    lc_image_destroy(img);
}

static int files_equal(const char *a, const char *b)
{
    size_t na, nb;
    unsigned char *pa = slurp(a, &na), *pb = slurp(b, &nb);
    int eq = pa && pb && na == nb && memcmp(pa, pb, na) == 0;
    free(pa);
    free(pb);
    return eq;
}

static void test_dither_png(void)
{
    enum { W = 64, H = 64 };
    lc_image *img = make_image(W, H);
    if (!img)
        return;
    for (size_t i = 0; i < (size_t)W * H * 4; i++)
        img->rgba[i] = 100.25f / 255.0f; /* 255v + 0.5 = 100.75 */
    lc_image_output_options o;
    lc_image_output_options_init(&o);
    lc_diag d;
    lc_diag_init(&d);
    CHECK(lc_image_write(in_dir("plain.png"), img, &o, &d) == LC_OK);
    o.seed = 99; /* intensity 0: the seed does not matter and nothing changes */
    CHECK(lc_image_write(in_dir("zero.png"), img, &o, &d) == LC_OK);
    CHECK(files_equal(in_dir("plain.png"), in_dir("zero.png")));

    o.dither_intensity = 1.0f;
    CHECK(lc_image_write(in_dir("d1.png"), img, &o, &d) == LC_OK);
    CHECK(lc_image_write(in_dir("d2.png"), img, &o, &d) == LC_OK);
    CHECK(files_equal(in_dir("d1.png"), in_dir("d2.png"))); /* deterministic */
    o.seed = 100;
    CHECK(lc_image_write(in_dir("d3.png"), img, &o, &d) == LC_OK);
    CHECK(!files_equal(in_dir("d1.png"), in_dir("d3.png")));

    /* Intensity 1 adds (r − 0.5)/255: 100.75 + (r − 0.5) reaches 101 when r ≥ 0.75, so a
     * quarter of the pixels become 101, the rest stay 100, and a pixel's three channels
     * move together. */
    lc_image *back = NULL;
    CHECK(lc_image_read(in_dir("d1.png"), &back, &d) == LC_OK);
    if (back) {
        int n101 = 0, other = 0, split = 0;
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++) {
                int r = sample(back, x, y, 0, 255);
                n101 += r == 101;
                other += r != 100 && r != 101;
                split += sample(back, x, y, 1, 255) != r || sample(back, x, y, 2, 255) != r;
            }
        CHECK(other == 0 && split == 0);
        CHECK_NEAR(n101 / (double)(W * H), 0.25, 0.03); /* σ = 0.0068 */
    }
    lc_image_destroy(back);

    /* A region with its origin in the frame gets the same dither as those pixels of the
     * full frame. */
    lc_image *part = make_image(5, 3);
    if (part) {
        for (size_t i = 0; i < 5 * 3 * 4; i++)
            part->rgba[i] = 100.25f / 255.0f;
        lc_image_output_options r = o;
        r.seed = 99;
        r.origin_x = 10;
        r.origin_y = 20;
        r.frame_width = W;
        o.seed = 99;
        CHECK(lc_image_write(in_dir("full.png"), img, &o, &d) == LC_OK);
        CHECK(lc_image_write(in_dir("region.png"), part, &r, &d) == LC_OK);
        lc_image *full = NULL, *reg = NULL;
        CHECK(lc_image_read(in_dir("full.png"), &full, &d) == LC_OK);
        CHECK(lc_image_read(in_dir("region.png"), &reg, &d) == LC_OK);
        if (full && reg) {
            int bad = 0;
            for (int y = 0; y < 3; y++)
                for (int x = 0; x < 5; x++)
                    bad += sample(reg, x, y, 0, 255) != sample(full, 10 + x, 20 + y, 0, 255);
            CHECK(bad == 0);
        }
        lc_image_destroy(full);
        lc_image_destroy(reg);
        lc_image_destroy(part);
    }
    lc_image_destroy(img);
}

static void fill_special(lc_image *img)
{
    static const float special[] = {0.0f, -0.0f, 1.0f, 1.5f, -3.25f, 1e30f, -1e-30f,
                                    65504.0f, 1.0000001f, 0.1f, 1e-40f /* subnormal */};
    size_t n = (size_t)img->width * (size_t)img->height * 4;
    for (size_t i = 0; i < n; i++)
        img->rgba[i] = i < sizeof special / sizeof special[0]
                           ? special[i]
                           : (float)((double)i * 0.37 - 100.0) / 7.0f;
}

static void test_exr(void)
{
    lc_image *img = make_image(37, 23); /* more than one 16-line ZIP chunk, odd sizes */
    if (!img)
        return;
    fill_special(img);
    size_t bytes = (size_t)37 * 23 * 4 * sizeof(float);
    lc_image_output_options o;
    lc_image_output_options_init(&o);
    for (int pass = 0; pass < 2; pass++) {
        o.exr_compression = pass ? LC_IMAGE_EXR_NONE : LC_IMAGE_EXR_ZIP;
        /* Colour management and dither are for PNG only. */
        o.color_management = LC_IMAGE_CM_SRGB;
        o.dither_intensity = 2.0f;
        const char *path = in_dir(pass ? "raw.exr" : "zip.Exr");
        lc_diag d;
        lc_diag_init(&d);
        CHECK(lc_image_write(path, img, &o, &d) == LC_OK);
        lc_image *back = NULL;
        CHECK(lc_image_read(path, &back, &d) == LC_OK);
        CHECK(back && back->width == 37 && back->height == 23);
        if (back && back->width == 37 && back->height == 23)
            CHECK(memcmp(back->rgba, img->rgba, bytes) == 0); /* bit-exact */
        lc_image_destroy(back);
        size_t size;
        unsigned char *raw = slurp(path, &size);
        /* The OpenEXR magic number 20000630 = 0x01312f76, little-endian. */
        CHECK(raw && size > 4 && raw[0] == 0x76 && raw[1] == 0x2f && raw[2] == 0x31 &&
              raw[3] == 0x01);
        if (pass && raw) {
            /* Uncompressed, one scanline a chunk: int32 y, int32 byte count, then the line's
             * A, B, G, R values in turn (channels sorted by name), little-endian. Look for
             * line 5 of the image, built here byte by byte. */
            enum { LINE = 8 + 37 * 16 };
            unsigned char want[LINE];
            uint32_t head[2] = {5, 37 * 16};
            for (int k = 0; k < 8; k++)
                want[k] = (unsigned char)(head[k / 4] >> (8 * (k % 4)));
            static const int order[4] = {3, 2, 1, 0}; /* A, B, G, R */
            for (int c = 0; c < 4; c++)
                for (int x = 0; x < 37; x++) {
                    uint32_t u;
                    memcpy(&u, &lc_image_pixel(img, x, 5)[order[c]], 4);
                    for (int k = 0; k < 4; k++)
                        want[8 + 4 * (37 * c + x) + k] = (unsigned char)(u >> (8 * k));
                }
            int found = 0;
            for (size_t at = 0; !found && size >= LINE && at <= size - LINE; at++)
                found = memcmp(raw + at, want, LINE) == 0;
            CHECK(found);
        }
        free(raw);
    }
    lc_image_destroy(img);
}

static void test_pfm(void)
{
    lc_image *img = make_image(3, 2);
    if (!img)
        return;
    fill_special(img);
    /* Row 1 (the bottom row) pixel 0: R = 2, G = −1.5, B = 0.5. */
    float *p = lc_image_pixel(img, 0, 1);
    p[0] = 2.0f;
    p[1] = -1.5f;
    p[2] = 0.5f;
    /* Row 0 (the top row) pixel 2: R = 1e30 (not clamped). */
    lc_image_pixel(img, 2, 0)[0] = 1e30f;
    lc_diag d;
    lc_diag_init(&d);
    const char *path = in_dir("img.pfm");
    CHECK(lc_image_write(path, img, NULL, &d) == LC_OK);
    size_t size;
    unsigned char *raw = slurp(path, &size);
    static const char header[] = "PF\n3 2\n-1.0\n";
    size_t hl = sizeof header - 1;
    CHECK(raw && size == hl + 3 * 2 * 12);
    if (raw && size == hl + 3 * 2 * 12) {
        CHECK(memcmp(raw, header, hl) == 0);
        /* The file's first row is the image's bottom row: 2.0f = 0x40000000,
         * −1.5f = 0xbfc00000, 0.5f = 0x3f000000, little-endian. */
        static const unsigned char first[12] = {0, 0, 0, 0x40, 0, 0, 0xc0, 0xbf, 0, 0, 0, 0x3f};
        CHECK(memcmp(raw + hl, first, 12) == 0);
        /* The file's last row is the image's top row; its pixel 2 R is 1e30f = 0x7149f2ca. */
        static const unsigned char big[4] = {0xca, 0xf2, 0x49, 0x71};
        CHECK(memcmp(raw + hl + 36 + 24, big, 4) == 0);
    }
    free(raw);
    lc_image *back = NULL;
    CHECK(lc_image_read(path, &back, &d) == LC_OK);
    if (back && back->width == 3 && back->height == 2) {
        int bad = 0;
        for (int i = 0; i < 6; i++) {
            bad += memcmp(back->rgba + 4 * i, img->rgba + 4 * i, 3 * sizeof(float)) != 0;
            bad += back->rgba[4 * i + 3] != 1.0f;
        }
        CHECK(bad == 0);
    } else {
        CHECK(!"PFM read back");
    }
    lc_image_destroy(back);

    /* A big-endian grey PFM ("Pf", positive scale) as another program may write it. */
    const char *grey = in_dir("grey.pfm");
    FILE *f = fopen(grey, "wb");
    if (f) {
        static const unsigned char px[8] = {0x3f, 0x80, 0, 0, 0xc0, 0x20, 0, 0}; /* 1, −2.5 */
        fputs("Pf\n2 1\n1.0\n", f);
        fwrite(px, 1, sizeof px, f);
        fclose(f);
    }
    back = NULL;
    CHECK(lc_image_read_pfm(grey, &back, &d) == LC_OK);
    if (back) {
        CHECK(back->rgba[0] == 1.0f && back->rgba[2] == 1.0f && back->rgba[3] == 1.0f);
        CHECK(back->rgba[4] == -2.5f && back->rgba[6] == -2.5f);
    }
    lc_image_destroy(back);
    write_text(in_dir("trunc.pfm"), "PF\n2 2\n-1.0\nabc");
    lc_diag_init(&d);
    back = NULL;
    CHECK(lc_image_read_pfm(in_dir("trunc.pfm"), &back, &d) == LC_ERROR_INVALID && !back);
    CHECK_STR_CONTAINS(d.message, "truncated");
    lc_image_destroy(img);
}

static const char *const formats[3] = {"png", "exr", "pfm"};

static void test_failed_writes(void)
{
    lc_image *img = make_image(40, 30);
    if (!img)
        return;
    /* Noise, so that even the compressed PNG is far larger than the size limit below. */
    uint32_t state = 2463534242u;
    for (uint32_t i = 0; i < 40 * 30 * 4; i++) {
        state ^= state << 13; /* xorshift32 */
        state ^= state >> 17;
        state ^= state << 5;
        img->rgba[i] = (float)(state >> 24) / 255.0f;
    }
    char name[64], path[1200];
    for (int i = 0; i < 3; i++) {
        lc_diag d;
        /* A folder that does not exist. */
        snprintf(path, sizeof path, "%s/no-such-folder/out.%s", g_dir, formats[i]);
        lc_diag_init(&d);
        CHECK(lc_image_write(path, img, NULL, &d) == LC_ERROR_IO);
        CHECK(d.status == LC_ERROR_IO);
        CHECK_STR_CONTAINS(d.message, path);
        CHECK_STR_CONTAINS(d.message, strerror(ENOENT));
        CHECK(access(path, F_OK) != 0);

        /* A path through a regular file. */
        write_text(in_dir("a-file"), "x");
        snprintf(path, sizeof path, "%s/a-file/out.%s", g_dir, formats[i]);
        lc_diag_init(&d);
        CHECK(lc_image_write(path, img, NULL, &d) == LC_ERROR_IO);
        CHECK_STR_CONTAINS(d.message, strerror(ENOTDIR));

        /* The target is a folder that is not empty: the temporary file is complete, the
         * rename fails, and the temporary file must go. */
        snprintf(name, sizeof name, "dir.%s", formats[i]);
        mkdir(in_dir(name), 0700);
        snprintf(path, sizeof path, "%s/%s/keep", g_dir, name);
        write_text(path, "keep");
        lc_diag_init(&d);
        CHECK(lc_image_write(in_dir(name), img, NULL, &d) == LC_ERROR_IO);
        CHECK_STR_CONTAINS(d.message, name);
        snprintf(name, sizeof name, ".dir.%s.", formats[i]);
        CHECK(count_prefixed(g_dir, name) == 0);
        size_t size;
        unsigned char *kept = slurp(path, &size);
        CHECK(kept && strcmp((char *)kept, "keep") == 0);
        free(kept);

        /* Running out of file size mid-write (RLIMIT_FSIZE → EFBIG): no temporary file, and
         * the existing target keeps its bytes. */
        snprintf(name, sizeof name, "full.%s", formats[i]);
        write_text(in_dir(name), "old target");
        struct rlimit old, lim;
        getrlimit(RLIMIT_FSIZE, &old);
        lim = old;
        lim.rlim_cur = 2000; /* the PNG holds 3600 noise bytes, the others 14400 or more */
        void (*prev)(int) = signal(SIGXFSZ, SIG_IGN);
        setrlimit(RLIMIT_FSIZE, &lim);
        lc_diag_init(&d);
        lc_status st = lc_image_write(in_dir(name), img, NULL, &d);
        setrlimit(RLIMIT_FSIZE, &old);
        signal(SIGXFSZ, prev);
        CHECK(st == LC_ERROR_IO);
        CHECK_STR_CONTAINS(d.message, name);
        if (i != 0) /* zlib output is buffered; libpng may fail later with the same errno */
            CHECK_STR_CONTAINS(d.message, strerror(EFBIG));
        snprintf(path, sizeof path, ".full.%s.", formats[i]);
        CHECK(count_prefixed(g_dir, path) == 0);
        kept = slurp(in_dir(name), &size);
        CHECK(kept && strcmp((char *)kept, "old target") == 0);
        free(kept);

        /* A success replaces the target. */
        lc_diag_init(&d);
        CHECK(lc_image_write(in_dir(name), img, NULL, &d) == LC_OK);
        lc_image *back = NULL;
        CHECK(lc_image_read(in_dir(name), &back, &d) == LC_OK);
        CHECK(back && back->width == 40 && back->height == 30);
        lc_image_destroy(back);
    }

    /* A read-only folder. As root the permission does not stop the write, so this part
     * runs only for other users. */
    mkdir(in_dir("ro"), 0700);
    write_text(in_dir("ro/t.png"), "old");
    chmod(in_dir("ro"), 0500);
    if (geteuid() != 0) {
        lc_diag d;
        lc_diag_init(&d);
        CHECK(lc_image_write(in_dir("ro/t.png"), img, NULL, &d) == LC_ERROR_IO);
        CHECK_STR_CONTAINS(d.message, strerror(EACCES));
        size_t size;
        unsigned char *kept = slurp(in_dir("ro/t.png"), &size);
        CHECK(kept && strcmp((char *)kept, "old") == 0);
        free(kept);
        CHECK(count_prefixed(in_dir("ro"), ".t.png.") == 0);
    }
    chmod(in_dir("ro"), 0700);

    /* Not an image format we write, and bad arguments. */
    lc_diag d;
    lc_diag_init(&d);
    CHECK(lc_image_write(in_dir("x.jpg"), img, NULL, &d) == LC_ERROR_INVALID);
    CHECK_STR_CONTAINS(d.message, ".png, .exr or .pfm");
    CHECK(access(in_dir("x.jpg"), F_OK) != 0);
    lc_diag_init(&d);
    CHECK(lc_image_write(in_dir(".png"), img, NULL, &d) == LC_ERROR_INVALID);
    lc_diag_init(&d);
    CHECK(lc_image_write(in_dir("null.png"), NULL, NULL, &d) == LC_ERROR_INVALID);
    CHECK(lc_image_write(in_dir("null.png"), NULL, NULL, NULL) == LC_ERROR_INVALID);
    /* No temporary file anywhere in the folder after all of this. */
    CHECK(count_prefixed(g_dir, ".") == 2); /* "." and ".." */
    lc_image_destroy(img);
}

static void test_failed_reads(void)
{
    lc_diag d;
    lc_image *img = (lc_image *)&d; /* set to NULL on failure */
    for (int i = 0; i < 3; i++) {
        char path[1100];
        snprintf(path, sizeof path, "%s/missing.%s", g_dir, formats[i]);
        lc_diag_init(&d);
        CHECK(lc_image_read(path, &img, &d) == LC_ERROR_IO && img == NULL);
        CHECK_STR_CONTAINS(d.message, strerror(ENOENT));
        snprintf(path, sizeof path, "%s/junk.%s", g_dir, formats[i]);
        write_text(path, "this is not an image file at all, not even close");
        lc_diag_init(&d);
        lc_status st = lc_image_read(path, &img, &d);
        CHECK((st == LC_ERROR_INVALID || st == LC_ERROR_IO) && img == NULL);
        CHECK_STR_CONTAINS(d.message, path);
    }
}

int main(void)
{
    const char *tmp = getenv("TMPDIR");
    snprintf(g_dir, sizeof g_dir, "%s/lc-image-XXXXXX", tmp && *tmp ? tmp : "/tmp");
    if (!mkdtemp(g_dir)) {
        perror("mkdtemp");
        return 1;
    }
    test_create();
    test_ftochar();
    test_srgb();
    test_dither_offset();
    test_png_8();
    test_png_16();
    test_png_srgb();
    test_dither_png();
    test_exr();
    test_pfm();
    test_failed_writes();
    test_failed_reads();
    nftw(g_dir, rm_entry, 16, FTW_DEPTH | FTW_PHYS);
    return lc_check_finish();
}
