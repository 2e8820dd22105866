/* SPDX-License-Identifier: MIT */
/* A .blend file as a Lucerna scene document (docs/blend.md): the same YAML tree the YAML
 * loader validates (scene/tree.h), so --set, validation, defaults and errors are one code
 * path. Node positions are replaced by a label naming the block (code, index, file offset)
 * and the object, carried in each node's `file` with line 0. */
#ifndef LC_BLEND_BLEND_H
#define LC_BLEND_BLEND_H

#include <stdbool.h>
#include <stddef.h>

#include "lucerna/status.h"
#include "scene/tree.h"

bool lc_blend_detect(const void *data, size_t size);

typedef struct lc_blend_doc {
    lc_yaml_node *root;
    char **warnings;      /* "object \"Cube\": modifier Subsurf not applied (rendered unmodified)" */
    int warning_count;
    char *summary;        /* "Blender 2.79 file (v279.0, 64-bit little-endian, gzip), scene \"Scene\"" */
    char **labels;        /* the nodes' `file` strings */
    size_t label_count, label_capacity;
    char **warn_store;
    int warning_capacity;
} lc_blend_doc;

/* Reads `size` bytes of a .blend (raw, gzip or zstd) into a scene document. `scene` names
 * the scene to read (NULL: the file's current one). On failure fills diag ("FILE: error:
 * CODE block #I at file offset O: …"). */
lc_status lc_blend_read(const void *data, size_t size, const char *file, const char *scene,
                        lc_blend_doc *out, lc_diag *diag);
/* Frees the tree, the labels and the warnings. */
void lc_blend_doc_free(lc_blend_doc *doc);

#endif
