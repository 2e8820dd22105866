/* SPDX-License-Identifier: MIT */
#define _POSIX_C_SOURCE 200809L

#include "io/image.h"

#include "core/diag.h"

#include <errno.h>
#include <png.h>
#include <setjmp.h>
#include <stdlib.h>
#include <string.h>

/* What libpng's callbacks report back: libpng errors longjmp to the caller's setjmp after
 * png_on_error has kept the message; our I/O callbacks keep errno first. */
typedef struct png_io {
    FILE *fp;
    int err;       /* errno of a failed read or write, else 0 */
    char msg[256]; /* libpng's message */
} png_io;

static void png_on_error(png_structp png, png_const_charp msg)
{
    png_io *io = png_get_error_ptr(png);
    snprintf(io->msg, sizeof io->msg, "%s", msg ? msg : "libpng error");
    png_longjmp(png, 1);
}

static void png_on_warning(png_structp png, png_const_charp msg)
{
    (void)png;
    (void)msg; /* the library never prints */
}

static void png_on_write(png_structp png, png_bytep data, size_t length)
{
    png_io *io = png_get_io_ptr(png);
    errno = 0;
    if (fwrite(data, 1, length, io->fp) != length) {
        io->err = errno ? errno : EIO;
        png_error(png, "write failed");
    }
}

static void png_on_flush(png_structp png)
{
    (void)png; /* lc_image_tmp_commit flushes */
}

static void png_on_read(png_structp png, png_bytep data, size_t length)
{
    png_io *io = png_get_io_ptr(png);
    errno = 0;
    if (fread(data, 1, length, io->fp) != length) {
        if (ferror(io->fp))
            io->err = errno ? errno : EIO;
        png_error(png, "the file is truncated");
    }
}

static void png_fill_row(unsigned char *row, const lc_image *image, int y,
                         const lc_image_output_options *o)
{
    const float *src = image->rgba + 4 * (size_t)y * (size_t)image->width;
    uint64_t frame_width = (uint64_t)(o->frame_width > 0 ? o->frame_width : image->width);
    uint64_t first = ((uint64_t)o->origin_y + (uint64_t)y) * frame_width + (uint64_t)o->origin_x;
    for (int x = 0; x < image->width; x++) {
        float offset = lc_image_dither_offset(o->seed, first + (uint64_t)x, o->dither_intensity);
        for (int c = 0; c < 3; c++) {
            unsigned q = lc_image_encode_value(src[4 * x + c], o->color_management, offset,
                                               o->depth);
            if (o->depth == 16) { /* PNG samples are big-endian */
                *row++ = (unsigned char)(q >> 8);
                *row++ = (unsigned char)q;
            } else {
                *row++ = (unsigned char)q;
            }
        }
    }
}

