/* lucerna falloff: prints a lamp's distance factor and intensity (scene-format.md §8). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "args.h"
#include "cli.h"
#include "lucerna/lamp.h"
#include "lucerna/scene.h"

static const char falloff_help[] =
    "usage: lucerna falloff [SCENE --lamp NAME | --compat 2.49|2.79] [--set KEY=VALUE]...\n"
    "                       (--at R[,R...] | --from A --to B --steps N)\n"
    "\n"
    "Prints the distance falloff of a lamp as tab-separated columns\n"
    "  distance  visibility  intensity\n"
    "where visibility is BI's distance factor after the Sphere clip and the 0.001 cut-off,\n"
    "and intensity is the signed energy times visibility.\n"
    "\n"
    "  SCENE --lamp NAME   the lamp object NAME of a scene file\n"
    "  --compat V          without a scene: the default lamp of Blender 2.49 (default) or 2.79\n"
    "  --set KEY=VALUE     override a value; without a scene KEY is a lamp key\n"
    "                      (--set distance=10, --set falloff_type=INVERSE_SQUARE,\n"
    "                      --set 'falloff_curve={points: [[0,1],[1,0]]}'); with a scene it is\n"
    "                      a scene path (--set objects.Lamp.lamp.distance=10)\n"
    "  --at R,R,...        these distances (Blender units, >= 0)\n"
    "  --from A --to B --steps N   N >= 2 distances A + i(B - A)/(N - 1)\n";

enum { MAX_SETS = 256, MAX_AT = 100000 };

static int print_diag(const lc_diag *diag)
{
    char buf[2048];
    fprintf(stderr, "%s\n", lc_diag_format(diag, buf, sizeof buf));
    return 2;
}

/* Parses "R,R,..." into a fresh array; returns its length or -1 (error printed). */
static long parse_at_list(const char *text, double **out)
{
    long n = 1;
    for (const char *p = text; *p; p++)
        n += *p == ',';
    if (n > MAX_AT) {
        fprintf(stderr, "lucerna falloff: error: --at: at most %d distances\n", MAX_AT);
        return -1;
    }
    double *v = malloc((size_t)n * sizeof *v);
    char *copy = strdup(text);
    if (!v || !copy) {
        free(v);
        free(copy);
        fprintf(stderr, "lucerna falloff: error: out of memory\n");
        return -1;
    }
    long i = 0;
    char *save = NULL;
    for (char *tok = copy;; tok = NULL) {
        char *t = strtok_r(tok, ",", &save);
        if (!t)
            break;
        if (!lc_cli_parse_double(t, "--at", &v[i]) || v[i] < 0) {
            if (v[i] < 0)
                fprintf(stderr, "lucerna falloff: error: --at: a distance must be >= 0; got %s\n", t);
            free(v);
            free(copy);
            return -1;
        }
        i++;
    }
    free(copy);
    if (i != n) {
        free(v);
        fprintf(stderr, "lucerna falloff: error: --at: expected numbers separated by commas; got \"%s\"\n", text);
        return -1;
    }
    *out = v;
    return n;
}

