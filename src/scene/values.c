/* SPDX-License-Identifier: MIT */
#include "scene/values.h"

#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/diag.h"

const lc_range LC_RANGE_ANY = {-HUGE_VAL, HUGE_VAL, false, false};
const lc_range LC_RANGE_NONNEG = {0.0, HUGE_VAL, false, false};
const lc_range LC_RANGE_POS = {0.0, HUGE_VAL, true, false};
const lc_range LC_RANGE_UNIT = {0.0, 1.0, false, false};

void lc_path_key(char *out, const char *parent, const char *key)
{
    if (parent && parent[0])
        snprintf(out, LC_DIAG_PATH_MAX, "%s.%s", parent, key);
    else
        snprintf(out, LC_DIAG_PATH_MAX, "%s", key);
}

void lc_path_index(char *out, const char *parent, size_t index)
{
    snprintf(out, LC_DIAG_PATH_MAX, "%s[%zu]", parent, index);
}

bool lc_fail(lc_load_ctx *c, const lc_yaml_node *at, const char *path, const char *fmt, ...)
{
    char message[LC_DIAG_MESSAGE_MAX];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(message, sizeof message, fmt, ap);
    va_end(ap);
    if (c->status == LC_OK)
        c->status = LC_ERROR_INVALID;
    lc_diag_set(c->diag, LC_ERROR_INVALID, at ? at->file : c->file, at ? at->line : 1,
                at ? at->column : 1, path, "%s", message);
    return false;
}

bool lc_fail_nomem(lc_load_ctx *c, const lc_yaml_node *at, const char *path)
{
    c->status = LC_ERROR_NOMEM;
    lc_diag_set(c->diag, LC_ERROR_NOMEM, at ? at->file : c->file, at ? at->line : 0,
                at ? at->column : 0, path, "out of memory");
    return false;
}

static bool is_bool_text(const char *t, bool *value)
{
    if (!strcmp(t, "true") || !strcmp(t, "True") || !strcmp(t, "TRUE")) {
        *value = true;
        return true;
    }
    if (!strcmp(t, "false") || !strcmp(t, "False") || !strcmp(t, "FALSE")) {
        *value = false;
        return true;
    }
    return false;
}

/* Copies at most 48 characters of `text`, control bytes and quotes escaped, so that a
 * diagnostic stays one readable line whatever the input holds. */
static void sanitize(const char *text, size_t length, char *out, size_t size)
{
    size_t o = 0, shown = 0;
    for (size_t i = 0; i < length && o + 8 < size; i++) {
        unsigned char ch = (unsigned char)text[i];
        if (shown >= 48) {
            memcpy(out + o, "...", 3);
            o += 3;
            break;
        }
        if ((ch & 0xC0) != 0x80)
            shown++;
        if (ch < 0x20 || ch == 0x7F || ch == '"' || ch == '\\') {
            o += (size_t)snprintf(out + o, size - o, ch == '"' ? "\\\"" : ch == '\\' ? "\\\\" : "\\x%02X", ch);
        } else {
            out[o++] = (char)ch;
        }
    }
    out[o] = '\0';
}

void lc_describe(const lc_yaml_node *node, char *out, size_t size)
{
    if (!node) {
        snprintf(out, size, "nothing");
        return;
    }
    switch (node->kind) {
    case LC_YAML_MAPPING:
        snprintf(out, size, node->count ? "a mapping" : "an empty mapping");
        return;
    case LC_YAML_SEQUENCE:
        if (node->count == 1)
            snprintf(out, size, "a list of 1 item");
        else
            snprintf(out, size, "a list of %zu items", node->count);
        return;
    case LC_YAML_SCALAR:
        break;
    }
    bool b;
    double d;
    char text[256];
    sanitize(node->text, node->length, text, sizeof text);
    if (lc_yaml_is_null(node))
        snprintf(out, size, "null");
    else if (node->plain && (is_bool_text(node->text, &b) || lc_scalar_number(node, &d)))
        snprintf(out, size, "%s", text);
    else
        snprintf(out, size, "\"%s\"", text);
}

static bool all_digits(const char *s, const char *digits)
{
    if (!*s)
        return false;
    for (; *s; s++)
        if (!strchr(digits, *s))
            return false;
    return true;
}

