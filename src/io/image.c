/* SPDX-License-Identifier: MIT */
#define _POSIX_C_SOURCE 200809L

#include "io/image.h"

#include "core/alloc.h"
#include "core/diag.h"
#include "core/rng.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

lc_status lc_image_create(int width, int height, lc_image **out, lc_diag *diag)
{
    *out = NULL;
    if (width < 1 || height < 1 || width > LC_IMAGE_SIZE_MAX || height > LC_IMAGE_SIZE_MAX ||
        (size_t)width * (size_t)height > LC_IMAGE_PIXELS_MAX)
        return lc_diag_set(diag, LC_ERROR_INVALID, NULL, 0, 0, NULL,
                           "image size %d x %d is out of range (1..%d each, at most %zu pixels)",
                           width, height, (int)LC_IMAGE_SIZE_MAX, LC_IMAGE_PIXELS_MAX);
    lc_image *image = malloc(sizeof *image);
    float *rgba = lc_alloc_big_zeroed((size_t)width * (size_t)height * 4, sizeof *rgba);
    if (!image || !rgba) {
        free(image);
        free(rgba);
        return lc_diag_set(diag, LC_ERROR_NOMEM, NULL, 0, 0, NULL,
                           "out of memory for a %d x %d image", width, height);
    }
    image->width = width;
    image->height = height;
    image->rgba = rgba;
    *out = image;
    return LC_OK;
}

void lc_image_destroy(lc_image *image)
{
    if (!image)
        return;
    free(image->rgba);
    free(image);
}

void lc_image_output_options_init(lc_image_output_options *options)
{
    memset(options, 0, sizeof *options);
    options->depth = 8;
    options->color_management = LC_IMAGE_CM_NONE;
    options->dither_intensity = 0.0f;
    options->exr_compression = LC_IMAGE_EXR_ZIP;
}

/* ---- output transform ---- */

unsigned char lc_image_ftochar(float v)
{
    /* matches BI's FTOCHAR; the NaN test is ours (FTOCHAR's cast of NaN is undefined). */
    if (isnan(v) || v <= 0.0f)
        return 0;
    if (v > 1.0f - 0.5f / 255.0f)
        return 255;
    return (unsigned char)(255.0f * v + 0.5f);
}

unsigned short lc_image_ftoushort(float v)
{
    if (isnan(v) || v <= 0.0f)
        return 0;
    if (v > 1.0f - 0.5f / 65535.0f)
        return 65535;
    return (unsigned short)(65535.0f * v + 0.5f);
}

float lc_image_srgb_oetf(float v)
{
    /* IEC 61966-2-1; in double so that the result does not depend on the libm's powf. */
    if (!(v > 0.0031308f))
        return 12.92f * v;
    return (float)(1.055 * pow((double)v, 1.0 / 2.4) - 0.055);
}

float lc_image_dither_offset(uint32_t seed, uint64_t pixel, float intensity)
{
    if (intensity == 0.0f)
        return 0.0f;
    /* BI draws BLI_frand() per pixel from a shared generator; a hash of (seed, pixel) gives
     * the same distribution without depending on threads or --region. */
    lc_rng_key key = lc_rng_key_make(seed, pixel, 0, 0);
    float r = lc_rng_float(&key, LC_RNG_DIM_DITHER);
    return (r - 0.5f) * intensity / 255.0f;
}

unsigned lc_image_encode_value(float v, lc_image_color_management cm, float offset, int depth)
{
    if (cm == LC_IMAGE_CM_SRGB)
        v = lc_image_srgb_oetf(v);
    v += offset;
    return depth == 16 ? lc_image_ftoushort(v) : lc_image_ftochar(v);
}

/* ---- errors and temporary files ---- */

lc_status lc_image_check(const lc_image *image, const char *path, lc_diag *diag)
{
    if (!image || !image->rgba || image->width < 1 || image->height < 1 ||
        image->width > LC_IMAGE_SIZE_MAX || image->height > LC_IMAGE_SIZE_MAX ||
        (size_t)image->width * (size_t)image->height > LC_IMAGE_PIXELS_MAX)
        return lc_diag_set(diag, LC_ERROR_INVALID, path, 0, 0, NULL,
                           "cannot write '%s': no image or an image of invalid size", path);
    return LC_OK;
}