int lc_cli_falloff(int argc, char **argv)
{
    const char *scene_path = NULL, *lamp_name = NULL, *compat_text = NULL, *at = NULL;
    const char *from_text = NULL, *to_text = NULL, *steps_text = NULL;
    const char *sets[MAX_SETS];
    int set_count = 0;

    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        const char *next = i + 1 < argc ? argv[i + 1] : NULL;
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
            fputs(falloff_help, stdout);
            return 0;
        }
        const char **slot = !strcmp(a, "--lamp")     ? &lamp_name
                            : !strcmp(a, "--compat") ? &compat_text
                            : !strcmp(a, "--at")     ? &at
                            : !strcmp(a, "--from")   ? &from_text
                            : !strcmp(a, "--to")     ? &to_text
                            : !strcmp(a, "--steps")  ? &steps_text
                                                     : NULL;
        if (slot || !strcmp(a, "--set")) {
            if (!next)
                return lc_cli_usage_error("falloff", "%s needs a value", a);
            if (slot) {
                *slot = next;
            } else {
                if (set_count == MAX_SETS)
                    return lc_cli_usage_error("falloff", "at most %d --set options", MAX_SETS);
                sets[set_count++] = next;
            }
            i++;
        } else if (!strcmp(a, "--plot")) {
            return lc_cli_usage_error("falloff", "--plot is not available in this version yet");
        } else if (a[0] == '-' && a[1] != '\0') {
            return lc_cli_usage_error("falloff", "unknown option \"%s\"", a);
        } else if (!scene_path) {
            scene_path = a;
        } else {
            return lc_cli_usage_error("falloff", "unexpected argument \"%s\"", a);
        }
    }

    if (scene_path && compat_text)
        return lc_cli_usage_error("falloff", "--compat goes without a SCENE (the scene sets its compat)");
    if (scene_path && !lamp_name)
        return lc_cli_usage_error("falloff", "a SCENE needs --lamp NAME");
    if (!scene_path && lamp_name)
        return lc_cli_usage_error("falloff", "--lamp needs a SCENE");
    if (!at == !(from_text || to_text || steps_text))
        return lc_cli_usage_error("falloff", "give either --at R[,R...] or --from A --to B --steps N");

    double *dist = NULL;
    long count = 0;
    if (at) {
        count = parse_at_list(at, &dist);
        if (count < 0)
            return 2;
    } else {
        double a, b;
        long n;
        if (!from_text || !to_text || !steps_text)
            return lc_cli_usage_error("falloff", "--from, --to and --steps go together");
        if (!lc_cli_parse_double(from_text, "--from", &a) || !lc_cli_parse_double(to_text, "--to", &b) ||
            !lc_cli_parse_int(steps_text, "--steps", 2, MAX_AT, &n))
            return 2;
        if (a < 0 || b < 0)
            return lc_cli_usage_error("falloff", "--from and --to must be >= 0");
        dist = malloc((size_t)n * sizeof *dist);
        if (!dist)
            return lc_cli_usage_error("falloff", "out of memory");
        for (long i = 0; i < n; i++)
            dist[i] = a + (double)i * (b - a) / (double)(n - 1);
        count = n;
    }

    lc_lamp lamp;
    lc_compat compat = LC_COMPAT_249;
    lc_diag diag;
    lc_diag_init(&diag);
    int status = 0;
    if (scene_path) {
        lc_scene *scene = NULL;
        if (lc_scene_load(scene_path, sets, set_count, &scene, &diag) != LC_OK) {
            status = print_diag(&diag);
        } else {
            const lc_lamp *found = lc_scene_find_lamp(scene, lamp_name);
            if (!found) {
                status = lc_cli_usage_error("falloff", "the scene has no lamp object named \"%s\"", lamp_name);
            } else {
                lamp = *found;
                compat = lc_scene_compat(scene);
            }
            lc_scene_destroy(scene);
        }
    } else {
        if (compat_text && lc_compat_parse(compat_text, &compat) != LC_OK) {
            status = lc_cli_usage_error("falloff", "--compat: expected 2.49 or 2.79; got \"%s\"", compat_text);
        } else {
            lc_lamp_init(&lamp, compat);
            if (lc_lamp_apply_sets(&lamp, compat, sets, set_count, &diag) != LC_OK)
                status = print_diag(&diag);
        }
    }
    if (status == 0) {
        float energy = lc_lamp_signed_energy(&lamp);
        printf("distance\tvisibility\tintensity\n");
        for (long i = 0; i < count; i++) {
            float v = lc_lamp_visibility(&lamp, compat, (float)dist[i]);
            printf("%.9g\t%.9g\t%.9g\n", dist[i], (double)v, (double)(energy * v));
        }
        if (fflush(stdout) != 0 || ferror(stdout)) {
            fprintf(stderr, "lucerna falloff: error: writing the output failed\n");
            status = 1;
        }
    }
    free(dist);
    return status;
}
