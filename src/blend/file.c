/* SPDX-License-Identifier: MIT */
/* The .blend header, block list, old-pointer map and SDNA catalogue (blend-format.md §1–§2).
 * Every number taken from the file is checked before it is used as a size, an index or an
 * offset; the block list and the catalogue are validated once, here, so that the scene
 * mapping only has to check element reads against their block (lc_blend_in). */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "blend/file.h"
#include "core/diag.h"

enum { MAX_BLOCKS = 1 << 26, MAX_SDNA_ENTRIES = 1 << 20 };

lc_status lc_blend_fail(const lc_blend_file *bf, const lc_blend_block *b, const char *fmt, ...)
{
    char msg[LC_DIAG_MESSAGE_MAX];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    if (b)
        return lc_diag_set(bf->diag, LC_ERROR_INVALID, bf->name, 0, 0, "",
                           "%s block #%zu at file offset %zu: %s", b->code,
                           lc_blend_block_index(bf, b), b->offset, msg);
    return lc_diag_set(bf->diag, LC_ERROR_INVALID, bf->name, 0, 0, "", "%s", msg);
}

static uint16_t rd16(const lc_blend_file *bf, size_t at)
{
    const uint8_t *p = bf->buf + at;
    return bf->big_endian ? (uint16_t)(p[0] << 8 | p[1]) : (uint16_t)(p[1] << 8 | p[0]);
}

static uint32_t rd32(const lc_blend_file *bf, size_t at)
{
    const uint8_t *p = bf->buf + at;
    if (bf->big_endian)
        return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | p[3];
    return (uint32_t)p[3] << 24 | (uint32_t)p[2] << 16 | (uint32_t)p[1] << 8 | p[0];
}

static uint64_t rd64(const lc_blend_file *bf, size_t at)
{
    uint64_t a = rd32(bf, at), b = rd32(bf, at + 4);
    return bf->big_endian ? a << 32 | b : b << 32 | a;
}

uint32_t lc_blend_u32(const lc_blend_file *bf, size_t at)
{
    return at + 4 <= bf->size ? rd32(bf, at) : 0;
}

float lc_blend_f32(const lc_blend_file *bf, size_t at)
{
    uint32_t u = lc_blend_u32(bf, at);
    float f;
    memcpy(&f, &u, sizeof f);
    return f;
}

uint64_t lc_blend_raw_ptr(const lc_blend_file *bf, size_t at)
{
    if (at + (size_t)bf->ptr_size > bf->size)
        return 0;
    return bf->ptr_size == 8 ? rd64(bf, at) : rd32(bf, at);
}

static lc_status parse_header(lc_blend_file *bf)
{
    const uint8_t *p = bf->buf;
    if (bf->size < 12 || memcmp(p, "BLENDER", 7))
        return lc_blend_fail(bf, NULL, "not a .blend file (no \"BLENDER\" header)");
    if (p[7] == '_' || p[7] == '-') {
        bf->ptr_size = p[7] == '_' ? 4 : 8;
        if (p[8] != 'v' && p[8] != 'V')
            return lc_blend_fail(bf, NULL, "the header's byte order is '%c', expected 'v' or 'V'",
                                 p[8] >= 32 && p[8] < 127 ? p[8] : '?');
        bf->big_endian = p[8] == 'V';
        for (int i = 9; i < 12; i++)
            if (p[i] < '0' || p[i] > '9')
                return lc_blend_fail(bf, NULL, "the header's version is not three digits");
        bf->version = (p[9] - '0') * 100 + (p[10] - '0') * 10 + (p[11] - '0');
        bf->header_size = 12;
        return LC_OK;
    }
    if (bf->size >= 17 && !memcmp(p + 7, "17-01v", 6)) {
        for (int i = 13; i < 17; i++)
            if (p[i] < '0' || p[i] > '9')
                return lc_blend_fail(bf, NULL, "the header's version is not four digits");
        bf->ptr_size = 8;
        bf->big_endian = false;
        bf->large_bhead = true;
        bf->version = ((p[13] - '0') * 1000 + (p[14] - '0') * 100 + (p[15] - '0') * 10 + (p[16] - '0'));
        bf->header_size = 17;
        return LC_OK;
    }
    char h[18];
    size_t n = bf->size < 17 ? bf->size : 17;
    for (size_t i = 0; i < n; i++)
        h[i] = p[i] >= 32 && p[i] < 127 ? (char)p[i] : '?';
    h[n] = '\0';
    return lc_blend_fail(bf, NULL, "a Blender file of an unknown (newer) format: header \"%s\"", h);
}