lc_status lc_image_write_png(const char *path, const lc_image *image,
                             const lc_image_output_options *options, lc_diag *diag)
{
    lc_status st = lc_image_check(image, path, diag);
    if (st != LC_OK)
        return st;
    lc_image_output_options o;
    if (options)
        o = *options;
    else
        lc_image_output_options_init(&o);
    if (o.depth == 0)
        o.depth = 8;
    if (o.origin_x < 0 || o.origin_y < 0 || o.frame_width < 0)
        return lc_diag_set(diag, LC_ERROR_INVALID, path, 0, 0, NULL,
                           "cannot write '%s': negative region origin or frame width", path);
    if (o.depth != 8 && o.depth != 16)
        return lc_diag_set(diag, LC_ERROR_INVALID, path, 0, 0, NULL,
                           "cannot write '%s': PNG depth must be 8 or 16; got %d", path, o.depth);

    unsigned char *row;
    lc_image_tmpfile tmp;
    st = lc_image_tmp_begin(&tmp, path, (size_t)image->width * 3 * (size_t)(o.depth / 8), &row, diag);
    if (st != LC_OK)
        return st;
    png_io io = {tmp.fp, 0, ""};
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &io, png_on_error,
                                              png_on_warning);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    if (!info) {
        png_destroy_write_struct(&png, NULL);
        free(row);
        lc_image_tmp_abort(&tmp);
        return lc_diag_set(diag, LC_ERROR_NOMEM, path, 0, 0, NULL,
                           "cannot write '%s': out of memory", path);
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        free(row);
        lc_image_tmp_abort(&tmp);
        if (io.err)
            return lc_image_io_error(diag, path, "write", NULL, io.err);
        return lc_image_io_error(diag, path, "write", io.msg, 0);
    }
    png_set_write_fn(png, &io, png_on_write, png_on_flush);
    png_set_IHDR(png, info, (png_uint_32)image->width, (png_uint_32)image->height, o.depth,
                 PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    /* An sRGB chunk only where the values are sRGB-encoded; BI writes no colour chunk, and a
     * linear image without one is shown as BI 2.49's was. */
    if (o.color_management == LC_IMAGE_CM_SRGB)
        png_set_sRGB(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
    png_write_info(png, info);
    for (int y = 0; y < image->height; y++) {
        png_fill_row(row, image, y, &o);
        png_write_row(png, row);
    }
    png_write_end(png, info);
    png_destroy_write_struct(&png, &info);
    free(row);
    return lc_image_tmp_commit(&tmp, diag);
}

lc_status lc_image_read_png(const char *path, lc_image **out, lc_diag *diag)
{
    *out = NULL;
    FILE *f = fopen(path, "rb");
    if (!f)
        return lc_image_io_error(diag, path, "read", NULL, errno);
    unsigned char sig[8];
    if (fread(sig, 1, sizeof sig, f) != sizeof sig || png_sig_cmp(sig, 0, sizeof sig) != 0) {
        fclose(f);
        return lc_diag_set(diag, LC_ERROR_INVALID, path, 0, 0, NULL,
                           "cannot read '%s': not a PNG file", path);
    }
    png_io io = {f, 0, ""};
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &io, png_on_error,
                                             png_on_warning);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    if (!info) {
        png_destroy_read_struct(&png, NULL, NULL);
        fclose(f);
        return lc_diag_set(diag, LC_ERROR_NOMEM, path, 0, 0, NULL,
                           "cannot read '%s': out of memory", path);
    }
    /* Assigned after setjmp and used after a longjmp, hence volatile. */
    lc_image *volatile image = NULL;
    unsigned char *volatile pixels = NULL;
    png_bytep *volatile rows = NULL;
    volatile lc_status fail = LC_ERROR_INVALID;
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, &info, NULL);
        free(rows);
        free(pixels);
        lc_image_destroy(image);
        fclose(f);
        if (fail == LC_ERROR_NOMEM)
            return lc_diag_set(diag, LC_ERROR_NOMEM, path, 0, 0, NULL,
                               "cannot read '%s': out of memory", path);
        if (io.err)
            return lc_image_io_error(diag, path, "read", NULL, io.err);
        return lc_diag_set(diag, LC_ERROR_INVALID, path, 0, 0, NULL, "cannot read '%s': %s",
                           path, io.msg);
    }
    png_set_read_fn(png, &io, png_on_read);
    png_set_sig_bytes(png, sizeof sig);
    png_set_user_limits(png, LC_IMAGE_SIZE_MAX, LC_IMAGE_SIZE_MAX);
    png_read_info(png, info);
    png_uint_32 width = png_get_image_width(png, info), height = png_get_image_height(png, info);
    int color = png_get_color_type(png, info);
    int depth = png_get_bit_depth(png, info);
    /* Whatever the file holds becomes 8- or 16-bit RGBA. */
    if (color == PNG_COLOR_TYPE_PALETTE)
        png_set_palette_to_rgb(png);
    if (color == PNG_COLOR_TYPE_GRAY && depth < 8)
        png_set_expand_gray_1_2_4_to_8(png);
    if (png_get_valid(png, info, PNG_INFO_tRNS))
        png_set_tRNS_to_alpha(png);
    if (color == PNG_COLOR_TYPE_GRAY || color == PNG_COLOR_TYPE_GRAY_ALPHA)
        png_set_gray_to_rgb(png);
    if (!(color & PNG_COLOR_MASK_ALPHA) && !png_get_valid(png, info, PNG_INFO_tRNS))
        png_set_add_alpha(png, depth == 16 ? 0xffff : 0xff, PNG_FILLER_AFTER);
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    int out_depth = png_get_bit_depth(png, info);
    size_t rowbytes = png_get_rowbytes(png, info);
    if (png_get_channels(png, info) != 4 || (out_depth != 8 && out_depth != 16) ||
        rowbytes != (size_t)width * 4 * (size_t)(out_depth / 8))
        png_error(png, "unsupported PNG layout");
    lc_image *img;
    fail = lc_image_create((int)width, (int)height, &img, NULL);
    if (fail != LC_OK)
        png_error(png, "image too large");
    image = img;
    fail = LC_ERROR_NOMEM;
    pixels = malloc(rowbytes * height);
    rows = malloc(sizeof *rows * height);
    if (!pixels || !rows)
        png_error(png, "out of memory");
    fail = LC_ERROR_INVALID;
    for (png_uint_32 y = 0; y < height; y++)
        rows[y] = pixels + rowbytes * y;
    png_read_image(png, rows);
    png_read_end(png, NULL);

    size_t n = (size_t)width * height * 4;
    if (out_depth == 16)
        for (size_t i = 0; i < n; i++)
            img->rgba[i] = (float)((unsigned)pixels[2 * i] << 8 | pixels[2 * i + 1]) / 65535.0f;
    else
        for (size_t i = 0; i < n; i++)
            img->rgba[i] = (float)pixels[i] / 255.0f;
    png_destroy_read_struct(&png, &info, NULL);
    free(rows);
    free(pixels);
    fclose(f);
    *out = img;
    return LC_OK;
}