bool lc_scalar_number(const lc_yaml_node *node, double *out)
{
    if (!node || node->kind != LC_YAML_SCALAR || !node->plain || node->length != strlen(node->text))
        return false;
    const char *t = node->text;
    if (!strcmp(t, ".nan") || !strcmp(t, ".NaN") || !strcmp(t, ".NAN")) {
        *out = NAN;
        return true;
    }
    const char *u = (t[0] == '+' || t[0] == '-') ? t + 1 : t;
    double sign = t[0] == '-' ? -1.0 : 1.0;
    if (!strcmp(u, ".inf") || !strcmp(u, ".Inf") || !strcmp(u, ".INF")) {
        *out = sign * HUGE_VAL;
        return true;
    }
    if (t == u && t[0] == '0' && (t[1] == 'x' || t[1] == 'o')) {
        bool hex = t[1] == 'x';
        if (!all_digits(t + 2, hex ? "0123456789abcdefABCDEF" : "01234567"))
            return false;
        *out = (double)strtoull(t + 2, NULL, hex ? 16 : 8);
        return true;
    }
    /* [-+]? ( \. [0-9]+ | [0-9]+ ( \. [0-9]* )? ) ( [eE] [-+]? [0-9]+ )? */
    const char *p = u;
    size_t int_digits = 0, frac_digits = 0;
    while (*p >= '0' && *p <= '9')
        p++, int_digits++;
    if (*p == '.') {
        p++;
        while (*p >= '0' && *p <= '9')
            p++, frac_digits++;
    }
    if (!int_digits && !frac_digits)
        return false;
    if (*p == 'e' || *p == 'E') {
        p++;
        if (*p == '+' || *p == '-')
            p++;
        if (!(*p >= '0' && *p <= '9'))
            return false;
        while (*p >= '0' && *p <= '9')
            p++;
    }
    if (*p)
        return false;
    errno = 0;
    *out = strtod(t, NULL);
    return true;
}

static void range_text(lc_range r, char *out, size_t size)
{
    bool has_lo = isfinite(r.lo), has_hi = isfinite(r.hi);
    if (has_lo && has_hi && !r.lo_open && !r.hi_open)
        snprintf(out, size, " in %g..%g", r.lo, r.hi);
    else if (has_lo && has_hi)
        snprintf(out, size, " %s %g and %s %g", r.lo_open ? ">" : ">=", r.lo,
                 r.hi_open ? "<" : "<=", r.hi);
    else if (has_lo)
        snprintf(out, size, " %s %g", r.lo_open ? ">" : ">=", r.lo);
    else if (has_hi)
        snprintf(out, size, " %s %g", r.hi_open ? "<" : "<=", r.hi);
    else
        out[0] = '\0';
}

bool lc_read_float(lc_load_ctx *c, const lc_yaml_node *node, const char *path, lc_range range,
                   float *out)
{
    char got[320], rt[96];
    double v;
    range_text(range, rt, sizeof rt);
    if (!lc_scalar_number(node, &v)) {
        lc_describe(node, got, sizeof got);
        return lc_fail(c, node, path, "expected a number%s; got %s", rt, got);
    }
    if (!isfinite(v) || fabs(v) > FLT_MAX) {
        lc_describe(node, got, sizeof got);
        return lc_fail(c, node, path, "expected a finite number%s; got %s", rt, got);
    }
    if (v < range.lo || v > range.hi || (range.lo_open && v == range.lo) ||
        (range.hi_open && v == range.hi)) {
        lc_describe(node, got, sizeof got);
        return lc_fail(c, node, path, "expected a number%s; got %s", rt, got);
    }
    /* The range is checked again on the stored float: 1e-46 passes "> 0" as a double but
     * rounds to 0 (a float denormal such as 1e-40 stays > 0 and is accepted). */
    float f = (float)v;
    if ((double)f < range.lo || (double)f > range.hi || (range.lo_open && (double)f == range.lo) ||
        (range.hi_open && (double)f == range.hi)) {
        lc_describe(node, got, sizeof got);
        return lc_fail(c, node, path, "expected a number%s; got %s (%g as a float)", rt, got,
                       (double)f);
    }
    *out = f;
    return true;
}

bool lc_read_int(lc_load_ctx *c, const lc_yaml_node *node, const char *path, long long lo,
                 long long hi, long long *out)
{
    char got[320], rt[96];
    double v;
    if (hi >= 2147483647LL)
        snprintf(rt, sizeof rt, " >= %lld", lo);
    else
        snprintf(rt, sizeof rt, " in %lld..%lld", lo, hi);
    if (!lc_scalar_number(node, &v)) {
        lc_describe(node, got, sizeof got);
        return lc_fail(c, node, path, "expected an integer%s; got %s", rt, got);
    }
    if (!isfinite(v) || v != floor(v)) {
        lc_describe(node, got, sizeof got);
        return lc_fail(c, node, path, "expected an integer%s; got %s", rt, got);
    }
    if (v < (double)lo || v > (double)hi) {
        lc_describe(node, got, sizeof got);
        return lc_fail(c, node, path, "expected an integer%s; got %s", rt, got);
    }
    *out = (long long)v;
    return true;
}

