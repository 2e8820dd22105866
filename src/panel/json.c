/* SPDX-License-Identifier: MIT */
#include "panel/json.h"

#include "scene/tree.h"

#include <libfyaml.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static bool grow(lc_buf *b, size_t need)
{
    if (b->failed)
        return false;
    if (b->len + need + 1 <= b->cap)
        return true;
    size_t cap = b->cap ? b->cap : 256;
    while (cap < b->len + need + 1)
        cap *= 2;
    char *d = realloc(b->data, cap);
    if (!d) {
        b->failed = true;
        return false;
    }
    b->data = d;
    b->cap = cap;
    return true;
}

void lc_buf_add(lc_buf *b, const void *data, size_t len)
{
    if (!grow(b, len))
        return;
    memcpy(b->data + b->len, data, len);
    b->len += len;
    b->data[b->len] = '\0';
}

void lc_buf_printf(lc_buf *b, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    char small[256];
    int n = vsnprintf(small, sizeof small, fmt, ap);
    va_end(ap);
    if (n < 0)
        return;
    if ((size_t)n < sizeof small) {
        lc_buf_add(b, small, (size_t)n);
        return;
    }
    if (!grow(b, (size_t)n))
        return;
    va_start(ap, fmt);
    vsnprintf(b->data + b->len, (size_t)n + 1, fmt, ap);
    va_end(ap);
    b->len += (size_t)n;
}

void lc_buf_str(lc_buf *b, const char *s)
{
    lc_buf_add(b, "\"", 1);
    for (const unsigned char *p = (const unsigned char *)(s ? s : ""); *p; p++) {
        if (*p == '"' || *p == '\\') {
            char e[2] = {'\\', (char)*p};
            lc_buf_add(b, e, 2);
        } else if (*p < 0x20) {
            lc_buf_printf(b, "\\u%04x", *p);
        } else {
            lc_buf_add(b, p, 1);
        }
    }
    lc_buf_add(b, "\"", 1);
}

void lc_buf_num(lc_buf *b, double v)
{
    if (isfinite(v))
        lc_buf_printf(b, "%.9g", v);
    else
        lc_buf_add(b, "null", 4);
}

void lc_buf_free(lc_buf *b)
{
    free(b->data);
    memset(b, 0, sizeof *b);
}

struct fy_document *lc_json_parse(const char *text, size_t len, char *err, size_t err_size)
{
    struct fy_diag *diag = lc_yaml_quiet_diag();
    if (!diag) {
        snprintf(err, err_size, "out of memory");
        return NULL;
    }
    struct fy_parse_cfg cfg = {0};
    cfg.flags = FYPCF_QUIET | FYPCF_JSON_FORCE;
    cfg.diag = diag;
    struct fy_document *doc = len ? fy_document_build_from_string(&cfg, text, len) : NULL;
    if (!doc || !fy_document_root(doc) || fy_node_get_type(fy_document_root(doc)) != FYNT_MAPPING) {
        void *it = NULL;
        struct fy_diag_error *e = NULL, *first = NULL;
        while ((e = fy_diag_errors_iterate(diag, &it)))
            if (!first)
                first = e;
        if (first)
            snprintf(err, err_size, "expected a JSON object; got a syntax error at %d:%d: %s",
                     first->line, first->column, first->msg ? first->msg : "");
        else
            snprintf(err, err_size, "expected a JSON object as the request body");
        if (doc)
            fy_document_destroy(doc);
        doc = NULL;
    }
    fy_diag_set_collect_errors(diag, false);
    fy_diag_unref(diag);
    return doc;
}

struct fy_node *lc_json_get(struct fy_node *map, const char *key)
{
    if (!map || fy_node_get_type(map) != FYNT_MAPPING)
        return NULL;
    return fy_node_mapping_lookup_by_string(map, key, FY_NT);
}

static const char *plain_text(struct fy_node *node, size_t *len)
{
    if (!node || fy_node_get_type(node) != FYNT_SCALAR || fy_node_get_style(node) != FYNS_PLAIN)
        return NULL;
    return fy_node_get_scalar(node, len);
}

bool lc_json_number(struct fy_node *node, double *out)
{
    size_t len = 0;
    const char *t = plain_text(node, &len);
    if (!t || !len || len > 64)
        return false;
    char tmp[80];
    memcpy(tmp, t, len);
    tmp[len] = '\0';
    char *end = NULL;
    double v = strtod(tmp, &end);
    if (!end || *end || !isfinite(v) || !strcmp(tmp, "true") || !strcmp(tmp, "false"))
        return false;
    *out = v;
    return true;
}

bool lc_json_bool(struct fy_node *node, bool *out)
{
    size_t len = 0;
    const char *t = plain_text(node, &len);
    if (t && len == 4 && !memcmp(t, "true", 4))
        return *out = true, true;
    if (t && len == 5 && !memcmp(t, "false", 5))
        return *out = false, true;
    return false;
}

bool lc_json_string(struct fy_node *node, char *out, size_t size)
{
    if (!node || fy_node_get_type(node) != FYNT_SCALAR || fy_node_get_style(node) == FYNS_PLAIN)
        return false;
    size_t len = 0;
    const char *t = fy_node_get_scalar(node, &len);
    if (!t || len >= size || memchr(t, '\0', len))
        return false;
    memcpy(out, t, len);
    out[len] = '\0';
    return true;
}
