/* SPDX-License-Identifier: MIT */
/* lucerna render --frames/--frame/--tile (frames.h). */
#include "frames.h"

#include <errno.h>
#include <fcntl.h>
#include <inttypes.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "args.h"
#include "lucerna/anim.h"

static bool parse_long(const char *s, const char **end, long *out)
{
    char *e = NULL;
    errno = 0;
    long v = strtol(s, &e, 10);
    if (e == s || errno == ERANGE)
        return false;
    *end = e;
    *out = v;
    return true;
}

int lc_cli_frames_option(lc_cli_frames *f, int argc, char **argv, int *i)
{
    const char *a = argv[*i];
    if (!strcmp(a, "--no-overwrite")) {
        f->no_overwrite = true;
        return 1;
    }
    if (!strcmp(a, "--placeholders")) {
        f->placeholders = true;
        return 1;
    }
    bool frames = !strcmp(a, "--frames"), frame = !strcmp(a, "--frame"), tile = !strcmp(a, "--tile");
    if (!frames && !frame && !tile)
        return 0;
    if (*i + 1 >= argc)
        return lc_cli_usage_error("render", "%s needs a value", a);
    const char *v = argv[++*i], *e = v;
    if (tile) {
        long n, k;
        if (!parse_long(v, &e, &k) || *e != '/' || !parse_long(e + 1, &e, &n) || *e || n < 1 ||
            n > 65536 || k < 1 || k > n)
            return lc_cli_usage_error("render", "--tile: expected I/N with 1 <= I <= N <= 65536; got \"%s\"", v);
        f->tile_index = k;
        f->tile_count = n;
        return 1;
    }
    long first, last, step = 1;
    bool ok = parse_long(v, &e, &first);
    last = first;
    if (ok && frames && *e == '-')
        ok = parse_long(e + 1, &e, &last);
    if (ok && frames && *e == ':')
        ok = parse_long(e + 1, &e, &step);
    if (!ok || *e || first < -1048574 || last > 1048574 || last < first || step < 1)
        return lc_cli_usage_error("render", frames ? "--frames: expected A-B or A-B:STEP with A <= B, STEP >= 1; got \"%s\""
                                                   : "--frame: expected a frame number; got \"%s\"", v);
    f->has_range = true;
    f->first = first;
    f->last = last;
    f->step = step;
    return 1;
}

bool lc_cli_frames_wanted(const lc_cli_frames *f, const lc_scene *scene)
{
    return f->has_range || f->tile_count > 0 || lc_scene_is_animated(scene);
}

bool lc_cli_frame_path(const char *pattern, long frame, char *out, size_t size)
{
    const char *name = strrchr(pattern, '/');
    name = name ? name + 1 : pattern;
    const char *run = NULL;
    size_t run_len = 0;
    for (const char *p = name; *p; p++) {
        if (*p != '#')
            continue;
        const char *q = p;
        while (*q == '#')
            q++;
        run = p;
        run_len = (size_t)(q - p);
        p = q - 1;
    }
    int n;
    if (run) {
        n = snprintf(out, size, "%.*s%.*ld%s", (int)(run - pattern), pattern, (int)run_len, frame,
                     run + run_len);
    } else {
        const char *dot = strrchr(name, '.');
        size_t stem = dot && dot != name ? (size_t)(dot - pattern) : strlen(pattern);
        n = snprintf(out, size, "%.*s%.4ld%s", (int)stem, pattern, frame, pattern + stem);
    }
    return n >= 0 && (size_t)n < size;
}

bool lc_cli_tile_rect(int width, int height, long index, long count, int rect[4], int *cols,
                      int *rows)
{
    long r = 1;
    for (long d = 1; d * d <= count; d++)
        if (count % d == 0)
            r = d;
    long c = count / r;
    *cols = (int)c;
    *rows = (int)r;
    if (c > width || r > height)
        return false;
    long row = (index - 1) / c, col = (index - 1) % c;
    rect[0] = (int)(col * width / c);
    rect[2] = (int)((col + 1) * width / c);
    rect[1] = (int)(row * height / r);
    rect[3] = (int)((row + 1) * height / r);
    return true;
}

static uint64_t fnv(uint64_t h, const void *data, size_t n)
{
    const unsigned char *p = data;
    for (size_t i = 0; i < n; i++)
        h = (h ^ p[i]) * 1099511628211ULL;
    return h;
}

bool lc_cli_scene_signature(const char *scene_path, const char *const *sets, int set_count,
                            long frame, int depth, uint64_t *out)
{
    FILE *fp = fopen(scene_path, "rb");
    if (!fp)
        return false;
    uint64_t h = 14695981039346656037ULL;
    char buf[1 << 16];
    size_t got;
    while ((got = fread(buf, 1, sizeof buf, fp)) > 0)
        h = fnv(h, buf, got);
    bool bad = ferror(fp) != 0;
    fclose(fp);
    for (int i = 0; i < set_count; i++)
        h = fnv(h, sets[i], strlen(sets[i]) + 1);
    char tail[64];
    snprintf(tail, sizeof tail, "frame %ld depth %d", frame, depth);
    *out = fnv(h, tail, strlen(tail));
    return !bad;
}

/* Creates the folders of `path` (as Blender does for its output). */
static void make_parent_folders(const char *path)
{
    char dir[4096];
    snprintf(dir, sizeof dir, "%s", path);
    for (char *p = dir + 1; *p; p++) {
        if (*p != '/')
            continue;
        *p = '\0';
        mkdir(dir, 0777);
        *p = '/';
    }
}