static int cmp_old(const void *a, const void *b, void *ctx);

static const lc_blend_file *sort_ctx;
static int cmp_old_q(const void *a, const void *b)
{
    return cmp_old(a, b, (void *)sort_ctx);
}

static int cmp_old(const void *a, const void *b, void *ctx)
{
    const lc_blend_file *bf = ctx;
    uint64_t x = bf->blocks[*(const uint32_t *)a].old, y = bf->blocks[*(const uint32_t *)b].old;
    if (x != y)
        return x < y ? -1 : 1;
    uint32_t i = *(const uint32_t *)a, j = *(const uint32_t *)b;
    return i < j ? -1 : i > j;
}

static bool mapped_code(const char *code)
{
    static const char *const skip[] = {"REND", "GLOB", "TEST", "USER", "DNA1", "ENDB"};
    for (size_t i = 0; i < sizeof skip / sizeof *skip; i++)
        if (!strcmp(code, skip[i]))
            return false;
    return true;
}

static lc_status parse_blocks(lc_blend_file *bf)
{
    size_t at = (size_t)bf->header_size;
    size_t head = bf->large_bhead ? 32 : bf->ptr_size == 8 ? 24 : 20;
    size_t cap = 0;
    bool ended = false;
    while (at < bf->size) {
        lc_blend_block b;
        memset(&b, 0, sizeof b);
        b.offset = at;
        if (bf->size - at < 4)
            break;
        memcpy(b.code, bf->buf + at, 4);
        if (!memcmp(b.code, "ENDB", 4)) {
            ended = true; /* a short ENDB header is allowed, trailing bytes ignored */
            break;
        }
        if (bf->size - at < head) {
            return lc_blend_fail(bf, NULL, "the file is truncated: block #%zu at file offset %zu "
                                 "has a %zu-byte header but only %zu bytes remain",
                                 bf->block_count, at, head, bf->size - at);
        }
        uint64_t len, nr;
        if (bf->large_bhead) {
            b.sdna = rd32(bf, at + 4);
            b.old = rd64(bf, at + 8);
            len = rd64(bf, at + 16);
            nr = rd64(bf, at + 24);
        } else {
            len = rd32(bf, at + 4);
            if (len >> 31)
                len = UINT64_MAX; /* negative */
            b.old = bf->ptr_size == 8 ? rd64(bf, at + 8) : rd32(bf, at + 8);
            b.sdna = rd32(bf, at + 8 + (size_t)bf->ptr_size);
            nr = rd32(bf, at + 12 + (size_t)bf->ptr_size);
        }
        /* 2-letter ID codes of a big-endian file: bytes "\0\0OB" → "OB". */
        if (bf->big_endian && b.code[0] == 0 && b.code[1] == 0) {
            b.code[0] = b.code[2];
            b.code[1] = b.code[3];
            b.code[2] = b.code[3] = 0;
        }
        for (int i = 0; i < 4; i++)
            if (b.code[i] && (b.code[i] < 32 || b.code[i] > 126))
                b.code[i] = '?';
        b.code[4] = '\0';
        b.nr = nr;
        b.data = at + head;
        if (len == UINT64_MAX || len > bf->size - b.data) {
            size_t idx = bf->block_count;
            lc_blend_block *tmp = &b;
            (void)tmp;
            return lc_diag_set(bf->diag, LC_ERROR_INVALID, bf->name, 0, 0, "",
                               "%s block #%zu at file offset %zu: its length %lld runs past the "
                               "end of the file (%zu bytes remain): truncated or damaged", b.code, idx, at,
                               len == UINT64_MAX ? -1LL : (long long)len, bf->size - b.data);
        }
        b.len = (size_t)len;
        if (bf->block_count == cap) {
            if (cap >= MAX_BLOCKS)
                return lc_blend_fail(bf, NULL, "more than %d blocks", MAX_BLOCKS);
            size_t n = cap ? cap * 2 : 256;
            lc_blend_block *nb = realloc(bf->blocks, n * sizeof *nb);
            if (!nb)
                return lc_diag_set(bf->diag, LC_ERROR_NOMEM, bf->name, 0, 0, "", "out of memory");
            bf->blocks = nb;
            cap = n;
        }
        bf->blocks[bf->block_count++] = b;
        at = b.data + b.len;
    }
    if (!ended)
        return lc_blend_fail(bf, NULL, "the file is truncated: no ENDB block after %zu blocks "
                             "(%zu bytes)", bf->block_count, bf->size);
    bf->by_old = malloc((bf->block_count ? bf->block_count : 1) * sizeof *bf->by_old);
    if (!bf->by_old)
        return lc_diag_set(bf->diag, LC_ERROR_NOMEM, bf->name, 0, 0, "", "out of memory");
    for (size_t i = 0; i < bf->block_count; i++)
        if (bf->blocks[i].old && mapped_code(bf->blocks[i].code))
            bf->by_old[bf->by_old_count++] = (uint32_t)i;
    sort_ctx = bf;
    qsort(bf->by_old, bf->by_old_count, sizeof *bf->by_old, cmp_old_q);
    return LC_OK;
}

