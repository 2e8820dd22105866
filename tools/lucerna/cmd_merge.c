/* SPDX-License-Identifier: MIT */
/* lucerna merge: assembles the tiles of `lucerna render --tile I/N` into the frame
 * (docs/cli.md § lucerna merge). Each tile's "<image>.tile" file says which scene, frame,
 * size, grid and tile it is; the merge refuses tiles that disagree, a missing tile and a tile
 * given twice. */
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "args.h"
#include "cli.h"
#include "frames.h"
#include "io/image.h"

static const char merge_help[] =
    "usage: lucerna merge TILE... -o OUT\n"
    "\n"
    "Assembles the N tiles that 'lucerna render --tile I/N' wrote (each with its OUT.tile\n"
    "signature file) into one image OUT (.exr, .pfm or .png; PNG tiles only into a PNG).\n"
    "Every tile 1..N of one scene, frame, size and grid must be given exactly once.\n"
    "\n"
    "Exit status: 0 done, 1 writing failed, 2 bad command line or tiles.\n";

typedef struct tile_info {
    char signature[17];
    long frame, index, count;
    int width, height, cols, rows, depth;
    int region[4];
} tile_info;

static bool read_tile_file(const char *image, tile_info *t)
{
    char path[4200];
    snprintf(path, sizeof path, "%s.tile", image);
    FILE *fp = fopen(path, "r");
    if (!fp) {
        fprintf(stderr, "lucerna merge: error: %s: no signature file %s (was it rendered with --tile?)\n",
                image, path);
        return false;
    }
    int version = 0;
    int n = fscanf(fp, "lucerna-tile %d\nsignature %16s\nframe %ld\nsize %d %d\ngrid %d %d\n"
                       "tile %ld %ld\nregion %d %d %d %d\ndepth %d",
                   &version, t->signature, &t->frame, &t->width, &t->height, &t->cols, &t->rows,
                   &t->index, &t->count, &t->region[0], &t->region[1], &t->region[2],
                   &t->region[3], &t->depth);
    fclose(fp);
    if (n != 14 || version != 1) {
        fprintf(stderr, "lucerna merge: error: %s: not a lucerna-tile 1 signature file\n", path);
        return false;
    }
    return true;
}

