/* SPDX-License-Identifier: MIT */
/* Shading one tile (see tile.h). BI's per-pixel flow (bi-lamp-model.md §8): the samples of a
 * pixel are traced, grouped by the BI triangle they hit, and each group is shaded once at
 * the centLut-quantised centroid of its samples (every sample with Full OSA), on the plane of
 * its face; the colour is splatted with the group's mask weights; the sky goes under what is
 * not covered (`sky_tile`, alpha-under). */
#include "render/tile.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/diag.h"
#include "core/rng.h"
#include "lamp/area.h"
#include "lamp/shadow.h"
#include "render/shadow_cull.h"

lc_status lc_tile_counts_init(lc_tile_counts *counts, int lamp_count)
{
    memset(counts, 0, sizeof *counts);
    counts->mismatch_pixel = UINT64_MAX;
    counts->lamp_shadow_rays = calloc((size_t)(lamp_count > 0 ? lamp_count : 1), sizeof(uint64_t));
    return counts->lamp_shadow_rays ? LC_OK : LC_ERROR_NOMEM;
}

void lc_tile_counts_add(lc_tile_counts *into, const lc_tile_counts *from, int lamp_count)
{
    into->camera_rays += from->camera_rays;
    into->shading_points += from->shading_points;
    into->shadow_rays += from->shadow_rays;
    into->adaptive_early_exits += from->adaptive_early_exits;
    into->shadow_calls += from->shadow_calls;
    into->culled_lit += from->culled_lit;
    into->culled_occluded += from->culled_occluded;
    into->unused += from->unused;
    into->cull_mismatches += from->cull_mismatches;
    if (from->mismatch_pixel < into->mismatch_pixel) {
        into->mismatch_pixel = from->mismatch_pixel;
        into->mismatch_x = from->mismatch_x, into->mismatch_y = from->mismatch_y;
        into->mismatch_lamp = from->mismatch_lamp, into->mismatch_value = from->mismatch_value;
    }
    if (into->lamp_shadow_rays && from->lamp_shadow_rays)
        for (int i = 0; i < lamp_count; i++)
            into->lamp_shadow_rays[i] += from->lamp_shadow_rays[i];
}

void lc_tile_counts_free(lc_tile_counts *counts)
{
    free(counts->lamp_shadow_rays);
    memset(counts, 0, sizeof *counts);
}

lc_status lc_tile_worker_init(lc_tile_worker *worker, const lc_render_state *state, int tile_size)
{
    memset(worker, 0, sizeof *worker);
    worker->state = state;
    worker->tile_size = tile_size;
    size_t side = (size_t)tile_size + 2;
    worker->buffer = malloc(side * side * 4 * sizeof(float));
    return worker->buffer ? LC_OK : LC_ERROR_NOMEM;
}

void lc_tile_worker_free(lc_tile_worker *worker)
{
    free(worker->buffer);
    memset(worker, 0, sizeof *worker);
}

/* The BI triangle a sample hit: samples hitting the same one are shaded together. */
typedef struct hit_group {
    lc_accel_hit hit;
    uint32_t mask;
} hit_group;

static lc_vec3 vertex(const lc_mesh *m, uint32_t i)
{
    return lc_v3(m->positions[3 * i], m->positions[3 * i + 1], m->positions[3 * i + 2]);
}

static lc_vec3 vertex_normal(const lc_mesh *m, uint32_t i)
{
    return lc_v3(m->normals[3 * i], m->normals[3 * i + 1], m->normals[3 * i + 2]);
}

/* The sky colour through BI position (xs, ys) (`shadeSkyView` without textures): the horizon,
 * or with Blend (1 − b)·horizon + b·zenith, b = |0.5 + view.y| of the unit camera-space view
 * vector, BI's non-Real sky. */
static void sky_color(const lc_render_state *state, float xs, float ys, float out[3])
{
    const lc_world *w = &state->scene->world;
    if (!w->use_sky_blend) {
        memcpy(out, w->horizon_color, 3 * sizeof(float));
        return;
    }
    lc_camera_ray ray;
    lc_camera_ray_at(&state->camera, xs, ys, &ray, NULL);
    float b = fabsf(0.5f + ray.dir.y);
    if (b > 1.0f)
        b = 1.0f;
    for (int c = 0; c < 3; c++)
        out[c] = (1.0f - b) * w->horizon_color[c] + b * w->zenith_color[c];
}

