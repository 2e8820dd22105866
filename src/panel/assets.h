/* SPDX-License-Identifier: MIT */
/* The page's files, built into the binary (embed.cmake turns src/panel/web/ into C arrays). */
#ifndef LC_PANEL_ASSETS_H
#define LC_PANEL_ASSETS_H

#include <stddef.h>

typedef struct lc_asset {
    const char *path; /* "/index.html", "/app.js", … */
    const char *type; /* the Content-Type */
    const unsigned char *data;
    size_t size;
} lc_asset;

/* The asset served at `path`, or NULL. */
const lc_asset *lc_panel_asset(const char *path);

#endif