int lc_cli_merge(int argc, char **argv)
{
    const char *out = NULL;
    const char **tiles = calloc((size_t)argc, sizeof *tiles);
    int count = 0, status = 2;
    if (!tiles)
        return lc_cli_usage_error("merge", "out of memory");
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
            fputs(merge_help, stdout);
            free(tiles);
            return 0;
        }
        if (!strcmp(argv[i], "-o")) {
            if (i + 1 >= argc) {
                free(tiles);
                return lc_cli_usage_error("merge", "-o needs a value");
            }
            out = argv[++i];
        } else if (argv[i][0] == '-' && argv[i][1]) {
            free(tiles);
            return lc_cli_usage_error("merge", "unknown option \"%s\"", argv[i]);
        } else {
            tiles[count++] = argv[i];
        }
    }
    const char *ext = out ? strrchr(out, '.') : NULL;
    if (!out || count == 0 || !ext ||
        (strcasecmp(ext, ".png") && strcasecmp(ext, ".exr") && strcasecmp(ext, ".pfm"))) {
        free(tiles);
        return lc_cli_usage_error("merge", out ? "-o: expected a .png, .exr or .pfm file; got \"%s\""
                                               : "expected TILE... -o OUT%s", out ? out : "");
    }
    tile_info *info = calloc((size_t)count, sizeof *info);
    char *seen = NULL;
    lc_image *frame = NULL;
    lc_diag diag;
    char buf[2048];
    if (!info)
        goto done;
    bool png_tiles = false;
    for (int i = 0; i < count; i++) {
        if (!read_tile_file(tiles[i], &info[i]))
            goto done;
        const tile_info *a = &info[0], *b = &info[i];
        const char *te = strrchr(tiles[i], '.');
        bool png = te && !strcasecmp(te, ".png");
        if (i == 0)
            png_tiles = png;
        if (strcmp(a->signature, b->signature) || a->frame != b->frame || a->width != b->width ||
            a->height != b->height || a->count != b->count || a->cols != b->cols ||
            a->rows != b->rows || a->depth != b->depth || png != png_tiles) {
            fprintf(stderr, "lucerna merge: error: %s is a tile of another render than %s "
                            "(signature %s frame %ld %dx%d grid %ldx%d/%d, against %s frame %ld %dx%d grid %ldx%d/%d)\n",
                    tiles[i], tiles[0], b->signature, b->frame, b->width, b->height, b->count,
                    b->cols, b->rows, a->signature, a->frame, a->width, a->height, a->count,
                    a->cols, a->rows);
            goto done;
        }
        int rect[4], cols, rows;
        if (b->index < 1 || b->index > b->count ||
            !lc_cli_tile_rect(b->width, b->height, b->index, b->count, rect, &cols, &rows) ||
            memcmp(rect, b->region, sizeof rect) || cols != b->cols || rows != b->rows) {
            fprintf(stderr, "lucerna merge: error: %s.tile: tile %ld/%ld does not match the grid\n",
                    tiles[i], b->index, b->count);
            goto done;
        }
    }
    if (png_tiles && strcasecmp(ext, ".png")) {
        fprintf(stderr, "lucerna merge: error: PNG tiles hold 8- or 16-bit values: merge them into a .png\n");
        goto done;
    }
    long n = info[0].count;
    if (!(seen = calloc((size_t)n + 1, 1)))
        goto done;
    for (int i = 0; i < count; i++) {
        if (seen[info[i].index]) {
            fprintf(stderr, "lucerna merge: error: tile %ld/%ld is given twice (%s)\n", info[i].index, n,
                    tiles[i]);
            goto done;
        }
        seen[info[i].index] = 1;
    }
    for (long k = 1; k <= n; k++) {
        if (!seen[k]) {
            fprintf(stderr, "lucerna merge: error: tile %ld/%ld is missing (%d of %ld tiles given)\n", k, n,
                    count, n);
            goto done;
        }
    }
    lc_diag_init(&diag);
    if (lc_image_create(info[0].width, info[0].height, &frame, &diag) != LC_OK)
        goto failed;
    for (int i = 0; i < count; i++) {
        lc_image *t = NULL;
        const int *r = info[i].region;
        if (lc_image_read(tiles[i], &t, &diag) != LC_OK)
            goto failed;
        if (t->width != r[2] - r[0] || t->height != r[3] - r[1]) {
            fprintf(stderr, "lucerna merge: error: %s is %d x %d; its tile is %d x %d\n", tiles[i],
                    t->width, t->height, r[2] - r[0], r[3] - r[1]);
            lc_image_destroy(t);
            goto done;
        }
        for (int y = 0; y < t->height; y++)
            memcpy(lc_image_pixel(frame, r[0], r[1] + y), lc_image_pixel(t, 0, y),
                   (size_t)t->width * 4 * sizeof(float));
        lc_image_destroy(t);
    }
    /* PNG tiles: their stored values v / 255 (or / 65535) quantise back to v unchanged. */
    lc_image_output_options o;
    lc_image_output_options_init(&o);
    o.depth = info[0].depth;
    if (lc_image_write(out, frame, &o, &diag) != LC_OK) {
        fprintf(stderr, "%s\n", lc_diag_format(&diag, buf, sizeof buf));
        status = 1;
        goto done;
    }
    status = 0;
    goto done;
failed:
    fprintf(stderr, "%s\n", lc_diag_format(&diag, buf, sizeof buf));
done:
    lc_image_destroy(frame);
    free(seen);
    free(info);
    free(tiles);
    return status;
}
