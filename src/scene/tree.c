/* SPDX-License-Identifier: MIT */
#include "scene/tree.h"

#include <libfyaml.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "core/diag.h"

lc_yaml_node *lc_yaml_new(lc_yaml_kind kind, const char *file, int line, int column)
{
    lc_yaml_node *n = calloc(1, sizeof *n);
    if (!n)
        return NULL;
    n->kind = kind;
    n->file = file;
    n->line = line;
    n->column = column;
    return n;
}

static lc_yaml_node *new_scalar_n(const char *text, size_t length, const char *file, int line,
                                  int column)
{
    lc_yaml_node *n = lc_yaml_new(LC_YAML_SCALAR, file, line, column);
    if (!n)
        return NULL;
    n->text = malloc(length + 1);
    if (!n->text) {
        free(n);
        return NULL;
    }
    if (length)
        memcpy(n->text, text, length);
    n->text[length] = '\0';
    n->length = length;
    n->plain = true;
    return n;
}

lc_yaml_node *lc_yaml_new_scalar(const char *text, const char *file, int line, int column)
{
    return new_scalar_n(text, strlen(text), file, line, column);
}

void lc_yaml_free(lc_yaml_node *node)
{
    if (!node)
        return;
    /* Depth is bounded by LC_YAML_MAX_DEPTH plus the few levels --set may add. */
    size_t n = node->kind == LC_YAML_MAPPING ? 2 * node->count : node->count;
    for (size_t i = 0; i < n; i++)
        lc_yaml_free(node->items[i]);
    free(node->items);
    free(node->text);
    free(node);
}

static bool reserve(lc_yaml_node *node, size_t need)
{
    if (need <= node->capacity)
        return true;
    size_t cap = node->capacity ? node->capacity : 4;
    while (cap < need) {
        if (cap > ((size_t)-1) / 2 / sizeof *node->items)
            return false;
        cap *= 2;
    }
    lc_yaml_node **items = realloc(node->items, cap * sizeof *items);
    if (!items)
        return false;
    node->items = items;
    node->capacity = cap;
    return true;
}

bool lc_yaml_append(lc_yaml_node *seq, lc_yaml_node *item)
{
    if (!reserve(seq, seq->count + 1))
        return false;
    seq->items[seq->count++] = item;
    return true;
}

bool lc_yaml_map_append(lc_yaml_node *map, lc_yaml_node *key, lc_yaml_node *value)
{
    if (!reserve(map, 2 * map->count + 2))
        return false;
    map->items[2 * map->count] = key;
    map->items[2 * map->count + 1] = value;
    map->count++;
    return true;
}

lc_yaml_node *lc_yaml_get(const lc_yaml_node *map, const char *key)
{
    if (!map || map->kind != LC_YAML_MAPPING)
        return NULL;
    size_t len = strlen(key);
    for (size_t i = 0; i < map->count; i++) {
        const lc_yaml_node *k = map->items[2 * i];
        if (k->kind == LC_YAML_SCALAR && k->length == len && !memcmp(k->text, key, len))
            return map->items[2 * i + 1];
    }
    return NULL;
}

bool lc_yaml_is_null(const lc_yaml_node *node)
{
    if (!node || node->kind != LC_YAML_SCALAR || !node->plain)
        return false;
    const char *t = node->text;
    return !t[0] || !strcmp(t, "~") || !strcmp(t, "null") || !strcmp(t, "Null") ||
           !strcmp(t, "NULL");
}

typedef struct frame {
    lc_yaml_node *node;
    lc_yaml_node *pending_key; /* a mapping's key waiting for its value */
} frame;

static void quiet_output(struct fy_diag *diag, void *user, const char *buf, size_t len)
{
    (void)diag, (void)user, (void)buf, (void)len;
}

/* Positions from libfyaml events are 0-based; a missing mark (an empty value) takes the
 * position of its parent. */
static void event_position(struct fy_event *e, const frame *top, int *line, int *column)
{
    const struct fy_mark *m = fy_event_start_mark(e);
    if (m && m->line >= 0) {
        *line = m->line + 1;
        *column = m->column + 1;
    } else if (top && top->pending_key) {
        *line = top->pending_key->line;
        *column = top->pending_key->column;
    } else if (top) {
        *line = top->node->line;
        *column = top->node->column;
    } else {
        *line = *column = 1;
    }
}

