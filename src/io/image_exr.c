/* SPDX-License-Identifier: MIT */
#define _POSIX_C_SOURCE 200809L

#include "io/image.h"

#include "core/diag.h"

#include <errno.h>
#include <fcntl.h>
#include <openexr.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* OpenEXR's C core reads and writes through our callbacks on a file descriptor we own, so the
 * temporary file is ours and errno reaches the message. */
typedef struct exr_io {
    int fd;
    int err;       /* errno of a failed read or write, else 0 */
    char msg[256]; /* the library's first message */
} exr_io;

static void exr_on_error(exr_const_context_t ctxt, exr_result_t code, const char *msg)
{
    (void)code;
    void *ud = NULL;
    if (exr_get_user_data(ctxt, &ud) != EXR_ERR_SUCCESS || !ud)
        return;
    exr_io *io = ud;
    if (!io->msg[0])
        snprintf(io->msg, sizeof io->msg, "%s", msg ? msg : "");
}

static int64_t exr_on_write(exr_const_context_t ctxt, void *ud, const void *buffer, uint64_t sz,
                            uint64_t offset, exr_stream_error_func_ptr_t error_cb)
{
    (void)ctxt;
    (void)error_cb;
    exr_io *io = ud;
    const unsigned char *p = buffer;
    uint64_t done = 0;
    while (done < sz) {
        ssize_t n = pwrite(io->fd, p + done, (size_t)(sz - done), (off_t)(offset + done));
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0) {
            io->err = n < 0 ? errno : EIO;
            return -1;
        }
        done += (uint64_t)n;
    }
    return (int64_t)sz;
}

static int64_t exr_on_read(exr_const_context_t ctxt, void *ud, void *buffer, uint64_t sz,
                           uint64_t offset, exr_stream_error_func_ptr_t error_cb)
{
    (void)ctxt;
    (void)error_cb;
    exr_io *io = ud;
    unsigned char *p = buffer;
    uint64_t done = 0;
    while (done < sz) {
        ssize_t n = pread(io->fd, p + done, (size_t)(sz - done), (off_t)(offset + done));
        if (n < 0 && errno == EINTR)
            continue;
        if (n < 0) {
            io->err = errno;
            return -1;
        }
        if (n == 0)
            break; /* end of file: a short read, which the library reports */
        done += (uint64_t)n;
    }
    return (int64_t)done;
}

static int64_t exr_on_size(exr_const_context_t ctxt, void *ud)
{
    (void)ctxt;
    exr_io *io = ud;
    struct stat st;
    return fstat(io->fd, &st) == 0 ? (int64_t)st.st_size : -1;
}

/* R, G, B, A → 0..3; any other channel name → -1. */
static int exr_channel_index(const char *name)
{
    static const char *const names[4] = {"R", "G", "B", "A"};
    for (int i = 0; i < 4; i++)
        if (name && strcmp(name, names[i]) == 0)
            return i;
    return -1;
}

static lc_status exr_error(lc_diag *diag, const char *path, const char *verb, const exr_io *io,
                           exr_result_t rv)
{
    if (io->err)
        return lc_image_io_error(diag, path, verb, NULL, io->err);
    if (rv == EXR_ERR_OUT_OF_MEMORY)
        return lc_diag_set(diag, LC_ERROR_NOMEM, path, 0, 0, NULL,
                           "cannot %s '%s': out of memory", verb, path);
    const char *why = io->msg[0] ? io->msg : exr_get_default_error_message(rv);
    return lc_image_io_error(diag, path, verb, why, 0);
}

