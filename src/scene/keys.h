/* The keys of a scene file (scene-format.md §3–§7) as tables: one entry per key, in the
 * documented order, with its type, range and place in the scene model. The loader reads
 * the plain entries with lc_get_keys and the scene writer (write.c) writes them with the
 * same table, so a key, its order and its enum names live here and nowhere else. Entries
 * marked LC_KEY_OWN_READ / LC_KEY_OWN_WRITE are read / written by the section's own
 * code (look_at, names, meshes, the falloff curve, …). */
#ifndef LC_SCENE_KEYS_H
#define LC_SCENE_KEYS_H

#include <stddef.h>

#include "scene/values.h"

typedef enum lc_key_kind {
    LC_KEY_FLOAT,  /* float */
    LC_KEY_FLOAT3, /* float[3] */
    LC_KEY_INT,    /* int, lo … hi */
    LC_KEY_UINT32, /* uint32_t, lo … hi */
    LC_KEY_BOOL,   /* bool */
    LC_KEY_ENUM,   /* an int-sized enum: names[i] stores values[i] (i when values is NULL) */
    LC_KEY_LAYERS, /* uint32_t layer mask, written as a list of layer numbers */
    LC_KEY_OTHER   /* the section's own code reads and writes it */
} lc_key_kind;

enum {
    LC_KEY_OWN_READ = 1,  /* lc_get_keys skips it */
    LC_KEY_OWN_WRITE = 2, /* the writer asks the section's code */
    LC_KEY_OWN = 3
};

typedef struct lc_scene_key {
    const char *name; /* NULL ends a table */
    lc_key_kind kind;
    int flags;         /* LC_KEY_OWN_* */
    unsigned mask;     /* objects: 1 << lc_object_type; primitives: 1 << lc_primitive_type */
    size_t offset;     /* into the section's struct */
    lc_range range;    /* FLOAT, FLOAT3 */
    long long lo, hi;  /* INT, UINT32 */
    const char *const *names; /* ENUM, NULL-terminated */
    const int *values;        /* ENUM */
} lc_scene_key;

/* Sections, in file order. */
extern const lc_scene_key lc_keys_top[];      /* format, compat, render, …, objects */
extern const lc_scene_key lc_keys_render[];   /* lc_render_settings */
extern const lc_scene_key lc_keys_world[];    /* lc_world */
extern const lc_scene_key lc_keys_camera[];   /* lc_scene_camera */
extern const lc_scene_key lc_keys_material[]; /* name + lc_material */
extern const lc_scene_key lc_keys_object[];   /* lc_object; mask = object types */
extern const lc_scene_key lc_keys_primitive[];/* lc_primitive; mask = primitive types */
extern const lc_scene_key lc_keys_lamp[];     /* lc_lamp */
extern const lc_scene_key lc_keys_curve[];    /* lc_curve (all own) */

/* Mesh forms other than a primitive, and the union reported when none is given. */
extern const char *const lc_inline_mesh_keys[];
extern const char *const lc_file_mesh_keys[];
extern const char *const lc_any_mesh_keys[];

/* Enum names, index order = the model's values (unless a field gives values). */
extern const char *const lc_object_type_names[];   /* lc_object_type */
extern const char *const lc_primitive_names[];     /* lc_primitive_type */
extern const char *const lc_handle_names[];        /* lc_handle */
extern const char *const lc_handle_names_249[];
extern const char *const lc_falloff_names_249[];
extern const char *const lc_extend_names[];        /* lc_extend */

enum { LC_KEYS_MAX = 64 };

/* The names of the entries of `fields` whose mask has a bit of `mask` (all entries for
 * mask ~0u), NULL-terminated, into names[LC_KEYS_MAX + 1]. */
void lc_key_names(const lc_scene_key *fields, unsigned mask, const char **names);

/* lc_check_keys with the names of lc_key_names(fields, mask). */
bool lc_check_key_table(lc_load_ctx *c, const lc_yaml_node *map, const char *path,
                        const lc_scene_key *fields, unsigned mask);

/* Reads every entry of `fields` (with a bit of `mask`, without LC_KEY_OWN_READ) present in
 * `map` into the struct at `base`, in table order; absent keys keep their value. */
bool lc_get_keys(lc_load_ctx *c, const lc_yaml_node *map, const char *path,
                 const lc_scene_key *fields, unsigned mask, void *base);

#endif