static bool is_str_tag(struct fy_token *tag)
{
    if (!tag)
        return false;
    size_t len = 0;
    const char *t = fy_token_get_text(tag, &len);
    return t && ((len == 5 && !memcmp(t, "!!str", 5)) ||
                 (len == 21 && !memcmp(t, "tag:yaml.org,2002:str", 21)));
}

static bool is_break(char c)
{
    return c == '\n' || c == '\r';
}

static bool is_blank(char c)
{
    return c == ' ' || c == '\t';
}

/* libfyaml 0.7.12 garbles quoted scalars: adjacent '' escapes ('a''''b' reads as "a'''"), a
 * continuation line starting with '', escaped backslashes before an escaped line break (no
 * text at all), "\r\n" read as two breaks; and it leaks its chunk buffer whenever the text
 * outgrows its own size estimate (found by fuzz_scene; tests/fuzz/regressions/scene/). So
 * the loader decodes quoted scalars itself from the source between the quotes, which
 * libfyaml's token marks delimit.
 *
 * Single-quoted, YAML 1.2 §7.3.2: '' is one quote; a line break with the blanks around it
 * folds to a space, or to n line feeds when n empty lines follow; the first line keeps its
 * leading blanks and the last its trailing ones. `out` holds `len` bytes (the text never
 * grows); returns the text length. */
static size_t fold_single_quoted(const char *raw, size_t len, char *out)
{
    size_t o = 0, i = 0, empties = 0;
    bool first = true;
    for (;;) {
        size_t end = i;
        while (end < len && !is_break(raw[end]))
            end++;
        bool last = end == len;
        size_t s = i, e = end;
        if (!first)
            while (s < e && is_blank(raw[s]))
                s++;
        if (!last)
            while (e > s && is_blank(raw[e - 1]))
                e--;
        if (!first && !last && s == e) {
            empties++;
        } else {
            if (!first) {
                if (empties) {
                    memset(out + o, '\n', empties);
                    o += empties;
                } else {
                    out[o++] = ' ';
                }
                empties = 0;
            }
            for (size_t k = s; k < e; k++) {
                out[o++] = raw[k];
                if (raw[k] == '\'' && k + 1 < e && raw[k + 1] == '\'')
                    k++;
            }
        }
        if (last)
            return o;
        i = end + (raw[end] == '\r' && end + 1 < len && raw[end + 1] == '\n' ? 2 : 1);
        first = false;
    }
}

/* Index just past the line break at raw[i] ("\r\n" is one). */
static size_t skip_break(const char *raw, size_t len, size_t i)
{
    return i + (raw[i] == '\r' && i + 1 < len && raw[i + 1] == '\n' ? 2 : 1);
}

static int hex_digit(char c)
{
    return c >= '0' && c <= '9' ? c - '0'
           : c >= 'a' && c <= 'f' ? c - 'a' + 10
           : c >= 'A' && c <= 'F' ? c - 'A' + 10
                                  : -1;
}

