/* SPDX-License-Identifier: MIT */
#define _POSIX_C_SOURCE 200809L

#include "io/image.h"

#include "core/diag.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>

/* PFM stores IEEE floats in the byte order the scale's sign names (negative: little-endian).
 * We go through the bit pattern so that the host's byte order does not matter. */
static void pfm_put_le(unsigned char *p, float v)
{
    uint32_t u;
    memcpy(&u, &v, sizeof u);
    p[0] = (unsigned char)u;
    p[1] = (unsigned char)(u >> 8);
    p[2] = (unsigned char)(u >> 16);
    p[3] = (unsigned char)(u >> 24);
}

static float pfm_get(const unsigned char *p, int little)
{
    uint32_t u = little ? (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 |
                              (uint32_t)p[3] << 24
                        : (uint32_t)p[3] | (uint32_t)p[2] << 8 | (uint32_t)p[1] << 16 |
                              (uint32_t)p[0] << 24;
    float v;
    memcpy(&v, &u, sizeof v);
    return v;
}

lc_status lc_image_write_pfm(const char *path, const lc_image *image, lc_diag *diag)
{
    lc_status st = lc_image_check(image, path, diag);
    if (st != LC_OK)
        return st;
    size_t w = (size_t)image->width;
    unsigned char *row;
    lc_image_tmpfile tmp;
    st = lc_image_tmp_begin(&tmp, path, w * 12, &row, diag);
    if (st != LC_OK)
        return st;
    errno = 0;
    int ok = fprintf(tmp.fp, "PF\n%d %d\n-1.0\n", image->width, image->height) > 0;
    /* The bottom row first: PFM rows run from the bottom of the picture up. */
    for (int y = image->height - 1; ok && y >= 0; y--) {
        const float *src = image->rgba + 4 * (size_t)y * w;
        for (size_t x = 0; x < w; x++)
            for (int c = 0; c < 3; c++)
                pfm_put_le(row + 12 * x + 4 * (size_t)c, src[4 * x + (size_t)c]);
        ok = fwrite(row, 12, w, tmp.fp) == w;
    }
    free(row);
    if (!ok) {
        int err = errno ? errno : EIO;
        lc_image_tmp_abort(&tmp);
        return lc_image_io_error(diag, path, "write", NULL, err);
    }
    return lc_image_tmp_commit(&tmp, diag);
}

static int pfm_is_space(int c)
{
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

/* Reads one whitespace-delimited header token, skipping the whitespace before it, and
 * consumes the single whitespace character after it. */
static int pfm_token(FILE *f, char *buf, size_t size)
{
    int c;
    do
        c = getc(f);
    while (c != EOF && pfm_is_space(c));
    size_t n = 0;
    while (c != EOF && !pfm_is_space(c)) {
        if (n + 1 >= size)
            return 0;
        buf[n++] = (char)c;
        c = getc(f);
    }
    buf[n] = '\0';
    return n > 0 && c != EOF;
}

static int pfm_parse_int(const char *s, int *out)
{
    char *end;
    errno = 0;
    long v = strtol(s, &end, 10);
    if (errno || *end || v < 1 || v > LC_IMAGE_SIZE_MAX)
        return 0;
    *out = (int)v;
    return 1;
}

lc_status lc_image_read_pfm(const char *path, lc_image **out, lc_diag *diag)
{
    *out = NULL;
    FILE *f = fopen(path, "rb");
    if (!f)
        return lc_image_io_error(diag, path, "read", NULL, errno);
    char tok[64];
    int width = 0, height = 0, channels = 0;
    double scale = 0.0;
    if (pfm_token(f, tok, sizeof tok))
        channels = strcmp(tok, "PF") == 0 ? 3 : strcmp(tok, "Pf") == 0 ? 1 : 0;
    int ok = channels != 0 && pfm_token(f, tok, sizeof tok) && pfm_parse_int(tok, &width) &&
             pfm_token(f, tok, sizeof tok) && pfm_parse_int(tok, &height) &&
             pfm_token(f, tok, sizeof tok);
    if (ok) {
        char *end;
        scale = strtod(tok, &end);
        ok = *end == '\0' && scale != 0.0;
    }
    if (!ok) {
        fclose(f);
        return lc_diag_set(diag, LC_ERROR_INVALID, path, 0, 0, NULL,
                           "cannot read '%s': not a PFM file (bad header)", path);
    }
    lc_image *image;
    lc_status st = lc_image_create(width, height, &image, diag);
    size_t w = (size_t)width, stride = (size_t)channels * 4;
    unsigned char *row = st == LC_OK ? malloc(w * stride) : NULL;
    if (st == LC_OK && !row)
        st = lc_diag_set(diag, LC_ERROR_NOMEM, path, 0, 0, NULL,
                         "cannot read '%s': out of memory", path);
    int little = scale < 0.0;
    for (int y = height - 1; st == LC_OK && y >= 0; y--) {
        if (fread(row, stride, w, f) != w) {
            st = ferror(f) ? lc_image_io_error(diag, path, "read", NULL, errno ? errno : EIO)
                           : lc_diag_set(diag, LC_ERROR_INVALID, path, 0, 0, NULL,
                                         "cannot read '%s': the file is truncated", path);
            break;
        }
        float *dst = lc_image_pixel(image, 0, y);
        for (size_t x = 0; x < w; x++) {
            for (int c = 0; c < 3; c++)
                dst[4 * x + (size_t)c] =
                    pfm_get(row + stride * x + 4 * (size_t)(channels == 3 ? c : 0), little);
            dst[4 * x + 3] = 1.0f;
        }
    }
    free(row);
    fclose(f);
    if (st != LC_OK) {
        lc_image_destroy(image);
        return st;
    }
    *out = image;
    return LC_OK;
}
