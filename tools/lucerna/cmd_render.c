/* SPDX-License-Identifier: MIT */
/* lucerna render: renders a scene to PNG, EXR or PFM (scene-format.md §8). */
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/resource.h>
#include <time.h>
#include <unistd.h>

#include "args.h"
#include "cli.h"
#include "frames.h"
#include "lucerna/render.h"
#include "lucerna/scene.h"

static const char render_help[] =
    "usage: lucerna render SCENE [-o OUT] [--depth 8|16] [--set KEY=VALUE]... [--scene NAME] [--threads N]\n"
    "                      [--region X0 Y0 X1 Y1] [--progress auto|bar|lines|none] [--stats FILE|-]\n"
    "                      [--save-partial] [--shadow-culling on|off|verify]\n"
    "                      [--frames A-B[:STEP] | --frame N] [--no-overwrite]\n"
    "                      [--placeholders] [--tile I/N]\n"
    "\n"
    "Renders SCENE (YAML or JSON, format lucerna/1) to an image.\n"
    "\n"
    "  -o OUT            .png (8-bit RGB, or 16 with --depth 16), .exr (32-bit float RGBA),\n"
    "                    .pfm (linear float RGB); default <scene stem>.png here\n"
    "  --set KEY=VALUE   override a scene value: objects.Lamp.lamp.distance=100\n"
    "  --scene NAME      of a .blend file, render the scene NAME (default: the file's current one)\n"
    "  --threads N       render threads, 0 = all cores (default: render.threads)\n"
    "  --region X0 Y0 X1 Y1  only these pixels (top-left origin, X1 Y1 exclusive)\n"
    "  --progress MODE   auto (a bar on a terminal), bar, lines (one line per 10 %), none\n"
    "  --stats FILE|-    write work counts and timings as JSON\n"
    "  --save-partial    when interrupted (SIGINT, SIGTERM), still write the finished tiles\n"
    "                    (the others transparent black); the exit status stays 1\n"
    "  --shadow-culling M  on: answer soft shadows that provably reach the whole lamp without\n"
    "                    rays (the same image); off: trace every ray; verify: prove and trace,\n"
    "                    exit 1 if a proof disagrees (default: render.shadow_culling, on)\n"
    "  --frames A-B[:STEP], --frame N  render these frames (default: the scene's frame_start\n"
    "                    to frame_end when it is animated); OUT names each frame as Blender\n"
    "                    does: the last run of # is the frame number, zero-padded, else 4\n"
    "                    digits go before the extension (out.png -> out0001.png)\n"
    "  --no-overwrite    skip frames whose output exists\n"
    "  --placeholders    create an empty output file before rendering a frame (several\n"
    "                    machines sharing a range skip each other's frames with --no-overwrite)\n"
    "  --tile I/N        only tile I of N of a fixed grid, with a signature file OUT.tile for\n"
    "                    'lucerna merge'\n"
    "\n"
    "Exit status: 0 done, 1 rendering or writing failed, 2 bad command line or scene.\n";

enum { MAX_SETS = 256 };

static volatile sig_atomic_t interrupted;

static void on_signal(int sig)
{
    (void)sig;
    interrupted = 1;
}

typedef enum { PROGRESS_NONE, PROGRESS_BAR, PROGRESS_LINES } progress_mode;

typedef struct progress_state {
    progress_mode mode;
    int last_decile;
} progress_state;

static void on_progress(void *ctx, int done, int total)
{
    progress_state *p = ctx;
    if (p->mode == PROGRESS_BAR) {
        int width = 40, filled = (int)((long)done * width / total);
        fprintf(stderr, "\r[%.*s%*s] %3d%%", filled, "########################################",
                width - filled, "", (int)((long)done * 100 / total));
        if (done == total)
            fputc('\n', stderr);
    } else if (p->mode == PROGRESS_LINES) {
        int decile = (int)((long)done * 10 / total);
        for (; p->last_decile < decile; p->last_decile++)
            fprintf(stderr, "lucerna render: %d%%\n", (p->last_decile + 1) * 10);
    }
}

static double now_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* A JSON string body: quotes, backslashes and control characters escaped. */
static void json_string(FILE *f, const char *s)
{
    fputc('"', f);
    for (; *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (c == '"' || c == '\\')
            fprintf(f, "\\%c", c);
        else if (c < 0x20)
            fprintf(f, "\\u%04x", c);
        else
            fputc(c, f);
    }
    fputc('"', f);
}

