/* SPDX-License-Identifier: MIT */
/* Float RGBA images and their files: PNG (8/16-bit), OpenEXR (32-bit float), PFM.
 *
 * Writers write to a temporary file ".<name>.XXXXXX" in the target's folder and rename it over
 * the target only when it is complete, so a failed write leaves no temporary file and leaves
 * an existing target untouched. The new file gets the mode of the target it replaces, else
 * 0644. Every call that can fail returns an lc_status and fills a caller-owned lc_diag (which
 * may be NULL): LC_ERROR_IO for a file that cannot be read or written (the message names the
 * file and gives strerror or the library's reason), LC_ERROR_INVALID for bad arguments or a
 * malformed file, LC_ERROR_NOMEM for out of memory. Nothing here prints.
 *
 * Thread safety: functions on different images and different paths may run concurrently; an
 * image is not locked. */
#ifndef LC_IO_IMAGE_H
#define LC_IO_IMAGE_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "lucerna/status.h"

/* Largest width or height, and largest pixel count, an image may have (scene-format §3). */
enum { LC_IMAGE_SIZE_MAX = 65536 };
#define LC_IMAGE_PIXELS_MAX ((size_t)1 << 28)

/* width × height pixels of 4 floats (R, G, B, A), row-major, row 0 at the TOP.
 * Pixel (x, y) is rgba[4 * (y * width + x) + channel]. Owned by whoever created it. */
typedef struct lc_image {
    int width;
    int height;
    float *rgba;
} lc_image;

/* Creates a zero-filled image (all channels 0) of 1..LC_IMAGE_SIZE_MAX × 1..LC_IMAGE_SIZE_MAX
 * pixels, at most LC_IMAGE_PIXELS_MAX. *out is NULL on failure. */
lc_status lc_image_create(int width, int height, lc_image **out, lc_diag *diag);

/* Frees an image; NULL is allowed. */
void lc_image_destroy(lc_image *image);

static inline float *lc_image_pixel(lc_image *image, int x, int y)
{
    return image->rgba + 4 * ((size_t)y * (size_t)image->width + (size_t)x);
}

typedef enum lc_image_color_management {
    LC_IMAGE_CM_NONE = 0, /* linear values straight to the quantiser (BI 2.49) */
    LC_IMAGE_CM_SRGB = 1  /* the sRGB OETF first (BI 2.79 "Default" view, sRGB display) */
} lc_image_color_management;

typedef enum lc_image_exr_compression {
    LC_IMAGE_EXR_ZIP = 0, /* lossless, 16 scanlines a chunk */
    LC_IMAGE_EXR_NONE = 1
} lc_image_exr_compression;

/* How an image is written. All-zero is valid and means: 8-bit, no colour management, no
 * dither, ZIP-compressed EXR. Colour management and dither apply to PNG only; EXR and PFM
 * get the linear values, not clamped. */
typedef struct lc_image_output_options {
    int depth;                                  /* PNG bits per channel: 8 or 16 (0 = 8) */
    lc_image_color_management color_management;
    float dither_intensity;                     /* 0..2; BI r.dither_intensity */
    uint32_t seed;                              /* render.seed */
    /* Where pixel (0, 0) of this image sits in the full frame, and the full frame's width
     * (0 = this image's width), so that a --region gets the same dither as the same pixels
     * of a full render. */
    int origin_x, origin_y;
    int frame_width;
    lc_image_exr_compression exr_compression;
} lc_image_output_options;

/* The defaults above, spelled out. */
void lc_image_output_options_init(lc_image_output_options *options);

/* Writes by the extension of `path`, case-insensitive: .png, .exr or .pfm; any other is
 * LC_ERROR_INVALID. options may be NULL (the defaults). */
lc_status lc_image_write(const char *path, const lc_image *image,
                         const lc_image_output_options *options, lc_diag *diag);

/* PNG, RGB without alpha, options->depth bits, after lc_image_encode_value. */
lc_status lc_image_write_png(const char *path, const lc_image *image,
                             const lc_image_output_options *options, lc_diag *diag);

/* OpenEXR, one scanline part, 32-bit float channels A, B, G, R, the values as they are. */
lc_status lc_image_write_exr(const char *path, const lc_image *image,
                             const lc_image_output_options *options, lc_diag *diag);

