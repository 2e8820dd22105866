/* SPDX-License-Identifier: MIT */
/* The tile renderer: camera rays, BI's once-per-face-per-pixel OSA shading, the pixel filter
 * splat and the sky, over a tile queue shared by all threads.
 *
 * Determinism: every output pixel is the sum of the splats of its 3 × 3 source pixels, added
 * in row-major source order, then the sky. A tile recomputes the one-pixel ring of source
 * pixels around it rather than sharing partial sums, so the bits of a pixel depend on
 * neither the tile layout nor the thread count nor the region. */
#include "lucerna/render.h"

#include <pthread.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "core/diag.h"
#include "io/image.h"
#include "render/prepare.h"
#include "render/shadow_cull.h"
#include "render/tile.h"

enum { TILE_SIZE = 64 };

void lc_render_stats_init(lc_render_stats *stats)
{
    memset(stats, 0, sizeof *stats);
}

void lc_render_stats_free(lc_render_stats *stats)
{
    if (!stats)
        return;
    free(stats->lamp_names);
    free(stats->lamp_shadow_rays);
    memset(stats, 0, sizeof *stats);
}

void lc_render_options_init(lc_render_options *options)
{
    memset(options, 0, sizeof *options);
}

int lc_render_image_width(const lc_image *image) { return image->width; }
int lc_render_image_height(const lc_image *image) { return image->height; }
const float *lc_render_image_pixels(const lc_image *image) { return image->rgba; }
void lc_render_image_destroy(lc_image *image) { lc_image_destroy(image); }

static double now_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

typedef struct render_job {
    const lc_render_state *state;
    const lc_render_options *options;
    int x0, y0, x1, y1;          /* the rendered rectangle of the full frame */
    int tiles_x, tiles_total;
    atomic_int next_tile;
    atomic_int cancelled;
    lc_image *image;             /* (x1 − x0) × (y1 − y0) */
    unsigned char *tile_done;    /* per tile: finished (for a partial image) */
    pthread_mutex_t lock;        /* progress calls and the stats merge */
    int tiles_done;
    lc_tile_counts counts;
    lc_status status;            /* first failure of a worker */
} render_job;

static void *render_worker(void *arg)
{
    render_job *job = arg;
    lc_tile_worker worker;
    lc_tile_counts counts;
    lc_status st = lc_tile_counts_init(&counts, job->state->lamp_count);
    if (st == LC_OK)
        st = lc_tile_worker_init(&worker, job->state, TILE_SIZE);
    else
        memset(&worker, 0, sizeof worker);
    for (;;) {
        if (st != LC_OK || atomic_load(&job->cancelled))
            break;
        if (job->options->cancel && *job->options->cancel) {
            atomic_store(&job->cancelled, 1);
            break;
        }
        int t = atomic_fetch_add(&job->next_tile, 1);
        if (t >= job->tiles_total)
            break;
        int tx0 = job->x0 + (t % job->tiles_x) * TILE_SIZE;
        int ty0 = job->y0 + (t / job->tiles_x) * TILE_SIZE;
        int tx1 = tx0 + TILE_SIZE < job->x1 ? tx0 + TILE_SIZE : job->x1;
        int ty1 = ty0 + TILE_SIZE < job->y1 ? ty0 + TILE_SIZE : job->y1;
        if (!lc_tile_render(&worker, tx0, ty0, tx1, ty1, job->image, job->x0, job->y0,
                            job->options->cancel, &counts)) {
            atomic_store(&job->cancelled, 1);
            break;
        }
        pthread_mutex_lock(&job->lock);
        job->tile_done[t] = 1;
        job->tiles_done++;
        if (job->options->progress)
            job->options->progress(job->options->progress_ctx, job->tiles_done, job->tiles_total);
        pthread_mutex_unlock(&job->lock);
    }
    lc_tile_worker_free(&worker);
    pthread_mutex_lock(&job->lock);
    lc_tile_counts_add(&job->counts, &counts, job->state->lamp_count);
    if (st != LC_OK && job->status == LC_OK)
        job->status = st;
    pthread_mutex_unlock(&job->lock);
    lc_tile_counts_free(&counts);
    return NULL;
}

