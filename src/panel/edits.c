/* SPDX-License-Identifier: MIT */
#include "panel/edits.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/diag.h"
#include "scene/tree.h"

void lc_edits_free(lc_edits *e)
{
    for (int i = 0; i < e->count; i++) {
        free(e->items[i].key);
        free(e->items[i].value);
    }
    free(e->items);
    e->items = NULL;
    e->count = 0;
}

static char *dup(const char *s)
{
    return strdup(s); /* POSIX 2008 (_POSIX_C_SOURCE) */
}

bool lc_edits_copy(lc_edits *dst, const lc_edits *src)
{
    dst->items = src->count ? calloc((size_t)src->count, sizeof *dst->items) : NULL;
    dst->count = 0;
    if (src->count && !dst->items)
        return false;
    for (int i = 0; i < src->count; i++) {
        lc_edit *d = &dst->items[i];
        d->object = src->items[i].object;
        d->key = dup(src->items[i].key);
        d->value = dup(src->items[i].value);
        dst->count++;
        if (!d->key || !d->value) {
            lc_edits_free(dst);
            return false;
        }
    }
    return true;
}

bool lc_edits_put(lc_edits *e, int object, const char *key, const char *value)
{
    char *v = dup(value);
    if (!v)
        return false;
    for (int i = 0; i < e->count; i++) {
        if (e->items[i].object == object && !strcmp(e->items[i].key, key)) {
            free(e->items[i].value);
            e->items[i].value = v;
            return true;
        }
    }
    char *k = dup(key);
    lc_edit *items = realloc(e->items, (size_t)(e->count + 1) * sizeof *items);
    if (!k || !items) {
        free(k);
        free(v);
        if (items)
            e->items = items;
        return false;
    }
    e->items = items;
    e->items[e->count++] = (lc_edit){object, k, v};
    return true;
}

char **lc_edits_sets(const lc_edits *e, const char *const *names, int *count)
{
    *count = 0;
    char **sets = calloc((size_t)e->count + 1, sizeof *sets);
    if (!sets)
        return NULL;
    for (int i = 0; i < e->count; i++) {
        const lc_edit *ed = &e->items[i];
        char id[32];
        const char *name = names[ed->object];
        if (strchr(name, '.') || strchr(name, '=')) {
            snprintf(id, sizeof id, "%d", ed->object);
            name = id;
        }
        size_t n = strlen(name) + strlen(ed->key) + strlen(ed->value) + 32;
        sets[i] = malloc(n);
        if (!sets[i]) {
            lc_sets_free(sets, i);
            return NULL;
        }
        snprintf(sets[i], n, "objects.%s.lamp.%s=%s", name, ed->key, ed->value);
        (*count)++;
    }
    return sets;
}

void lc_sets_free(char **sets, int count)
{
    if (!sets)
        return;
    for (int i = 0; i < count; i++)
        free(sets[i]);
    free(sets);
}

/* One change of the text: replace [start, end) with text (end == start: an insertion). */
typedef struct patch {
    size_t start, end;
    char *text;
    int order;
} patch;

static int patch_cmp(const void *a, const void *b)
{
    const patch *x = a, *y = b;
    if (x->start != y->start)
        return x->start < y->start ? -1 : 1;
    return x->order - y->order;
}

/* The line's indentation (spaces) of the node at byte `at`. */
static size_t line_start(const char *text, size_t at)
{
    while (at > 0 && text[at - 1] != '\n')
        at--;
    return at;
}

/* Just past the end of the line holding byte `at` (after its '\n', or the end of text). */
static size_t line_end(const char *text, size_t len, size_t at)
{
    while (at < len && text[at] != '\n')
        at++;
    return at < len ? at + 1 : len;
}

static char *format_pair(const char *prefix, const char *key, const char *value, const char *suffix)
{
    size_t n = strlen(prefix) + strlen(key) + strlen(value) + strlen(suffix) + 4;
    char *s = malloc(n);
    if (s)
        snprintf(s, n, "%s%s: %s%s", prefix, key, value, suffix);
    return s;
}

/* The patch that adds `key: value` to the mapping `map` (parsed from text). */
static char *insert_into(const lc_yaml_node *map, const char *text, size_t len, const char *key,
                         const char *value, size_t *at)
{
    if (map->flow) {
        /* before the closing brace */
        size_t close = map->end - 1;
        *at = close;
        while (*at > map->start + 1 && (text[*at - 1] == ' ' || text[*at - 1] == '\t'))
            (*at)--;
        return format_pair(map->count ? ", " : "", key, value, "");
    }
    /* a block mapping: a new line after the last pair, at the first key's column */
    const lc_yaml_node *first = map->items[0];
    size_t indent = first->start - line_start(text, first->start);
    size_t last_end = map->items[2 * map->count - 1]->end;
    if (last_end < map->items[2 * map->count - 2]->end)
        last_end = map->items[2 * map->count - 2]->end;
    *at = line_end(text, len, last_end);
    char pad[256];
    if (indent >= sizeof pad)
        indent = sizeof pad - 1;
    memset(pad, ' ', indent);
    pad[indent] = '\0';
    bool need_break = *at == len && (len == 0 || text[len - 1] != '\n');
    char prefix[260];
    snprintf(prefix, sizeof prefix, "%s%s", need_break ? "\n" : "", pad);
    return format_pair(prefix, key, value, "\n");
}

