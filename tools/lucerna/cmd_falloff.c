/* SPDX-License-Identifier: MIT */
/* lucerna falloff: prints a lamp's distance factor and intensity (scene-format.md §8). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "args.h"
#include "cli.h"
#include "lucerna/anim.h"
#include "lucerna/lamp.h"
#include "lucerna/scene.h"
#include "plot.h"

static const char falloff_help[] =
    "usage: lucerna falloff [SCENE --lamp NAME... | --compat 2.49|2.79] [--set KEY=VALUE]...\n"
    "                       (--at R[,R...] | --from A --to B --steps N)\n"
    "                       [--variant 'LABEL: KEY=VALUE[; KEY=VALUE]...']... [--preset light-decays]\n"
    "                       [--plot FILE.svg|FILE.png [--plot-size WxH] [--title TEXT]]\n"
    "\n"
    "Prints the distance falloff of a lamp as tab-separated columns\n"
    "  distance  visibility  intensity\n"
    "where visibility is BI's distance factor after the Sphere clip and the 0.001 cut-off,\n"
    "and intensity is the signed energy times visibility. With several curves (lamps,\n"
    "variants, a preset) each adds the columns \"visibility (LABEL)\" and \"intensity (LABEL)\".\n"
    "\n"
    "  SCENE --lamp NAME   the lamp object NAME of a scene file; repeat --lamp for several\n"
    "  --frame N           with SCENE: the lamps as animated at frame N\n"
    "  --scene NAME        of a .blend SCENE, the scene NAME (default: the file's current one)\n"
    "  --compat V          without a scene: the default lamp of Blender 2.49 (default) or 2.79\n"
    "  --set KEY=VALUE     override a value; without a scene KEY is a lamp key\n"
    "                      (--set distance=10, --set falloff_type=INVERSE_SQUARE,\n"
    "                      --set 'falloff_curve={points: [[0,1],[1,0]]}'); with a scene it is\n"
    "                      a scene path (--set objects.Lamp.lamp.distance=10)\n"
    "  --at R,R,...        these distances (Blender units, >= 0)\n"
    "  --from A --to B --steps N   N >= 2 distances A + i(B - A)/(N - 1)\n"
    "  --variant 'LABEL: KEY=VALUE; ...'   a curve per lamp: the lamp with these lamp keys\n"
    "                      set (even with a scene: --variant 'short: distance=5'), named\n"
    "                      LABEL; repeatable ('base:' is the lamp as it is). Without\n"
    "                      --variant each lamp is one curve.\n"
    "  --preset light-decays   the manual's \"Light decays\" graph for the lamp of Dist D:\n"
    "                      (a) Inverse Linear, (b) Lin/Quad with Linear 0 and Quad 1,\n"
    "                      (c) both 0.5, (d) both 0, each also with Sphere (dashed);\n"
    "                      distances 0 to 2D unless --at or --from are given\n"
    "  --plot FILE         also draw intensity against distance (the same distances) as an\n"
    "                      SVG or PNG picked by the extension, with a legend\n"
    "  --plot-size WxH     the plot's size in points (SVG) or pixels (PNG); default 800x500,\n"
    "                      200 to 8192 each\n"
    "  --title TEXT        the plot's title\n"
    "  --angle DEG         spot lamps: the line DEG degrees off the spot axis (default 0):\n"
    "                      visibility is falloff times the cone factor; sun, hemi and area\n"
    "                      lamps are refused (they have no distance falloff)\n"
    "\n"
    "Exit status: 0 success, 1 the output or the plot could not be written, 2 a bad command\n"
    "line or scene.\n";

enum {
    MAX_SETS = 256,
    MAX_AT = 100000,
    MAX_LAMPS = 64,
    MAX_VARIANTS = 64,
    MAX_CURVES = 64,
    MAX_VARIANT_SETS = 64,
    LABEL_MAX = 256,
    PRESET_STEPS = 401
};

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

/* True if text is valid UTF-8 without control characters (a legend label or title). */
static bool printable_utf8(const char *text)
{
    const unsigned char *p = (const unsigned char *)text;
    while (*p) {
        unsigned c = *p;
        int extra = c < 0x80 ? 0 : (c & 0xE0) == 0xC0 ? 1 : (c & 0xF0) == 0xE0 ? 2 : (c & 0xF8) == 0xF0 ? 3 : -1;
        if (extra < 0 || c < 0x20 || c == 0x7F || c == 0xC0 || c == 0xC1 || c > 0xF4)
            return false;
        unsigned cp = extra == 0 ? c : c & (0x3Fu >> extra);
        for (int k = 1; k <= extra; k++) {
            if ((p[k] & 0xC0) != 0x80)
                return false;
            cp = cp << 6 | (p[k] & 0x3Fu);
        }
        /* overlong forms, surrogates, beyond U+10FFFF */
        if ((extra == 2 && cp < 0x800) || (extra == 3 && (cp < 0x10000 || cp > 0x10FFFF)) ||
            (cp >= 0xD800 && cp <= 0xDFFF))
            return false;
        p += 1 + extra;
    }
    return true;
}

