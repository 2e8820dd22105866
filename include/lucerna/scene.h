/* SPDX-License-Identifier: MIT */
/* Lucerna — scenes: loading, --set overrides and validation (scene-format.md §1–§7).
 *
 * A scene is loaded from YAML or JSON, the --set overrides are grafted onto the parsed
 * tree, and the result is validated as a whole; a scene that loads is complete and valid
 * (every default filled in, every lamp curve built). Errors go into the caller's lc_diag
 * as "file:line:column: error: key.path: expected …; got …" (lc_diag_format), where file is
 * the scene path as given, or "--set" with line N for the N-th override (the column counted in
 * its VALUE text). Every non-OK status from a loading function is a problem with the scene
 * or a file it references (the CLI's exit status 2): LC_ERROR_IO when the scene file
 * cannot be read, LC_ERROR_NOMEM when memory ran out, LC_ERROR_INVALID otherwise. Mesh
 * files are only checked to open; importing them is the caller's job.
 *
 * The loaders never print, never abort, never recurse without bound, and free everything
 * they allocated on every error path. A loaded lc_scene is immutable: any number of threads
 * may read it at once. */
#ifndef LUCERNA_SCENE_H
#define LUCERNA_SCENE_H

#include <stddef.h>

#include "lucerna/lamp.h"
#include "lucerna/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Everything this header declares is the library's exported API (-fvisibility=hidden
 * hides the rest; tests/abi/lucerna.symbols lists what is exported). */
#if defined(__GNUC__)
#pragma GCC visibility push(default)
#endif

typedef struct lc_scene lc_scene;

/* Loads the scene file `path`, applies `sets` ("KEY=VALUE" strings, `set_count` of them,
 * in order; a later one wins) and validates. On success *out owns a new scene (free with
 * lc_scene_destroy); on failure *out is NULL and diag (which may be NULL) says why.
 * KEY is a dotted path whose list items are named by their `name`
 * (objects.Lamp.lamp.distance) or, failing that, by a 0-based index; a missing mapping key
 * is created with its parent mappings, a missing list item is an error. VALUE is a YAML
 * scalar or flow value ([1, 0, 0], {points: [[0, 1], [1, 0]]}). */
lc_status lc_scene_load(const char *path, const char *const *sets, int set_count,
                        lc_scene **out, lc_diag *diag);

/* For a scene read from a .blend: a line saying which Blender version, pointer size, byte
 * order and compression the file has and which scene was read; NULL for a YAML scene. */
const char *lc_scene_source(const lc_scene *scene);
/* What the loader skipped or changed, one line each: the .blend reader's (what a file has that
 * Lucerna does not render) and the animation's ("scene.yaml:12:9: warning: animation[0]…
 * drivers are not supported…"). What a lamp asks for that is not rendered: lc_scene_warnings. */
int lc_scene_warning_count(const lc_scene *scene);
const char *lc_scene_warning(const lc_scene *scene, int index);
/* As lc_scene_load; a .blend file (recognised by its bytes, docs/blend.md) gives its scene
 * named `blend_scene`, or its current scene when that is NULL. A YAML scene with a
 * non-NULL `blend_scene` is an error. */
lc_status lc_scene_load_named(const char *path, const char *blend_scene,
                              const char *const *sets, int set_count, lc_scene **out,
                              lc_diag *diag);

/* As lc_scene_load from NUL-terminated text; `name_for_diags` is the file name errors cite
 * and the base of relative mesh file paths (its folder; the current folder if it has no
 * '/'). */
lc_status lc_scene_load_string(const char *text, const char *name_for_diags,
                               const char *const *sets, int set_count, lc_scene **out,
                               lc_diag *diag);

/* As lc_scene_load_string from `size` bytes that need not be NUL-terminated (fuzzing). */
lc_status lc_scene_load_memory(const void *data, size_t size, const char *name_for_diags,
                               const char *const *sets, int set_count, lc_scene **out,
                               lc_diag *diag);

/* Frees a scene; NULL is a no-op. */
void lc_scene_destroy(lc_scene *scene);

/* The scene's `compat`. */
lc_compat lc_scene_compat(const lc_scene *scene);

/* The output image size: max(1, floor(resolution × percentage / 100)) per axis. */
void lc_scene_output_size(const lc_scene *scene, int *width, int *height);

/* render.threads (0 = all cores). */
int lc_scene_threads(const lc_scene *scene);