lc_status lc_image_io_error(lc_diag *diag, const char *file, const char *verb, const char *what,
                            int err)
{
    char reason[256] = "";
    if (err != 0 && strerror_r(err, reason, sizeof reason) != 0)
        snprintf(reason, sizeof reason, "error %d", err);
    const char *sep1 = what ? ": " : "";
    const char *sep2 = err ? ": " : "";
    return lc_diag_set(diag, LC_ERROR_IO, file, 0, 0, NULL, "cannot %s '%s'%s%s%s%s", verb, file,
                       sep1, what ? what : "", sep2, reason);
}

lc_status lc_image_tmp_open(lc_image_tmpfile *tmp, const char *target, lc_diag *diag)
{
    tmp->target = target;
    tmp->path[0] = '\0';
    tmp->fd = -1;
    tmp->fp = NULL;
    tmp->buffer = NULL;
    const char *slash = strrchr(target, '/');
    size_t dir_len = slash ? (size_t)(slash - target) + 1 : 0;
    const char *name = target + dir_len;
    if (*name == '\0')
        return lc_image_io_error(diag, target, "write", "the path names a folder", 0);
    int n = snprintf(tmp->path, sizeof tmp->path, "%.*s.%s.XXXXXX", (int)dir_len, target, name);
    if (n < 0 || (size_t)n >= sizeof tmp->path) {
        tmp->path[0] = '\0';
        return lc_image_io_error(diag, target, "write", NULL, ENAMETOOLONG);
    }
    tmp->fd = mkstemp(tmp->path);
    if (tmp->fd < 0) {
        int err = errno;
        tmp->path[0] = '\0';
        return lc_image_io_error(diag, target, "write", "creating a temporary file", err);
    }
    /* mkstemp makes the file 0600; an output image should be as readable as any other file.
     * Keep the mode of the file we replace, else 0644 (reading umask is not thread-safe). */
    struct stat st;
    mode_t mode = stat(target, &st) == 0 && S_ISREG(st.st_mode) ? (st.st_mode & 07777) : 0644;
    if (fchmod(tmp->fd, mode) != 0) {
        int err = errno;
        lc_image_tmp_abort(tmp);
        return lc_image_io_error(diag, target, "write", "setting the file mode", err);
    }
    return LC_OK;
}

enum { LC_IMAGE_STREAM_BUFFER = 1 << 20 };

lc_status lc_image_tmp_stream(lc_image_tmpfile *tmp, lc_diag *diag)
{
    tmp->fp = fdopen(tmp->fd, "wb");
    if (!tmp->fp) {
        int err = errno;
        lc_image_tmp_abort(tmp);
        return lc_image_io_error(diag, tmp->target, "write", NULL, err);
    }
    /* A 1 MiB buffer: stdio's default 4 KiB made a 640 × 360 float image 660 write calls,
     * ~4 ms on the benchmark machine. (glibc ignores the size without a buffer of ours.)
     * Without memory the default buffer stays. */
    tmp->buffer = malloc(LC_IMAGE_STREAM_BUFFER);
    if (tmp->buffer && setvbuf(tmp->fp, tmp->buffer, _IOFBF, LC_IMAGE_STREAM_BUFFER) != 0) {
        free(tmp->buffer);
        tmp->buffer = NULL;
    }
    return LC_OK;
}

/* No fsync: the rename makes the image appear whole or not at all to every reader, whatever
 * happens to this process; surviving a crash of the machine itself is the file system's job.
 * An fsync cost 40 ms per 2.7 MB image on the benchmark machine, a third of a small frame. */