/* The sky of image pixel (x, y): BI's `sky_tile` calls `shadeSkyPixel` at the pixel's integer
 * BI coordinates, its lower-left corner, not its centre (measured against BI 2.79: with the
 * centre the Blend sky is half a pixel off in y). */
static void sky_pixel(const lc_render_state *state, int x, int y, float out[3])
{
    float xs, ys;
    lc_camera_sample_position(&state->camera, x, y, -0.5f, -0.5f, &xs, &ys);
    sky_color(state, xs, ys, out);
}

/* Where the view ray (org, dir) meets the plane through `a` with normal `fn`
 * (`shade_input_calc_viewco`); `fallback_t` for a ray parallel to the plane. */
static lc_vec3 plane_point_on_ray(lc_vec3 org, lc_vec3 dir, lc_vec3 a, lc_vec3 fn, float fallback_t)
{
    float denom = lc_v3_dot(fn, dir);
    float t = denom != 0.0f ? lc_v3_dot(lc_v3_sub(a, org), fn) / denom : fallback_t;
    if (!isfinite(t))
        t = fallback_t;
    return lc_v3_add(org, lc_v3_scale(dir, t));
}

/* The same for the view ray through BI position (xs, ys); its direction in *dir. */
static lc_vec3 plane_point(const lc_render_state *state, float xs, float ys, lc_vec3 a, lc_vec3 fn,
                           float fallback_t, lc_vec3 *dir)
{
    lc_camera_ray ray;
    lc_camera_ray_at(&state->camera, xs, ys, NULL, &ray);
    if (dir)
        *dir = ray.dir;
    return plane_point_on_ray(ray.origin, ray.dir, a, fn, fallback_t);
}

/* The world-space view rays of a pixel's OSA samples, as source_pixel_osa traced them. The
 * shading point and the shadow origins under sample s lie on ray s (the same (xs, ys), so
 * the same ray): they are taken from here instead of being computed again. */
typedef struct pixel_rays {
    lc_vec3 org[LC_OSA_MAX], dir[LC_OSA_MAX];
} pixel_rays;

/* One shading sample: what the shadow callback needs to know about it. */
typedef struct shade_ctx {
    const lc_render_state *state;
    const hit_group *group;
    int sx, sy;                     /* the source pixel */
    uint32_t mask;                  /* the OSA samples it stands for */
    uint32_t sample;                /* its index within the pixel, for the random numbers */
    lc_vec3 plane_a, plane_n;       /* the face plane */
    bool owned;                     /* count its work */
    lc_tile_counts *counts;
    const pixel_rays *rays;         /* the pixel's OSA view rays, or NULL */
} shade_ctx;

typedef struct occlusion_ctx {
    const lc_render_state *state;
    const lc_accel *accel;
    lc_accel_skip skip;
    uint32_t layer_mask;
} occlusion_ctx;

static uint32_t occluded(void *vctx, uint32_t count, const lc_ray_batch *rays)
{
    const occlusion_ctx *o = vctx;
    uint32_t r = count == 1
        ? (lc_accel_occluded(o->accel, lc_ray_batch_origin(rays, 0), lc_ray_batch_dir(rays, 0),
                             rays->tfar[0], &o->skip, o->layer_mask) ? 1u : 0u)
        : lc_accel_occluded16(o->accel, count, rays, &o->skip, o->layer_mask);
    if (o->state->shadow_ray_hook)
        o->state->shadow_ray_hook(o->state->shadow_ray_hook_ctx, count, rays, &o->skip,
                                  o->layer_mask, r);
    return r;
}

/* shadfac[3] of one lamp (`ray_shadow`): with OSA, the ray origins are the face-plane points
 * under the covered sub-samples, in BI's visit order, when 1 < covered ≤ max
 * (`ray_shadow_jittered_coords`); else the shading point. */
