/* SPDX-License-Identifier: MIT */
/* A small owned YAML tree with 1-based source positions, built from libfyaml's event
 * stream. The loader validates this tree rather than libfyaml's document because
 * libfyaml 0.7 exposes no marks for collection nodes, and because --set grafts nodes
 * parsed from another text (whose positions must keep pointing into that text). */
#ifndef LC_SCENE_TREE_H
#define LC_SCENE_TREE_H

#include <stdbool.h>
#include <stddef.h>

#include "lucerna/status.h"

typedef enum lc_yaml_kind { LC_YAML_SCALAR, LC_YAML_SEQUENCE, LC_YAML_MAPPING } lc_yaml_kind;

typedef struct lc_yaml_node lc_yaml_node;
struct lc_yaml_node {
    lc_yaml_kind kind;
    const char *file; /* borrowed: the scene name or "--set:N", owned by the loader */
    int line, column; /* 1-based */
    char *text;       /* scalar text (NUL-terminated, escapes resolved) */
    size_t length;    /* bytes in text (may hold NULs from \0 escapes) */
    bool plain;       /* an unquoted scalar: may be a number, bool or null */
    /* sequence: items[0 … count-1]; mapping: keys items[2i], values items[2i+1] */
    lc_yaml_node **items;
    size_t count, capacity; /* count = items for a sequence, pairs for a mapping */
};

enum { LC_YAML_MAX_DEPTH = 64 };

/* Parses one YAML document from data[0 … size). On failure fills diag (file:line:column of
 * the syntax error) and returns non-OK; *out is NULL. An empty stream gives a NULL root
 * with LC_OK. `file` must outlive the tree. */
lc_status lc_yaml_parse(const char *data, size_t size, const char *file, lc_yaml_node **out,
                        lc_diag *diag);

void lc_yaml_free(lc_yaml_node *node);

lc_yaml_node *lc_yaml_new(lc_yaml_kind kind, const char *file, int line, int column);
lc_yaml_node *lc_yaml_new_scalar(const char *text, const char *file, int line, int column);
/* Appends an item (sequence) or a key and a value (mapping); false on out of memory, in
 * which case nothing was taken. */
bool lc_yaml_append(lc_yaml_node *seq, lc_yaml_node *item);
bool lc_yaml_map_append(lc_yaml_node *map, lc_yaml_node *key, lc_yaml_node *value);

/* A plain-or-quoted scalar key's value in a mapping, or NULL. */
lc_yaml_node *lc_yaml_get(const lc_yaml_node *map, const char *key);
/* A plain null (`~`, `null`, empty). */
bool lc_yaml_is_null(const lc_yaml_node *node);

#endif