/* SDNA ----------------------------------------------------------------------------------- */

typedef struct sdna_reader {
    lc_blend_file *bf;
    const lc_blend_block *b;
    size_t at, end;
} sdna_reader;

static bool sd_tag(sdna_reader *r, const char *tag)
{
    r->at = (r->at - r->b->data + 3) / 4 * 4 + r->b->data;
    if (r->at > r->end || r->end - r->at < 4 || memcmp(r->bf->buf + r->at, tag, 4)) {
        lc_blend_fail(r->bf, r->b, "the SDNA catalogue has no \"%s\" section where expected", tag);
        return false;
    }
    r->at += 4;
    return true;
}

static bool sd_count(sdna_reader *r, uint32_t *out, const char *what)
{
    if (r->end - r->at < 4) {
        lc_blend_fail(r->bf, r->b, "the SDNA catalogue is truncated in its %s", what);
        return false;
    }
    *out = rd32(r->bf, r->at);
    r->at += 4;
    if (*out > MAX_SDNA_ENTRIES || *out > r->end - r->at) {
        lc_blend_fail(r->bf, r->b, "the SDNA catalogue promises %u %s, more than its block holds",
                      *out, what);
        return false;
    }
    return true;
}

static bool sd_strings(sdna_reader *r, uint32_t n, const char ***out, const char *what)
{
    const char **v = malloc((n ? n : 1) * sizeof *v);
    if (!v) {
        lc_diag_set(r->bf->diag, LC_ERROR_NOMEM, r->bf->name, 0, 0, "", "out of memory");
        return false;
    }
    *out = v;
    for (uint32_t i = 0; i < n; i++) {
        const uint8_t *s = r->bf->buf + r->at;
        const uint8_t *z = memchr(s, 0, r->end - r->at);
        if (!z) {
            lc_blend_fail(r->bf, r->b, "SDNA %s %u is not terminated inside the block", what, i);
            return false;
        }
        v[i] = (const char *)s;
        r->at += (size_t)(z - s) + 1;
    }
    return true;
}

