/* SPDX-License-Identifier: MIT */
#define _DEFAULT_SOURCE /* madvise */

#include "core/alloc.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>

enum { LC_HUGE_PAGE = 2u << 20 };

void *lc_alloc_big(size_t bytes)
{
    if (bytes < LC_HUGE_PAGE)
        return malloc(bytes ? bytes : 1);
    if (bytes > SIZE_MAX - LC_HUGE_PAGE)
        return NULL;
    size_t rounded = (bytes + LC_HUGE_PAGE - 1) / LC_HUGE_PAGE * LC_HUGE_PAGE;
    void *p = aligned_alloc(LC_HUGE_PAGE, rounded);
    if (!p)
        return malloc(bytes);
#ifdef MADV_HUGEPAGE
    madvise(p, rounded, MADV_HUGEPAGE); /* a hint; refused, the pages stay ordinary */
#endif
    return p;
}

void *lc_alloc_big_zeroed(size_t count, size_t size)
{
    if (size && count > SIZE_MAX / size)
        return NULL;
    size_t bytes = count * size;
    if (bytes < LC_HUGE_PAGE)
        return calloc(bytes ? bytes : 1, 1);
    void *p = lc_alloc_big(bytes);
    if (p)
        memset(p, 0, bytes);
    return p;
}