static int write_stats(const char *path, const lc_render_stats *s, double load, double total)
{
    FILE *f = strcmp(path, "-") ? fopen(path, "w") : stdout;
    if (!f) {
        perror(path);
        return 1;
    }
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    fprintf(f, "{\"camera_rays\": %llu, \"shading_points\": %llu, \"shadow_rays\": %llu, "
               "\"adaptive_early_exits\": %llu, \"lamps\": {",
            (unsigned long long)s->camera_rays, (unsigned long long)s->shading_points,
            (unsigned long long)s->shadow_rays, (unsigned long long)s->adaptive_early_exits);
    for (int i = 0; i < s->lamp_count; i++) {
        fprintf(f, "%s", i ? ", " : "");
        json_string(f, s->lamp_names[i]);
        fprintf(f, ": {\"shadow_rays\": %llu}", (unsigned long long)s->lamp_shadow_rays[i]);
    }
    static const char *const modes[] = {"scene", "on", "off", "verify"};
    fprintf(f, "}, \"shadow_calls\": %llu, \"shadow_calls_culled\": {\"lit\": %llu, \"occluded\": %llu}, "
               "\"shadow_calls_unused\": %llu, \"shadow_culling\": \"%s\", \"shadow_cull_bytes\": %llu",
            (unsigned long long)s->shadow_calls, (unsigned long long)s->shadow_calls_culled_lit,
            (unsigned long long)s->shadow_calls_culled_occluded, (unsigned long long)s->shadow_calls_unused,
            modes[s->shadow_culling & 3], (unsigned long long)s->shadow_cull_bytes);
    fprintf(f, ", \"seconds\": {\"load\": %.6f, \"build\": %.6f, \"render\": %.6f, \"total\": %.6f}, "
               "\"peak_rss_bytes\": %lld, \"threads\": %d, \"triangles\": %llu}\n",
            load, s->seconds_build, s->seconds_render, total, (long long)ru.ru_maxrss * 1024LL,
            s->threads, (unsigned long long)s->triangles);
    int bad = ferror(f);
    if (f != stdout)
        bad |= fclose(f) != 0;
    else
        bad |= fflush(f) != 0;
    if (bad) {
        fprintf(stderr, "lucerna render: error: cannot write the stats to %s\n", path);
        return 1;
    }
    return 0;
}

/* "<stem>.png" of the scene path's last component. */
static char *default_output(const char *scene_path)
{
    const char *base = strrchr(scene_path, '/');
    base = base ? base + 1 : scene_path;
    const char *dot = strrchr(base, '.');
    size_t stem = dot && dot != base ? (size_t)(dot - base) : strlen(base);
    char *out = malloc(stem + 5);
    if (out) {
        memcpy(out, base, stem);
        memcpy(out + stem, ".png", 5);
    }
    return out;
}

static int print_diag(const lc_diag *diag)
{
    char buf[2048];
    fprintf(stderr, "%s\n", lc_diag_format(diag, buf, sizeof buf));
    return 2;
}