/* One --variant: its label and its KEY=VALUE sets, pointing into `text` (owned). */
typedef struct falloff_variant {
    char *text;
    const char *label;
    const char *sets[MAX_VARIANT_SETS];
    int set_count;
} falloff_variant;

static char *trim(char *s)
{
    while (*s == ' ' || *s == '\t')
        s++;
    size_t n = strlen(s);
    while (n > 0 && (s[n - 1] == ' ' || s[n - 1] == '\t'))
        s[--n] = '\0';
    return s;
}

/* Parses "LABEL: KEY=VALUE[; KEY=VALUE]..." (the sets may be empty: the lamp as it is).
 * Returns false with the error printed. */
static bool parse_variant(const char *arg, falloff_variant *v)
{
    v->text = strdup(arg);
    v->set_count = 0;
    if (!v->text) {
        lc_cli_usage_error("falloff", "out of memory");
        return false;
    }
    char *colon = strchr(v->text, ':');
    if (!colon) {
        lc_cli_usage_error("falloff", "--variant: expected 'LABEL: KEY=VALUE[; KEY=VALUE]...'; got \"%s\"", arg);
        return false;
    }
    *colon = '\0';
    v->label = trim(v->text);
    if (!v->label[0] || strlen(v->label) >= LABEL_MAX || !printable_utf8(v->label)) {
        lc_cli_usage_error("falloff", "--variant: the LABEL before ':' must be 1 to %d bytes of printable UTF-8; got \"%s\"",
                           LABEL_MAX - 1, arg);
        return false;
    }
    char *save = NULL;
    for (char *tok = colon + 1;; tok = NULL) {
        char *t = strtok_r(tok, ";", &save);
        if (!t)
            break;
        t = trim(t);
        if (!t[0])
            continue;
        char *eq = strchr(t, '=');
        if (!eq) {
            lc_cli_usage_error("falloff", "--variant \"%s\": expected KEY=VALUE; got \"%s\"", v->label, t);
            return false;
        }
        /* "KEY = VALUE" becomes "KEY=VALUE" in place: the key ends before the spaces. */
        *eq = '\0';
        char *key_end = t + strlen(trim(t));
        char *value = trim(eq + 1);
        *key_end = '=';
        memmove(key_end + 1, value, strlen(value) + 1);
        if (v->set_count == MAX_VARIANT_SETS) {
            lc_cli_usage_error("falloff", "--variant \"%s\": at most %d KEY=VALUE", v->label, MAX_VARIANT_SETS);
            return false;
        }
        v->sets[v->set_count++] = t;
    }
    return true;
}

/* Parses "WxH" into a plot size. */
static bool parse_size(const char *text, int *w, int *h)
{
    char *end = NULL;
    long a = strtol(text, &end, 10);
    if (end == text || (*end != 'x' && *end != 'X'))
        return false;
    const char *rest = end + 1;
    long b = strtol(rest, &end, 10);
    if (end == rest || *end != '\0' || a < LC_PLOT_SIZE_MIN || a > LC_PLOT_SIZE_MAX || b < LC_PLOT_SIZE_MIN ||
        b > LC_PLOT_SIZE_MAX)
        return false;
    *w = (int)a;
    *h = (int)b;
    return true;
}

static const char *compat_name(lc_compat compat)
{
    return compat == LC_COMPAT_279 ? "2.79" : "2.49";
}

