/* SPDX-License-Identifier: MIT */
/* The render-ready form of a scene: world-space meshes in one ray accelerator, the BI camera,
 * the lamps prepared for shading, the OSA pattern and filter table. Built once per render,
 * then read-only (shared by all render threads). */
#ifndef LC_RENDER_PREPARE_H
#define LC_RENDER_PREPARE_H

#include <stdbool.h>
#include <stdint.h>

#include "accel/accel.h"
#include "accel/shaft.h"
#include "geom/mesh.h"
#include "lucerna/render.h"
#include "render/camera.h"
#include "render/filter.h"
#include "scene/scene.h"
#include "shade/shade.h"

typedef struct lc_render_mesh {
    const lc_object *object;
    const lc_material *material;
    lc_mesh mesh;                   /* world space, finalized */
} lc_render_mesh;

/* Benchmark only (bench/embree_limit.c): receives every shadow-ray batch after it was traced,
 * with its skip face, layer mask and result bits. May be called from several render threads
 * at once. */
typedef void (*lc_shadow_ray_hook)(void *ctx, uint32_t count, const lc_ray_batch *rays,
                                   const lc_accel_skip *skip, uint32_t layer_mask,
                                   uint32_t occluded);

typedef struct lc_render_state {
    const lc_scene *scene;
    int width, height;              /* the full frame */
    lc_camera camera;
    bool use_osa;
    lc_osa_pattern osa;
    lc_filter_table filter;
    int mesh_count;                 /* index = accel mesh index */
    lc_render_mesh *meshes;
    lc_accel *accel;
    int lamp_count;
    lc_shade_lamp *lamps;
    const char **lamp_names;
    uint64_t triangles;
    lc_shadow_culling shadow_culling; /* ON, OFF or VERIFY (render/shadow_cull.h) */
    lc_shaft *shaft;                /* the culling structure; NULL when not culling */
    lc_shadow_ray_hook shadow_ray_hook; /* NULL in lc_render */
    void *shadow_ray_hook_ctx;
} lc_render_state;

/* Builds the state for `scene`. On error everything built so far is freed. */
lc_status lc_render_state_build(lc_render_state *state, const lc_scene *scene, lc_diag *diag);
void lc_render_state_free(lc_render_state *state);

/* The state's meshes as the accelerators take them (mesh index = accel index): layers and
 * the cast-shadow flag of each. A new array (free it), or NULL when out of memory. */
lc_accel_mesh *lc_render_accel_meshes(const lc_render_state *state);

/* lc_render with the state's shadow_ray_hook set to (hook, hook_ctx); lc_render passes NULL. */
lc_status lc_render_internal(const lc_scene *scene, const lc_render_options *options,
                             lc_shadow_ray_hook hook,
                             void *hook_ctx, lc_image **out, lc_render_stats *stats,
                             lc_diag *diag);

/* world_from_object of an object or the camera: T·R·S, R from rotation_euler or look_at. */
lc_status lc_render_object_matrix(const float location[3], const float rotation_euler[3],
                                  const float scale[3], bool has_look_at,
                                  const float look_at[3], lc_mat4 *out, lc_diag *diag);

#endif
