/* SPDX-License-Identifier: MIT */
#include "args.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

int lc_cli_usage_error(const char *command, const char *fmt, ...)
{
    fprintf(stderr, "lucerna %s: error: ", command);
    va_list ap;
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fprintf(stderr, "\n(see 'lucerna %s --help')\n", command);
    return 2;
}

bool lc_cli_parse_double(const char *text, const char *what, double *out)
{
    char *end = NULL;
    errno = 0;
    double v = strtod(text, &end);
    if (end == text || *end != '\0' || errno == ERANGE || !isfinite(v)) {
        fprintf(stderr, "lucerna: error: %s: expected a finite number; got \"%s\"\n", what, text);
        return false;
    }
    *out = v;
    return true;
}

bool lc_cli_parse_int(const char *text, const char *what, long min, long max, long *out)
{
    char *end = NULL;
    errno = 0;
    long v = strtol(text, &end, 10);
    if (end == text || *end != '\0' || errno == ERANGE || v < min || v > max) {
        fprintf(stderr, "lucerna: error: %s: expected an integer in %ld..%ld; got \"%s\"\n", what,
                min, max, text);
        return false;
    }
    *out = v;
    return true;
}
