/* SPDX-License-Identifier: MIT */
/* The panel's edits: one YAML value per (lamp object, lamp key), turned into the --set lines
 * the CLI accepts, and spliced into the scene file's bytes by Save. */
#ifndef LC_PANEL_EDITS_H
#define LC_PANEL_EDITS_H

#include <stdbool.h>
#include <stddef.h>

#include "lucerna/status.h"

typedef struct lc_edit {
    int object;  /* index in the scene's objects */
    char *key;   /* a lamp key (lamp_schema.h) */
    char *value; /* YAML text, as after `=` in --set */
} lc_edit;

typedef struct lc_edits {
    lc_edit *items;
    int count;
} lc_edits;

void lc_edits_free(lc_edits *e);
bool lc_edits_copy(lc_edits *dst, const lc_edits *src);
/* Replaces the value of (object, key), or appends it. */
bool lc_edits_put(lc_edits *e, int object, const char *key, const char *value);

/* "objects.NAME.lamp.KEY=VALUE" lines (the object's index stands for a name with a dot).
 * names[i] is object i's name. The strings are malloc'ed; free with lc_sets_free. */
char **lc_edits_sets(const lc_edits *e, const char *const *names, int *count);
void lc_sets_free(char **sets, int count);

/* The scene text with each edit's value spliced over the old value's bytes, or inserted as
 * a new key with the mapping's indentation (flow mappings get ", key: value"); every other
 * byte is kept. *out is malloc'ed and NUL-terminated. */
lc_status lc_edits_splice(const lc_edits *e, const char *text, size_t len, const char *file,
                          char **out, size_t *out_len, lc_diag *diag);

#endif