/* Copies the job's counts into the caller's stats (which own their arrays afterwards). */
static lc_status fill_stats(lc_render_stats *stats, const render_job *job,
                            const lc_render_state *state, int threads, lc_diag *diag)
{
    lc_render_stats_init(stats);
    size_t n = (size_t)(state->lamp_count ? state->lamp_count : 1);
    stats->lamp_names = calloc(n, sizeof *stats->lamp_names);
    stats->lamp_shadow_rays = calloc(n, sizeof *stats->lamp_shadow_rays);
    if (!stats->lamp_names || !stats->lamp_shadow_rays) {
        lc_render_stats_free(stats);
        return lc_diag_set(diag, LC_ERROR_NOMEM, NULL, 0, 0, NULL, "out of memory");
    }
    stats->camera_rays = job->counts.camera_rays;
    stats->shading_points = job->counts.shading_points;
    stats->shadow_rays = job->counts.shadow_rays;
    stats->adaptive_early_exits = job->counts.adaptive_early_exits;
    stats->shadow_calls = job->counts.shadow_calls;
    stats->shadow_calls_culled_lit = job->counts.culled_lit;
    stats->shadow_calls_culled_occluded = job->counts.culled_occluded;
    stats->shadow_calls_unused = job->counts.unused;
    stats->shadow_culling = state->shadow_culling;
    stats->shadow_cull_bytes = lc_shaft_memory_bytes(state->shaft);
    stats->lamp_count = state->lamp_count;
    for (int i = 0; i < state->lamp_count; i++) {
        stats->lamp_names[i] = state->lamp_names[i];
        stats->lamp_shadow_rays[i] = job->counts.lamp_shadow_rays[i];
    }
    stats->threads = threads;
    stats->triangles = state->triangles;
    return LC_OK;
}

/* A partial image keeps the finished tiles; the others become transparent black. */
static void clear_unfinished_tiles(render_job *job)
{
    for (int t = 0; t < job->tiles_total; t++) {
        if (job->tile_done[t])
            continue;
        int tx0 = (t % job->tiles_x) * TILE_SIZE, ty0 = (t / job->tiles_x) * TILE_SIZE;
        int tx1 = tx0 + TILE_SIZE < job->image->width ? tx0 + TILE_SIZE : job->image->width;
        int ty1 = ty0 + TILE_SIZE < job->image->height ? ty0 + TILE_SIZE : job->image->height;
        for (int y = ty0; y < ty1; y++)
            memset(lc_image_pixel(job->image, tx0, y), 0, (size_t)(tx1 - tx0) * 4 * sizeof(float));
    }
}

static int resolve_threads(const lc_scene *scene, const lc_render_options *options)
{
    int n = options->threads > 0 ? options->threads : lc_scene_threads(scene);
    if (n <= 0) {
        long cores = sysconf(_SC_NPROCESSORS_ONLN);
        n = cores > 0 ? (int)cores : 1;
    }
    return n > 1024 ? 1024 : n;
}

lc_status lc_render(const lc_scene *scene, const lc_render_options *options, lc_image **out,
                    lc_render_stats *stats, lc_diag *diag)
{
    return lc_render_internal(scene, options, NULL, NULL, out, stats, diag);
}