static double seconds_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* The tile's signature file "<image>.tile", written through a temporary file and a rename. */
static bool write_tile_file(const char *image_path, uint64_t sig, long frame, int width,
                            int height, int cols, int rows, long index, long count,
                            const int rect[4], int depth)
{
    char path[4200], tmp[4300];
    snprintf(path, sizeof path, "%s.tile", image_path);
    snprintf(tmp, sizeof tmp, "%s.tmp%ld", path, (long)getpid());
    FILE *fp = fopen(tmp, "w");
    if (!fp)
        return false;
    fprintf(fp, "lucerna-tile 1\nsignature %016" PRIx64 "\nframe %ld\nsize %d %d\ngrid %d %d\n"
                "tile %ld %ld\nregion %d %d %d %d\ndepth %d\n",
            sig, frame, width, height, cols, rows, index, count, rect[0], rect[1], rect[2],
            rect[3], depth);
    bool ok = !ferror(fp);
    ok &= fclose(fp) == 0;
    if (ok && rename(tmp, path) == 0)
        return true;
    remove(tmp);
    return false;
}

static bool file_exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

static bool file_empty(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && st.st_size == 0;
}

int lc_cli_render_frames(lc_scene *scene, const char *scene_path, const char *const *sets,
                         int set_count, lc_render_options *options, const lc_cli_frames *f,
                         const char *out_pattern, int depth, bool progress_lines)
{
    for (int i = 0; i < lc_scene_warning_count(scene); i++)
        fprintf(stderr, "%s\n", lc_scene_warning(scene, i));
    int start, end, step, current;
    lc_scene_frame_range(scene, &start, &end, &step, &current);
    long first = start, last = end < start ? start : end, by = step; /* Blender moves an end
                                                                      before the start to it */
    bool naming = f->has_range || lc_scene_is_animated(scene);
    if (f->has_range) {
        first = f->first;
        last = f->last;
        by = f->step;
    } else if (!lc_scene_is_animated(scene)) {
        first = last = current; /* a tile of the still */
    }
    int width, height, rect[4] = {0, 0, 0, 0}, cols = 1, rows = 1;
    lc_scene_output_size(scene, &width, &height);
    if (f->tile_count > 0) {
        if (!lc_cli_tile_rect(width, height, f->tile_index, f->tile_count, rect, &cols, &rows))
            return lc_cli_usage_error("render", "--tile: %ld tiles make a %d x %d grid, larger than the %d x %d frame",
                                      f->tile_count, cols, rows, width, height);
        options->use_region = true;
        memcpy(options->region, rect, sizeof rect);
    }
    long total = (last - first) / by + 1, done = 0, skipped = 0, failed = 0, n = 0;
    double t0 = seconds_now();
    int status = 0;
    char path[4096], buf[2048];
    for (long frame = first; frame <= last && status == 0; frame += by) {
        n++;
        if (!naming)
            snprintf(path, sizeof path, "%s", out_pattern);
        else if (!lc_cli_frame_path(out_pattern, frame, path, sizeof path))
            return lc_cli_usage_error("render", "-o: the name for frame %ld is too long", frame);
        bool exists = file_exists(path);
        if (f->no_overwrite && exists && (f->placeholders || !file_empty(path))) {
            skipped++;
            if (progress_lines)
                fprintf(stderr, "lucerna render: frame %ld (%ld/%ld) exists, skipped: %s\n", frame, n,
                        total, path);
            continue;
        }
        make_parent_folders(path);
        bool placed = false;
        if (f->placeholders && !exists) {
            int fd = open(path, O_WRONLY | O_CREAT | O_EXCL, 0644);
            if (fd >= 0) {
                close(fd);
                placed = true;
            }
        }
        double tf = seconds_now();
        lc_diag diag;
        lc_diag_init(&diag);
        lc_status st = lc_scene_set_frame(scene, (int)frame, &diag);
        if (st != LC_OK) {
            fprintf(stderr, "%s\n", lc_diag_format(&diag, buf, sizeof buf));
            status = 2;
        }
        uint64_t sig = 0;
        if (status == 0 && f->tile_count > 0 &&
            (!lc_cli_scene_signature(scene_path, sets, set_count, frame, depth, &sig) ||
             !write_tile_file(path, sig, frame, width, height, cols, rows, f->tile_index,
                              f->tile_count, rect, depth))) {
            fprintf(stderr, "lucerna render: error: cannot write the tile signature %s.tile\n", path);
            status = 1;
        }
        lc_image *image = NULL;
        if (status == 0) {
            st = lc_render(scene, options, &image, NULL, &diag);
            if (st != LC_OK) {
                fprintf(stderr, "%s\n", lc_diag_format(&diag, buf, sizeof buf));
                status = (st == LC_ERROR_INVALID || st == LC_ERROR_IO) ? 2 : 1;
            }
        }
        if (image) {
            lc_diag_init(&diag);
            if (lc_render_write(scene, image, path, depth, rect[0], rect[1], &diag) != LC_OK) {
                fprintf(stderr, "%s\n", lc_diag_format(&diag, buf, sizeof buf));
                status = 1;
            } else if (st != LC_OK) {
                fprintf(stderr, "lucerna render: wrote the finished tiles to %s\n", path);
            }
            lc_render_image_destroy(image);
        }
        if (status != 0) {
            failed++;
            if (placed && file_empty(path))
                remove(path);
            break;
        }
        done++;
        if (progress_lines)
            fprintf(stderr, "lucerna render: frame %ld (%ld/%ld) %.3f s: %s\n", frame, n, total,
                    seconds_now() - tf, path);
    }
    if (progress_lines || total > 1)
        fprintf(stderr, "lucerna render: %ld frame%s: %ld rendered, %ld skipped, %ld failed, %ld not started; %.3f s\n",
                total, total == 1 ? "" : "s", done, skipped, failed, total - done - skipped - failed,
                seconds_now() - t0);
    return status;
}