/* Appends code point cp as UTF-8; false for a surrogate or a value past U+10FFFF. */
static bool put_utf8(uint32_t cp, char *out, size_t *o)
{
    if ((cp >= 0xD800 && cp <= 0xDFFF) || cp > 0x10FFFF)
        return false;
    if (cp < 0x80) {
        out[(*o)++] = (char)cp;
    } else if (cp < 0x800) {
        out[(*o)++] = (char)(0xC0 | (cp >> 6));
        out[(*o)++] = (char)(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
        out[(*o)++] = (char)(0xE0 | (cp >> 12));
        out[(*o)++] = (char)(0x80 | ((cp >> 6) & 0x3F));
        out[(*o)++] = (char)(0x80 | (cp & 0x3F));
    } else {
        out[(*o)++] = (char)(0xF0 | (cp >> 18));
        out[(*o)++] = (char)(0x80 | ((cp >> 12) & 0x3F));
        out[(*o)++] = (char)(0x80 | ((cp >> 6) & 0x3F));
        out[(*o)++] = (char)(0x80 | (cp & 0x3F));
    }
    return true;
}

/* A double-quoted scalar's content, as YAML 1.2 §7.3.1 says: the escapes of §5.7; a line
 * break with the blanks around it folds as in fold_single_quoted; an escaped line break
 * ("\" at the end of a line) joins the lines, keeping the blanks before the "\", dropping
 * the next line's leading ones, each empty line after it giving a line feed. `out` holds
 * 2 × `len` bytes (\L and \P grow from 2 bytes to 3). False on an escape libfyaml should
 * have rejected (then its own text is used). */
static bool fold_double_quoted(const char *raw, size_t len, char *out, size_t *out_len)
{
    static const char simple_in[] = "0abt\tnvfre \"/\\";
    static const char simple_out[] = "\0\a\b\t\t\n\v\f\r\x1B \"/\\";
    size_t o = 0, i = 0;
    while (i < len) {
        char c = raw[i];
        if (is_blank(c)) {
            size_t j = i;
            while (j < len && is_blank(raw[j]))
                j++;
            if (j == len || !is_break(raw[j])) { /* blanks before a break fold away */
                memcpy(out + o, raw + i, j - i);
                o += j - i;
            }
            i = j;
            continue;
        }
        bool escaped_break = c == '\\' && i + 1 < len && is_break(raw[i + 1]);
        if (is_break(c) || escaped_break) {
            i = skip_break(raw, len, escaped_break ? i + 1 : i);
            size_t empties = 0;
            for (;;) {
                size_t j = i;
                while (j < len && is_blank(raw[j]))
                    j++;
                i = j;
                if (j == len || !is_break(raw[j]))
                    break;
                empties++;
                i = skip_break(raw, len, j);
            }
            if (empties) {
                memset(out + o, '\n', empties);
                o += empties;
            } else if (!escaped_break) {
                out[o++] = ' ';
            }
            continue;
        }
        if (c != '\\') {
            out[o++] = c;
            i++;
            continue;
        }
        if (i + 1 == len)
            return false;
        char e = raw[i + 1];
        i += 2;
        const char *simple = e ? strchr(simple_in, e) : NULL;
        if (simple) {
            out[o++] = simple_out[simple - simple_in];
            continue;
        }
        uint32_t cp = 0;
        int digits = e == 'x' ? 2 : e == 'u' ? 4 : e == 'U' ? 8 : 0;
        if (e == 'N')
            cp = 0x85;
        else if (e == '_')
            cp = 0xA0;
        else if (e == 'L')
            cp = 0x2028;
        else if (e == 'P')
            cp = 0x2029;
        else if (!digits || len - i < (size_t)digits)
            return false;
        for (int k = 0; k < digits; k++) {
            int h = hex_digit(raw[i++]);
            if (h < 0)
                return false;
            cp = cp << 4 | (uint32_t)h;
        }
        if (!put_utf8(cp, out, &o))
            return false;
    }
    *out_len = o;
    return true;
}

/* A quoted scalar decoded from the source (fold_single_quoted, fold_double_quoted); NULL if
 * out of memory, or if libfyaml's marks do not delimit it inside `data` or the decoder gives
 * up (then *fallback is set and libfyaml's text is used). */
static lc_yaml_node *quoted_scalar(const char *data, size_t size, struct fy_token *tok,
                                   bool double_quoted, const char *file, int line, int column,
                                   bool *fallback)
{
    const struct fy_mark *sm = fy_token_start_mark(tok), *em = fy_token_end_mark(tok);
    *fallback = !sm || !em || sm->input_pos > em->input_pos || em->input_pos > size;
    if (*fallback)
        return NULL;
    size_t len = em->input_pos - sm->input_pos, n = 0;
    char *text = malloc(2 * len + 1);
    if (!text)
        return NULL;
    if (double_quoted)
        *fallback = !fold_double_quoted(data + sm->input_pos, len, text, &n);
    else
        n = fold_single_quoted(data + sm->input_pos, len, text);
    lc_yaml_node *node = *fallback ? NULL : new_scalar_n(text, n, file, line, column);
    free(text);
    return node;
}

/* Rejects what no scene needs and libfyaml 0.7 mishandles: control bytes, invalid UTF-8
 * (a directive followed by a stray byte makes its scanner loop forever) and directives. */
static lc_status prescan(const unsigned char *p, size_t size, const char *file, lc_diag *diag)
{
    int line = 1, column = 1;
    for (size_t i = 0; i < size;) {
        unsigned char b = p[i];
        if (b == '\n') {
            line++, column = 1, i++;
            continue;
        }
        if ((b < 0x20 && b != '\t' && b != '\r') || b == 0x7F)
            return lc_diag_set(diag, LC_ERROR_INVALID, file, line, column, "",
                               "expected text; got the control byte 0x%02X", b);
        if (b == '%' && column == 1)
            return lc_diag_set(diag, LC_ERROR_INVALID, file, line, column, "",
                               "expected a mapping; got a directive (directives are not supported)");
        size_t len = b < 0x80 ? 1 : (b & 0xE0) == 0xC0 ? 2 : (b & 0xF0) == 0xE0 ? 3 : (b & 0xF8) == 0xF0 ? 4 : 0;
        uint32_t cp = len == 1 ? b : len == 2 ? (b & 0x1Fu) : len == 3 ? (b & 0x0Fu) : (b & 0x07u);
        bool ok = len > 0 && i + len <= size;
        for (size_t k = 1; ok && k < len; k++) {
            ok = (p[i + k] & 0xC0) == 0x80;
            cp = (cp << 6) | (p[i + k] & 0x3Fu);
        }
        /* No overlong forms, surrogates or code points past U+10FFFF. */
        static const uint32_t min_cp[5] = {0, 0, 0x80, 0x800, 0x10000};
        if (ok && (cp < min_cp[len] || (cp >= 0xD800 && cp <= 0xDFFF) || cp > 0x10FFFF))
            ok = false;
        if (!ok)
            return lc_diag_set(diag, LC_ERROR_INVALID, file, line, column, "",
                               "expected UTF-8 text; got the byte 0x%02X", b);
        i += len;
        column++;
    }
    return LC_OK;
}

lc_status lc_yaml_parse(const char *data, size_t size, const char *file, lc_yaml_node **out,
                        lc_diag *diag)
{
    *out = NULL;
    lc_status pre = prescan((const unsigned char *)data, size, file, diag);
    if (pre != LC_OK)
        return pre;
    struct fy_diag_cfg dcfg;
    fy_diag_cfg_default(&dcfg);
    dcfg.fp = NULL;
    dcfg.output_fn = quiet_output;
    dcfg.colorize = false;
    struct fy_diag *fdiag = fy_diag_create(&dcfg);
    if (!fdiag)
        return lc_diag_set(diag, LC_ERROR_NOMEM, file, 0, 0, "", "out of memory");
    fy_diag_set_collect_errors(fdiag, true);
    struct fy_parse_cfg cfg = {0};
    cfg.flags = FYPCF_QUIET | FYPCF_DEFAULT_VERSION_1_2 | FYPCF_JSON_NONE;
    cfg.diag = fdiag;
    struct fy_parser *parser = fy_parser_create(&cfg);
    if (!parser || fy_parser_set_string(parser, data, size) != 0) {
        if (parser)
            fy_parser_destroy(parser);
        fy_diag_unref(fdiag);
        return lc_diag_set(diag, LC_ERROR_NOMEM, file, 0, 0, "", "out of memory");
    }

    frame stack[LC_YAML_MAX_DEPTH];
    int depth = 0, documents = 0;
    lc_yaml_node *root = NULL;
    lc_status status = LC_OK;
    struct fy_event *e;
    while (status == LC_OK && (e = fy_parser_parse(parser))) {
        frame *top = depth ? &stack[depth - 1] : NULL;
        int line, column;
        event_position(e, top, &line, &column);
        lc_yaml_node *node = NULL;
        const enum fy_event_type type = e->type;
        switch (type) {
        case FYET_DOCUMENT_START:
            if (++documents > 1)
                status = lc_diag_set(diag, LC_ERROR_INVALID, file, line, column, "",
                                     "expected a single YAML document; got a second one");
            break;
        case FYET_ALIAS:
            if (column > 1)
                column--; /* marked after the `*` */
            status = lc_diag_set(diag, LC_ERROR_INVALID, file, line, column, "",
                                 "expected a value; got an alias (aliases are not supported)");
            break;
        case FYET_SCALAR: {
            bool fallback = true;
            enum fy_scalar_style style =
                e->scalar.value ? fy_scalar_token_get_style(e->scalar.value) : FYSS_PLAIN;
            if (style == FYSS_SINGLE_QUOTED || style == FYSS_DOUBLE_QUOTED)
                node = quoted_scalar(data, size, e->scalar.value, style == FYSS_DOUBLE_QUOTED,
                                     file, line, column, &fallback);
            if (fallback) {
                size_t len = 0;
                const char *text =
                    e->scalar.value ? fy_token_get_text(e->scalar.value, &len) : "";
                node = new_scalar_n(text ? text : "", text ? len : 0, file, line, column);
            }
            if (node)
                node->plain = e->scalar.value &&
                              fy_scalar_token_get_style(e->scalar.value) == FYSS_PLAIN &&
                              !is_str_tag(e->scalar.tag);
            if (node && !e->scalar.value)
                node->plain = true; /* an empty value is a null */
            /* libfyaml marks a quoted scalar after its opening quote: cite the quote. */
            if (node && e->scalar.value && node->column > 1 &&
                (style == FYSS_SINGLE_QUOTED || style == FYSS_DOUBLE_QUOTED))
                node->column--;
            break;
        }
        case FYET_SEQUENCE_START:
        case FYET_MAPPING_START:
            if (depth >= LC_YAML_MAX_DEPTH) {
                status = lc_diag_set(diag, LC_ERROR_INVALID, file, line, column, "",
                                     "expected at most %d levels of nesting; got more",
                                     LC_YAML_MAX_DEPTH);
                break;
            }
            node = lc_yaml_new(e->type == FYET_MAPPING_START ? LC_YAML_MAPPING : LC_YAML_SEQUENCE,
                               file, line, column);
            break;
        case FYET_SEQUENCE_END:
        case FYET_MAPPING_END:
            if (depth > 0)
                depth--;
            break;
        default:
            break;
        }
        fy_parser_event_free(parser, e);
        if (status != LC_OK)
            break;
        bool is_node = type == FYET_SCALAR || type == FYET_SEQUENCE_START ||
                       type == FYET_MAPPING_START;
        if (!is_node)
            continue;
        if (!node) {
            status = lc_diag_set(diag, LC_ERROR_NOMEM, file, line, column, "", "out of memory");
            break;
        }
        /* Attach at once, so that everything built is owned by `root` (or a pending key)
         * whatever happens next. */
        bool ok = true;
        if (!top) {
            if (root) { /* cannot happen with one document; be safe */
                lc_yaml_free(node);
                node = NULL;
            } else {
                root = node;
            }
        } else if (top->node->kind == LC_YAML_SEQUENCE) {
            ok = lc_yaml_append(top->node, node);
        } else if (!top->pending_key) {
            top->pending_key = node;
        } else {
            ok = lc_yaml_map_append(top->node, top->pending_key, node);
            if (ok)
                top->pending_key = NULL;
        }
        if (!ok) {
            lc_yaml_free(node);
            status = lc_diag_set(diag, LC_ERROR_NOMEM, file, line, column, "", "out of memory");
            break;
        }
        if (node && node->kind != LC_YAML_SCALAR)
            stack[depth++] = (frame){node, NULL};
    }
    if (status == LC_OK && fy_parser_get_stream_error(parser)) {
        void *it = NULL;
        struct fy_diag_error *err, *first = NULL;
        while ((err = fy_diag_errors_iterate(fdiag, &it)))
            if (!first && err->type >= FYET_ERROR)
                first = err;
        if (first)
            status = lc_diag_set(diag, LC_ERROR_INVALID, file, first->line > 0 ? first->line : 1,
                                 first->column > 0 ? first->column : 1, "",
                                 "expected valid YAML; got a syntax error: %s",
                                 first->msg ? first->msg : "unknown");
        else
            status = lc_diag_set(diag, LC_ERROR_INVALID, file, 1, 1, "",
                                 "expected valid YAML; got a syntax error");
    }
    for (int i = 0; i < depth; i++)
        lc_yaml_free(stack[i].pending_key);
    fy_parser_destroy(parser);
    /* Turning collection off frees the collected errors (and the tokens they hold). */
    fy_diag_set_collect_errors(fdiag, false);
    fy_diag_unref(fdiag);
    if (status != LC_OK) {
        lc_yaml_free(root);
        return status;
    }
    *out = root;
    return LC_OK;
}
