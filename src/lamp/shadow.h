/* SPDX-License-Identifier: MIT */
/* BI's ray-traced shadow estimator for a point lamp (rayshade.c ray_shadow_qmc, 2.79 at
 * depth 0; 2.49 differs only in the ortho basis), with occlusion delegated to a callback so
 * the estimator can run without a renderer: the renderer passes Embree, tests pass fakes.
 *
 * The estimate is BI's sequential loop, reproduced exactly, but the rays are traced in
 * batches of up to LC_SHADOW_BATCH through the callback:
 *   - Constant QMC (Hammersley) traces every ray in batches of 16.
 *   - Adaptive QMC (Halton) traces the first max/3 + 1 rays (the exit rule cannot fire
 *     earlier), then continues 16 at a time; the exit rule is replayed ray by ray over the
 *     results, so the fraction and the counted rays equal the sequential loop's. Lanes after
 *     the exit are traced but not counted.
 *   - Rays that are identical in BI's loop (no disc: a hard shadow, or Soft Size 0 — ray n
 *     repeats ray n mod origin_count) are traced once and counted once; their result is
 *     reused wherever BI would trace them again, so the fraction is still BI's.
 *
 * Everything is pure and reentrant: no allocation (at most LC_SHADOW_MAX_RAYS results live
 * on the stack), no global state; any number of threads may call it at once on shared const
 * queries, as long as the callback itself is thread-safe for its ctx. */
#ifndef LC_LAMP_SHADOW_H
#define LC_LAMP_SHADOW_H

#include <stdbool.h>
#include <stdint.h>

#include "core/ray_batch.h"
#include "core/rng.h"
#include "core/vec.h"
#include "lucerna/lamp.h"

enum {
    LC_SHADOW_BATCH = LC_RAY_BATCH_MAX, /* rays per callback call, at most: 16 */
    LC_SHADOW_MAX_SAMPLES = 16,    /* shadow_ray_samples is clamped to 1 … this */
    LC_SHADOW_MAX_ORIGINS = 16,    /* origin_count at most: one per OSA sample, BI's 16 */
    LC_SHADOW_MAX_RAYS = 16 * 16 + 1 /* max of one call: tot/osa + 1 with osa = 1 */
};

/* Tests `count` (1 … LC_SHADOW_BATCH) rays for occlusion and returns a mask with bit i set
 * when ray i is blocked. Row i of `rays` is ray i: its start, a unit direction and tfar > 0,
 * the distance to the lamp sample point (hits count only for 0 < t < tfar, BI's test). The
 * batch is owned by the estimator and valid only during the call. The callback is called on
 * the calling thread; the renderer maps it onto lc_accel_occluded16 (which skips the
 * originating face and applies the layer mask, both carried in ctx). Bits at or above
 * `count` are ignored. */
typedef uint32_t (*lc_shadow_occluded_fn)(void *ctx, uint32_t count, const lc_ray_batch *rays);

/* One estimator call: one lamp seen from one shading sample. Plain data, caller-owned;
 * `lamp` and `origins` are borrowed for the duration of the call only. */
typedef struct lc_shadow_query {
    lc_vec3 lamp_position;   /* lar->co, in the same space as the origins */
    const lc_lamp *lamp;     /* shadow_ray_samples, shadow_soft_size (disc diameter),
                              * shadow_ray_sample_method, shadow_adaptive_threshold */
    lc_compat compat;        /* selects the ortho basis (2.49 VecOrthoBasisf / 2.79) */
    const lc_vec3 *origins;  /* ray origins: the shading point, or with OSA the jittered
                              * origins of ray_shadow_jittered_coords in BI's visit order
                              * (the caller builds them); ray n starts at
                              * origins[n % origin_count] */
    uint32_t origin_count;   /* 1 … LC_SHADOW_MAX_ORIGINS */
    bool face_full_osa;      /* the face is shaded with Full OSA (R_FULL_OSA) */
    uint32_t osa;            /* OSA samples per pixel, 0 = OSA off */
    lc_rng_key key;          /* (seed, pixel, shading sample, lamp) of this call */
    /* Spot, sun and area lamps (bi-lamp-types.md §2.4): the soft source is the rectangle
     * lamp_position + M·((s0 − ½)·size_x, (s1 − ½)·size_y, 0) of QMC sample (s0, s1), M's
     * columns rect_x = M·(1,0,0), rect_y = M·(0,1,0) (with the lamp's scale); the sample
     * count is total_samples (samples² or samples·samples_y) instead of samples². Zero
     * (rect false) keeps the point lamp's disc. */
    bool rect;
    lc_vec3 rect_x, rect_y;
    float size_x, size_y;
    uint32_t total_samples;  /* with rect: 1 … LC_SHADOW_MAX_SAMPLES² */
} lc_shadow_query;

typedef struct lc_shadow_stats {
    uint32_t rays;        /* distinct rays whose result entered the estimate (the contract's
                           * shadow_rays: BI's `samples`, duplicates counted once) */
    uint32_t rays_traced; /* rays handed to the callback, including lanes past an exit */
    uint32_t bi_samples;  /* BI's `samples` at the end of its loop (the divisor n) */
    bool early_exit;      /* the adaptive rule stopped the loop before max */
} lc_shadow_stats;

/* The ray count `max_samples` of ray_shadow_qmc for this query:
 * do_soft = tot ≥ 2, tot = samples² (rect: total_samples); with Full OSA (face_full_osa and osa > 0):
 * do_soft ? samples²/osa + 1 : 1; otherwise do_soft ? samples² : (osa > 4 ? osa : 5).
 * samples is clamped to 1 … LC_SHADOW_MAX_SAMPLES. Pure. */