lc_status lc_image_write_exr(const char *path, const lc_image *image,
                             const lc_image_output_options *options, lc_diag *diag)
{
    lc_status st = lc_image_check(image, path, diag);
    if (st != LC_OK)
        return st;
    exr_compression_t comp = options && options->exr_compression == LC_IMAGE_EXR_NONE
                                 ? EXR_COMPRESSION_NONE
                                 : EXR_COMPRESSION_ZIP;
    lc_image_tmpfile tmp;
    st = lc_image_tmp_open(&tmp, path, diag);
    if (st != LC_OK)
        return st;

    exr_io io = {tmp.fd, 0, ""};
    exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
    init.error_handler_fn = exr_on_error;
    init.user_data = &io;
    init.write_fn = exr_on_write;

    size_t w = (size_t)image->width;
    exr_context_t ctx = NULL;
    exr_encode_pipeline_t enc = EXR_ENCODE_PIPELINE_INITIALIZER;
    int have_enc = 0, part = 0;
    int32_t lines = 0;
    exr_result_t rv = exr_start_write(&ctx, tmp.path, EXR_WRITE_FILE_DIRECTLY, &init);
    if (rv == EXR_ERR_SUCCESS)
        rv = exr_add_part(ctx, NULL, EXR_STORAGE_SCANLINE, &part);
    if (rv == EXR_ERR_SUCCESS)
        rv = exr_initialize_required_attr_simple(ctx, part, image->width, image->height, comp);
    static const char *const names[4] = {"R", "G", "B", "A"};
    for (int c = 0; c < 4 && rv == EXR_ERR_SUCCESS; c++)
        rv = exr_add_channel(ctx, part, names[c], EXR_PIXEL_FLOAT, EXR_PERCEPTUALLY_LOGARITHMIC,
                             1, 1);
    if (rv == EXR_ERR_SUCCESS)
        rv = exr_write_header(ctx);
    if (rv == EXR_ERR_SUCCESS)
        rv = exr_get_scanlines_per_chunk(ctx, part, &lines);
    if (rv == EXR_ERR_SUCCESS && lines < 1)
        rv = EXR_ERR_INVALID_ARGUMENT;
    for (int y = 0; rv == EXR_ERR_SUCCESS && y < image->height; y += lines) {
        exr_chunk_info_t chunk;
        rv = exr_write_scanline_chunk_info(ctx, part, y, &chunk);
        if (rv != EXR_ERR_SUCCESS)
            break;
        rv = have_enc ? exr_encoding_update(ctx, part, &chunk, &enc)
                      : exr_encoding_initialize(ctx, part, &chunk, &enc);
        if (rv != EXR_ERR_SUCCESS)
            break;
        int first = !have_enc;
        have_enc = 1;
        /* Interleaved RGBA rows; the file's channels come sorted (A, B, G, R). */
        const float *rows = image->rgba + 4 * (size_t)chunk.start_y * w;
        for (int c = 0; c < enc.channel_count; c++) {
            exr_coding_channel_info_t *ch = &enc.channels[c];
            int idx = exr_channel_index(ch->channel_name);
            ch->encode_from_ptr = (const uint8_t *)(rows + (idx < 0 ? 0 : idx));
            ch->user_pixel_stride = 4 * (int32_t)sizeof(float);
            ch->user_line_stride = (int32_t)(4 * sizeof(float) * w);
            ch->user_bytes_per_element = (int16_t)sizeof(float);
            ch->user_data_type = EXR_PIXEL_FLOAT;
        }
        if (first)
            rv = exr_encoding_choose_default_routines(ctx, part, &enc);
        if (rv == EXR_ERR_SUCCESS)
            rv = exr_encoding_run(ctx, part, &enc);
    }
    if (have_enc)
        exr_encoding_destroy(ctx, &enc);
    /* exr_finish writes the chunk offset table; its failure fails the file too. */
    exr_result_t fin = ctx ? exr_finish(&ctx) : EXR_ERR_SUCCESS;
    if (rv == EXR_ERR_SUCCESS)
        rv = fin;
    if (rv != EXR_ERR_SUCCESS) {
        lc_image_tmp_abort(&tmp);
        return exr_error(diag, path, "write", &io, rv);
    }
    return lc_image_tmp_commit(&tmp, diag);
}

