/* SPDX-License-Identifier: MIT */
/* .blend containers: the raw file, gzip (2.4x–2.9x "Compress File") and zstd (3.0+, frames
 * plus a skippable seek table that a streaming decoder passes over). The whole stream is
 * inflated into memory, never past `cap` bytes: a larger result is refused as a
 * decompression bomb before it is allocated. */
#include <stdlib.h>
#include <string.h>
#include <zlib.h>
#include <zstd.h>

#include "blend/file.h"
#include "core/diag.h"

bool lc_blend_detect(const void *data, size_t size)
{
    const unsigned char *p = data;
    if (size >= 7 && !memcmp(p, "BLENDER", 7))
        return true;
    if (size >= 2 && p[0] == 0x1f && p[1] == 0x8b)
        return true;
    return size >= 4 && p[0] == 0x28 && p[1] == 0xb5 && p[2] == 0x2f && p[3] == 0xfd;
}

/* Grows *buf to at least `need` bytes (doubling), never beyond cap. */
static int grow(uint8_t **buf, size_t *capacity, size_t need, size_t cap)
{
    if (need <= *capacity)
        return 1;
    if (need > cap)
        return 0;
    size_t n = *capacity ? *capacity : 1 << 16;
    while (n < need)
        n = n > cap / 2 ? cap : n * 2;
    uint8_t *b = realloc(*buf, n);
    if (!b)
        return -1;
    *buf = b;
    *capacity = n;
    return 1;
}

/* Room for `step` more bytes after `used` (fewer at the cap); a full buffer at the cap is a
 * decompression bomb. */
static lc_status room(uint8_t **buf, size_t *capacity, size_t used, size_t step, size_t cap,
                      const char *file, lc_diag *diag)
{
    if (grow(buf, capacity, used + step > cap ? cap : used + step, cap) < 0)
        return lc_diag_set(diag, LC_ERROR_NOMEM, file, 0, 0, "", "out of memory");
    if (used == *capacity)
        return lc_diag_set(diag, LC_ERROR_INVALID, file, 0, 0, "",
                           "the decompressed file would exceed %zu MiB (a decompression bomb?); "
                           "refused", cap >> 20);
    return LC_OK;
}

static lc_status inflate_gzip(const uint8_t *in, size_t size, size_t cap, const char *file,
                              uint8_t **out, size_t *out_size, lc_diag *diag)
{
    z_stream z;
    memset(&z, 0, sizeof z);
    if (inflateInit2(&z, 15 + 32) != Z_OK)
        return lc_diag_set(diag, LC_ERROR_NOMEM, file, 0, 0, "", "out of memory");
    uint8_t *buf = NULL;
    size_t capacity = 0, used = 0;
    lc_status st = LC_OK;
    z.next_in = (Bytef *)in;
    size_t left = size;
    for (;;) {
        if (z.avail_in == 0 && left) {
            z.avail_in = left > (1u << 30) ? 1u << 30 : (uInt)left;
            left -= z.avail_in;
        }
        if ((st = room(&buf, &capacity, used, 1 << 16, cap, file, diag)) != LC_OK)
            break;
        z.next_out = buf + used;
        z.avail_out = (uInt)(capacity - used > (1u << 30) ? 1u << 30 : capacity - used);
        uInt before = z.avail_out;
        int r = inflate(&z, Z_NO_FLUSH);
        used += before - z.avail_out;
        if (r == Z_STREAM_END)
            break;
        if (r == Z_BUF_ERROR && z.avail_in == 0 && left == 0) {
            st = lc_diag_set(diag, LC_ERROR_INVALID, file, 0, 0, "",
                             "the gzip stream is truncated after %zu bytes of the file", size);
            break;
        }
        if (r != Z_OK && r != Z_BUF_ERROR) {
            st = lc_diag_set(diag, r == Z_MEM_ERROR ? LC_ERROR_NOMEM : LC_ERROR_INVALID, file, 0,
                             0, "", "the gzip stream is damaged at byte %zu of the file: %s",
                             (size_t)(z.next_in - in), z.msg ? z.msg : "inflate failed");
            break;
        }
    }
    inflateEnd(&z);
    if (st != LC_OK) {
        free(buf);
        return st;
    }
    *out = buf;
    *out_size = used;
    return LC_OK;
}

static lc_status inflate_zstd(const uint8_t *in, size_t size, size_t cap, const char *file,
                              uint8_t **out, size_t *out_size, lc_diag *diag)
{
    ZSTD_DStream *z = ZSTD_createDStream();
    if (!z)
        return lc_diag_set(diag, LC_ERROR_NOMEM, file, 0, 0, "", "out of memory");
    /* A frame whose window is larger than 128 MiB is refused by the decoder (memory). */
    ZSTD_DCtx_setParameter(z, ZSTD_d_windowLogMax, 27);
    uint8_t *buf = NULL;
    size_t capacity = 0, used = 0, last = 1;
    lc_status st = LC_OK;
    ZSTD_inBuffer ib = {in, size, 0};
    while (ib.pos < ib.size || last != 0) {
        if ((st = room(&buf, &capacity, used, 1 << 17, cap, file, diag)) != LC_OK)
            break;
        ZSTD_outBuffer ob = {buf + used, capacity - used, 0};
        size_t before_in = ib.pos;
        last = ZSTD_decompressStream(z, &ob, &ib);
        used += ob.pos;
        if (ZSTD_isError(last)) {
            st = lc_diag_set(diag, LC_ERROR_INVALID, file, 0, 0, "",
                             "the zstd stream is damaged near byte %zu of the file: %s", ib.pos,
                             ZSTD_getErrorName(last));
            break;
        }
        if (ib.pos == ib.size && ob.pos == 0 && ib.pos == before_in && last != 0) {
            st = lc_diag_set(diag, LC_ERROR_INVALID, file, 0, 0, "",
                             "the zstd stream is truncated after %zu bytes of the file", size);
            break;
        }
    }
    ZSTD_freeDStream(z);
    if (st != LC_OK) {
        free(buf);
        return st;
    }
    *out = buf;
    *out_size = used;
    return LC_OK;
}

lc_status lc_blend_decompress(const void *data, size_t size, size_t cap, const char *file,
                              uint8_t **out, size_t *out_size, lc_blend_compression *comp,
                              lc_diag *diag)
{
    const uint8_t *p = data;
    *out = NULL;
    *out_size = 0;
    if (size >= 2 && p[0] == 0x1f && p[1] == 0x8b) {
        *comp = LC_BLEND_GZIP;
        return inflate_gzip(p, size, cap, file, out, out_size, diag);
    }
    if (size >= 4 && p[0] == 0x28 && p[1] == 0xb5 && p[2] == 0x2f && p[3] == 0xfd) {
        *comp = LC_BLEND_ZSTD;
        return inflate_zstd(p, size, cap, file, out, out_size, diag);
    }
    *comp = LC_BLEND_RAW;
    if (size > cap)
        return lc_diag_set(diag, LC_ERROR_INVALID, file, 0, 0, "",
                           "expected a .blend file of at most %zu MiB; got more", cap >> 20);
    uint8_t *b = malloc(size ? size : 1);
    if (!b)
        return lc_diag_set(diag, LC_ERROR_NOMEM, file, 0, 0, "", "out of memory");
    memcpy(b, p, size);
    *out = b;
    *out_size = size;
    return LC_OK;
}
