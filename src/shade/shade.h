/* SPDX-License-Identifier: MIT */
/* BI's per-lamp shading loop on plain structs (matches `shade_lamp_loop` and
 * `shade_one_light`, bi-lamp-model.md §2–§3) for point lamps without textures, ramps,
 * tangents or ambient occlusion.
 *
 * Pure: no allocation, no global state; thread-safe as long as the shadow callback is. */
#ifndef LC_SHADE_SHADE_H
#define LC_SHADE_SHADE_H

#include <stdbool.h>
#include <stdint.h>

#include "core/vec.h"
#include "lucerna/lamp.h"
#include "lucerna/material.h"

/* One shading sample, in render (camera) space. */
typedef struct lc_shade_input {
    lc_vec3 position;             /* P (shi->co) */
    lc_vec3 normal;               /* unit, already turned toward the viewer (−shi->vn) */
    lc_vec3 to_eye;               /* unit V = point→eye (−shi->view; (0, 0, 1) in ortho) */
    bool smooth;                  /* R_SMOOTH face */
    float smooth_threshold;       /* ob->smoothresh (set_phong_threshold) */
    uint32_t object_layers;       /* obi->lay */
    uint32_t render_layers;       /* shi->lay, the render layer's mask */
    lc_compat compat;
    bool use_shadows;             /* scene R_SHADOW */
    bool use_raytrace;            /* scene R_RAYTRACE: without it lamps lose LA_SHAD_RAY */
    const lc_material *material;
    float world_ambient[3];       /* world ambr, ambg, ambb */
    bool skip_unused_shadows;     /* do not compute a shadow that cannot change the result:
                                     diffuse ≤ 0 (or NaN) and a specular term of exactly 0 */
} lc_shade_input;

/* A lamp ready for shading (a LampRen). */
typedef struct lc_shade_lamp {
    lc_vec3 position;             /* lar->co, render space */
    const lc_lamp *lamp;          /* its curve must have been built */
    float color[3];               /* lc_lamp_shading_color: signed energy × colour */
    uint32_t layers;              /* lar->lay = ob->lay & 0xFFFFFF */
} lc_shade_lamp;

/* The light fraction shadfac[3] (1 = fully lit) of lamp `lamp_index` at the sample; called
 * only where BI would compute a shadow (scene shadows on, the material receives shadows,
 * the lamp has a ray shadow with raytracing on, and the lamp reaches the point). */
typedef float (*lc_shade_light_fraction_fn)(void *ctx, int lamp_index, const lc_shade_lamp *lamp,
                                            const lc_shade_input *input);

/* The ShadeResult pieces. */
typedef struct lc_shade_result {
    float diff[3];     /* diffuse without shadow; not clamped (2.49: starts at emit) */
    float shad[3];     /* diffuse with shadow, clamped ≥ 0 (2.49: emit inside the clamp) */
    float spec[3];     /* specular, clamped ≥ 0 */
    float emit[3];     /* material colour × emit */
    float ambient[3];  /* material ambient × world ambient */
    float combined[3]; /* the pixel colour (alpha is 1: no transparency) */
    int shadows_unused; /* lamps whose shadow skip_unused_shadows left out */
} lc_shade_result;

/* Fills `lamp` for shading: colour from lc_lamp_shading_color, position and layers as
 * given. `source` must outlive `lamp`. */
void lc_shade_lamp_prepare(lc_shade_lamp *lamp, const lc_lamp *source, lc_vec3 position,
                           uint32_t layers);

/* Shades one sample under `count` lamps. `light_fraction` may be NULL (every lamp fully
 * lit); `ctx` is passed through to it. */
void lc_shade_sample(const lc_shade_input *input, const lc_shade_lamp *lamps, int count,
                     lc_shade_light_fraction_fn light_fraction, void *ctx, lc_shade_result *out);

#endif
