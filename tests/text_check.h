/* SPDX-License-Identifier: MIT */
/* Text builders shared by the pathological-input tests. */
#ifndef LC_TESTS_TEXT_CHECK_H
#define LC_TESTS_TEXT_CHECK_H

#include <stdlib.h>
#include <string.h>

/* head + count × unit + tail in a new string (free it), or NULL without memory. */
static inline char *lc_check_repeat(const char *head, const char *unit, size_t count, const char *tail)
{
    size_t hl = strlen(head), ul = strlen(unit), tl = strlen(tail);
    char *text = malloc(hl + ul * count + tl + 1);
    if (!text)
        return NULL;
    memcpy(text, head, hl);
    for (size_t i = 0; i < count; i++)
        memcpy(text + hl + i * ul, unit, ul);
    memcpy(text + hl + ul * count, tail, tl + 1);
    return text;
}

#endif
