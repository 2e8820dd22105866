/* SPDX-License-Identifier: MIT */
/* Rewrites one field of a decompressed .blend in memory, found by SDNA name: the first
 * block of struct STRUCT (or its `nth` block), field PATH ("mode", "r.xsch", "cm.totpoint"),
 * array entry `index`, to `value` in the field's own type and the file's byte order. Used by
 * test_blend.c and by the blendpatch tool (tests/blend/blendpatch.c). */
#ifndef LC_TESTS_BLENDPATCH_H
#define LC_TESTS_BLENDPATCH_H

#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#include "blend/file.h"

/* Offset of the field in buf, or 0 when not found; *prim and *elem describe it. */
static inline size_t lc_blendpatch_locate(uint8_t *buf, size_t size, const char *strct, int nth,
                                          uint32_t elem, const char *path, uint32_t index,
                                          lc_blend_field *field, bool *big_endian, int *ptr_size)
{
    lc_diag d;
    lc_diag_init(&d);
    uint8_t *copy = malloc(size);
    if (!copy)
        return 0;
    memcpy(copy, buf, size);
    lc_blend_file bf = {0};
    if (lc_blend_file_open(&bf, copy, size, "patch", &d) != LC_OK)
        return 0;
    size_t at = 0;
    int s = lc_blend_struct_index(&bf, strct);
    lc_blend_field f = lc_blend_find(&bf, s, path);
    int seen = 0;
    for (size_t i = 0; s >= 0 && f.found && i < bf.block_count; i++)
        if (bf.blocks[i].sdna == (uint32_t)s && seen++ == nth) {
            at = bf.blocks[i].data + (size_t)elem * bf.structs[s].size + f.offset +
                 (size_t)index * f.elem;
            break;
        }
    *field = f;
    *big_endian = bf.big_endian;
    *ptr_size = bf.ptr_size;
    lc_blend_file_free(&bf);
    return at;
}

static inline void lc_blendpatch_put(uint8_t *p, uint64_t v, unsigned n, bool be)
{
    for (unsigned i = 0; i < n; i++)
        p[be ? n - 1 - i : i] = (uint8_t)(v >> (8 * i));
}

/* Writes `value` (converted to the field's type; a pointer takes the integer). */
static inline bool lc_blendpatch_elem(uint8_t *buf, size_t size, const char *strct, int nth,
                                      uint32_t elem, const char *path, uint32_t index,
                                      double value)
{
    lc_blend_field f;
    bool be;
    int ps;
    size_t at = lc_blendpatch_locate(buf, size, strct, nth, elem, path, index, &f, &be, &ps);
    if (!at || index >= f.count || at + f.elem > size)
        return false;
    uint64_t bits;
    if (f.pointer) {
        bits = (uint64_t)value;
    } else if (f.prim == LC_BP_FLOAT) {
        float x = (float)value;
        uint32_t u;
        memcpy(&u, &x, 4);
        bits = u;
    } else if (f.prim == LC_BP_DOUBLE) {
        memcpy(&bits, &value, 8);
    } else {
        bits = (uint64_t)(int64_t)value;
    }
    lc_blendpatch_put(buf + at, bits, f.elem, be);
    return true;
}

static inline bool lc_blendpatch(uint8_t *buf, size_t size, const char *strct, int nth,
                                 const char *path, uint32_t index, double value)
{
    return lc_blendpatch_elem(buf, size, strct, nth, 0, path, index, value);
}

/* The value of a pointer field of the nth block of a struct (0 if absent). */
static inline uint64_t lc_blendpatch_get_ptr(uint8_t *buf, size_t size, const char *strct, int nth,
                                             const char *path)
{
    lc_blend_field f;
    bool be;
    int ps;
    size_t at = lc_blendpatch_locate(buf, size, strct, nth, 0, path, 0, &f, &be, &ps);
    if (!at || !f.pointer || at + (size_t)ps > size)
        return 0;
    uint64_t v = 0;
    for (int i = 0; i < ps; i++)
        v |= (uint64_t)buf[at + (size_t)(be ? ps - 1 - i : i)] << (8 * i);
    return v;
}

/* Which block of a struct (its nth) has the old pointer `old`; -1 if none. */
static inline int lc_blendpatch_nth_of(uint8_t *buf, size_t size, const char *strct, uint64_t old)
{
    lc_diag d;
    lc_diag_init(&d);
    uint8_t *copy = malloc(size);
    if (!copy)
        return -1;
    memcpy(copy, buf, size);
    lc_blend_file bf = {0};
    if (lc_blend_file_open(&bf, copy, size, "patch", &d) != LC_OK)
        return -1;
    int s = lc_blend_struct_index(&bf, strct), seen = 0, found = -1;
    for (size_t i = 0; s >= 0 && i < bf.block_count; i++)
        if (bf.blocks[i].sdna == (uint32_t)s) {
            if (bf.blocks[i].old == old) {
                found = seen;
                break;
            }
            seen++;
        }
    lc_blend_file_free(&bf);
    return found;
}

#endif
