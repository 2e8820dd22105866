/* The keys of a scene file (scene-format.md §3–§7) as tables: one entry per key, in the
 * documented order, with its type, range and place in the scene model. The loader reads
 * the plain entries with lc_get_fields and the scene writer (write.c) writes them with the
 * same table, so a key, its order and its enum names live here and nowhere else. Entries
 * marked LC_FIELD_OWN_READ / LC_FIELD_OWN_WRITE are read / written by the section's own
 * code (look_at, names, meshes, the falloff curve, …). */
#ifndef LC_SCENE_FIELDS_H
#define LC_SCENE_FIELDS_H

#include <stddef.h>

#include "scene/values.h"

typedef enum lc_field_kind {
    LC_FIELD_FLOAT,  /* float */
    LC_FIELD_FLOAT3, /* float[3] */
    LC_FIELD_INT,    /* int, lo … hi */
    LC_FIELD_UINT32, /* uint32_t, lo … hi */
    LC_FIELD_BOOL,   /* bool */
    LC_FIELD_ENUM,   /* an int-sized enum: names[i] stores values[i] (i when values is NULL) */
    LC_FIELD_LAYERS, /* uint32_t layer mask, written as a list of layer numbers */
    LC_FIELD_OTHER   /* the section's own code reads and writes it */
} lc_field_kind;

enum {
    LC_FIELD_OWN_READ = 1,  /* lc_get_fields skips it */
    LC_FIELD_OWN_WRITE = 2, /* the writer asks the section's code */
    LC_FIELD_OWN = 3
};

typedef struct lc_field {
    const char *name; /* NULL ends a table */
    lc_field_kind kind;
    int flags;         /* LC_FIELD_OWN_* */
    unsigned mask;     /* objects: 1 << lc_object_type; primitives: 1 << lc_primitive_type */
    size_t offset;     /* into the section's struct */
    lc_range range;    /* FLOAT, FLOAT3 */
    long long lo, hi;  /* INT, UINT32 */
    const char *const *names; /* ENUM, NULL-terminated */
    const int *values;        /* ENUM */
} lc_field;

/* Sections, in file order. */
extern const lc_field lc_top_fields[];      /* format, compat, render, …, objects */
extern const lc_field lc_render_fields[];   /* lc_render_settings */
extern const lc_field lc_world_fields[];    /* lc_world */
extern const lc_field lc_camera_fields[];   /* lc_scene_camera */
extern const lc_field lc_material_fields[]; /* name + lc_material */
extern const lc_field lc_object_fields[];   /* lc_object; mask = object types */
extern const lc_field lc_primitive_fields[];/* lc_primitive; mask = primitive types */
extern const lc_field lc_lamp_fields[];     /* lc_lamp */
extern const lc_field lc_curve_fields[];    /* lc_curve (all own) */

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

enum { LC_FIELDS_MAX = 64 };

/* The names of the entries of `fields` whose mask has a bit of `mask` (all entries for
 * mask ~0u), NULL-terminated, into names[LC_FIELDS_MAX + 1]. */
void lc_field_names(const lc_field *fields, unsigned mask, const char **names);

/* lc_check_keys with the names of lc_field_names(fields, mask). */
bool lc_check_fields(lc_load_ctx *c, const lc_yaml_node *map, const char *path,
                     const lc_field *fields, unsigned mask);

/* Reads every entry of `fields` (with a bit of `mask`, without LC_FIELD_OWN_READ) present in
 * `map` into the struct at `base`, in table order; absent keys keep their value. */
bool lc_get_fields(lc_load_ctx *c, const lc_yaml_node *map, const char *path,
                   const lc_field *fields, unsigned mask, void *base);

#endif