/* Objects in file order; names are owned by the scene. */
int lc_scene_object_count(const lc_scene *scene);
const char *lc_scene_object_name(const lc_scene *scene, int index);

/* The lamp of the LAMP object named `name`, or NULL if there is none (or the object is a
 * mesh). The pointer lives as long as the scene; its curve is built. */
const lc_lamp *lc_scene_find_lamp(const lc_scene *scene, const char *name);

/* What the scene asks for that is not rendered (buffer shadows, spot halos, BI's NaN cases),
 * one line per lamp ("lamp \"Spot\": …\n"), written to buf (truncated to size, always
 * NUL-terminated when size > 0; buf may be NULL). Returns the number of lines. */
int lc_scene_warnings(const lc_scene *scene, char *buf, size_t size);

/* ---- writing (scene-format.md, "Converted files") ----
 *
 * The writer turns a loaded scene back into a complete lucerna/1 file: `format`, `compat`
 * and every section with every key, in the order scene-format.md lists them, defaults
 * written out, floats in the shortest decimal that reads back to the same bits. Loading the
 * output gives the same scene, so it renders bit for bit the same image, and writing that
 * scene again gives the same text. Names are double-quoted (JSON escapes); inline meshes stay
 * inline (one vertex or face per line), primitives stay primitives, and a mesh file is
 * referenced by a path relative to the output file's folder. */

typedef enum lc_scene_syntax {
    LC_SCENE_SYNTAX_AUTO = 0, /* lc_scene_write: JSON for a path ending in .json (any case),
                               * else YAML; lc_scene_write_memory: YAML */
    LC_SCENE_SYNTAX_YAML = 1,
    LC_SCENE_SYNTAX_JSON = 2
} lc_scene_syntax;

typedef struct lc_scene_write_options {
    lc_scene_syntax syntax;
    /* YAML only: text written first, each of its lines as a "# " comment; NULL for none.
     * (JSON has no comments.) */
    const char *comment;
    /* lc_scene_write_memory only: the folder mesh file paths are made relative to (the
     * folder the text will be saved in); NULL or "" = the current folder. lc_scene_write
     * uses the output file's folder. */
    const char *mesh_folder;
} lc_scene_write_options;

/* All zero: AUTO syntax, no comment, the current folder. */
void lc_scene_write_options_init(lc_scene_write_options *options);

/* Writes `scene` to `path`: the text goes to a temporary file beside it that is renamed over
 * `path` when complete, so `path` is either untouched or the whole new file, never a part.
 * `options` may be NULL (the defaults). Returns LC_ERROR_IO when the file or its folder
 * cannot be written (or a mesh file the scene references no longer resolves),
 * LC_ERROR_NOMEM, or LC_ERROR_INTERNAL if the scene holds a value the writer cannot name;
 * diag (may be NULL) says why. The scene is only read: any number of threads may write the
 * same scene at once, to different paths. */
lc_status lc_scene_write(const lc_scene *scene, const char *path,
                         const lc_scene_write_options *options, lc_diag *diag);

/* As lc_scene_write into memory: on success *text is a new NUL-terminated buffer of *size
 * bytes (without the NUL) that the caller frees with free(); on failure *text is NULL and
 * *size 0. */
lc_status lc_scene_write_memory(const lc_scene *scene, const lc_scene_write_options *options,
                                char **text, size_t *size, lc_diag *diag);

/* Parses a compat value: "2.49" or "2.79" (also "2.490" and the like: compared as numbers).
 * Returns LC_ERROR_INVALID for anything else, leaving *out alone. */
lc_status lc_compat_parse(const char *text, lc_compat *out);

/* Applies "KEY=VALUE" overrides to `lamp` as if they were keys of a scene's `lamp`
 * mapping (distance=10, falloff_curve={points: [[0,1],[1,0]], handle_types: [AUTO,
 * VECTOR]}, falloff_curve.extend=HORIZONTAL), validated exactly like one; keys not named
 * keep their value in *lamp. Errors cite "--set:N:COL" (file "--set", line N). On success the curve is rebuilt; on
 * failure *lamp is unchanged. */
lc_status lc_lamp_apply_sets(lc_lamp *lamp, lc_compat compat, const char *const *sets,
                             int set_count, lc_diag *diag);

#if defined(__GNUC__)
#pragma GCC visibility pop
#endif

#ifdef __cplusplus
}
#endif
#endif
