/* SPDX-License-Identifier: MIT */
/* Allocations of big arrays (images, mesh arrays): from 2 MiB up they are aligned to 2 MiB
 * and offered to the kernel as transparent huge pages (Linux, where the system allows them
 * on request), so touching them costs one page fault per 2 MiB instead of one per 4 KiB.
 * On the benchmark machine (a VM) a fault costs about 5 µs: a 640 × 360 image was 900 of
 * them, a 1 M-triangle scene 28 000. Smaller sizes, other systems and a refused hint get
 * ordinary memory. Release with free(). */
#ifndef LC_CORE_ALLOC_H
#define LC_CORE_ALLOC_H

#include <stddef.h>

/* As malloc(bytes) (at least 1 byte, so NULL means out of memory). */
void *lc_alloc_big(size_t bytes);

/* As calloc: count · size zeroed bytes; NULL when out of memory or the product overflows. */
void *lc_alloc_big_zeroed(size_t count, size_t size);

#endif
