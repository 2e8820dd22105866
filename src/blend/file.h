/* SPDX-License-Identifier: MIT */
/* The .blend container and catalogue (docs/blend.md): decompression (raw, gzip, zstd) with
 * a size cap, the file header, the block list, the old-pointer map and the SDNA, with
 * fields looked up by name once per struct. Nothing read from the file is trusted: every
 * length, count, index, offset and pointer is checked against the buffer before use, and
 * every failure is an lc_diag naming the block (code, index, file offset). */
#ifndef LC_BLEND_FILE_H
#define LC_BLEND_FILE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "lucerna/status.h"

/* The decompressed size cap: larger is "a decompression bomb" (docs/blend.md). */
#define LC_BLEND_MAX_SIZE ((size_t)1 << 31)

typedef enum lc_blend_compression {
    LC_BLEND_RAW = 0,
    LC_BLEND_GZIP = 1,
    LC_BLEND_ZSTD = 2
} lc_blend_compression;

/* Detects a .blend from its first bytes: "BLENDER", gzip or zstd magic. */
bool lc_blend_detect(const void *data, size_t size);

/* Decompresses into a new buffer (*out, *out_size, to free()); a raw file is copied. */
lc_status lc_blend_decompress(const void *data, size_t size, size_t cap, const char *file,
                              uint8_t **out, size_t *out_size, lc_blend_compression *comp,
                              lc_diag *diag);

typedef struct lc_blend_block {
    char code[5];        /* NUL-terminated; 2-letter ID codes normalised ("OB") */
    uint32_t sdna;       /* struct index */
    uint64_t old;        /* the writer's address */
    uint64_t nr;         /* element count */
    size_t len;          /* payload bytes */
    size_t offset;       /* of the block header in the (decompressed) file */
    size_t data;         /* of the payload */
} lc_blend_block;

typedef enum lc_blend_prim {
    LC_BP_NONE = 0, /* not a primitive (a struct, or a zero-size type) */
    LC_BP_CHAR, LC_BP_UCHAR, LC_BP_SHORT, LC_BP_USHORT, LC_BP_INT, LC_BP_UINT,
    LC_BP_FLOAT, LC_BP_DOUBLE, LC_BP_INT64, LC_BP_UINT64, LC_BP_INT8, LC_BP_LONG
} lc_blend_prim;

typedef struct lc_blend_sfield {
    const char *type;  /* type name (in the file's buffer, NUL-terminated) */
    char key[64];      /* the bare identifier */
    int type_index;
    bool pointer;      /* `*name`, `(*name)()`, `*name[n]` … */
    uint32_t count;    /* product of the [n] dimensions, 1 if none */
    uint32_t size;     /* total bytes */
    uint32_t offset;
} lc_blend_sfield;

typedef struct lc_blend_struct {
    int type_index;
    const char *name;
    uint32_t size;     /* TLEN */
    int field_count;
    lc_blend_sfield *fields;
    bool valid;        /* the field sizes add up to TLEN */
} lc_blend_struct;

/* A field found by path ("r.xsch", "cm[0]" is not a path: use `elem`); absent if !found. */
typedef struct lc_blend_field {
    bool found;
    bool pointer;
    lc_blend_prim prim;
    uint32_t offset;   /* from the start of the outer struct */
    uint32_t count;    /* array elements */
    uint32_t elem;     /* bytes per element */
    int struct_index;  /* for an inline struct field, or -1 */
} lc_blend_field;

typedef struct lc_blend_file {
    const char *name;      /* for diagnostics */
    uint8_t *buf;
    size_t size;
    lc_blend_compression compression;
    int ptr_size;          /* 4 or 8 */
    bool big_endian;
    int header_size;       /* 12 or 17 */
    bool large_bhead;      /* v1 header: 32-byte block headers */
    int version;           /* 279 = 2.79; 500 = 5.0 */
    int subversion;        /* GLOB's, or 0 */
    uint64_t curscene;     /* GLOB's, or 0 */
    lc_blend_block *blocks;
    size_t block_count;
    uint32_t *by_old;      /* block indices sorted by old pointer */
    size_t by_old_count;
    /* SDNA */
    const char **names;
    uint32_t name_count;
    const char **types;
    uint16_t *tlen;
    uint32_t type_count;
    lc_blend_struct *structs;
    uint32_t struct_count;
    int *struct_of_type;   /* type index → struct index or -1 */
    lc_diag *diag;
} lc_blend_file;

