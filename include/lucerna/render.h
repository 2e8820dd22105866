/* SPDX-License-Identifier: MIT */
/* Lucerna — rendering a loaded scene to a float image, and writing it.
 *
 * lc_render traces the scene with all cores through a tile queue. The image is a pure
 * function of the scene: any thread count, any --region gives the same bits for the same
 * pixels. The library never prints; progress comes through a callback. */
#ifndef LUCERNA_RENDER_H
#define LUCERNA_RENDER_H

#include <signal.h>
#include <stdbool.h>
#include <stdint.h>

#include "lucerna/scene.h"
#include "lucerna/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Everything this header declares is the library's exported API (-fvisibility=hidden
 * hides the rest; tests/abi/lucerna.symbols lists what is exported). */
#if defined(__GNUC__)
#pragma GCC visibility push(default)
#endif

/* A float RGBA image, row 0 at the top (the same struct as the writers use). */
typedef struct lc_image lc_image;

/* Called after each finished tile with the count of finished and total tiles. Calls are
 * serialised (never two at once) but may come from any render thread. */
typedef void (*lc_render_progress_fn)(void *ctx, int tiles_done, int tiles_total);

/* Exact shadow-shaft culling (docs/performance.md § Shadow culling): soft-shadow calls whose
 * rays provably all reach the lamp are answered without rays, and shadows that cannot change
 * the pixel are not computed; the image is the same bit for bit. */
typedef enum lc_shadow_culling {
    LC_SHADOW_CULLING_SCENE = 0,     /* the scene's render.shadow_culling (default ON) */
    LC_SHADOW_CULLING_ON = 1,
    LC_SHADOW_CULLING_OFF = 2,       /* trace every shadow ray, as without culling */
    LC_SHADOW_CULLING_VERIFY = 3     /* prove, trace anyway, and fail the render
                                        (LC_ERROR_INTERNAL) where a proof disagrees */
} lc_shadow_culling;

typedef struct lc_render_options {
    int threads;                     /* > 0: that many; 0: render.threads, or all cores */
    bool use_region;                 /* render only region = [x0, x1) × [y0, y1) */
    int region[4];                   /* x0, y0, x1, y1 in output pixels, (0, 0) top-left */
    lc_render_progress_fn progress;  /* may be NULL */
    void *progress_ctx;
    const volatile sig_atomic_t *cancel; /* may be NULL; nonzero stops the render within a
                                            pixel per thread */
    bool keep_partial;               /* when cancelled: still return the image, its finished
                                        tiles rendered and the others transparent black */
    lc_shadow_culling shadow_culling; /* LC_SHADOW_CULLING_SCENE by default */
} lc_render_options;

/* Work counts (scene-format.md §8 --stats). Rays of the one-pixel apron that tiles share
 * are traced more than once but counted once. */
typedef struct lc_render_stats {
    uint64_t camera_rays;            /* primary rays */
    uint64_t shading_points;         /* shaded samples */
    uint64_t shadow_rays;            /* occlusion queries that entered a shadow estimate */
    uint64_t adaptive_early_exits;   /* estimator calls stopped by the adaptive rule */
    int lamp_count;                  /* lamps on visible layers, in scene order */
    const char **lamp_names;         /* owned by the stats; names point into the scene */
    uint64_t *lamp_shadow_rays;
    int threads;                     /* threads used */
    double seconds_build;            /* meshes, import and the ray accelerator */
    double seconds_render;
    uint64_t triangles;              /* BI triangles (a quad counts 2) */
    /* Shadow estimator calls (one lamp at one shading sample): traced, answered lit or
     * occluded by a shaft proof without rays (with VERIFY: proved, and traced as well),
     * and not computed because the shadow could not change the pixel. */
    uint64_t shadow_calls;
    uint64_t shadow_calls_culled_lit, shadow_calls_culled_occluded;
    uint64_t shadow_calls_unused;
    int shadow_culling;              /* the mode used: LC_SHADOW_CULLING_ON, _OFF or _VERIFY */
    uint64_t shadow_cull_bytes;      /* memory of the culling structure (0 when not built) */
} lc_render_stats;

/* Zeroes stats. */
void lc_render_stats_init(lc_render_stats *stats);
/* Frees what lc_render put in stats (NULL-safe), leaving it zeroed. */
void lc_render_stats_free(lc_render_stats *stats);

/* Sets options to the defaults: all cores, the whole frame, no progress, no cancel. */
void lc_render_options_init(lc_render_options *options);

/* Renders `scene` into a new image (the frame, or the region) in *out. stats may be NULL.
 * Errors: LC_ERROR_INVALID for a bad region or mesh data (diag names the scene file, line and
 * column of the object's mesh), LC_ERROR_IO for a mesh file that cannot be imported,
 * LC_ERROR_NOMEM, LC_ERROR_INTERNAL (the ray library failed), LC_ERROR_INTERRUPTED when
 * *options->cancel became nonzero. *out is NULL on any error, except LC_ERROR_INTERRUPTED
 * with options->keep_partial, where it holds the partial image (stats are not filled).
 * Mesh files are imported in a forked child process (so that a crash of the importer on a
 * damaged file is an error, not a crash of the caller).
 * Thread safety: concurrent renders of the same scene are safe. */
lc_status lc_render(const lc_scene *scene, const lc_render_options *options, lc_image **out,
                    lc_render_stats *stats, lc_diag *diag);

/* Writes an image rendered from `scene` to `path`; the extension picks the format (.png with
 * depth 8 or 16, .exr, .pfm), the scene's colour management and dither apply to PNG. (origin_x,
 * origin_y) is the image's top-left pixel in the full frame (the region's x0, y0), so a
 * region is dithered like the same pixels of a full frame. Written to a temporary file and
 * renamed: a failed write leaves no file and an existing one untouched. */
lc_status lc_render_write(const lc_scene *scene, const lc_image *image, const char *path,
                          int depth, int origin_x, int origin_y, lc_diag *diag);

/* The BI triangles (a quad counts 2) of every object in scene order (0 for lamps), built as
 * the renderer builds them (mesh files imported); counts has lc_scene_object_count entries.
 * Errors as lc_render's for mesh data. */
lc_status lc_render_triangle_counts(const lc_scene *scene, uint64_t *counts, lc_diag *diag);

/* Image access. */
int lc_render_image_width(const lc_image *image);
int lc_render_image_height(const lc_image *image);
const float *lc_render_image_pixels(const lc_image *image); /* 4 floats a pixel, RGBA */
void lc_render_image_destroy(lc_image *image);

#if defined(__GNUC__)
#pragma GCC visibility pop
#endif

#ifdef __cplusplus
}
#endif
#endif
