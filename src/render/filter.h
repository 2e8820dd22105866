/* SPDX-License-Identifier: MIT */
/* BI's OSA sub-sample pattern and pixel reconstruction filters (bi-lamp-model.md §8).
 *
 * Reproduces `init_render_jit` (the jitter table as constants), `make_sample_tables` and
 * `calc_weight` of 2.49/2.79 `initrender.c`, and the shadow-origin visit order of
 * `ray_shadow_jittered_coords` (rayshade.c). Pure functions over plain structs.
 *
 * Conventions: jitter offsets are BI's, relative to the pixel centre, x right and y UP the
 * image (BI's rows run bottom to top); see render/camera.h for turning them into sample
 * positions. Filter weights are given in OUTPUT orientation (y down) for splatting. */
#ifndef LC_RENDER_FILTER_H
#define LC_RENDER_FILTER_H

#include <stdbool.h>
#include <stdint.h>

#include "lucerna/status.h"
#include "scene/scene.h"

enum { LC_OSA_MAX = 16 };

/* Filter types are the scene's lc_pixel_filter (values are Blender's `r.filtertype`). */

typedef struct lc_osa_pattern {
    int count;                    /* 5, 8, 11 or 16 */
    float jit[LC_OSA_MAX][2];     /* sample s at pixel centre + (jit[s][0], jit[s][1]), y up;
                                     every value in [−0.5, 0.5) */
    int shadow_order[LC_OSA_MAX]; /* the order in which covered samples become shadow-ray
                                     origins (identity for 5) */
} lc_osa_pattern;

/* Fills `pattern` for `count` samples from BI's `BLI_initjit` table (values of a float32 port
 * of the generator, bi-lamp-model.md §8). Returns false, leaving it untouched, unless count is
 * 5, 8, 11 or 16. */
bool lc_osa_pattern_init(lc_osa_pattern *pattern, int count);

/* BI's centLut: −0.45 + j/16 for j in 0…15 (clamped). */
float lc_osa_cent_lut(int j);

/* The centLut index of a covered-sample centroid, as `make_sample_tables` builds `centmask`:
 * j = (int)(8 + 15.9·sum/covered), clamped to 0…15, where `sum` is the sum of the covered
 * samples' jitter along one axis and `covered` ≥ 1 their number. Note the truncation is of
 * the whole 8 + 15.9·mean (always ≥ 0.05), i.e. a floor, not 8 + trunc(15.9·mean). */
int lc_osa_cent_index(float sum, int covered);

/* The offset (BI convention, y up) at which a face covering the samples in `mask` (bit s =
 * sample s) is shaded when it is not Full-OSA: (centLut[jx], centLut[jy]) of the centroid.
 * The sums are formed as BI does (samples 0–7, then 8–15, in float). mask 0 gives (0, 0). */
void lc_osa_centroid(const lc_osa_pattern *pattern, uint32_t mask, float *dx, float *dy);

/* One `calc_weight` value for a sample at distance `dist` (pixels) from a neighbour pixel
 * centre, filter size `size` (BI's r.gauss):
 *   BOX: 1 for the centre pixel, 0 for the others (`centre` says which);
 *   TENT: size − dist if dist < size, else 0;
 *   GAUSSIAN: exp(−(dist·size)²) − exp(−size²·2.25);
 *   QUADRATIC, CUBIC, CATMULLROM, MITCHELL (B = C = 1/3): kernel(dist·size).
 * The result may be negative (Mitchell, Catmull-Rom lobes, Gaussian tails). */
float lc_filter_weight(lc_pixel_filter type, float size, float dist, bool centre);

/* Per-sample splat weights: weight[s][1 + dy][1 + dx] is the share of sample s's value that
 * goes to output pixel (x + dx, y + dy), dx, dy in −1…1, y DOWN, normalised by the total over
 * all 9 neighbours and all samples (so a pixel whose every sample is covered by one constant
 * colour splats total weight 1, and a uniform image stays uniform). */
typedef struct lc_filter_table {
    int count;
    float weight[LC_OSA_MAX][3][3];
} lc_filter_table;

/* Builds the table for `pattern` and filter (type, size), as `make_sample_tables`. Returns
 * LC_ERROR_INVALID (diag path "render.pixel_filter_type" or "render.filter_size") for an
 * unknown type, a non-finite or non-positive size, or weights whose total is not positive. */
lc_status lc_filter_table_init(lc_filter_table *table, const lc_osa_pattern *pattern,
                               lc_pixel_filter type, float size, lc_diag *diag);

/* The 3 × 3 weights (y down, as above) of a face covering the samples in `mask`: the sum of
 * their per-sample weights, added in BI's order (`fmask1[mask & 255] + fmask2[mask >> 8]`). */
void lc_filter_mask_weights(const lc_filter_table *table, uint32_t mask, float out[3][3]);

/* Adds weights[1+dy][1+dx]·value to pixel (x+dx, y+dy) of a row-major buffer of `width` ×
 * `height` pixels with `channels` floats each (row 0 on top); neighbours outside the buffer
 * are skipped. BI renders a 2-pixel apron around every tile (`initparts`, crop = 2), the
 * image border included, so render the samples of a 1-pixel ring outside the image too if
 * border pixels should receive their full weight. */
void lc_filter_splat(const float weights[3][3], const float *value, int channels, float *buf,
                     int width, int height, int x, int y);

#endif