static float light_fraction(void *vctx, int lamp_index, const lc_shade_lamp *lamp,
                            const lc_shade_input *in)
{
    const shade_ctx *c = vctx;
    const lc_render_state *state = c->state;
    const lc_material *mat = state->meshes[c->group->hit.mesh].material;
    const lc_lamp *lp = lamp->lamp;
    lc_shadow_query q;
    memset(&q, 0, sizeof q);
    q.lamp_position = lamp->position;
    q.lamp = lp;
    if (lp->type != LC_LAMP_POINT) {
        /* Spot, sun and area: the rectangle source in the lamp plane (bi-lamp-types.md §2.4). */
        q.rect = true;
        q.rect_x = lamp->axis_x, q.rect_y = lamp->axis_y;
        q.size_x = lp->shadow_soft_size;
        q.size_y = lp->type == LC_LAMP_AREA && lp->shape == LC_AREA_RECTANGLE ? lp->size_y : lp->shadow_soft_size;
        q.total_samples = (uint32_t)lc_lamp_total_samples(lp);
        /* The sun's "position" is up-sun of the shading point at maxdist. */
        if (lp->type == LC_LAMP_SUN)
            q.lamp_position = lc_v3_sub(in->position, lc_v3_scale(lamp->axis, lamp->maxdist));
    }
    q.compat = in->compat;
    q.face_full_osa = mat->use_full_oversampling;
    q.osa = state->use_osa ? (uint32_t)state->osa.count : 0;
    /* The ring of source pixels outside the frame is numbered too: pixel ids run over the
     * frame grown by one pixel on every side. */
    uint64_t pixel = (uint64_t)(c->sy + 1) * (uint64_t)(state->width + 2) + (uint64_t)(c->sx + 1);
    q.key = lc_rng_key_make(state->scene->render.seed, pixel, c->sample, (uint32_t)lamp_index);

    _Static_assert((int)LC_OSA_MAX <= (int)LC_SHADOW_MAX_ORIGINS, "one shadow origin per OSA sample");
    lc_vec3 origins[LC_OSA_MAX];
    uint32_t n = 0;
    int covered = __builtin_popcount(c->mask);
    /* Several covered samples come only from source_pixel_osa, which passes its rays. */
    if (state->use_osa && covered > 1 && c->rays && (uint32_t)covered <= lc_shadow_max_samples(&q)) {
        for (int i = 0; i < state->osa.count; i++) {
            int s = state->osa.shadow_order[i];
            if (c->mask & (1u << s))
                origins[n++] = plane_point_on_ray(c->rays->org[s], c->rays->dir[s], c->plane_a,
                                                  c->plane_n, c->group->hit.t);
        }
    } else {
        origins[n++] = in->position;
    }
    q.origins = origins;
    q.origin_count = n;

    occlusion_ctx o;
    o.state = state;
    o.accel = state->accel;
    o.skip.mesh = c->group->hit.mesh;
    o.skip.face = c->group->hit.face;
    /* isec.lay: the lamp's layers with Layer or "This Layer Only" shadows, else all. */
    o.layer_mask = (lamp->lamp->use_own_layer || lamp->lamp->use_shadow_layer) ? lamp->layers : 0xFFFFFFFFu;
    lc_shadow_stats st;
    memset(&st, 0, sizeof st);
    float f = 1.0f;
    bool lit = false;
    if (lp->type == LC_LAMP_AREA && lp->shadow_ray_sample_method == LC_SHADOW_CONSTANT_JITTERED && lamp->area) {
        lc_jitter_query jq;
        jq.lamp_position = lamp->position;
        jq.origin = in->position;
        jq.rect_x = lamp->axis_x, jq.rect_y = lamp->axis_y;
        jq.samples = (uint32_t)lamp->area->samples;
        jq.osa = q.osa;
        jq.mask = c->mask;
        jq.umbra = lp->use_umbra;
        float scratch[LC_AREA_MAX_SAMPLES][2];
        lc_rng_key nk = lc_rng_key_make(state->scene->render.seed, pixel, 0, (uint32_t)lamp_index);
        jq.table = lc_area_shadow_table(lamp->area, lp, c->sx, c->sy, &nk, scratch);
        lit = lc_shadow_cull_jitter_lit(state, &jq, &o.skip, o.layer_mask);
        if (!lit || state->shadow_culling == LC_SHADOW_CULLING_VERIFY)
            f = lc_shadow_jitter_fraction(&jq, occluded, &o, &st, NULL);
    } else {
        lit = lc_shadow_cull_lit(state, &q, &o.skip, o.layer_mask);
        if (!lit || state->shadow_culling == LC_SHADOW_CULLING_VERIFY)
            f = lc_shadow_light_fraction(&q, occluded, &o, &st);
    }
    if (lit && f != 1.0f) {
        c->counts->cull_mismatches++;
        if (pixel < c->counts->mismatch_pixel) {
            c->counts->mismatch_pixel = pixel;
            c->counts->mismatch_x = c->sx, c->counts->mismatch_y = c->sy;
            c->counts->mismatch_lamp = lamp_index, c->counts->mismatch_value = f;
        }
    }
    if (c->owned) {
        c->counts->culled_lit += lit ? 1u : 0u;
        c->counts->shadow_calls += !lit || state->shadow_culling == LC_SHADOW_CULLING_VERIFY ? 1u : 0u;
        c->counts->shadow_rays += st.rays;
        c->counts->lamp_shadow_rays[lamp_index] += st.rays;
        c->counts->adaptive_early_exits += st.early_exit ? 1u : 0u;
    }
    return f;
}

