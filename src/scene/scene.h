/* SPDX-License-Identifier: MIT */
/* The owning scene model the renderer reads (scene-format.md §3–§7): plain structs, filled
 * with defaults of the scene's compat and validated by the loader. Lengths in Blender units,
 * angles in radians, colours linear. */
#ifndef LC_SCENE_SCENE_H
#define LC_SCENE_SCENE_H

#include <stdbool.h>
#include <stdint.h>

#include "lucerna/lamp.h"
#include "lucerna/material.h"
#include "lucerna/scene.h"
#include "geom/primitive.h"

typedef enum lc_pixel_filter {
    LC_PIXEL_FILTER_BOX = 0,
    LC_PIXEL_FILTER_TENT,
    LC_PIXEL_FILTER_QUADRATIC,
    LC_PIXEL_FILTER_CUBIC,
    LC_PIXEL_FILTER_CATMULLROM,
    LC_PIXEL_FILTER_GAUSSIAN,
    LC_PIXEL_FILTER_MITCHELL
} lc_pixel_filter;

typedef enum lc_color_management {
    LC_COLOR_MANAGEMENT_NONE = 0,
    LC_COLOR_MANAGEMENT_SRGB = 1
} lc_color_management;

enum { LC_SCENE_LAYER_COUNT = 20, LC_SCENE_MAX_PIXELS = 1 << 28 };

typedef struct lc_render_settings {
    int resolution_x, resolution_y; /* 1 … 65536 */
    int resolution_percentage;      /* 1 … 100 */
    int width, height;              /* output: max(1, floor(resolution × percentage / 100)) */
    bool use_antialiasing;          /* OSA */
    int antialiasing_samples;       /* 5, 8, 11 or 16 */
    lc_pixel_filter pixel_filter_type;
    float filter_size;              /* 0.5 … 1.5 */
    bool use_shadows;               /* R_SHADOW */
    bool use_raytrace;              /* off strips ray shadows */
    uint32_t layers;                /* bit i = scene layer i visible (20 bits) */
    lc_color_management color_management;
    float dither_intensity;         /* 0 … 2 */
    uint32_t seed;
    int threads;                    /* 0 = all cores */
    int shadow_culling;             /* 0 ON, 1 OFF, 2 VERIFY (render.shadow_culling) */
    int frame_start, frame_end, frame_step, frame_current; /* anim.c */
} lc_render_settings;

typedef struct lc_world {
    float horizon_color[3];
    float zenith_color[3];
    bool use_sky_blend;
    float ambient_color[3];
} lc_world;

/* Values match render's lc_camera_proj and lc_camera_fit. */
typedef enum lc_camera_type {
    LC_CAMERA_PERSP = 0,
    LC_CAMERA_ORTHO = 1
} lc_camera_type;
typedef enum lc_sensor_fit {
    LC_SENSOR_FIT_AUTO = 0,
    LC_SENSOR_FIT_HORIZONTAL = 1,
    LC_SENSOR_FIT_VERTICAL = 2
} lc_sensor_fit;

typedef struct lc_scene_camera {
    lc_camera_type type;
    float lens;                          /* mm, 1 … 5000 */
    float sensor_width, sensor_height;   /* mm, > 0 */
    lc_sensor_fit sensor_fit;
    float ortho_scale;                   /* > 0 */
    float shift_x, shift_y;
    float clip_start, clip_end;          /* 0 < start < end */
    float location[3];
    float rotation_euler[3];             /* XYZ; ignored when has_look_at */
    bool has_look_at;
    float look_at[3];
} lc_scene_camera;

typedef enum lc_object_type { LC_OBJECT_MESH = 0, LC_OBJECT_LAMP = 1 } lc_object_type;

typedef enum lc_mesh_source {
    LC_MESH_PRIMITIVE = 0,
    LC_MESH_INLINE = 1,
    LC_MESH_FILE = 2
} lc_mesh_source;

typedef struct lc_scene_mesh {
    lc_mesh_source source;
    lc_primitive primitive;         /* LC_MESH_PRIMITIVE: geom's operator parameters */
    /* LC_MESH_INLINE: vertex i is positions[3i … 3i+2]; face f has the indices
     * face_indices[face_starts[f] … face_starts[f+1]-1] (3 or more each). */
    uint32_t vertex_count;
    float *positions;
    uint32_t face_count;
    uint32_t *face_starts;          /* face_count + 1 entries */
    uint32_t *face_indices;
    char *file;                     /* LC_MESH_FILE: path resolved against the scene folder */
    int line, column;               /* the `mesh` node, for import errors (file: scene name) */
} lc_scene_mesh;

typedef struct lc_object {
    char *name;
    lc_object_type type;
    float location[3];
    float rotation_euler[3];        /* XYZ; ignored when has_look_at */
    float scale[3];                 /* no component 0 */
    bool has_look_at;
    float look_at[3];
    uint32_t layers;                /* 20-bit mask */
    /* LC_OBJECT_MESH */
    int material;                   /* index into materials, or -1: the default material */
    bool use_smooth;
    lc_scene_mesh mesh;
    /* LC_OBJECT_LAMP: curve built with lc_curve_update */
    lc_lamp lamp;
} lc_object;

typedef struct lc_anim lc_anim; /* anim.c */

struct lc_scene {
    lc_compat compat;
    char *file;                     /* the name errors cite (the scene path as given) */
    char *folder;                   /* the scene file's folder, for relative file paths */
    lc_render_settings render;
    lc_world world;
    lc_scene_camera camera;
    int material_count;
    lc_material *materials;
    char **material_names;
    lc_material default_material;   /* for meshes without a material */
    int object_count;
    lc_object *objects;
    /* The text and the --set options the scene was built from (src/scene/edit.c rebuilds it
     * with one more for lc_scene_set_*); source is NULL for a scene not loaded from text. */
    char *source;
    size_t source_size;
    char **sets;
    int set_count;
    lc_anim *anim;                  /* NULL without an `animation` section */
    /* A scene read from a .blend (docs/blend.md): what the file is, and what was skipped. */
    char *blend_summary;            /* NULL for a YAML scene */
    char **warnings;
    int warning_count;
};

/* Keeps a copy of the text and sets a scene was built from in it (edit.c); LC_ERROR_NOMEM. */
lc_status lc_scene_keep_source(lc_scene *scene, const char *data, size_t size,
                               const char *const *sets, int set_count, lc_diag *diag);
/* Frees what lc_scene_keep_source kept. */
void lc_scene_free_source(lc_scene *scene);

#endif