bool lc_read_bool(lc_load_ctx *c, const lc_yaml_node *node, const char *path, bool *out)
{
    bool v;
    if (node && node->kind == LC_YAML_SCALAR && node->plain && is_bool_text(node->text, &v)) {
        *out = v;
        return true;
    }
    char got[320];
    lc_describe(node, got, sizeof got);
    return lc_fail(c, node, path, "expected true or false; got %s", got);
}

static void join_names(const char *const *names, char *out, size_t size)
{
    size_t o = 0;
    out[0] = '\0';
    for (int i = 0; names[i] && o + 1 < size; i++)
        o += (size_t)snprintf(out + o, size - o, "%s%s", i ? ", " : "", names[i]);
}

bool lc_read_enum(lc_load_ctx *c, const lc_yaml_node *node, const char *path,
                  const char *const *names, int *out)
{
    if (node && node->kind == LC_YAML_SCALAR) {
        for (int i = 0; names[i]; i++) {
            if (node->length == strlen(names[i]) && !strcmp(node->text, names[i])) {
                *out = i;
                return true;
            }
        }
    }
    char got[320], list[512];
    lc_describe(node, got, sizeof got);
    join_names(names, list, sizeof list);
    if (names[0] && !names[1])
        return lc_fail(c, node, path, "expected %s; got %s", list, got);
    return lc_fail(c, node, path, "expected one of %s; got %s", list, got);
}

bool lc_read_name(lc_load_ctx *c, const lc_yaml_node *node, const char *path, const char **out)
{
    if (node && node->kind == LC_YAML_SCALAR && !lc_yaml_is_null(node) && node->length > 0 &&
        node->length == strlen(node->text)) {
        *out = node->text;
        return true;
    }
    char got[320];
    lc_describe(node, got, sizeof got);
    return lc_fail(c, node, path, "expected a non-empty name; got %s", got);
}

bool lc_read_floats(lc_load_ctx *c, const lc_yaml_node *node, const char *path, int n,
                    lc_range range, float *out)
{
    char got[320], rt[96];
    if (!node || node->kind != LC_YAML_SEQUENCE || node->count != (size_t)n) {
        lc_describe(node, got, sizeof got);
        range_text(range, rt, sizeof rt);
        return lc_fail(c, node, path, "expected a list of %d numbers%s; got %s", n,
                       range.lo == -HUGE_VAL && range.hi == HUGE_VAL ? "" : rt, got);
    }
    float tmp[4];
    for (int i = 0; i < n && i < 4; i++) {
        char p[LC_DIAG_PATH_MAX];
        lc_path_index(p, path, (size_t)i);
        if (!lc_read_float(c, node->items[i], p, range, &tmp[i]))
            return false;
    }
    memcpy(out, tmp, (size_t)n * sizeof *out);
    return true;
}

bool lc_read_layers(lc_load_ctx *c, const lc_yaml_node *node, const char *path, uint32_t *out)
{
    if (!node || node->kind != LC_YAML_SEQUENCE || node->count == 0) {
        char got[320];
        lc_describe(node, got, sizeof got);
        return lc_fail(c, node, path, "expected a non-empty list of layer numbers 0..19; got %s",
                       got);
    }
    uint32_t mask = 0;
    for (size_t i = 0; i < node->count; i++) {
        char p[LC_DIAG_PATH_MAX];
        long long v = 0;
        lc_path_index(p, path, i);
        if (!lc_read_int(c, node->items[i], p, 0, 19, &v))
            return false;
        mask |= 1u << v;
    }
    *out = mask;
    return true;
}

bool lc_expect_map(lc_load_ctx *c, const lc_yaml_node *node, const char *path)
{
    if (node && node->kind == LC_YAML_MAPPING)
        return true;
    char got[320];
    lc_describe(node, got, sizeof got);
    return lc_fail(c, node, path, "expected a mapping; got %s", got);
}

/* Levenshtein distance, capped: names are short, and a long key is no typo of one. */
static size_t edit_distance(const char *a, const char *b)
{
    size_t la = strlen(a), lb = strlen(b);
    if (la > 64 || lb > 64)
        return 1000;
    size_t row[65];
    for (size_t j = 0; j <= lb; j++)
        row[j] = j;
    for (size_t i = 1; i <= la; i++) {
        size_t diag = row[0];
        row[0] = i;
        for (size_t j = 1; j <= lb; j++) {
            size_t up = row[j];
            size_t best = diag + (a[i - 1] != b[j - 1]);
            if (row[j - 1] + 1 < best)
                best = row[j - 1] + 1;
            if (up + 1 < best)
                best = up + 1;
            row[j] = best;
            diag = up;
        }
    }
    return row[lb];
}

