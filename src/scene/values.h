/* SPDX-License-Identifier: MIT */
/* Typed reads of lc_yaml_node values with scene-format.md §2 diagnostics. Every reader
 * returns false after recording the first error in the context's diag; a key that is
 * absent leaves the output untouched (it keeps its default). */
#ifndef LC_SCENE_VALUES_H
#define LC_SCENE_VALUES_H

#include <stdbool.h>
#include <stdint.h>

#include "lucerna/lamp.h"
#include "scene/tree.h"

typedef struct lc_load_ctx {
    lc_diag *diag;
    const char *file; /* cited (at 1:1) by errors that have no node, e.g. an empty scene */
    lc_compat compat;
    lc_status status; /* LC_OK until the first error */
} lc_load_ctx;

/* A closed, half-open or open interval; ±HUGE_VAL for no bound. */
typedef struct lc_range {
    double lo, hi;
    bool lo_open, hi_open;
} lc_range;

extern const lc_range LC_RANGE_ANY, LC_RANGE_NONNEG, LC_RANGE_POS, LC_RANGE_UNIT;

/* "parent.key" (or "key" when parent is empty) into out[LC_DIAG_PATH_MAX]. */
void lc_path_key(char *out, const char *parent, const char *key);
/* "parent[index]". */
void lc_path_index(char *out, const char *parent, size_t index);

bool lc_fail(lc_load_ctx *c, const lc_yaml_node *at, const char *path, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;
bool lc_fail_nomem(lc_load_ctx *c, const lc_yaml_node *at, const char *path);

/* A short rendering of a value for "got …": 2.5, true, null, "text", a mapping, a list of 3
 * items. */
void lc_describe(const lc_yaml_node *node, char *out, size_t size);

/* A mapping whose keys are all in `keys` (NULL-terminated), none twice; an unknown key is
 * reported with the nearest known one. */
bool lc_expect_map(lc_load_ctx *c, const lc_yaml_node *node, const char *path);
bool lc_check_keys(lc_load_ctx *c, const lc_yaml_node *map, const char *path,
                   const char *const *keys);
/* A required key: reported at the mapping when missing. */
bool lc_require(lc_load_ctx *c, const lc_yaml_node *map, const char *path, const char *key,
                const lc_yaml_node **out);

/* Numbers follow the YAML 1.2 core schema (plain scalars only). */
bool lc_scalar_number(const lc_yaml_node *node, double *out);

bool lc_read_float(lc_load_ctx *c, const lc_yaml_node *node, const char *path, lc_range range,
                   float *out);
bool lc_read_int(lc_load_ctx *c, const lc_yaml_node *node, const char *path, long long lo,
                 long long hi, long long *out);
bool lc_read_bool(lc_load_ctx *c, const lc_yaml_node *node, const char *path, bool *out);
/* One of `names` (NULL-terminated); *out is its index. */
bool lc_read_enum(lc_load_ctx *c, const lc_yaml_node *node, const char *path,
                  const char *const *names, int *out);
bool lc_read_name(lc_load_ctx *c, const lc_yaml_node *node, const char *path,
                  const char **out);
/* A list of exactly n numbers, each in range. */
bool lc_read_floats(lc_load_ctx *c, const lc_yaml_node *node, const char *path, int n,
                    lc_range range, float *out);
/* A non-empty list of layer numbers 0 … 19, as a bit mask. */
bool lc_read_layers(lc_load_ctx *c, const lc_yaml_node *node, const char *path, uint32_t *out);

/* The key-level forms: look `key` up in `map` and read it if present. */
bool lc_get_float(lc_load_ctx *c, const lc_yaml_node *map, const char *path, const char *key,
                  lc_range range, float *out);
bool lc_get_int(lc_load_ctx *c, const lc_yaml_node *map, const char *path, const char *key,
                long long lo, long long hi, int *out);
bool lc_get_bool(lc_load_ctx *c, const lc_yaml_node *map, const char *path, const char *key,
                 bool *out);
bool lc_get_enum(lc_load_ctx *c, const lc_yaml_node *map, const char *path, const char *key,
                 const char *const *names, int *out);
bool lc_get_floats(lc_load_ctx *c, const lc_yaml_node *map, const char *path, const char *key,
                   int n, lc_range range, float *out);
bool lc_get_layers(lc_load_ctx *c, const lc_yaml_node *map, const char *path, const char *key,
                   uint32_t *out);

/* The scene's `lamp` mapping onto *lamp (whose values are the defaults); builds the curve. */
bool lc_parse_lamp(lc_load_ctx *c, const lc_yaml_node *map, const char *path, lc_lamp *lamp);

/* Grafts one "KEY=VALUE" option onto *root (created as a mapping when NULL). `src` names the
 * option ("--set:N") and must outlive the tree. */
lc_status lc_apply_set(lc_yaml_node **root, const char *set, const char *src, lc_diag *diag);

#endif