/* Shades the group's triangle at BI position (xs, ys): the view ray meets the face plane
 * (`shade_input_calc_viewco`), the normal is the face's or the interpolated vertex normal,
 * both turned toward the viewer. `mask` and `sample` say which OSA samples it stands for. */
static void shade_at(const lc_render_state *state, const hit_group *g, int sx, int sy,
                     uint32_t mask, uint32_t sample, float xs, float ys, const pixel_rays *rays,
                     int ray, bool owned, lc_tile_counts *counts, float out_rgb[3])
{
    const lc_scene *scene = state->scene;
    const lc_render_mesh *rm = &state->meshes[g->hit.mesh];
    const lc_mesh *m = &rm->mesh;
    const uint32_t *f = &m->faces[4 * g->hit.face];
    uint32_t ia = f[0], ib = g->hit.triangle ? f[2] : f[1], ic = g->hit.triangle ? f[3] : f[2];
    lc_vec3 a = vertex(m, ia), b = vertex(m, ib), c = vertex(m, ic);

    lc_vec3 fn = lc_v3(m->face_normals[3 * g->hit.face], m->face_normals[3 * g->hit.face + 1],
                       m->face_normals[3 * g->hit.face + 2]);
    if (lc_v3_dot(fn, fn) == 0.0f)
        fn = g->hit.ng;
    /* (xs, ys) is on view ray `ray` of `rays` when ray ≥ 0. */
    lc_vec3 dir = ray >= 0 ? rays->dir[ray] : lc_v3(0, 0, 0);
    lc_vec3 p = ray >= 0 ? plane_point_on_ray(rays->org[ray], dir, a, fn, g->hit.t)
                         : plane_point(state, xs, ys, a, fn, g->hit.t, &dir);
    lc_vec3 to_eye = lc_v3_neg(dir);

    /* Two-sided: the face normal, and the vertex normals with it, face the viewer. */
    float flip = lc_v3_dot(fn, to_eye) < 0.0f ? -1.0f : 1.0f;
    lc_vec3 n = lc_v3_scale(fn, flip);
    if (m->smooth && m->normals) {
        lc_vec3 e0 = lc_v3_sub(b, a), e1 = lc_v3_sub(c, a), e2 = lc_v3_sub(p, a);
        float d00 = lc_v3_dot(e0, e0), d01 = lc_v3_dot(e0, e1), d11 = lc_v3_dot(e1, e1);
        float d20 = lc_v3_dot(e2, e0), d21 = lc_v3_dot(e2, e1);
        float det = d00 * d11 - d01 * d01;
        if (det != 0.0f) {
            float u = (d11 * d20 - d01 * d21) / det, v = (d00 * d21 - d01 * d20) / det;
            lc_vec3 vn = lc_v3_add(lc_v3_add(lc_v3_scale(vertex_normal(m, ia), 1.0f - u - v),
                                             lc_v3_scale(vertex_normal(m, ib), u)),
                                   lc_v3_scale(vertex_normal(m, ic), v));
            vn = lc_v3_normalize(vn);
            if (lc_v3_dot(vn, vn) > 0.0f && isfinite(vn.x))
                n = lc_v3_scale(vn, flip);
        }
    }

    lc_shade_input in;
    memset(&in, 0, sizeof in);
    in.position = p;
    in.normal = n;
    in.to_eye = to_eye;
    in.smooth = m->smooth;
    in.smooth_threshold = m->smooth_threshold;
    in.object_layers = rm->object->layers;
    in.render_layers = (1u << LC_SCENE_LAYER_COUNT) - 1u; /* BI's default render layer: all 20 */
    in.compat = scene->compat;
    in.use_shadows = scene->render.use_shadows;
    in.use_raytrace = scene->render.use_raytrace;
    in.material = rm->material;
    memcpy(in.world_ambient, scene->world.ambient_color, sizeof in.world_ambient);
    in.skip_unused_shadows = state->shadow_culling != LC_SHADOW_CULLING_OFF;
    shade_ctx ctx = {state, g, sx, sy, mask, sample, a, fn, owned, counts, rays};
    lc_shade_result res;
    lc_shade_sample(&in, state->lamps, state->lamp_count, light_fraction, &ctx, &res);
    memcpy(out_rgb, res.combined, 3 * sizeof(float));
    if (owned) {
        counts->shading_points++;
        counts->unused += (uint64_t)res.shadows_unused;
    }
}

