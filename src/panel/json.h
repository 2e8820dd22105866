/* SPDX-License-Identifier: MIT */
/* Small JSON helpers for the panel: an append buffer that writes JSON, and strict parsing of
 * request bodies with libfyaml (FYPCF_JSON_FORCE). */
#ifndef LC_PANEL_JSON_H
#define LC_PANEL_JSON_H

#include <stdbool.h>
#include <stddef.h>

typedef struct lc_buf {
    char *data;
    size_t len, cap;
    bool failed; /* out of memory: the content is incomplete */
} lc_buf;

void lc_buf_printf(lc_buf *b, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
void lc_buf_add(lc_buf *b, const void *data, size_t len);
void lc_buf_str(lc_buf *b, const char *s);    /* a JSON string, quoted and escaped */
void lc_buf_num(lc_buf *b, double v);         /* %.9g, null when not finite */
void lc_buf_free(lc_buf *b);

struct fy_document;
struct fy_node;
/* Parses `len` bytes as JSON; NULL with a message in err on failure. */
struct fy_document *lc_json_parse(const char *text, size_t len, char *err, size_t err_size);
struct fy_node *lc_json_get(struct fy_node *map, const char *key);
/* A JSON number; false if the node is not one. */
bool lc_json_number(struct fy_node *node, double *out);
bool lc_json_bool(struct fy_node *node, bool *out);
/* A JSON string's text (NUL-terminated copy in out); false if not a string or too long. */
bool lc_json_string(struct fy_node *node, char *out, size_t size);

#endif