static lc_blend_prim prim_of(const char *t)
{
    static const struct { const char *n; lc_blend_prim p; } tab[] = {
        {"char", LC_BP_CHAR}, {"uchar", LC_BP_UCHAR}, {"short", LC_BP_SHORT},
        {"ushort", LC_BP_USHORT}, {"int", LC_BP_INT}, {"uint", LC_BP_UINT},
        {"float", LC_BP_FLOAT}, {"double", LC_BP_DOUBLE}, {"int64_t", LC_BP_INT64},
        {"uint64_t", LC_BP_UINT64}, {"int8_t", LC_BP_INT8}, {"uint8_t", LC_BP_UCHAR},
        {"int16_t", LC_BP_SHORT}, {"uint16_t", LC_BP_USHORT}, {"int32_t", LC_BP_INT},
        {"uint32_t", LC_BP_UINT}, {"long", LC_BP_LONG}, {"ulong", LC_BP_UINT},
        {"bool", LC_BP_UCHAR},
    };
    for (size_t i = 0; i < sizeof tab / sizeof *tab; i++)
        if (!strcmp(t, tab[i].n))
            return tab[i].p;
    return LC_BP_NONE;
}

static unsigned prim_size(lc_blend_prim p)
{
    switch (p) {
    case LC_BP_CHAR: case LC_BP_UCHAR: case LC_BP_INT8: return 1;
    case LC_BP_SHORT: case LC_BP_USHORT: return 2;
    case LC_BP_INT: case LC_BP_UINT: case LC_BP_FLOAT: case LC_BP_LONG: return 4;
    case LC_BP_DOUBLE: case LC_BP_INT64: case LC_BP_UINT64: return 8;
    default: return 0;
    }
}

/* Splits a declarator ("*mtex[18]", "(*doit)()", "obmat[4][4]") into key, pointer, count. */
static bool parse_decl(const char *name, lc_blend_sfield *f)
{
    size_t k = 0;
    uint64_t count = 1;
    f->pointer = false;
    for (const char *p = name; *p; p++) {
        if (*p == '*') {
            f->pointer = true;
        } else if (*p == '[') {
            uint64_t n = 0;
            p++;
            while (*p >= '0' && *p <= '9') {
                n = n * 10 + (uint64_t)(*p - '0');
                if (n > 1u << 24)
                    return false;
                p++;
            }
            if (*p != ']' || n == 0)
                return false;
            count *= n;
            if (count > 1u << 24)
                return false;
        } else if (*p == '(' || *p == ')') {
            if (p[0] == '(' && p[1] == ')')
                f->pointer = true;
        } else if (k + 1 < sizeof f->key) {
            f->key[k++] = *p;
        } else {
            return false;
        }
    }
    f->key[k] = '\0'; /* may be empty (2.4x ClothSimSettings has a field named "[3]") */
    f->count = (uint32_t)count;
    return true;
}