static bool trace(const lc_render_state *state, float xs, float ys, lc_accel_hit *hit)
{
    lc_camera_ray ray;
    lc_camera_ray_at(&state->camera, xs, ys, NULL, &ray);
    return lc_accel_intersect(state->accel, ray.origin, ray.dir, ray.t_min, ray.t_max, hit);
}

/* One source pixel with OSA: traced, grouped, shaded and splatted into buf at (bx, by). */
static void source_pixel_osa(const lc_render_state *state, int sx, int sy, float *buf, int bw,
                             int bh, int bx, int by, bool owned, lc_tile_counts *counts)
{
    const lc_osa_pattern *osa = &state->osa;
    hit_group groups[LC_OSA_MAX];
    int ng = 0;
    /* The pixel's samples go as one coherent packet over the union of their clip intervals;
     * a lane whose closest hit lies before its own clip start is traced again alone (one
     * past its own clip end is a miss: nothing nearer was hit). */
    pixel_rays rays;
    lc_vec3 *org = rays.org, *dir = rays.dir;
    float tmin[LC_OSA_MAX], tmax[LC_OSA_MAX], t0 = INFINITY, t1 = 0.0f;
    for (int s = 0; s < osa->count; s++) {
        float xs, ys;
        lc_camera_sample_position(&state->camera, sx, sy, osa->jit[s][0], osa->jit[s][1], &xs, &ys);
        lc_camera_ray ray;
        lc_camera_ray_at(&state->camera, xs, ys, NULL, &ray);
        org[s] = ray.origin, dir[s] = ray.dir, tmin[s] = ray.t_min, tmax[s] = ray.t_max;
        t0 = fminf(t0, ray.t_min);
        t1 = fmaxf(t1, ray.t_max);
    }
    lc_accel_hit hits[LC_OSA_MAX];
    uint32_t hit_mask = lc_accel_intersect16(state->accel, (uint32_t)osa->count, org, dir, t0, t1, hits);
    for (int s = 0; s < osa->count; s++) {
        if (!(hit_mask & (1u << s)) || hits[s].t > tmax[s])
            continue;
        if (!(hits[s].t > tmin[s]) &&
            !lc_accel_intersect(state->accel, org[s], dir[s], tmin[s], tmax[s], &hits[s]))
            continue;
        const lc_accel_hit *hit = &hits[s];
        int g = 0;
        while (g < ng && !(groups[g].hit.mesh == hit->mesh && groups[g].hit.face == hit->face &&
                           groups[g].hit.triangle == hit->triangle))
            g++;
        if (g == ng) {
            groups[ng].hit = *hit;
            groups[ng++].mask = 0;
        }
        groups[g].mask |= 1u << s;
    }
    if (owned)
        counts->camera_rays += (uint64_t)osa->count;

    for (int g = 0; g < ng; g++) {
        const lc_material *mat = state->meshes[groups[g].hit.mesh].material;
        float w[3][3], rgba[4] = {0, 0, 0, 1}, xs, ys;
        if (mat->use_full_oversampling) {
            for (int s = 0; s < osa->count; s++) {
                if (!(groups[g].mask & (1u << s)))
                    continue;
                lc_camera_sample_position(&state->camera, sx, sy, osa->jit[s][0], osa->jit[s][1], &xs, &ys);
                shade_at(state, &groups[g], sx, sy, 1u << s, (uint32_t)s, xs, ys, &rays, s, owned,
                         counts, rgba);
                lc_filter_mask_weights(&state->filter, 1u << s, w);
                lc_filter_splat((const float(*)[3])w, rgba, 4, buf, bw, bh, bx, by);
            }
        } else {
            float dx, dy;
            lc_osa_centroid(osa, groups[g].mask, &dx, &dy);
            lc_camera_sample_position(&state->camera, sx, sy, dx, dy, &xs, &ys);
            /* the lowest covered sample names this shading sample */
            uint32_t first = (uint32_t)__builtin_ctz(groups[g].mask);
            shade_at(state, &groups[g], sx, sy, groups[g].mask, first, xs, ys, &rays, -1, owned,
                     counts, rgba);
            lc_filter_mask_weights(&state->filter, groups[g].mask, w);
            lc_filter_splat((const float(*)[3])w, rgba, 4, buf, bw, bh, bx, by);
        }
    }
}

