/* SPDX-License-Identifier: MIT */
/* Lucerna — the embedding API: open a scene of any supported format, look its objects, lamps,
 * materials and render settings up as typed values, change them, render into a buffer the
 * caller owns, and the library's version.
 *
 * Ownership: every lc_scene comes from an lc_scene_open / lc_scene_load* call and is freed
 * with lc_scene_destroy. Getters copy into caller-owned structs; names (`const char *`) are
 * owned by the scene and live until the scene is destroyed or next changed.
 *
 * Errors: every fallible call returns an lc_status and, when `diag` is not NULL, fills it
 * (lucerna/status.h). Nothing here prints, exits or aborts.
 *
 * Thread safety: a scene may be read (getters, lc_render, lc_render_into) by any number of
 * threads at once. The lc_scene_set* functions change the scene: call them only when no other
 * thread uses that scene (no render running). Distinct scenes are independent. */
#ifndef LUCERNA_API_H
#define LUCERNA_API_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "lucerna/lamp.h"
#include "lucerna/material.h"
#include "lucerna/render.h"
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

/* "0.1.0": the version of the library (not of the headers); never NULL. */
const char *lc_version(void);

/* sizeof the public struct named `type_name` ("lc_lamp", "lc_render_stats", …) as this
 * library was built, or 0 for a name it does not know: bindings that mirror the structs
 * (python/lucerna) check their layout with it. */
size_t lc_sizeof(const char *type_name);

/* ---- Opening a scene ------------------------------------------------------------------ */

typedef enum lc_scene_format {
    LC_SCENE_FORMAT_UNKNOWN = 0,
    LC_SCENE_FORMAT_YAML = 1,  /* YAML 1.2 (scene-format.md); the default for text */
    LC_SCENE_FORMAT_JSON = 2,  /* JSON (a YAML subset, read by the same loader) */
    LC_SCENE_FORMAT_BLEND = 3  /* a Blender .blend file (starts with "BLENDER") */
} lc_scene_format;

/* What the first bytes of a scene say it is: "BLENDER" → BLEND, first non-blank byte '{' or
 * '[' → JSON, anything else → YAML; size 0 → UNKNOWN. Never fails. */
lc_scene_format lc_scene_detect_format(const void *data, size_t size);

/* Opens a scene file of any supported format (detected from its content, not its name) and
 * applies `sets` as lc_scene_load does (which reads YAML, JSON and Blender 2.4x–5.x .blend
 * files, docs/blend.md; a .blend gives its current scene: lc_scene_load_named picks another).
 * Errors as lc_scene_load. */
lc_status lc_scene_open(const char *path, const char *const *sets, int set_count,
                        lc_scene **out, lc_diag *diag);

/* As lc_scene_open from `size` bytes (need not be NUL-terminated); `name_for_diags` as in
 * lc_scene_load_string. */
lc_status lc_scene_open_memory(const void *data, size_t size, const char *name_for_diags,
                               const char *const *sets, int set_count, lc_scene **out,
                               lc_diag *diag);

/* ---- Looking things up ------------------------------------------------------------------ */

typedef enum lc_scene_object_type {
    LC_SCENE_OBJECT_MESH = 0,
    LC_SCENE_OBJECT_LAMP = 1
} lc_scene_object_type;

/* An object as the scene describes it (scene-format.md § objects). */
typedef struct lc_scene_object_info {
    const char *name;             /* owned by the scene */
    lc_scene_object_type type;
    float location[3];
    float rotation_euler[3];      /* radians, XYZ; ignored when has_look_at */
    float scale[3];
    bool has_look_at;
    float look_at[3];
    uint32_t layers;              /* bit i = layer i (20 bits) */
    int material;                 /* MESH: index into the materials, -1 = the default one */
    bool use_smooth;              /* MESH */
} lc_scene_object_info;

/* Render settings as the scene describes them (scene-format.md § render). */
typedef struct lc_scene_render_info {
    int resolution_x, resolution_y, resolution_percentage;
    int width, height;            /* the output size these give */
    bool use_antialiasing;
    int antialiasing_samples;
    float filter_size;
    bool use_shadows;
    bool use_raytrace;
    uint32_t layers;
    float dither_intensity;
    uint32_t seed;
    int threads;                  /* 0 = all cores */
} lc_scene_render_info;