static lc_status parse_sdna(lc_blend_file *bf)
{
    const lc_blend_block *dna = NULL;
    for (size_t i = 0; i < bf->block_count; i++)
        if (!strcmp(bf->blocks[i].code, "DNA1"))
            dna = &bf->blocks[i];
    if (!dna)
        return lc_blend_fail(bf, NULL, "the file has no DNA1 block (no SDNA catalogue): "
                             "nothing can be read from it");
    sdna_reader r = {bf, dna, dna->data, dna->data + dna->len};
    uint32_t n;
    if (dna->len < 8 || memcmp(bf->buf + dna->data, "SDNA", 4))
        return lc_blend_fail(bf, dna, "the SDNA catalogue does not start with \"SDNA\"");
    r.at += 4;
    if (!sd_tag(&r, "NAME") || !sd_count(&r, &n, "names") ||
        !sd_strings(&r, n, &bf->names, "name"))
        return bf->diag->status;
    bf->name_count = n;
    if (!sd_tag(&r, "TYPE") || !sd_count(&r, &n, "types") ||
        !sd_strings(&r, n, &bf->types, "type"))
        return bf->diag->status;
    bf->type_count = n;
    if (!sd_tag(&r, "TLEN"))
        return bf->diag->status;
    if ((r.end - r.at) / 2 < bf->type_count)
        return lc_blend_fail(bf, dna, "the SDNA type sizes run past the block");
    bf->tlen = malloc((bf->type_count ? bf->type_count : 1) * sizeof *bf->tlen);
    bf->struct_of_type = malloc((bf->type_count ? bf->type_count : 1) * sizeof *bf->struct_of_type);
    if (!bf->tlen || !bf->struct_of_type)
        return lc_diag_set(bf->diag, LC_ERROR_NOMEM, bf->name, 0, 0, "", "out of memory");
    for (uint32_t i = 0; i < bf->type_count; i++) {
        bf->tlen[i] = rd16(bf, r.at + 2 * i);
        bf->struct_of_type[i] = -1;
    }
    r.at += 2 * (size_t)bf->type_count;
    if (!sd_tag(&r, "STRC") || !sd_count(&r, &n, "structs"))
        return bf->diag->status;
    bf->structs = calloc(n ? n : 1, sizeof *bf->structs);
    if (!bf->structs)
        return lc_diag_set(bf->diag, LC_ERROR_NOMEM, bf->name, 0, 0, "", "out of memory");
    bf->struct_count = n;
    for (uint32_t s = 0; s < n; s++) {
        if (r.end - r.at < 4)
            return lc_blend_fail(bf, dna, "the SDNA catalogue is truncated in struct %u", s);
        uint16_t type = rd16(bf, r.at), fields = rd16(bf, r.at + 2);
        r.at += 4;
        if (type >= bf->type_count)
            return lc_blend_fail(bf, dna, "SDNA struct %u refers to type %u of %u", s, type,
                                 bf->type_count);
        if ((r.end - r.at) / 4 < fields)
            return lc_blend_fail(bf, dna, "SDNA struct %u (%s) promises %u fields, more than the "
                                 "block holds", s, bf->types[type], fields);
        lc_blend_struct *st = &bf->structs[s];
        st->type_index = type;
        st->name = bf->types[type];
        st->size = bf->tlen[type];
        st->field_count = fields;
        st->fields = calloc(fields ? fields : 1, sizeof *st->fields);
        if (!st->fields)
            return lc_diag_set(bf->diag, LC_ERROR_NOMEM, bf->name, 0, 0, "", "out of memory");
        if (bf->struct_of_type[type] < 0)
            bf->struct_of_type[type] = (int)s;
        for (uint16_t i = 0; i < fields; i++) {
            uint16_t ft = rd16(bf, r.at), fn = rd16(bf, r.at + 2);
            r.at += 4;
            if (ft >= bf->type_count || fn >= bf->name_count)
                return lc_blend_fail(bf, dna, "SDNA struct %u (%s) field %u refers to type %u "
                                     "of %u or name %u of %u", s, st->name, i, ft,
                                     bf->type_count, fn, bf->name_count);
            lc_blend_sfield *f = &st->fields[i];
            f->type_index = ft;
            f->type = bf->types[ft];
            if (!parse_decl(bf->names[fn], f))
                return lc_blend_fail(bf, dna, "SDNA struct %s has a field name it cannot parse: "
                                     "\"%.60s\"", st->name, bf->names[fn]);
        }
    }
    /* Offsets are running sums (DNA has no implicit padding); a struct whose sizes do not
     * add up to its TLEN is marked invalid and never read. */
    for (uint32_t s = 0; s < n; s++) {
        lc_blend_struct *st = &bf->structs[s];
        uint64_t off = 0;
        for (int i = 0; i < st->field_count; i++) {
            lc_blend_sfield *f = &st->fields[i];
            uint64_t elem = f->pointer ? (uint64_t)bf->ptr_size : bf->tlen[f->type_index];
            uint64_t size = elem * f->count;
            f->offset = (uint32_t)(off < UINT32_MAX ? off : UINT32_MAX);
            f->size = (uint32_t)(size < UINT32_MAX ? size : UINT32_MAX);
            off += size;
        }
        st->valid = off == st->size;
    }
    return LC_OK;
}

