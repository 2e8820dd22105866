/* SPDX-License-Identifier: MIT */
#include "core/diag.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

void lc_diag_init(lc_diag *diag)
{
    memset(diag, 0, sizeof *diag);
}

const char *lc_status_string(lc_status status)
{
    switch (status) {
    case LC_OK: return "ok";
    case LC_ERROR_INVALID: return "invalid input";
    case LC_ERROR_IO: return "input/output error";
    case LC_ERROR_NOMEM: return "out of memory";
    case LC_ERROR_INTERRUPTED: return "interrupted";
    case LC_ERROR_INTERNAL: return "internal error";
    }
    return "unknown status";
}

char *lc_diag_format(const lc_diag *diag, char *buf, unsigned long size)
{
    if (size == 0)
        return buf;
    const char *file = diag->file[0] ? diag->file : "lucerna";
    const char *sep = diag->path[0] ? ": " : "";
    if (diag->line > 0)
        snprintf(buf, size, "%s:%d:%d: error: %s%s%s", file, diag->line, diag->column,
                 diag->path, sep, diag->message);
    else
        snprintf(buf, size, "%s: error: %s%s%s", file, diag->path, sep, diag->message);
    return buf;
}

lc_status lc_diag_set(lc_diag *diag, lc_status status, const char *file, int line, int column,
                      const char *path, const char *fmt, ...)
{
    if (!diag || diag->status != LC_OK)
        return status; /* the first error wins */
    diag->status = status;
    snprintf(diag->file, sizeof diag->file, "%s", file ? file : "");
    diag->line = line;
    diag->column = column;
    snprintf(diag->path, sizeof diag->path, "%s", path ? path : "");
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(diag->message, sizeof diag->message, fmt, ap);
    va_end(ap);
    return status;
}
