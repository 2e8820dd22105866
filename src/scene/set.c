/* SPDX-License-Identifier: MIT */
/* --set KEY=VALUE (scene-format.md §8): the value is parsed as its own YAML text and grafted
 * onto the scene tree before validation, so one validator checks everything and the
 * grafted nodes cite "--set:N" and the line:column inside VALUE (load.c turns that into the
 * contract's "--set:N:COL"). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/diag.h"
#include "scene/values.h"

/* Problems with KEY itself are reported at the start of the option. */
static lc_status set_error(lc_diag *diag, const char *src, const char *path, const char *msg)
{
    return lc_diag_set(diag, LC_ERROR_INVALID, src, 1, 1, path, "%s", msg);
}

static lc_yaml_node *find_item(const lc_yaml_node *seq, const char *name)
{
    for (size_t i = 0; i < seq->count; i++) {
        const lc_yaml_node *n = lc_yaml_get(seq->items[i], "name");
        if (n && n->kind == LC_YAML_SCALAR && !strcmp(n->text, name))
            return seq->items[i];
    }
    /* Unnamed lists (curve points, layers) take a 0-based index. */
    char *end = NULL;
    if (name[0] >= '0' && name[0] <= '9') {
        unsigned long i = strtoul(name, &end, 10);
        if (end && !*end && i < seq->count)
            return seq->items[i];
    }
    return NULL;
}

lc_status lc_apply_set(lc_yaml_node **root, const char *set, const char *src, lc_diag *diag)
{
    const char *eq = strchr(set, '=');
    char msg[LC_DIAG_MESSAGE_MAX];
    if (!eq || eq == set) {
        snprintf(msg, sizeof msg, "expected KEY=VALUE; got \"%.200s\"", set);
        return set_error(diag, src, "", msg);
    }
    size_t key_len = (size_t)(eq - set);
    if (key_len >= LC_DIAG_PATH_MAX)
        return set_error(diag, src, "", "expected a KEY shorter than 256 characters");
    char key[LC_DIAG_PATH_MAX];
    memcpy(key, set, key_len);
    key[key_len] = '\0';
    for (size_t i = 0; i < key_len; i++) {
        if (key[i] == '.' && (i == 0 || i + 1 == key_len || key[i + 1] == '.')) {
            snprintf(msg, sizeof msg, "expected a dotted KEY (a.b.c); got \"%s\"", key);
            return set_error(diag, src, "", msg);
        }
    }

    const char *value_text = eq + 1;
    lc_yaml_node *value = NULL;
    lc_status st = lc_yaml_parse(value_text, strlen(value_text), src, &value, diag);
    if (st != LC_OK)
        return st;
    if (!value && !(value = lc_yaml_new_scalar("", src, 1, 1)))
        return lc_diag_set(diag, LC_ERROR_NOMEM, src, 1, 1, key, "out of memory");

    if (!*root && !(*root = lc_yaml_new(LC_YAML_MAPPING, src, 1, 1))) {
        lc_yaml_free(value);
        return lc_diag_set(diag, LC_ERROR_NOMEM, src, 1, 1, key, "out of memory");
    }
    lc_yaml_node *cur = *root;
    char path[LC_DIAG_PATH_MAX] = "";
    char *seg = key;
    for (;;) {
        char *dot = strchr(seg, '.');
        if (dot)
            *dot = '\0';
        bool last = !dot;
        char seg_path[LC_DIAG_PATH_MAX];
        lc_path_key(seg_path, path, seg);
        if (cur->kind == LC_YAML_SEQUENCE) {
            lc_yaml_node *item = find_item(cur, seg);
            if (!item) {
                lc_yaml_free(value);
                snprintf(msg, sizeof msg, "expected the name of an item of `%s`; got \"%s\"", path, seg);
                return set_error(diag, src, seg_path, msg);
            }
            if (last) {
                for (size_t i = 0; i < cur->count; i++) {
                    if (cur->items[i] == item) {
                        lc_yaml_free(item);
                        cur->items[i] = value;
                    }
                }
                return LC_OK;
            }
            cur = item;
        } else if (cur->kind == LC_YAML_MAPPING) {
            size_t found = cur->count;
            for (size_t i = 0; i < cur->count; i++) {
                const lc_yaml_node *k = cur->items[2 * i];
                if (k->kind == LC_YAML_SCALAR && !strcmp(k->text, seg))
                    found = i;
            }
            if (found < cur->count) {
                if (last) {
                    lc_yaml_free(cur->items[2 * found + 1]);
                    cur->items[2 * found + 1] = value;
                    return LC_OK;
                }
                cur = cur->items[2 * found + 1];
            } else {
                /* The two named lists cannot be created by naming an item in them. */
                if (!last && cur == *root && (!strcmp(seg, "objects") || !strcmp(seg, "materials"))) {
                    lc_yaml_free(value);
                    char *item = dot + 1, *next_dot = strchr(item, '.');
                    if (next_dot)
                        *next_dot = '\0';
                    char item_path[LC_DIAG_PATH_MAX];
                    lc_path_key(item_path, seg_path, item);
                    snprintf(msg, sizeof msg, "expected the name of an item of `%s`; got \"%s\" (the scene has no %s)", seg, item, seg);
                    return set_error(diag, src, item_path, msg);
                }
                lc_yaml_node *k = lc_yaml_new_scalar(seg, src, 1, 1);
                lc_yaml_node *v = last ? value : lc_yaml_new(LC_YAML_MAPPING, src, 1, 1);
                if (!k || !v || !lc_yaml_map_append(cur, k, v)) {
                    lc_yaml_free(k);
                    if (v != value)
                        lc_yaml_free(v);
                    lc_yaml_free(value);
                    return lc_diag_set(diag, LC_ERROR_NOMEM, src, 1, 1, key, "out of memory");
                }
                if (last)
                    return LC_OK;
                cur = v;
            }
        } else {
            lc_yaml_free(value);
            snprintf(msg, sizeof msg, "expected `%s` to be a mapping or a list to set `%s` in; got a single value", path, seg);
            return set_error(diag, src, seg_path, msg);
        }
        snprintf(path, sizeof path, "%s", seg_path);
        seg = dot + 1;
    }
}