/* "Inverse Linear, Dist 20" and the like: the falloff as Blender's lamp panel shows it. */
static void describe_lamp(const lc_lamp *l, char *buf, size_t size)
{
    int n;
    switch (l->falloff_type) {
    case LC_FALLOFF_CONSTANT:
        n = snprintf(buf, size, "Constant");
        break;
    case LC_FALLOFF_INVERSE_LINEAR:
        n = snprintf(buf, size, "Inverse Linear");
        break;
    case LC_FALLOFF_INVERSE_SQUARE:
        n = snprintf(buf, size, "Inverse Square");
        break;
    case LC_FALLOFF_CUSTOM_CURVE:
        n = snprintf(buf, size, "Custom Curve");
        break;
    case LC_FALLOFF_LINEAR_QUADRATIC_WEIGHTED:
        n = snprintf(buf, size, "Lin/Quad, Linear %g, Quad %g", (double)l->linear_attenuation,
                     (double)l->quadratic_attenuation);
        break;
    default:
        n = snprintf(buf, size, "Inverse Coefficients %g, %g, %g", (double)l->constant_coefficient,
                     (double)l->linear_coefficient, (double)l->quadratic_coefficient);
        break;
    }
    if (n >= 0 && (size_t)n < size)
        snprintf(buf + n, size - (size_t)n, "%s, Dist %g", l->use_sphere ? ", Sphere" : "", (double)l->distance);
}

typedef struct falloff_curve {
    lc_lamp lamp;
    char label[LABEL_MAX + 64];
    int color;
    bool dashed;
    float *vis;     /* per distance */
    double *intens; /* per distance */
} falloff_curve;

/* The manual's "Light decays" figure (2.4x manual, Lamp Falloff): the four falloffs (a)–(d),
 * each solid and again with Sphere, dashed, in the same colour. */
static int preset_light_decays(const lc_lamp *base, falloff_curve *out)
{
    static const struct {
        const char *label;
        lc_falloff type;
        float linear, quad;
    } rows[4] = {
        {"(a) Inverse Linear", LC_FALLOFF_INVERSE_LINEAR, 0.0f, 1.0f},
        {"(b) Lin/Quad, Linear 0, Quad 1", LC_FALLOFF_LINEAR_QUADRATIC_WEIGHTED, 0.0f, 1.0f},
        {"(c) Lin/Quad, Linear 0.5, Quad 0.5", LC_FALLOFF_LINEAR_QUADRATIC_WEIGHTED, 0.5f, 0.5f},
        {"(d) Lin/Quad, Linear 0, Quad 0", LC_FALLOFF_LINEAR_QUADRATIC_WEIGHTED, 0.0f, 0.0f},
    };
    int n = 0;
    for (int i = 0; i < 4; i++) {
        for (int sphere = 0; sphere < 2; sphere++) {
            falloff_curve *c = &out[n++];
            c->lamp = *base;
            c->lamp.falloff_type = rows[i].type;
            c->lamp.linear_attenuation = rows[i].linear;
            c->lamp.quadratic_attenuation = rows[i].quad;
            c->lamp.use_sphere = sphere;
            snprintf(c->label, sizeof c->label, "%s%s", rows[i].label, sphere ? ", Sphere" : "");
            c->color = i;
            c->dashed = sphere;
        }
    }
    return n;
}