/* PFM: "PF\n<width> <height>\n-1.0\n", then little-endian float R, G, B per pixel, the image's
 * bottom row first (the top row is the file's last), the values as they are. */
lc_status lc_image_write_pfm(const char *path, const lc_image *image, lc_diag *diag);

/* Readers, for tests and tools. *out is a new image (NULL on failure). Values are stored as
 * found, without an inverse transform: PNG samples become v / 255 or v / 65535 (grey expands
 * to RGB, a missing alpha is 1); EXR channels R, G, B, A convert to float (a missing channel
 * is 0, a missing A is 1); PFM ("PF" colour or "Pf" grey, either byte order) has A = 1. */
lc_status lc_image_read(const char *path, lc_image **out, lc_diag *diag);
lc_status lc_image_read_png(const char *path, lc_image **out, lc_diag *diag);
lc_status lc_image_read_exr(const char *path, lc_image **out, lc_diag *diag);
lc_status lc_image_read_pfm(const char *path, lc_image **out, lc_diag *diag);

/* The output transform's pieces, exposed for tests. */

/* BI's FTOCHAR (BKE_utildefines.h): v ≤ 0 → 0; v > 1 − 0.5/255 → 255; else
 * (unsigned char)(255·v + 0.5), in float. NaN → 0. */
unsigned char lc_image_ftochar(float v);

/* The same rule for 16 bits: v ≤ 0 → 0; v > 1 − 0.5/65535 → 65535; else
 * (unsigned short)(65535·v + 0.5). NaN → 0. */
unsigned short lc_image_ftoushort(float v);

/* The sRGB OETF: 12.92·v for v ≤ 0.0031308, else 1.055·v^(1/2.4) − 0.055. Negative values
 * and NaN pass through the linear branch. */
float lc_image_srgb_oetf(float v);

/* The dither offset BI adds to all channels of one pixel (IMB_rect_from_float):
 * (r − 0.5)·intensity/255, r in [0, 1) = lc_rng_float of (seed, pixel, LC_RNG_DIM_DITHER),
 * pixel = y·frame width + x in full-frame coordinates. 0 when intensity is 0. */
float lc_image_dither_offset(uint32_t seed, uint64_t pixel, float intensity);

/* One channel value as PNG stores it: colour management, plus `offset` (the pixel's dither
 * offset), then quantisation to `depth` bits (8 or 16). */
unsigned lc_image_encode_value(float v, lc_image_color_management cm, float offset, int depth);

/* For the writers in this module: LC_ERROR_INVALID unless image is non-NULL with a size
 * lc_image_create accepts and pixels. */
lc_status lc_image_check(const lc_image *image, const char *path, lc_diag *diag);

/* For the writers in this module: a temporary file beside the target. */
typedef struct lc_image_tmpfile {
    const char *target;
    char path[4096];
    int fd;
    FILE *fp; /* set by lc_image_tmp_stream; then owns fd */
    char *buffer; /* fp's buffer, freed after fclose */
} lc_image_tmpfile;

/* Creates ".<name>.XXXXXX" in the folder of `target` (mkstemp). */
lc_status lc_image_tmp_open(lc_image_tmpfile *tmp, const char *target, lc_diag *diag);

/* Wraps tmp->fd in a buffered stream, tmp->fp. */
lc_status lc_image_tmp_stream(lc_image_tmpfile *tmp, lc_diag *diag);

/* Flushes and closes the file (no fsync) and renames it over the target; on failure removes it.
 * Either way tmp is finished. */
lc_status lc_image_tmp_commit(lc_image_tmpfile *tmp, lc_diag *diag);

/* Closes and removes the temporary file. */
void lc_image_tmp_abort(lc_image_tmpfile *tmp);

/* The start of a row-by-row writer: a row buffer of `row_bytes` (*row, free it) and the
 * temporary file beside `path` opened as a stream. On failure nothing is left to free. */
lc_status lc_image_tmp_begin(lc_image_tmpfile *tmp, const char *path, size_t row_bytes,
                             unsigned char **row, lc_diag *diag);

/* Fills diag with LC_ERROR_IO, file = `file`, message "cannot <verb> '<file>': <what>" plus
 * ": <strerror(err)>" when err ≠ 0 (what may be NULL), and returns LC_ERROR_IO. */
lc_status lc_image_io_error(lc_diag *diag, const char *file, const char *verb, const char *what,
                            int err);

#endif
