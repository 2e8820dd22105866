/* SPDX-License-Identifier: MIT */
/* Shadow culling in the renderer (docs/performance.md § Shadow culling): the mode of a
 * render, the shaft structure behind it, and the proof for one shadow estimator call. */
#ifndef LC_RENDER_SHADOW_CULL_H
#define LC_RENDER_SHADOW_CULL_H

#include <stdbool.h>
#include <stdint.h>

#include "accel/accel.h"
#include "lamp/shadow.h"
#include "render/prepare.h"

/* Sets state->shadow_culling to `mode` (ON, OFF or VERIFY) and, unless OFF or no lamp has
 * soft ray shadows, builds state->shaft over the state's meshes. LC_ERROR_NOMEM on failure. */
lc_status lc_shadow_cull_prepare(lc_render_state *state, lc_shadow_culling mode, lc_diag *diag);

/* True when every ray of `query` (traced with skip and layer_mask, as the renderer's
 * occlusion callback traces them) is provably unoccluded: then the estimate is exactly 1
 * (1 − 0/n for any n the adaptive rule stops at). False when not shown, or not culling. */
bool lc_shadow_cull_lit(const lc_render_state *state, const lc_shadow_query *query,
                        const lc_accel_skip *skip, uint32_t layer_mask);

/* The same for a Constant Jittered area call: its one origin and lc_shadow_jitter_region.
 * Then the estimate is 1 − 0/div (or its sqrt), exactly 1; when the mask lets no ray through
 * (div = 0) the estimator returns 1 as well. */
bool lc_shadow_cull_jitter_lit(const lc_render_state *state, const lc_jitter_query *query,
                               const lc_accel_skip *skip, uint32_t layer_mask);

#endif
