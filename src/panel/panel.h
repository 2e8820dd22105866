/* SPDX-License-Identifier: MIT */
/* `lucerna panel`: a local web page to light a scene live (docs/panel.md). The server keeps
 * the scene file's bytes and a list of edits (--set lines, one per lamp key), renders the
 * edited scene progressively in a worker thread, and writes nothing until Save or Render. */
#ifndef LC_PANEL_PANEL_H
#define LC_PANEL_PANEL_H

#include <stdbool.h>
#include <stddef.h>

#include "lucerna/status.h"

typedef struct lc_panel lc_panel;

typedef struct lc_panel_options {
    const char *scene_path;   /* the only file read (with its mesh files) and written by Save */
    const char *listen;       /* address to bind; NULL: 127.0.0.1 */
    int port;                 /* 0: any free port */
    const char *token;        /* NULL: 128 random bits */
    const char *output;       /* Render's image; NULL: the scene path with .png */
    int threads;              /* render threads, 0: all cores */
    size_t max_body;          /* request body limit; 0: 64 KiB */
} lc_panel_options;

/* Starts the server (a scene that fails to load is not an error: the page shows it). */
lc_status lc_panel_start(const lc_panel_options *options, lc_panel **out, lc_diag *diag);
int lc_panel_port(const lc_panel *panel);
const char *lc_panel_token(const lc_panel *panel);
/* Waits until the render worker has finished the newest generation (tests, benchmarks). */
void lc_panel_wait_idle(lc_panel *panel);
/* Stops the server and the worker, frees everything. Unsaved edits are dropped. */
void lc_panel_stop(lc_panel *panel);

#endif
