/* lucerna convert: a scene to a complete Lucerna scene file (cli.md, "lucerna convert"). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "args.h"
#include "cli.h"
#include "lucerna/scene.h"

static const char convert_help[] =
    "usage: lucerna convert SCENE -o OUT.yaml|OUT.json [--set KEY=VALUE]... [--scene NAME]\n"
    "\n"
    "Loads and validates SCENE and writes it as a complete Lucerna scene file (format\n"
    "lucerna/1): every section and every key, defaults filled in, in the documented order.\n"
    "Rendering OUT gives the same image as rendering SCENE, bit for bit, and converting OUT\n"
    "again gives the same file (but for the first comment line, which names the source).\n"
    "\n"
    "  -o OUT            the file to write: .yaml or .yml (YAML), .json (JSON). It is written\n"
    "                    to a temporary file beside OUT and renamed, so OUT is never half\n"
    "                    written. Mesh file paths are rewritten relative to OUT's folder;\n"
    "                    inline meshes stay inline, primitives stay primitives.\n"
    "  --set KEY=VALUE   override a scene value before converting (as for render)\n"
    "  --scene NAME      the scene to read from a file that holds several (.blend)\n"
    "\n"
    "Exit status: 0 written, 1 OUT could not be written, 2 bad command line or scene.\n";

enum { MAX_SETS = 256 };

static bool has_extension(const char *path, const char *ext)
{
    size_t n = strlen(path), m = strlen(ext);
    return n > m && !strcasecmp(path + n - m, ext) && path[n - m - 1] != '/';
}

int lc_cli_convert(int argc, char **argv)
{
    const char *scene_path = NULL, *out_path = NULL, *scene_name = NULL;
    const char *sets[MAX_SETS];
    int set_count = 0;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        const char *next = i + 1 < argc ? argv[i + 1] : NULL;
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
            fputs(convert_help, stdout);
            return 0;
        }
        bool takes_value = !strcmp(a, "-o") || !strcmp(a, "--set") || !strcmp(a, "--scene");
        if (takes_value && !next)
            return lc_cli_usage_error("convert", "%s needs a value", a);
        if (!strcmp(a, "-o")) {
            out_path = next;
        } else if (!strcmp(a, "--set")) {
            if (set_count == MAX_SETS)
                return lc_cli_usage_error("convert", "at most %d --set options", MAX_SETS);
            sets[set_count++] = next;
        } else if (!strcmp(a, "--scene")) {
            scene_name = next;
        } else if (a[0] == '-' && a[1] != '\0') {
            return lc_cli_usage_error("convert", "unknown option \"%s\"", a);
        } else if (!scene_path) {
            scene_path = a;
            continue;
        } else {
            return lc_cli_usage_error("convert", "unexpected argument \"%s\"", a);
        }
        i++;
    }
    if (!scene_path)
        return lc_cli_usage_error("convert", "missing SCENE");
    if (!out_path)
        return lc_cli_usage_error("convert", "missing -o OUT (a .yaml, .yml or .json file)");
    bool json = has_extension(out_path, ".json");
    if (!json && !has_extension(out_path, ".yaml") && !has_extension(out_path, ".yml"))
        return lc_cli_usage_error("convert", "-o: expected a .yaml, .yml or .json file; got \"%s\"",
                                  out_path);

    char buf[2048];
    lc_diag diag;
    lc_diag_init(&diag);
    lc_scene *scene = NULL;
    if (lc_scene_load_named(scene_path, scene_name, sets, set_count, &scene, &diag) != LC_OK) {
        fprintf(stderr, "%s\n", lc_diag_format(&diag, buf, sizeof buf));
        return 2;
    }
    /* The source's last path component: the comment must not depend on where it was run. */
    const char *base = strrchr(scene_path, '/');
    base = base ? base + 1 : scene_path;
    size_t n = strlen(base) + 128;
    char *comment = malloc(n);
    if (!comment) {
        lc_scene_destroy(scene);
        fprintf(stderr, "lucerna convert: error: out of memory\n");
        return 1;
    }
    snprintf(comment, n, "%s, converted by lucerna %s convert", base, LC_VERSION);
    for (char *p = comment; *p; p++) /* a file name with a line break stays one line */
        if (*p == '\n' || *p == '\r')
            *p = '?';
    lc_scene_write_options options;
    lc_scene_write_options_init(&options);
    options.syntax = json ? LC_SCENE_SYNTAX_JSON : LC_SCENE_SYNTAX_YAML;
    options.comment = comment;
    lc_status st = lc_scene_write(scene, out_path, &options, &diag);
    free(comment);
    lc_scene_destroy(scene);
    if (st != LC_OK) {
        fprintf(stderr, "%s\n", lc_diag_format(&diag, buf, sizeof buf));
        return st == LC_ERROR_INVALID ? 2 : 1;
    }
    return 0;
}