/* The index of the object named `name` (0 … lc_scene_object_count − 1), or -1. */
int lc_scene_find_object(const lc_scene *scene, const char *name);

/* Object `index` into *out. LC_ERROR_INVALID (diag says why) for an index out of range. */
lc_status lc_scene_get_object(const lc_scene *scene, int index, lc_scene_object_info *out,
                              lc_diag *diag);

/* The lamp of the LAMP object named `name` into *out (its curve built).
 * LC_ERROR_INVALID if there is no such object or it is not a lamp. */
lc_status lc_scene_get_lamp(const lc_scene *scene, const char *name, lc_lamp *out,
                            lc_diag *diag);

/* Materials in file order; names are owned by the scene. */
int lc_scene_material_count(const lc_scene *scene);
const char *lc_scene_material_name(const lc_scene *scene, int index);

/* The material named `name` into *out; NULL or "" is the default material of meshes without
 * one. LC_ERROR_INVALID if there is no such material. */
lc_status lc_scene_get_material(const lc_scene *scene, const char *name, lc_material *out,
                                lc_diag *diag);

/* The render settings into *out. Never fails for a loaded scene. */
void lc_scene_get_render(const lc_scene *scene, lc_scene_render_info *out);

/* ---- Changing a scene ------------------------------------------------------------------- */
/* Every change is validated exactly as the same key in a scene file would be (the scene is
 * rebuilt from its text with the change as one more --set). On failure the scene is
 * unchanged and diag cites the change as "--set:N:COLUMN" (N = the number of changes so far,
 * counting the load's own sets, plus one). On success every pointer into the scene (names,
 * lc_scene_find_lamp) is invalidated. KEY is a --set key: a dotted path whose list items are
 * named by their `name` (objects.Lamp.lamp.distance, materials.Red.diffuse_color,
 * render.resolution_x, camera.lens). A scene opened from a .blend file has no text: its
 * changes are LC_ERROR_INVALID. */

/* "KEY=VALUE" strings, VALUE a YAML scalar or flow value, as `lucerna --set`. */
lc_status lc_scene_apply_sets(lc_scene *scene, const char *const *sets, int set_count,
                              lc_diag *diag);
lc_status lc_scene_set_float(lc_scene *scene, const char *key, double value, lc_diag *diag);
lc_status lc_scene_set_int(lc_scene *scene, const char *key, long long value, lc_diag *diag);
lc_status lc_scene_set_bool(lc_scene *scene, const char *key, bool value, lc_diag *diag);
/* An enum name (INVERSE_SQUARE) or a name (a material): written as a YAML quoted string. */
lc_status lc_scene_set_string(lc_scene *scene, const char *key, const char *value,
                              lc_diag *diag);
/* A list of n numbers: colours, locations ([r, g, b], [x, y, z]). */
lc_status lc_scene_set_floats(lc_scene *scene, const char *key, const float *values, int n,
                              lc_diag *diag);

/* ---- Rendering into the caller's memory ---------------------------------------------------- */

/* Renders as lc_render (same options: threads, region, progress callback, cancel flag) and
 * copies the result into `rgba`: height rows of width pixels, 4 floats (R, G, B, A, linear,
 * not clamped) each, row 0 at the top, rows `row_stride` floats apart (0 = width × 4).
 * width × height is the frame size (lc_scene_output_size) or the region's. `capacity` is the
 * number of floats `rgba` holds; too small is LC_ERROR_INVALID before anything renders.
 * *out_width and *out_height (either may be NULL) receive the size. With a cancel and
 * keep_partial, LC_ERROR_INTERRUPTED still fills the buffer with the finished tiles.
 * Errors as lc_render. */
lc_status lc_render_into(const lc_scene *scene, const lc_render_options *options, float *rgba,
                         size_t capacity, size_t row_stride, int *out_width, int *out_height,
                         lc_render_stats *stats, lc_diag *diag);

#if defined(__GNUC__)
#pragma GCC visibility pop
#endif

#ifdef __cplusplus
}
#endif
#endif