bool lc_check_keys(lc_load_ctx *c, const lc_yaml_node *map, const char *path,
                   const char *const *keys)
{
    if (!lc_expect_map(c, map, path))
        return false;
    for (size_t i = 0; i < map->count; i++) {
        const lc_yaml_node *k = map->items[2 * i];
        char p[LC_DIAG_PATH_MAX], got[320];
        if (k->kind != LC_YAML_SCALAR || k->length != strlen(k->text)) {
            lc_describe(k, got, sizeof got);
            return lc_fail(c, k, path, "expected a key name; got %s", got);
        }
        lc_path_key(p, path, k->text);
        int known = -1;
        for (int j = 0; keys[j]; j++)
            if (!strcmp(k->text, keys[j]))
                known = j;
        if (known < 0) {
            const char *best = NULL;
            size_t best_d = (size_t)-1;
            for (int j = 0; keys[j]; j++) {
                size_t d = edit_distance(k->text, keys[j]);
                if (d < best_d) {
                    best_d = d;
                    best = keys[j];
                }
            }
            char text[160];
            sanitize(k->text, k->length, text, sizeof text);
            size_t len = strlen(k->text);
            /* A suggestion within a third of the key's length: 1 edit up to 5 letters. */
            size_t limit = len <= 5 ? 1 : len / 3 > 2 ? len / 3 : 2;
            if (best && best_d <= limit && best_d < len)
                return lc_fail(c, k, p, "unknown key `%s`; did you mean `%s`?", text, best);
            char list[1024];
            join_names(keys, list, sizeof list);
            return lc_fail(c, k, p, "unknown key `%s`; expected one of %s", text, list);
        }
        /* Keys seen so far are all known and distinct, so this loop is short. */
        for (size_t j = 0; j < i; j++) {
            if (!strcmp(map->items[2 * j]->text, k->text))
                return lc_fail(c, k, p, "expected each key once; got a second `%s`", k->text);
        }
    }
    return true;
}

bool lc_require(lc_load_ctx *c, const lc_yaml_node *map, const char *path, const char *key,
                const lc_yaml_node **out)
{
    const lc_yaml_node *v = lc_yaml_get(map, key);
    if (v) {
        *out = v;
        return true;
    }
    char p[LC_DIAG_PATH_MAX];
    lc_path_key(p, path, key);
    return lc_fail(c, map, p, "missing required key `%s`", key);
}

bool lc_get_float(lc_load_ctx *c, const lc_yaml_node *map, const char *path, const char *key,
                  lc_range range, float *out)
{
    const lc_yaml_node *v = lc_yaml_get(map, key);
    char p[LC_DIAG_PATH_MAX];
    lc_path_key(p, path, key);
    return !v || lc_read_float(c, v, p, range, out);
}

bool lc_get_int(lc_load_ctx *c, const lc_yaml_node *map, const char *path, const char *key,
                long long lo, long long hi, int *out)
{
    const lc_yaml_node *v = lc_yaml_get(map, key);
    if (!v)
        return true;
    char p[LC_DIAG_PATH_MAX];
    lc_path_key(p, path, key);
    long long x;
    if (!lc_read_int(c, v, p, lo, hi, &x))
        return false;
    *out = (int)x;
    return true;
}

bool lc_get_bool(lc_load_ctx *c, const lc_yaml_node *map, const char *path, const char *key,
                 bool *out)
{
    const lc_yaml_node *v = lc_yaml_get(map, key);
    char p[LC_DIAG_PATH_MAX];
    lc_path_key(p, path, key);
    return !v || lc_read_bool(c, v, p, out);
}

bool lc_get_enum(lc_load_ctx *c, const lc_yaml_node *map, const char *path, const char *key,
                 const char *const *names, int *out)
{
    const lc_yaml_node *v = lc_yaml_get(map, key);
    char p[LC_DIAG_PATH_MAX];
    lc_path_key(p, path, key);
    return !v || lc_read_enum(c, v, p, names, out);
}

bool lc_get_floats(lc_load_ctx *c, const lc_yaml_node *map, const char *path, const char *key,
                   int n, lc_range range, float *out)
{
    const lc_yaml_node *v = lc_yaml_get(map, key);
    char p[LC_DIAG_PATH_MAX];
    lc_path_key(p, path, key);
    return !v || lc_read_floats(c, v, p, n, range, out);
}

bool lc_get_layers(lc_load_ctx *c, const lc_yaml_node *map, const char *path, const char *key,
                   uint32_t *out)
{
    const lc_yaml_node *v = lc_yaml_get(map, key);
    char p[LC_DIAG_PATH_MAX];
    lc_path_key(p, path, key);
    return !v || lc_read_layers(c, v, p, out);
}
