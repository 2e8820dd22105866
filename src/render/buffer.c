/* SPDX-License-Identifier: MIT */
/* lc_render_into (lucerna/api.h): lc_render, then the pixels copied into the caller's
 * buffer. */
#include <string.h>

#include "core/diag.h"
#include "io/image.h"
#include "lucerna/api.h"
#include "scene/scene.h"

lc_status lc_render_into(const lc_scene *scene, const lc_render_options *options, float *rgba,
                         size_t capacity, size_t row_stride, int *out_width, int *out_height,
                         lc_render_stats *stats, lc_diag *diag)
{
    int w = 0, h = 0;
    lc_scene_output_size(scene, &w, &h);
    if (options && options->use_region) {
        w = options->region[2] - options->region[0];
        h = options->region[3] - options->region[1];
    }
    if (w > 0 && h > 0) { /* a bad region is lc_render's error */
        size_t stride = row_stride ? row_stride : (size_t)w * 4;
        if (stride < (size_t)w * 4)
            return lc_diag_set(diag, LC_ERROR_INVALID, scene->file, 0, 0, "",
                               "expected a row stride of at least %d floats; got %zu", w * 4,
                               row_stride);
        size_t need = stride * (size_t)(h - 1) + (size_t)w * 4;
        if (!rgba || capacity < need)
            return lc_diag_set(diag, LC_ERROR_INVALID, scene->file, 0, 0, "",
                               "expected a buffer of at least %zu floats for %d x %d pixels; got %zu",
                               need, w, h, rgba ? capacity : 0);
    }
    lc_image *image = NULL;
    lc_status st = lc_render(scene, options, &image, stats, diag);
    if (image) {
        int iw = lc_render_image_width(image), ih = lc_render_image_height(image);
        size_t stride = row_stride ? row_stride : (size_t)iw * 4;
        const float *px = lc_render_image_pixels(image);
        for (int y = 0; y < ih; y++)
            memcpy(rgba + stride * (size_t)y, px + (size_t)iw * 4 * (size_t)y,
                   (size_t)iw * 4 * sizeof *rgba);
        if (out_width)
            *out_width = iw;
        if (out_height)
            *out_height = ih;
        lc_render_image_destroy(image);
    }
    return st;
}
