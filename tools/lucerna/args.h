/* SPDX-License-Identifier: MIT */
/* Small command-line parsing helpers shared by the commands. */
#ifndef LC_CLI_ARGS_H
#define LC_CLI_ARGS_H

#include <stdbool.h>

/* Parses a whole string as a finite number; false (with an error printed naming `what`)
 * otherwise. */
bool lc_cli_parse_double(const char *text, const char *what, double *out);
bool lc_cli_parse_int(const char *text, const char *what, long min, long max, long *out);

/* Prints "lucerna COMMAND: error: …" to stderr. Always returns 2 (the exit status). */
int lc_cli_usage_error(const char *command, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

#endif