lc_status lc_image_read_exr(const char *path, lc_image **out, lc_diag *diag)
{
    *out = NULL;
    exr_io io = {open(path, O_RDONLY), 0, ""};
    if (io.fd < 0)
        return lc_image_io_error(diag, path, "read", NULL, errno);
    exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
    init.error_handler_fn = exr_on_error;
    init.user_data = &io;
    init.read_fn = exr_on_read;
    init.size_fn = exr_on_size;

    exr_context_t ctx = NULL;
    exr_decode_pipeline_t dec = EXR_DECODE_PIPELINE_INITIALIZER;
    int have_dec = 0;
    lc_image *image = NULL;
    lc_status st = LC_OK;
    exr_storage_t storage = EXR_STORAGE_LAST_TYPE;
    exr_attr_box2i_t dw;
    memset(&dw, 0, sizeof dw);
    const exr_attr_chlist_t *chans = NULL;
    int32_t lines = 0;
    exr_result_t rv = exr_start_read(&ctx, path, &init);
    if (rv == EXR_ERR_SUCCESS)
        rv = exr_get_storage(ctx, 0, &storage);
    if (rv == EXR_ERR_SUCCESS)
        rv = exr_get_data_window(ctx, 0, &dw);
    if (rv == EXR_ERR_SUCCESS)
        rv = exr_get_channels(ctx, 0, &chans);
    if (rv == EXR_ERR_SUCCESS)
        rv = exr_get_scanlines_per_chunk(ctx, 0, &lines);
    if (rv == EXR_ERR_SUCCESS) {
        int64_t width = (int64_t)dw.max.x - dw.min.x + 1, height = (int64_t)dw.max.y - dw.min.y + 1;
        if (storage != EXR_STORAGE_SCANLINE)
            st = lc_diag_set(diag, LC_ERROR_INVALID, path, 0, 0, NULL,
                             "cannot read '%s': only scanline EXR images are supported", path);
        else if (width < 1 || height < 1 || width > LC_IMAGE_SIZE_MAX ||
                 height > LC_IMAGE_SIZE_MAX || lines < 1)
            st = lc_diag_set(diag, LC_ERROR_INVALID, path, 0, 0, NULL,
                             "cannot read '%s': data window out of range", path);
        else
            st = lc_image_create((int)width, (int)height, &image, diag);
    }
    if (rv == EXR_ERR_SUCCESS && st == LC_OK) {
        int has_alpha = 0;
        for (int i = 0; i < chans->num_channels; i++)
            has_alpha |= exr_channel_index(chans->entries[i].name.str) == 3;
        size_t n = (size_t)image->width * (size_t)image->height;
        if (!has_alpha)
            for (size_t i = 0; i < n; i++)
                image->rgba[4 * i + 3] = 1.0f;
    }
    size_t w = image ? (size_t)image->width : 0;
    for (int y = dw.min.y; rv == EXR_ERR_SUCCESS && st == LC_OK && y <= dw.max.y; y += lines) {
        exr_chunk_info_t chunk;
        rv = exr_read_scanline_chunk_info(ctx, 0, y, &chunk);
        if (rv != EXR_ERR_SUCCESS)
            break;
        rv = have_dec ? exr_decoding_update(ctx, 0, &chunk, &dec)
                      : exr_decoding_initialize(ctx, 0, &chunk, &dec);
        if (rv != EXR_ERR_SUCCESS)
            break;
        int first = !have_dec;
        have_dec = 1;
        float *rows = image->rgba + 4 * (size_t)(chunk.start_y - dw.min.y) * w;
        for (int c = 0; c < dec.channel_count; c++) {
            exr_coding_channel_info_t *ch = &dec.channels[c];
            int idx = exr_channel_index(ch->channel_name);
            /* A channel we do not keep, or a subsampled one, is not decoded. */
            if (idx < 0 || ch->x_samples != 1 || ch->y_samples != 1) {
                ch->decode_to_ptr = NULL;
                continue;
            }
            ch->decode_to_ptr = (uint8_t *)(rows + idx);
            ch->user_pixel_stride = 4 * (int32_t)sizeof(float);
            ch->user_line_stride = (int32_t)(4 * sizeof(float) * w);
            ch->user_bytes_per_element = (int16_t)sizeof(float);
            ch->user_data_type = EXR_PIXEL_FLOAT;
        }
        if (first)
            rv = exr_decoding_choose_default_routines(ctx, 0, &dec);
        if (rv == EXR_ERR_SUCCESS)
            rv = exr_decoding_run(ctx, 0, &dec);
    }
    if (have_dec)
        exr_decoding_destroy(ctx, &dec);
    if (ctx)
        exr_finish(&ctx);
    close(io.fd);
    if (st == LC_OK && rv != EXR_ERR_SUCCESS) {
        st = io.err ? lc_image_io_error(diag, path, "read", NULL, io.err)
                    : lc_diag_set(diag, rv == EXR_ERR_OUT_OF_MEMORY ? LC_ERROR_NOMEM
                                                                    : LC_ERROR_INVALID,
                                  path, 0, 0, NULL, "cannot read '%s': %s", path,
                                  io.msg[0] ? io.msg : exr_get_default_error_message(rv));
    }
    if (st != LC_OK) {
        lc_image_destroy(image);
        return st;
    }
    *out = image;
    return LC_OK;
}