lc_status lc_image_tmp_commit(lc_image_tmpfile *tmp, lc_diag *diag)
{
    int err = 0;
    if (tmp->fp) {
        if (fflush(tmp->fp) != 0 || ferror(tmp->fp))
            err = errno ? errno : EIO;
        if (fclose(tmp->fp) != 0 && !err)
            err = errno;
    } else if (close(tmp->fd) != 0) {
        err = errno;
    }
    free(tmp->buffer);
    tmp->buffer = NULL;
    tmp->fp = NULL;
    tmp->fd = -1;
    if (!err && rename(tmp->path, tmp->target) != 0)
        err = errno;
    if (err) {
        unlink(tmp->path);
        tmp->path[0] = '\0';
        return lc_image_io_error(diag, tmp->target, "write", NULL, err);
    }
    tmp->path[0] = '\0';
    return LC_OK;
}

void lc_image_tmp_abort(lc_image_tmpfile *tmp)
{
    if (tmp->fp)
        fclose(tmp->fp);
    else if (tmp->fd >= 0)
        close(tmp->fd);
    free(tmp->buffer);
    tmp->buffer = NULL;
    tmp->fp = NULL;
    tmp->fd = -1;
    if (tmp->path[0])
        unlink(tmp->path);
    tmp->path[0] = '\0';
}

/* ---- dispatch by extension ---- */

typedef enum image_format { IMAGE_UNKNOWN, IMAGE_PNG, IMAGE_EXR, IMAGE_PFM } image_format;

static int image_ascii_lower(int c)
{
    return c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c;
}

static int image_ends_with(const char *path, const char *ext)
{
    size_t n = strlen(path), m = strlen(ext);
    if (n <= m || path[n - m - 1] == '/')
        return 0; /* ".png" alone names no file */
    for (size_t i = 0; i < m; i++)
        if (image_ascii_lower((unsigned char)path[n - m + i]) != ext[i])
            return 0;
    return 1;
}

static image_format image_format_of(const char *path)
{
    if (image_ends_with(path, ".png"))
        return IMAGE_PNG;
    if (image_ends_with(path, ".exr"))
        return IMAGE_EXR;
    if (image_ends_with(path, ".pfm"))
        return IMAGE_PFM;
    return IMAGE_UNKNOWN;
}

lc_status lc_image_write(const char *path, const lc_image *image,
                         const lc_image_output_options *options, lc_diag *diag)
{
    if (!path)
        return lc_diag_set(diag, LC_ERROR_INVALID, NULL, 0, 0, NULL, "no output path");
    switch (image_format_of(path)) {
    case IMAGE_PNG: return lc_image_write_png(path, image, options, diag);
    case IMAGE_EXR: return lc_image_write_exr(path, image, options, diag);
    case IMAGE_PFM: return lc_image_write_pfm(path, image, diag);
    case IMAGE_UNKNOWN: break;
    }
    return lc_diag_set(diag, LC_ERROR_INVALID, path, 0, 0, NULL,
                       "cannot write '%s': unknown image format; expected .png, .exr or .pfm",
                       path);
}

lc_status lc_image_read(const char *path, lc_image **out, lc_diag *diag)
{
    *out = NULL;
    if (!path)
        return lc_diag_set(diag, LC_ERROR_INVALID, NULL, 0, 0, NULL, "no input path");
    switch (image_format_of(path)) {
    case IMAGE_PNG: return lc_image_read_png(path, out, diag);
    case IMAGE_EXR: return lc_image_read_exr(path, out, diag);
    case IMAGE_PFM: return lc_image_read_pfm(path, out, diag);
    case IMAGE_UNKNOWN: break;
    }
    return lc_diag_set(diag, LC_ERROR_INVALID, path, 0, 0, NULL,
                       "cannot read '%s': unknown image format; expected .png, .exr or .pfm",
                       path);
}

lc_status lc_image_tmp_begin(lc_image_tmpfile *tmp, const char *path, size_t row_bytes,
                             unsigned char **row, lc_diag *diag)
{
    *row = malloc(row_bytes);
    if (!*row)
        return lc_diag_set(diag, LC_ERROR_NOMEM, path, 0, 0, NULL,
                           "cannot write '%s': out of memory", path);
    lc_status st = lc_image_tmp_open(tmp, path, diag);
    if (st == LC_OK)
        st = lc_image_tmp_stream(tmp, diag);
    if (st != LC_OK) {
        free(*row);
        *row = NULL;
    }
    return st;
}
