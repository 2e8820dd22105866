/* SPDX-License-Identifier: MIT */
/* The lamp keys as the panel shows them (docs/panel.md): Blender's label, panel, order,
 * ranges and steps for each release, next to the validator's key table (lamp_keys.c), so
 * `lucerna panel` serves its controls from here and a new key needs one row, not a second
 * list in JavaScript. tests/unit/test_lamp_schema.c checks this table against the
 * validator: every key has a row, and every hard range is exactly what loading accepts. */
#ifndef LC_SCENE_LAMP_SCHEMA_H
#define LC_SCENE_LAMP_SCHEMA_H

#include <stdbool.h>
#include <stddef.h>

#include "lucerna/lamp.h"

typedef enum lc_ui_kind {
    LC_UI_FLOAT, LC_UI_INT, LC_UI_BOOL, LC_UI_ENUM, LC_UI_COLOR, LC_UI_CURVE
} lc_ui_kind;

/* How the page draws a control. */
typedef enum lc_field_widget {
    LC_WIDGET_NUMBER, LC_WIDGET_SLIDER, LC_WIDGET_TOGGLE, LC_WIDGET_MENU, LC_WIDGET_ROW,
    LC_WIDGET_COLOR, LC_WIDGET_CURVE
} lc_field_widget;

typedef struct lc_field_ui {
    const char *label;      /* Blender's label; NULL: not in this release's panels */
    const char *panel;      /* "Preview", "Lamp", "Shadow", "Falloff Curve" */
    int order;              /* top to bottom within the panel */
    lc_field_widget widget;
    bool inverted;          /* the control shows !value (2.49's No Diffuse / No Specular) */
    double soft_min, soft_max; /* drag and arrow range */
    double step;            /* one arrow click (Ctrl-drag snaps are derived from the range) */
    int decimals;
    const char *show_if;    /* "key=NAME|NAME" or "key!=NAME": shown only then; NULL always */
} lc_field_ui;

typedef struct lc_lamp_ui_field {
    const char *key;        /* the key of a scene's `lamp` mapping */
    lc_ui_kind kind;
    size_t offset;          /* of the value in lc_lamp */
    double hard_min, hard_max; /* what the validator accepts (min_open: > hard_min) */
    bool min_open;
    int enum_base;          /* unused: enum values map through the key table (lc_lamp_enum_index) */
    const char *tip;
    lc_field_ui ui[2];      /* by lc_compat */
} lc_lamp_ui_field;

/* The rows, in the validator's key order; *count gets their number. */
const lc_lamp_ui_field *lc_lamp_ui_fields(int *count);
const lc_lamp_ui_field *lc_lamp_ui_find(const char *key);

/* From lamp_keys.c: the validator's keys (NULL-terminated) and an enum key's names for a
 * release (also "handle_types" and "extend" of falloff_curve); NULL for other keys. */
const char *const *lc_lamp_key_names(void);
const char *const *lc_lamp_enum_names(const char *key, lc_compat compat);
/* The lamp types (bits 1 << lc_lamp_type) whose panels show `key`: the masks of its entries
 * in the key table, leaving out an area alias (an OWN entry next to a plain one). */
unsigned lc_lamp_key_types(const char *key);
/* The index in the key table's names of an enum key's stored value; -1 if none. */
int lc_lamp_enum_index(const char *key, int value);

#endif