lc_status lc_render_internal(const lc_scene *scene, const lc_render_options *options_in,
                             lc_shadow_ray_hook hook,
                             void *hook_ctx, lc_image **out, lc_render_stats *stats,
                             lc_diag *diag)
{
    *out = NULL;
    lc_render_options defaults;
    lc_render_options_init(&defaults);
    const lc_render_options *options = options_in ? options_in : &defaults;
    int width, height;
    lc_scene_output_size(scene, &width, &height);
    int x0 = 0, y0 = 0, x1 = width, y1 = height;
    if (options->use_region) {
        x0 = options->region[0];
        y0 = options->region[1];
        x1 = options->region[2];
        y1 = options->region[3];
        if (!(0 <= x0 && x0 < x1 && x1 <= width && 0 <= y0 && y0 < y1 && y1 <= height))
            return lc_diag_set(diag, LC_ERROR_INVALID, NULL, 0, 0, "--region",
                               "expected 0 <= X0 < X1 <= %d and 0 <= Y0 < Y1 <= %d; got %d %d %d %d",
                               width, height, x0, y0, x1, y1);
    }

    if ((unsigned)options->shadow_culling > LC_SHADOW_CULLING_VERIFY)
        return lc_diag_set(diag, LC_ERROR_INVALID, NULL, 0, 0, "--shadow-culling",
                           "expected on, off or verify; got mode %d", (int)options->shadow_culling);
    double t_build = now_seconds();
    lc_render_state state;
    lc_status st = lc_render_state_build(&state, scene, diag);
    if (st != LC_OK)
        return st;
    state.shadow_ray_hook = hook;
    state.shadow_ray_hook_ctx = hook_ctx;
    lc_shadow_culling culling = options->shadow_culling != LC_SHADOW_CULLING_SCENE
                                    ? options->shadow_culling
                                    : (lc_shadow_culling)(scene->render.shadow_culling + 1);
    st = lc_shadow_cull_prepare(&state, culling, diag);
    if (st != LC_OK) {
        lc_render_state_free(&state);
        return st;
    }
    double t_render = now_seconds();

    render_job job;
    memset(&job, 0, sizeof job);
    job.state = &state;
    job.options = options;
    job.x0 = x0, job.y0 = y0, job.x1 = x1, job.y1 = y1;
    job.tiles_x = (x1 - x0 + TILE_SIZE - 1) / TILE_SIZE;
    job.tiles_total = job.tiles_x * ((y1 - y0 + TILE_SIZE - 1) / TILE_SIZE);
    atomic_init(&job.next_tile, 0);
    atomic_init(&job.cancelled, 0);
    st = lc_image_create(x1 - x0, y1 - y0, &job.image, diag);
    if (st == LC_OK)
        st = lc_tile_counts_init(&job.counts, state.lamp_count);
    if (st == LC_OK && !(job.tile_done = calloc((size_t)job.tiles_total, 1)))
        st = LC_ERROR_NOMEM;
    if (st != LC_OK) {
        free(job.tile_done);
        lc_tile_counts_free(&job.counts);
        lc_image_destroy(job.image);
        lc_render_state_free(&state);
        return st == LC_ERROR_NOMEM ? lc_diag_set(diag, st, NULL, 0, 0, NULL, "out of memory") : st;
    }
    pthread_mutex_init(&job.lock, NULL);

    int threads = resolve_threads(scene, options);
    if (threads > job.tiles_total)
        threads = job.tiles_total;
    pthread_t *tids = calloc((size_t)threads, sizeof *tids);
    int started = 0;
    if (tids)
        for (; started < threads - 1; started++)
            if (pthread_create(&tids[started], NULL, render_worker, &job) != 0)
                break;
    render_worker(&job); /* the calling thread works too */
    for (int i = 0; i < started; i++)
        pthread_join(tids[i], NULL);
    free(tids);
    pthread_mutex_destroy(&job.lock);

    if (job.status != LC_OK)
        st = lc_diag_set(diag, job.status, NULL, 0, 0, NULL, "%s while rendering",
                         lc_status_string(job.status));
    else if (atomic_load(&job.cancelled))
        st = lc_diag_set(diag, LC_ERROR_INTERRUPTED, NULL, 0, 0, NULL, "the render was interrupted");
    else if (job.counts.cull_mismatches > 0)
        st = lc_diag_set(diag, LC_ERROR_INTERNAL, NULL, 0, 0, NULL,
                         "shadow culling verify: %llu shadow calls were proved lit but the rays "
                         "gave less (first: pixel %d %d, lamp \"%s\", traced %.9g)",
                         (unsigned long long)job.counts.cull_mismatches, job.counts.mismatch_x,
                         job.counts.mismatch_y, state.lamp_names[job.counts.mismatch_lamp],
                         (double)job.counts.mismatch_value);

    if (st == LC_OK && stats) {
        st = fill_stats(stats, &job, &state, started + 1, diag);
        stats->seconds_build = t_render - t_build;
        stats->seconds_render = now_seconds() - t_render;
    }
    lc_tile_counts_free(&job.counts);
    lc_render_state_free(&state);
    if (st == LC_ERROR_INTERRUPTED && options->keep_partial) {
        clear_unfinished_tiles(&job);
        *out = job.image;
    } else if (st != LC_OK) {
        lc_image_destroy(job.image);
    } else {
        *out = job.image;
    }
    free(job.tile_done);
    return st;
}

lc_status lc_render_write(const lc_scene *scene, const lc_image *image, const char *path,
                          int depth, int origin_x, int origin_y, lc_diag *diag)
{
    lc_image_output_options o;
    lc_image_output_options_init(&o);
    o.depth = depth;
    o.color_management = scene->render.color_management == LC_COLOR_MANAGEMENT_SRGB
                             ? LC_IMAGE_CM_SRGB : LC_IMAGE_CM_NONE;
    o.dither_intensity = scene->render.dither_intensity;
    o.seed = scene->render.seed;
    o.origin_x = origin_x;
    o.origin_y = origin_y;
    int frame_height;
    lc_scene_output_size(scene, &o.frame_width, &frame_height);
    return lc_image_write(path, image, &o, diag);
}