lc_status lc_edits_splice(const lc_edits *e, const char *text, size_t len, const char *file,
                          char **out, size_t *out_len, lc_diag *diag)
{
    *out = NULL;
    lc_yaml_node *root = NULL;
    lc_status st = lc_yaml_parse(text, len, file, &root, diag);
    if (st != LC_OK)
        return st;
    const lc_yaml_node *objects = lc_yaml_get(root, "objects");
    patch *patches = calloc((size_t)e->count + 1, sizeof *patches);
    int np = 0;
    if (!patches) {
        lc_yaml_free(root);
        return lc_diag_set(diag, LC_ERROR_NOMEM, file, 0, 0, "", "out of memory");
    }
    /* Keys missing from an object without a `lamp` mapping are gathered into one. */
    for (int i = 0; i < e->count && st == LC_OK; i++) {
        const lc_edit *ed = &e->items[i];
        const lc_yaml_node *obj = objects && objects->kind == LC_YAML_SEQUENCE &&
                                          (size_t)ed->object < objects->count
                                      ? objects->items[ed->object]
                                      : NULL;
        if (!obj || obj->kind != LC_YAML_MAPPING || !obj->count || !obj->end) {
            st = lc_diag_set(diag, LC_ERROR_INVALID, file, 0, 0, "objects",
                             "expected object %d in the file; it is not a mapping", ed->object);
            break;
        }
        const lc_yaml_node *lamp = lc_yaml_get(obj, "lamp");
        patch p = {0, 0, NULL, i};
        if (lamp && lamp->kind == LC_YAML_MAPPING && lamp->count && lamp->end) {
            const lc_yaml_node *v = lc_yaml_get(lamp, ed->key);
            if (v && v->end > v->start) {
                p.start = v->start;
                p.end = v->end;
                size_t n = strlen(ed->value) + 1;
                p.text = malloc(n);
                if (p.text)
                    memcpy(p.text, ed->value, n);
            } else if (!v) {
                p.text = insert_into(lamp, text, len, ed->key, ed->value, &p.start);
                p.end = p.start;
            } else {
                st = lc_diag_set(diag, LC_ERROR_INVALID, file, v->line, v->column, ed->key,
                                 "cannot place the new value of an empty `%s`", ed->key);
                break;
            }
        } else if (!lamp) {
            /* gather every key of this object into lamp: {…} */
            bool first = true;
            for (int k = 0; k < i; k++)
                if (e->items[k].object == ed->object)
                    first = false;
            if (!first)
                continue;
            {
                size_t n = 16;
                for (int k = i; k < e->count; k++)
                    if (e->items[k].object == ed->object)
                        n += strlen(e->items[k].key) + strlen(e->items[k].value) + 4;
                char *flow = malloc(n);
                if (!flow)
                    break;
                size_t o = (size_t)snprintf(flow, n, "{");
                for (int k = i; k < e->count; k++)
                    if (e->items[k].object == ed->object)
                        o += (size_t)snprintf(flow + o, n - o, "%s%s: %s", o > 1 ? ", " : "",
                                              e->items[k].key, e->items[k].value);
                snprintf(flow + o, n - o, "}");
                p.text = insert_into(obj, text, len, "lamp", flow, &p.start);
                p.end = p.start;
                free(flow);
            }
        } else {
            st = lc_diag_set(diag, LC_ERROR_INVALID, file, lamp->line, lamp->column, "lamp",
                             "expected `lamp` to be a mapping to save into");
            break;
        }
        if (!p.text) {
            if (st == LC_OK)
                st = lc_diag_set(diag, LC_ERROR_NOMEM, file, 0, 0, "", "out of memory");
            break;
        }
        patches[np++] = p;
    }
    lc_yaml_free(root);
    if (st == LC_OK) {
        qsort(patches, (size_t)np, sizeof *patches, patch_cmp);
        size_t total = len + 1;
        for (int i = 0; i < np; i++)
            total += strlen(patches[i].text);
        char *o = malloc(total);
        if (!o) {
            st = lc_diag_set(diag, LC_ERROR_NOMEM, file, 0, 0, "", "out of memory");
        } else {
            size_t w = 0, r = 0;
            for (int i = 0; i < np; i++) {
                if (patches[i].start < r) { /* overlapping spans cannot happen; be safe */
                    st = lc_diag_set(diag, LC_ERROR_INTERNAL, file, 0, 0, "", "overlapping edits");
                    break;
                }
                memcpy(o + w, text + r, patches[i].start - r);
                w += patches[i].start - r;
                size_t n = strlen(patches[i].text);
                memcpy(o + w, patches[i].text, n);
                w += n;
                r = patches[i].end;
            }
            memcpy(o + w, text + r, len - r);
            w += len - r;
            o[w] = '\0';
            if (st == LC_OK) {
                *out = o;
                *out_len = w;
            } else {
                free(o);
            }
        }
    }
    for (int i = 0; i < np; i++)
        free(patches[i].text);
    free(patches);
    return st;
}