lc_status lc_blend_file_open(lc_blend_file *bf, uint8_t *buf, size_t size, const char *name,
                             lc_diag *diag)
{
    lc_blend_compression comp = bf->compression;
    memset(bf, 0, sizeof *bf);
    bf->compression = comp;
    bf->buf = buf;
    bf->size = size;
    bf->name = name;
    bf->diag = diag;
    lc_status st = parse_header(bf);
    if (st == LC_OK)
        st = parse_blocks(bf);
    if (st == LC_OK)
        st = parse_sdna(bf);
    if (st == LC_OK) {
        for (size_t i = 0; i < bf->block_count; i++)
            if (!strcmp(bf->blocks[i].code, "GLOB")) {
                const lc_blend_block *g = &bf->blocks[i];
                int s = g->sdna < bf->struct_count ? (int)g->sdna : -1;
                if (s < 0 || strcmp(bf->structs[s].name, "FileGlobal"))
                    s = lc_blend_struct_index(bf, "FileGlobal");
                if (s >= 0) {
                    lc_blend_field fs = lc_blend_find(bf, s, "subversion");
                    lc_blend_field fc = lc_blend_find(bf, s, "curscene");
                    bf->subversion = lc_blend_to_int(lc_blend_num(bf, g, g->data, fs, 0, 0));
                    bf->curscene = lc_blend_ptr(bf, g, g->data, fc, 0);
                }
                break;
            }
    }
    if (st != LC_OK)
        lc_blend_file_free(bf);
    return st;
}

void lc_blend_file_free(lc_blend_file *bf)
{
    if (bf->structs)
        for (uint32_t i = 0; i < bf->struct_count; i++)
            free(bf->structs[i].fields);
    free(bf->structs);
    free(bf->names);
    free(bf->types);
    free(bf->tlen);
    free(bf->struct_of_type);
    free(bf->blocks);
    free(bf->by_old);
    free(bf->buf);
    lc_diag *d = bf->diag;
    const char *n = bf->name;
    memset(bf, 0, sizeof *bf);
    bf->diag = d;
    bf->name = n;
}

int lc_blend_struct_index(const lc_blend_file *bf, const char *name)
{
    for (uint32_t t = 0; t < bf->type_count; t++)
        if (bf->struct_of_type[t] >= 0 && !strcmp(bf->types[t], name))
            return bf->struct_of_type[t];
    return -1;
}

lc_blend_field lc_blend_find(const lc_blend_file *bf, int struct_index, const char *path)
{
    lc_blend_field out = {0};
    out.struct_index = -1;
    uint32_t base = 0;
    int s = struct_index;
    char part[64];
    for (int depth = 0; depth < 8; depth++) {
        if (s < 0 || (uint32_t)s >= bf->struct_count || !bf->structs[s].valid)
            return (lc_blend_field){.struct_index = -1};
        const char *dot = strchr(path, '.');
        size_t n = dot ? (size_t)(dot - path) : strlen(path);
        if (n >= sizeof part)
            return (lc_blend_field){.struct_index = -1};
        memcpy(part, path, n);
        part[n] = '\0';
        const lc_blend_struct *st = &bf->structs[s];
        const lc_blend_sfield *f = NULL;
        for (int i = 0; i < st->field_count; i++)
            if (!strcmp(st->fields[i].key, part)) {
                f = &st->fields[i];
                break;
            }
        if (!f)
            return (lc_blend_field){.struct_index = -1};
        base += f->offset;
        int inner = f->pointer ? -1 : bf->struct_of_type[f->type_index];
        if (dot) {
            if (inner < 0)
                return (lc_blend_field){.struct_index = -1};
            s = inner;
            path = dot + 1;
            continue;
        }
        out.found = true;
        out.pointer = f->pointer;
        out.prim = f->pointer ? LC_BP_NONE : prim_of(f->type);
        out.offset = base;
        out.count = f->count;
        out.elem = f->count ? f->size / f->count : 0;
        out.struct_index = inner;
        return out;
    }
    return (lc_blend_field){.struct_index = -1};
}