/* Parses a decompressed file. On failure fills diag and frees what it built. `buf` is
 * taken over (freed by lc_blend_file_free). */
lc_status lc_blend_file_open(lc_blend_file *bf, uint8_t *buf, size_t size, const char *name,
                             lc_diag *diag);
void lc_blend_file_free(lc_blend_file *bf);

/* An error naming block `b` (may be NULL): "NAME: error: CODE block #I at offset O: MSG". */
lc_status lc_blend_fail(const lc_blend_file *bf, const lc_blend_block *b, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

int lc_blend_struct_index(const lc_blend_file *bf, const char *name);
/* `path` is dotted through inline struct fields: "r.xsch", "view_settings.view_transform". */
lc_blend_field lc_blend_find(const lc_blend_file *bf, int struct_index, const char *path);

/* The block an old pointer designates, or NULL (dangling pointers are NULL, as in Blender). */
const lc_blend_block *lc_blend_deref(const lc_blend_file *bf, uint64_t ptr);
size_t lc_blend_block_index(const lc_blend_file *bf, const lc_blend_block *b);
/* Elements of `struct_index` the block holds: min(nr, len / sizeof). */
uint64_t lc_blend_elements(const lc_blend_file *bf, const lc_blend_block *b, int struct_index);

/* Reads of element `elem` of a struct array starting at block data offset `base`, field
 * `f`, array entry `i`. Out-of-block or absent reads give `fallback` (and false). */
/* A number read from the file as an integer of C's types, saturated: a fuzzed or damaged file
 * can declare any field as float or double and hold NaN or ±1e38 there, and converting such a
 * double to an integer type that cannot hold it is undefined behaviour. NaN gives 0. */
static inline long long lc_blend_to_ll(double d)
{
    /* ±2^62: the sum or difference of two such values still fits (face corner arithmetic). */
    return d != d ? 0 : d >= 0x1p62 ? (1LL << 62) : d <= -0x1p62 ? -(1LL << 62) : (long long)d;
}
static inline int lc_blend_to_int(double d)
{
    return d != d ? 0 : d >= 2147483647.0 ? 2147483647 : d <= -2147483648.0 ? (-2147483647 - 1) : (int)d;
}
/* Negative, NaN or ≥ 2^32 → UINT32_MAX: as an index, always out of range. */
static inline uint32_t lc_blend_to_u32(double d)
{
    return d >= 0.0 && d < 4294967296.0 ? (uint32_t)d : UINT32_MAX;
}
bool lc_blend_in(const lc_blend_block *b, uint64_t offset, uint64_t bytes);
double lc_blend_num(const lc_blend_file *bf, const lc_blend_block *b, uint64_t base,
                    lc_blend_field f, uint32_t i, double fallback);
uint64_t lc_blend_ptr(const lc_blend_file *bf, const lc_blend_block *b, uint64_t base,
                      lc_blend_field f, uint32_t i);
/* A char[] field as a NUL-terminated string into out[size]. */
void lc_blend_str(const lc_blend_file *bf, const lc_blend_block *b, uint64_t base,
                  lc_blend_field f, char *out, size_t size);
/* A pointer-sized raw read at an absolute buffer offset (for Material ** arrays). */
uint64_t lc_blend_raw_ptr(const lc_blend_file *bf, size_t at);
uint32_t lc_blend_u32(const lc_blend_file *bf, size_t at);
float lc_blend_f32(const lc_blend_file *bf, size_t at);

#endif