bool lc_tile_render(lc_tile_worker *worker, int x0, int y0, int x1, int y1, lc_image *image,
                    int origin_x, int origin_y, const volatile sig_atomic_t *cancel,
                    lc_tile_counts *counts)
{
    const lc_render_state *state = worker->state;
    const lc_camera *cam = &state->camera;
    float xs, ys, sky[3];

    if (!state->use_osa) {
        /* One sample at the pixel centre, neither filtered nor spread. */
        for (int y = y0; y < y1; y++) {
            for (int x = x0; x < x1; x++) {
                if (cancel && *cancel)
                    return false;
                float *px = lc_image_pixel(image, x - origin_x, y - origin_y);
                lc_camera_sample_position(cam, x, y, 0.0f, 0.0f, &xs, &ys);
                hit_group g;
                counts->camera_rays++;
                if (trace(state, xs, ys, &g.hit)) {
                    g.mask = 1;
                    shade_at(state, &g, x, y, 1u, 0u, xs, ys, NULL, -1, true, counts, px);
                } else {
                    sky_pixel(state, x, y, px);
                }
                px[3] = 1.0f;
            }
        }
        return true;
    }

    /* Source pixels: the tile and a one-pixel ring (outside the frame too, as BI's apron). */
    int bw = x1 - x0 + 2, bh = y1 - y0 + 2;
    float *buf = worker->buffer;
    memset(buf, 0, (size_t)bw * (size_t)bh * 4 * sizeof(float));
    for (int sy = y0 - 1; sy <= y1; sy++) {
        for (int sx = x0 - 1; sx <= x1; sx++) {
            if (cancel && *cancel)
                return false;
            bool owned = sx >= x0 && sx < x1 && sy >= y0 && sy < y1;
            source_pixel_osa(state, sx, sy, buf, bw, bh, sx - x0 + 1, sy - y0 + 1, owned, counts);
        }
    }
    for (int y = y0; y < y1; y++)
        for (int x = x0; x < x1; x++) {
            const float *src = buf + 4 * ((size_t)(y - y0 + 1) * (size_t)bw + (size_t)(x - x0 + 1));
            float *px = lc_image_pixel(image, x - origin_x, y - origin_y);
            memcpy(px, src, 4 * sizeof(float));
            if (px[3] < 1.0f) {
                sky_pixel(state, x, y, sky);
                float under = 1.0f - px[3];
                for (int c = 0; c < 3; c++)
                    px[c] += under * sky[c];
                px[3] = 1.0f;
            }
            /* BI's `clamp_alpha_rgb_range`, after the sky: the filter's negative lobes
             * (Mitchell, Catmull-Rom, …) may leave RGB below 0 and alpha outside 0…1. */
            for (int c = 0; c < 3; c++)
                px[c] = fmaxf(px[c], 0.0f);
            px[3] = fminf(fmaxf(px[3], 0.0f), 1.0f);
        }
    return true;
}
