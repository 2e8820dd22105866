/* SPDX-License-Identifier: MIT */
/* Lucerna — status codes and diagnostics.
 *
 * Every fallible call returns an lc_status. Calls that can explain a failure also take a
 * caller-owned lc_diag, which they fill on failure (the first error wins; later ones are
 * dropped). The library never prints and never exits. */
#ifndef LUCERNA_STATUS_H
#define LUCERNA_STATUS_H

#ifdef __cplusplus
extern "C" {
#endif

/* Everything this header declares is the library's exported API (-fvisibility=hidden
 * hides the rest; tests/abi/lucerna.symbols lists what is exported). */
#if defined(__GNUC__)
#pragma GCC visibility push(default)
#endif

typedef enum lc_status {
    LC_OK = 0,
    LC_ERROR_INVALID = 1,     /* bad input: a scene, a --set value, an argument */
    LC_ERROR_IO = 2,          /* a file could not be read or written */
    LC_ERROR_NOMEM = 3,       /* out of memory */
    LC_ERROR_INTERRUPTED = 4, /* stopped by lc_render_cancel or a signal */
    LC_ERROR_INTERNAL = 5     /* a library (Embree, libpng, …) failed */
} lc_status;

enum { LC_DIAG_FILE_MAX = 512, LC_DIAG_PATH_MAX = 256, LC_DIAG_MESSAGE_MAX = 1024 };

/* Where and why something failed. `line` and `column` are 1-based; 0 means unknown.
 * `file` is the scene file name, or "--set" for a --set option, whose 1-based position is
 * then `line` (printed "--set:N:COL", the column counted in its VALUE). */
typedef struct lc_diag {
    lc_status status;
    char file[LC_DIAG_FILE_MAX];
    int line;
    int column;
    char path[LC_DIAG_PATH_MAX];       /* key path, e.g. "objects[2].lamp.distance"; may be "" */
    char message[LC_DIAG_MESSAGE_MAX]; /* "expected …; got …" */
} lc_diag;

/* Clears a diagnostic to LC_OK with empty fields. Thread safety: per object. */
void lc_diag_init(lc_diag *diag);

/* Formats a diagnostic as "file:line:column: error: path: message" into buf (always
 * NUL-terminated when size > 0). Returns buf. */
char *lc_diag_format(const lc_diag *diag, char *buf, unsigned long size);

/* A short English name of a status code ("invalid input", …). Never NULL. */
const char *lc_status_string(lc_status status);

#if defined(__GNUC__)
#pragma GCC visibility pop
#endif

#ifdef __cplusplus
}
#endif
#endif