const lc_blend_block *lc_blend_deref(const lc_blend_file *bf, uint64_t ptr)
{
    if (!ptr)
        return NULL;
    size_t lo = 0, hi = bf->by_old_count;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (bf->blocks[bf->by_old[mid]].old < ptr)
            lo = mid + 1;
        else
            hi = mid;
    }
    if (lo < bf->by_old_count && bf->blocks[bf->by_old[lo]].old == ptr)
        return &bf->blocks[bf->by_old[lo]];
    return NULL;
}

size_t lc_blend_block_index(const lc_blend_file *bf, const lc_blend_block *b)
{
    return (size_t)(b - bf->blocks);
}

uint64_t lc_blend_elements(const lc_blend_file *bf, const lc_blend_block *b, int struct_index)
{
    if (!b || struct_index < 0 || (uint32_t)struct_index >= bf->struct_count)
        return 0;
    uint32_t size = bf->structs[struct_index].size;
    if (!size)
        return 0;
    uint64_t fit = b->len / size;
    return b->nr < fit ? b->nr : fit;
}

bool lc_blend_in(const lc_blend_block *b, uint64_t offset, uint64_t bytes)
{
    return b && offset >= b->data && offset <= b->data + b->len &&
           bytes <= b->data + b->len - offset;
}

double lc_blend_num(const lc_blend_file *bf, const lc_blend_block *b, uint64_t base,
                    lc_blend_field f, uint32_t i, double fallback)
{
    if (!f.found || f.pointer || i >= f.count)
        return fallback;
    unsigned sz = prim_size(f.prim);
    if (!sz || sz != f.elem)
        return fallback;
    uint64_t at = base + f.offset + (uint64_t)i * sz;
    if (!lc_blend_in(b, at, sz))
        return fallback;
    const uint8_t *p = bf->buf + at;
    switch (f.prim) {
    case LC_BP_CHAR: return (double)(signed char)p[0];
    case LC_BP_INT8: return (double)(int8_t)p[0];
    case LC_BP_UCHAR: return (double)p[0];
    case LC_BP_SHORT: return (double)(int16_t)rd16(bf, at);
    case LC_BP_USHORT: return (double)rd16(bf, at);
    case LC_BP_INT: case LC_BP_LONG: return (double)(int32_t)rd32(bf, at);
    case LC_BP_UINT: return (double)rd32(bf, at);
    case LC_BP_FLOAT: {
        uint32_t u = rd32(bf, at);
        float v;
        memcpy(&v, &u, sizeof v);
        return (double)v;
    }
    case LC_BP_DOUBLE: {
        uint64_t u = rd64(bf, at);
        double v;
        memcpy(&v, &u, sizeof v);
        return v;
    }
    case LC_BP_INT64: return (double)(int64_t)rd64(bf, at);
    case LC_BP_UINT64: return (double)rd64(bf, at);
    default: return fallback;
    }
}

uint64_t lc_blend_ptr(const lc_blend_file *bf, const lc_blend_block *b, uint64_t base,
                      lc_blend_field f, uint32_t i)
{
    if (!f.found || !f.pointer || i >= f.count)
        return 0;
    uint64_t at = base + f.offset + (uint64_t)i * (uint64_t)bf->ptr_size;
    if (!lc_blend_in(b, at, (uint64_t)bf->ptr_size))
        return 0;
    return bf->ptr_size == 8 ? rd64(bf, at) : rd32(bf, at);
}

void lc_blend_str(const lc_blend_file *bf, const lc_blend_block *b, uint64_t base,
                  lc_blend_field f, char *out, size_t size)
{
    out[0] = '\0';
    if (!f.found || f.pointer || (f.prim != LC_BP_CHAR && f.prim != LC_BP_UCHAR) || !size)
        return;
    uint64_t at = base + f.offset;
    uint64_t n = f.count;
    if (!lc_blend_in(b, at, n))
        return;
    size_t k = 0;
    for (; k + 1 < size && k < n && bf->buf[at + k]; k++)
        out[k] = (char)bf->buf[at + k];
    out[k] = '\0';
}