int lc_cli_render(int argc, char **argv)
{
    double t0 = now_seconds();
    const char *blend_scene = NULL, *scene_path = NULL, *out_path = NULL, *stats_path = NULL, *progress_text = "auto";
    const char *sets[MAX_SETS];
    int set_count = 0;
    long depth = 8, threads = -1;
    lc_render_options options;
    lc_render_options_init(&options);
    lc_cli_frames frames = {0};

    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        const char *next = i + 1 < argc ? argv[i + 1] : NULL;
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
            fputs(render_help, stdout);
            return 0;
        }
        int ours = lc_cli_frames_option(&frames, argc, argv, &i);
        if (ours == 2)
            return 2;
        if (ours)
            continue;
        if (!strcmp(a, "--save-partial")) {
            options.keep_partial = true;
            continue;
        }
        if (!strcmp(a, "--region")) {
            if (i + 4 >= argc)
                return lc_cli_usage_error("render", "--region needs X0 Y0 X1 Y1");
            for (int k = 0; k < 4; k++) {
                long v;
                if (!lc_cli_parse_int(argv[i + 1 + k], "--region", 0, 65536, &v))
                    return 2;
                options.region[k] = (int)v;
            }
            options.use_region = true;
            i += 4;
            continue;
        }
        bool takes_value = !strcmp(a, "-o") || !strcmp(a, "--depth") || !strcmp(a, "--set") ||
                           !strcmp(a, "--scene") || !strcmp(a, "--threads") || !strcmp(a, "--progress") ||
                           !strcmp(a, "--stats") || !strcmp(a, "--shadow-culling");
        if (takes_value && !next)
            return lc_cli_usage_error("render", "%s needs a value", a);
        if (!strcmp(a, "-o")) {
            out_path = next;
        } else if (!strcmp(a, "--depth")) {
            if (!lc_cli_parse_int(next, "--depth", 8, 16, &depth) || (depth != 8 && depth != 16))
                return lc_cli_usage_error("render", "--depth: expected 8 or 16; got \"%s\"", next);
        } else if (!strcmp(a, "--set")) {
            if (set_count == MAX_SETS)
                return lc_cli_usage_error("render", "at most %d --set options", MAX_SETS);
            sets[set_count++] = next;
        } else if (!strcmp(a, "--scene")) {
            blend_scene = next;
        } else if (!strcmp(a, "--threads")) {
            if (!lc_cli_parse_int(next, "--threads", 0, 1024, &threads))
                return 2;
        } else if (!strcmp(a, "--progress")) {
            progress_text = next;
        } else if (!strcmp(a, "--stats")) {
            stats_path = next;
        } else if (!strcmp(a, "--shadow-culling")) {
            if (!strcmp(next, "on"))
                options.shadow_culling = LC_SHADOW_CULLING_ON;
            else if (!strcmp(next, "off"))
                options.shadow_culling = LC_SHADOW_CULLING_OFF;
            else if (!strcmp(next, "verify"))
                options.shadow_culling = LC_SHADOW_CULLING_VERIFY;
            else
                return lc_cli_usage_error("render", "--shadow-culling: expected on, off or verify; got \"%s\"",
                                          next);
        } else if (a[0] == '-' && a[1] != '\0') {
            return lc_cli_usage_error("render", "unknown option \"%s\"", a);
        } else if (!scene_path) {
            scene_path = a;
            continue;
        } else {
            return lc_cli_usage_error("render", "unexpected argument \"%s\"", a);
        }
        i++;
    }
    if (!scene_path)
        return lc_cli_usage_error("render", "missing SCENE");
    progress_state progress = {PROGRESS_NONE, 0};
    if (!strcmp(progress_text, "auto"))
        progress.mode = isatty(STDERR_FILENO) ? PROGRESS_BAR : PROGRESS_NONE;
    else if (!strcmp(progress_text, "bar"))
        progress.mode = PROGRESS_BAR;
    else if (!strcmp(progress_text, "lines"))
        progress.mode = PROGRESS_LINES;
    else if (strcmp(progress_text, "none"))
        return lc_cli_usage_error("render", "--progress: expected auto, bar, lines or none; got \"%s\"",
                                  progress_text);

    char *default_out = NULL;
    if (!out_path) {
        out_path = default_out = default_output(scene_path);
        if (!out_path)
            return lc_cli_usage_error("render", "out of memory");
    }
    const char *ext = strrchr(out_path, '.');
    if (!ext || (strcasecmp(ext, ".png") && strcasecmp(ext, ".exr") && strcasecmp(ext, ".pfm"))) {
        free(default_out);
        return lc_cli_usage_error("render", "-o: expected a .png, .exr or .pfm file; got \"%s\"", out_path);
    }

    lc_diag diag;
    lc_diag_init(&diag);
    lc_scene *scene = NULL;
    if (lc_scene_load_named(scene_path, blend_scene, sets, set_count, &scene, &diag) != LC_OK) {
        free(default_out);
        return print_diag(&diag);
    }
    double t_loaded = now_seconds();
    {
        char warn[8192];
        if (lc_scene_warnings(scene, warn, sizeof warn) > 0)
            for (char *line = strtok(warn, "\n"); line; line = strtok(NULL, "\n"))
                fprintf(stderr, "lucerna render: warning: %s\n", line);
    }

    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    options.cancel = &interrupted;
    options.threads = threads > 0 ? (int)threads : 0;
    if (threads == 0)
        options.threads = (int)sysconf(_SC_NPROCESSORS_ONLN);
    if (progress.mode != PROGRESS_NONE) {
        options.progress = on_progress;
        options.progress_ctx = &progress;
    }

    if (lc_cli_frames_wanted(&frames, scene)) {
        if (progress.mode == PROGRESS_LINES)
            options.progress = NULL;
        int rc = lc_cli_render_frames(scene, scene_path, sets, set_count, &options, &frames, out_path,
                                      (int)depth, progress.mode == PROGRESS_LINES);
        lc_scene_destroy(scene);
        free(default_out);
        return rc;
    }

    lc_image *image = NULL;
    lc_render_stats stats;
    lc_render_stats_init(&stats);
    int status = 0;
    lc_status st = lc_render(scene, &options, &image, &stats, &diag);
    char buf[2048];
    if (st != LC_OK) {
        fprintf(stderr, "%s\n", lc_diag_format(&diag, buf, sizeof buf));
        status = (st == LC_ERROR_INVALID || st == LC_ERROR_IO) ? 2 : 1;
    }
    /* A partial image comes back only when interrupted with --save-partial. */
    if (image) {
        int ox = options.use_region ? options.region[0] : 0;
        int oy = options.use_region ? options.region[1] : 0;
        lc_diag_init(&diag);
        if (lc_render_write(scene, image, out_path, (int)depth, ox, oy, &diag) != LC_OK) {
            fprintf(stderr, "%s\n", lc_diag_format(&diag, buf, sizeof buf));
            status = 1;
        } else if (st != LC_OK) {
            fprintf(stderr, "lucerna render: wrote the finished tiles to %s\n", out_path);
        } else if (stats_path) {
            status = write_stats(stats_path, &stats, t_loaded - t0, now_seconds() - t0);
        }
    }
    lc_render_image_destroy(image);
    lc_render_stats_free(&stats);
    lc_scene_destroy(scene);
    free(default_out);
    return status;
}