uint32_t lc_shadow_max_samples(const lc_shadow_query *query);

/* The light fraction shadfac[3] = 1 − fac/n of ray_shadow_qmc (1 = fully lit, 0 = fully
 * shadowed) for an opaque-shadow receiver. Soft (do_soft): ray n ends at
 * lamp + dx·ru + dy·rv, (ru, rv) = ortho_basis(normalize(start − lamp)), (dx, dy) the disc
 * sample n (radius soft_size/2) of the Hammersley points with the key's offset (Constant
 * QMC) or of the Halton sequence from the key's start (Adaptive QMC, with the early exit
 * when max > 4, threshold > 0 and n > max/3, on fac/n > 1 − threshold or fac/n < threshold).
 * Hard: every ray ends at the lamp. A ray whose start equals its end is never blocked (BI
 * accepts 0 < t < dist only) and is not handed to the callback.
 *
 * `stats` may be NULL; when given it is overwritten (not accumulated). A NULL query, lamp,
 * origins or callback, or origin_count 0 or above LC_SHADOW_MAX_ORIGINS, returns 1 with zero
 * stats and calls nothing.
 * Thread-safe as described at the top. */
float lc_shadow_light_fraction(const lc_shadow_query *query, lc_shadow_occluded_fn occluded,
                               void *ctx, lc_shadow_stats *stats);

/* One Constant Jittered call of an area lamp (ray_shadow_jitter, bi-lamp-types.md §5.3). */
typedef struct lc_jitter_query {
    lc_vec3 lamp_position;     /* lar->co */
    lc_vec3 origin;            /* shi->co: every ray starts here (no OSA origin spreading) */
    lc_vec3 rect_x, rect_y;    /* M·(1,0,0), M·(0,1,0) */
    const float (*table)[2];   /* the call's jitter table (lc_area_shadow_table), S entries */
    uint32_t samples;          /* S, 1 … LC_SHADOW_MAX_SAMPLES² */
    uint32_t osa;              /* OSA samples per pixel, 0 = off */
    uint32_t mask;             /* shi->mask: the OSA samples this shading sample covers */
    bool umbra;                /* use_umbra: sqrt of the light fraction */
} lc_jitter_query;

/* The light fraction of a Constant Jittered area shadow. S < 2: one ray to the lamp centre,
 * 0 or 1. S ≥ 2: with OSA, sample s is tied to OSA sub-sample s mod osa and traced only when
 * that bit of the mask is set (after BI's fix-ups mask |= mask>>4 | mask>>8 for S = 4 and
 * mask |= mask>>9 for S = 9); the ray goes from the origin to lamp + M·(J[s].x, J[s].y, 0);
 * the result is 1 − blocked/traced, or its sqrt with umbra. When no ray is traced BI divides
 * 0 by 0 (NaN): Lucerna returns 1 (lit) and sets *undefined (may be NULL). The rays go through
 * `occluded` in batches of up to 16. `stats` as lc_shadow_light_fraction's. */
float lc_shadow_jitter_fraction(const lc_jitter_query *query, lc_shadow_occluded_fn occluded,
                                void *ctx, lc_shadow_stats *stats, bool *undefined);

/* Whether a Constant Jittered lamp with S samples can trace no ray for some single covered
 * OSA sub-sample (BI's 0/0 case) with `osa` samples per pixel (0 = off: never). */
bool lc_shadow_jitter_can_be_undefined(uint32_t samples, uint32_t osa);

/* The sample region of the rays from origins[origin] as a convex polygon (shadow culling,
 * accel/shaft.h): every end point lc_shadow_light_fraction gives a ray from that origin lies
 * inside it, up to the float rounding of the end point. For the disc it is the regular
 * LC_SHADOW_REGION_SIDES-gon circumscribing the disc (radius soft_size/2, grown by 1e-6) in
 * that origin's (ru, rv) basis: the end points are lamp + dx·ru + dy·rv with (dx, dy) in the
 * disc, and the map is affine, so the polygon holds them whatever the basis' rounding.
 * Writes at most LC_SHADOW_REGION_SIDES points and returns their count, or 0 when the rays
 * have no region to cull over (hard shadows, soft size 0, a bad query). Pure. */
/* For the rectangle source (rect: spot, sun, area with Constant or Adaptive QMC) it is the
 * rectangle lamp_position + su·rect_x + sv·rect_y, |su| ≤ |size_x|/2, |sv| ≤ |size_y|/2, grown
 * by 1e-6 (4 points), or 0 without do_soft or with a zero or non-finite side. */
enum { LC_SHADOW_REGION_SIDES = 8 };
uint32_t lc_shadow_region(const lc_shadow_query *query, uint32_t origin, lc_vec3 *out);

/* The parallelogram lamp + u·x + v·y, u in [x0, x1], v in [y0, y1] (each range grown by 1e-6
 * of its larger end), as 4 points in order, corners formed in double then rounded; 0 when a
 * range is empty or not finite. */
uint32_t lc_shadow_rect_region(lc_vec3 lamp, lc_vec3 x, lc_vec3 y, double x0, double x1, double y0,
                               double y1, lc_vec3 *out);

/* The region of a Constant Jittered call (as lc_shadow_region's): the bounding rectangle, in
 * (rect_x, rect_y), of the table entries the call can trace (all S, whatever the mask), so it
 * holds every end point lamp + rect_x·J[s].x + rect_y·J[s].y, jitter noise and dither
 * included (they are already in the table). 0 for S < 2 (one ray to the centre) or a
 * degenerate table. Writes at most 4 points. Pure. */
uint32_t lc_shadow_jitter_region(const lc_jitter_query *query, lc_vec3 *out);

#endif
