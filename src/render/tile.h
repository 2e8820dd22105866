/* SPDX-License-Identifier: MIT */
/* One tile: its source pixels (with a one-pixel ring when filtering), shaded and splatted
 * into a tile-local buffer, then the sky, then copied into the output image. */
#ifndef LC_RENDER_TILE_H
#define LC_RENDER_TILE_H

#include <signal.h>
#include <stdbool.h>
#include <stdint.h>

#include "io/image.h"
#include "render/prepare.h"

/* Work counted for the pixels a tile owns (its ring is counted by its neighbour). */
typedef struct lc_tile_counts {
    uint64_t camera_rays, shading_points, shadow_rays, adaptive_early_exits;
    uint64_t *lamp_shadow_rays;     /* one per lamp */
    /* Shadow estimator calls: traced, proved lit / occluded, skipped as unused. */
    uint64_t shadow_calls, culled_lit, culled_occluded, unused;
    /* VERIFY: calls (ring pixels too) whose proof the rays contradicted, and the first of
     * them by pixel id (UINT64_MAX when none): lamp and the traced value. */
    uint64_t cull_mismatches, mismatch_pixel;
    int mismatch_x, mismatch_y, mismatch_lamp;
    float mismatch_value;
} lc_tile_counts;

lc_status lc_tile_counts_init(lc_tile_counts *counts, int lamp_count);
void lc_tile_counts_add(lc_tile_counts *into, const lc_tile_counts *from, int lamp_count);
void lc_tile_counts_free(lc_tile_counts *counts);

/* Per-thread scratch memory. */
typedef struct lc_tile_worker {
    const lc_render_state *state;
    int tile_size;
    float *buffer;                  /* (tile_size + 2)² RGBA */
} lc_tile_worker;

lc_status lc_tile_worker_init(lc_tile_worker *worker, const lc_render_state *state, int tile_size);
void lc_tile_worker_free(lc_tile_worker *worker);

/* Renders the full-frame pixels [x0, x1) × [y0, y1) into `image`, whose pixel (0, 0) is
 * full-frame pixel (origin_x, origin_y), and adds the work to *counts. Checks *cancel (may be
 * NULL) before every pixel and returns false, the tile unfinished, once it is set. */
bool lc_tile_render(lc_tile_worker *worker, int x0, int y0, int x1, int y1, lc_image *image,
                    int origin_x, int origin_y, const volatile sig_atomic_t *cancel,
                    lc_tile_counts *counts);

#endif