int lc_cli_falloff(int argc, char **argv)
{
    const char *blend_scene = NULL, *scene_path = NULL, *compat_text = NULL, *at = NULL;
    const char *from_text = NULL, *to_text = NULL, *steps_text = NULL;
    const char *plot_path = NULL, *size_text = NULL, *title_text = NULL, *preset = NULL;
    const char *angle_text = NULL;
    const char *sets[MAX_SETS], *lamp_names[MAX_LAMPS], *variant_args[MAX_VARIANTS];
    int set_count = 0, lamp_count = 0, variant_count = 0;
    const char *frame_text = NULL; /* --frame N: the lamps as animated at frame N */

    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        const char *next = i + 1 < argc ? argv[i + 1] : NULL;
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
            fputs(falloff_help, stdout);
            return 0;
        }
        const char **slot = !strcmp(a, "--compat")      ? &compat_text
                            : !strcmp(a, "--at")        ? &at
                            : !strcmp(a, "--from")      ? &from_text
                            : !strcmp(a, "--to")        ? &to_text
                            : !strcmp(a, "--steps")     ? &steps_text
                            : !strcmp(a, "--plot")      ? &plot_path
                            : !strcmp(a, "--plot-size") ? &size_text
                            : !strcmp(a, "--title")     ? &title_text
                            : !strcmp(a, "--preset")    ? &preset
                            : !strcmp(a, "--angle")     ? &angle_text
                            : !strcmp(a, "--frame")     ? &frame_text
                            : !strcmp(a, "--scene")     ? &blend_scene
                                                        : NULL;
        /* Repeatable options: their list, its length and its limit. */
        const char **list = !strcmp(a, "--set")       ? sets
                            : !strcmp(a, "--lamp")    ? lamp_names
                            : !strcmp(a, "--variant") ? variant_args
                                                      : NULL;
        int *list_count = list == sets ? &set_count : list == lamp_names ? &lamp_count : &variant_count;
        int list_max = list == sets ? MAX_SETS : list == lamp_names ? MAX_LAMPS : MAX_VARIANTS;
        if (slot || list) {
            if (!next)
                return lc_cli_usage_error("falloff", "%s needs a value", a);
            if (slot) {
                *slot = next;
            } else {
                if (*list_count == list_max)
                    return lc_cli_usage_error("falloff", "at most %d %s options", list_max, a);
                list[(*list_count)++] = next;
            }
            i++;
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
    if (scene_path && lamp_count == 0)
        return lc_cli_usage_error("falloff", "a SCENE needs --lamp NAME");
    if (!scene_path && lamp_count > 0)
        return lc_cli_usage_error("falloff", "--lamp needs a SCENE");
    if (preset && strcmp(preset, "light-decays") != 0)
        return lc_cli_usage_error("falloff", "--preset: the only preset is light-decays; got \"%s\"", preset);
    if (preset && (variant_count > 0 || lamp_count > 1))
        return lc_cli_usage_error("falloff", "--preset light-decays draws one lamp, without --variant");
    if (!preset && !at == !(from_text || to_text || steps_text))
        return lc_cli_usage_error("falloff", "give either --at R[,R...] or --from A --to B --steps N");
    if (at && (from_text || to_text || steps_text))
        return lc_cli_usage_error("falloff", "give either --at R[,R...] or --from A --to B --steps N, not both");
    lc_plot_format plot_format;
    if (plot_path && !lc_plot_format_of(plot_path, &plot_format))
        return lc_cli_usage_error("falloff", "--plot: expected FILE.svg or FILE.png; got \"%s\"", plot_path);
    if (!plot_path && (size_text || title_text))
        return lc_cli_usage_error("falloff", "--plot-size and --title go with --plot");
    int plot_w = LC_PLOT_WIDTH_DEFAULT, plot_h = LC_PLOT_HEIGHT_DEFAULT;
    if (size_text && !parse_size(size_text, &plot_w, &plot_h))
        return lc_cli_usage_error("falloff", "--plot-size: expected WxH, each %d to %d; got \"%s\"", LC_PLOT_SIZE_MIN,
                                  LC_PLOT_SIZE_MAX, size_text);
    if (title_text && !printable_utf8(title_text))
        return lc_cli_usage_error("falloff", "--title: expected printable UTF-8 text");
    int per_lamp = variant_count > 0 ? variant_count : 1;
    if ((preset ? 8 : (lamp_count > 0 ? lamp_count : 1) * per_lamp) > MAX_CURVES)
        return lc_cli_usage_error("falloff", "at most %d curves (lamps times variants)", MAX_CURVES);

    /* Everything below frees through `done`. */
    falloff_variant variants[MAX_VARIANTS];
    int variants_parsed = 0;
    falloff_curve *curves = NULL;
    int curve_count = 0;
    double *dist = NULL;
    long count = 0;
    int status = 0;
    lc_diag diag;
    lc_diag_init(&diag);
    lc_scene *scene = NULL;
    lc_lamp base[MAX_LAMPS];
    const char *base_names[MAX_LAMPS];
    int base_count = 0;
    lc_compat compat = LC_COMPAT_249;

    for (; variants_parsed < variant_count; variants_parsed++) {
        if (!parse_variant(variant_args[variants_parsed], &variants[variants_parsed])) {
            variants_parsed++;
            status = 2;
            goto done;
        }
    }

    if (at) {
        count = parse_at_list(at, &dist);
        if (count < 0) {
            status = 2;
            goto done;
        }
    } else if (from_text || to_text || steps_text) {
        double a, b;
        long n;
        if (!from_text || !to_text || !steps_text) {
            status = lc_cli_usage_error("falloff", "--from, --to and --steps go together");
            goto done;
        }
        if (!lc_cli_parse_double(from_text, "--from", &a) || !lc_cli_parse_double(to_text, "--to", &b) ||
            !lc_cli_parse_int(steps_text, "--steps", 2, MAX_AT, &n)) {
            status = 2;
            goto done;
        }
        if (a < 0 || b < 0) {
            status = lc_cli_usage_error("falloff", "--from and --to must be >= 0");
            goto done;
        }
        dist = malloc((size_t)n * sizeof *dist);
        if (!dist) {
            status = lc_cli_usage_error("falloff", "out of memory");
            goto done;
        }
        for (long i = 0; i < n; i++)
            dist[i] = a + (double)i * (b - a) / (double)(n - 1);
        count = n;
    }

    if (scene_path) {
        if (lc_scene_load_named(scene_path, blend_scene, sets, set_count, &scene, &diag) != LC_OK) {
            status = print_diag(&diag);
            goto done;
        }
        long frame;
        if (frame_text && !lc_cli_parse_int(frame_text, "--frame", -1048574, 1048574, &frame)) {
            status = 2;
            goto done;
        }
        if (frame_text && lc_scene_set_frame(scene, (int)frame, &diag) != LC_OK) {
            status = print_diag(&diag);
            goto done;
        }
        compat = lc_scene_compat(scene);
        for (int i = 0; i < lamp_count; i++) {
            const lc_lamp *found = lc_scene_find_lamp(scene, lamp_names[i]);
            if (!found) {
                status = lc_cli_usage_error("falloff", "the scene has no lamp object named \"%s\"", lamp_names[i]);
                goto done;
            }
            base[base_count] = *found;
            base_names[base_count++] = lamp_names[i];
        }
    } else {
        if (compat_text && lc_compat_parse(compat_text, &compat) != LC_OK) {
            status = lc_cli_usage_error("falloff", "--compat: expected 2.49 or 2.79; got \"%s\"", compat_text);
            goto done;
        }
        lc_lamp_init(&base[0], compat);
        if (lc_lamp_apply_sets(&base[0], compat, sets, set_count, &diag) != LC_OK) {
            status = print_diag(&diag);
            goto done;
        }
        base_names[0] = NULL;
        base_count = 1;
    }

    curves = calloc(MAX_CURVES, sizeof *curves);
    if (!curves) {
        status = lc_cli_usage_error("falloff", "out of memory");
        goto done;
    }
    if (preset) {
        curve_count = preset_light_decays(&base[0], curves);
        if (!dist) {
            /* 0 to 2D, as the figure's x axis. */
            count = PRESET_STEPS;
            dist = malloc((size_t)count * sizeof *dist);
            if (!dist) {
                status = lc_cli_usage_error("falloff", "out of memory");
                goto done;
            }
            for (long i = 0; i < count; i++)
                dist[i] = 2.0 * (double)base[0].distance * (double)i / (double)(count - 1);
        }
    } else {
        for (int l = 0; l < base_count; l++) {
            for (int v = 0; v < per_lamp; v++) {
                falloff_curve *c = &curves[curve_count];
                c->lamp = base[l];
                c->color = curve_count;
                c->dashed = false;
                if (variant_count > 0 &&
                    lc_lamp_apply_sets(&c->lamp, compat, variants[v].sets, variants[v].set_count, &diag) != LC_OK) {
                    fprintf(stderr, "lucerna falloff: error: --variant \"%s\":\n", variants[v].label);
                    status = print_diag(&diag);
                    goto done;
                }
                char what[LABEL_MAX];
                if (variant_count > 0)
                    snprintf(what, sizeof what, "%s", variants[v].label);
                else
                    describe_lamp(&c->lamp, what, sizeof what);
                if (base_names[l] && (base_count > 1 || variant_count == 0))
                    snprintf(c->label, sizeof c->label, "%s: %s", base_names[l], what);
                else
                    snprintf(c->label, sizeof c->label, "%s", what);
                curve_count++;
            }
        }
    }

    /* Spot lamps: falloff × cone along a line at --angle degrees off the axis (in the lamp's
     * XZ plane, so a square spot's per-axis angle is the same). Sun, hemi and area lamps have
     * no distance falloff to print. */
    double angle = 0.0;
    if (angle_text && !lc_cli_parse_double(angle_text, "--angle", &angle)) {
        status = 2;
        goto done;
    }
    if (angle_text && !(angle >= 0.0 && angle <= 180.0)) {
        status = lc_cli_usage_error("falloff", "--angle: expected 0 to 180 degrees; got %s", angle_text);
        goto done;
    }
    for (int c = 0; c < curve_count; c++) {
        lc_lamp_type t = curves[c].lamp.type;
        if (t == LC_LAMP_SUN || t == LC_LAMP_HEMI || t == LC_LAMP_AREA) {
            fprintf(stderr, "lucerna falloff: error: %s%sa %s lamp has no distance falloff: %s\n",
                    base_names[0] ? curves[c].label : "", base_names[0] ? ": " : "", lc_lamp_type_name(t),
                    t == LC_LAMP_AREA ? "its light follows its form factor (lucerna render)"
                                      : "the same light at every distance");
            status = 2;
            goto done;
        }
        if (angle_text && t != LC_LAMP_SPOT) {
            status = lc_cli_usage_error("falloff", "--angle is for SPOT lamps; %s is a %s lamp", curves[c].label,
                                        lc_lamp_type_name(t));
            goto done;
        }
    }
    float cos_angle = (float)cos(angle * 3.14159265358979323846 / 180.0);

    for (int c = 0; c < curve_count; c++) {
        curves[c].vis = malloc((size_t)count * sizeof *curves[c].vis);
        curves[c].intens = malloc((size_t)count * sizeof *curves[c].intens);
        if (!curves[c].vis || !curves[c].intens) {
            status = lc_cli_usage_error("falloff", "out of memory");
            goto done;
        }
        float energy = lc_lamp_signed_energy(&curves[c].lamp);
        for (long i = 0; i < count; i++) {
            curves[c].vis[i] = curves[c].lamp.type == LC_LAMP_SPOT
                                   ? lc_lamp_spot_visibility(&curves[c].lamp, compat, (float)dist[i], cos_angle)
                                   : lc_lamp_visibility(&curves[c].lamp, compat, (float)dist[i]);
            curves[c].intens[i] = (double)(energy * curves[c].vis[i]);
        }
    }

    /* The table: one curve keeps the plain three columns. */
    if (curve_count == 1) {
        printf("distance\tvisibility\tintensity\n");
    } else {
        printf("distance");
        for (int c = 0; c < curve_count; c++)
            printf("\tvisibility (%s)\tintensity (%s)", curves[c].label, curves[c].label);
        printf("\n");
    }
    for (long i = 0; i < count; i++) {
        printf("%.9g", dist[i]);
        for (int c = 0; c < curve_count; c++)
            printf("\t%.9g\t%.9g", (double)curves[c].vis[i], curves[c].intens[i]);
        printf("\n");
    }
    if (fflush(stdout) != 0 || ferror(stdout)) {
        fprintf(stderr, "lucerna falloff: error: writing the output failed\n");
        status = 1;
        goto done;
    }

    if (plot_path) {
        lc_plot_curve pc[MAX_CURVES];
        for (int c = 0; c < curve_count; c++)
            pc[c] = (lc_plot_curve){curves[c].label, dist, curves[c].intens, count, curves[c].color, curves[c].dashed};
        char title[LABEL_MAX + 64];
        if (title_text)
            snprintf(title, sizeof title, "%s", title_text);
        else if (preset)
            snprintf(title, sizeof title, "Light decays (Dist D = %g BU)", (double)base[0].distance);
        else
            snprintf(title, sizeof title, "Lamp distance falloff (compat %s)", compat_name(compat));
        lc_plot plot = {title, "distance (BU)", "intensity", plot_w, plot_h, pc, curve_count};
        lc_diag_init(&diag);
        lc_status st = lc_plot_write(&plot, plot_path, &diag);
        if (st != LC_OK) {
            print_diag(&diag);
            status = st == LC_ERROR_INVALID ? 2 : 1;
        }
    }

done:
    for (int v = 0; v < variants_parsed; v++)
        free(variants[v].text);
    if (curves)
        for (int c = 0; c < MAX_CURVES; c++) {
            free(curves[c].vis);
            free(curves[c].intens);
        }
    free(curves);
    free(dist);
    lc_scene_destroy(scene);
    return status;
}
