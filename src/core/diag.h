/* SPDX-License-Identifier: MIT */
/* Internal helpers for filling an lc_diag. */
#ifndef LC_CORE_DIAG_H
#define LC_CORE_DIAG_H

#include "lucerna/status.h"

#if defined(__GNUC__)
#define LC_PRINTF(a, b) __attribute__((format(printf, a, b)))
#else
#define LC_PRINTF(a, b)
#endif

/* Records the first error in `diag` (which may be NULL) and returns `status`. A diag that
 * already holds an error keeps it. */
lc_status lc_diag_set(lc_diag *diag, lc_status status, const char *file, int line, int column,
                      const char *path, const char *fmt, ...) LC_PRINTF(7, 8);

#endif
