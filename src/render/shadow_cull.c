/* SPDX-License-Identifier: MIT */
#include "render/shadow_cull.h"

#include <stdlib.h>

#include "core/diag.h"

_Static_assert((int)LC_SHADOW_REGION_SIDES <= (int)LC_SHAFT_REGION_MAX, "a lamp region fits a shaft");

/* A lamp whose ray shadow samples an area (BI's do_soft with a soft size). */
static bool soft_ray_shadow(const lc_scene *scene, const lc_lamp *lamp)
{
    return scene->render.use_shadows && scene->render.use_raytrace &&
           lamp->shadow_method == LC_SHADOW_RAY && lamp->shadow_ray_samples >= 2 &&
           lamp->shadow_soft_size != 0.0f;
}

lc_status lc_shadow_cull_prepare(lc_render_state *state, lc_shadow_culling mode, lc_diag *diag)
{
    state->shadow_culling = mode;
    if (mode == LC_SHADOW_CULLING_OFF)
        return LC_OK;
    bool any = false;
    for (int i = 0; i < state->lamp_count; i++)
        any |= soft_ray_shadow(state->scene, state->lamps[i].lamp);
    if (!any)
        return LC_OK;
    lc_accel_mesh *am = lc_render_accel_meshes(state);
    if (!am)
        return lc_diag_set(diag, LC_ERROR_NOMEM, NULL, 0, 0, NULL, "out of memory");
    lc_status st = lc_shaft_create(am, (uint32_t)state->mesh_count, &state->shaft, diag);
    free(am);
    return st;
}

bool lc_shadow_cull_lit(const lc_render_state *state, const lc_shadow_query *query,
                        const lc_accel_skip *skip, uint32_t layer_mask)
{
    if (!state->shaft)
        return false;
    lc_vec3 regions[LC_SHADOW_MAX_ORIGINS * LC_SHADOW_REGION_SIDES];
    uint32_t n = 0, count = query->origin_count;
    if (count == 0 || count > LC_SHADOW_MAX_ORIGINS)
        return false;
    /* Ray j starts at origin j mod origin_count and ends in that origin's region; every
     * origin's region has the same count (8 for the disc, 4 for the rectangle), packed. */
    for (uint32_t o = 0; o < count; o++) {
        uint32_t k = lc_shadow_region(query, o, regions + o * n);
        if (k < 3 || (o > 0 && k != n))
            return false;
        n = k;
    }
    return lc_shaft_clear(state->shaft, query->origins, count, regions, n, skip, layer_mask);
}

bool lc_shadow_cull_jitter_lit(const lc_render_state *state, const lc_jitter_query *query,
                               const lc_accel_skip *skip, uint32_t layer_mask)
{
    if (!state->shaft)
        return false;
    lc_vec3 region[LC_SHADOW_REGION_SIDES];
    uint32_t n = lc_shadow_jitter_region(query, region);
    if (n < 3)
        return false;
    return lc_shaft_clear(state->shaft, &query->origin, 1, region, n, skip, layer_mask);
}
