/* SPDX-License-Identifier: MIT */
/* The panel server (panel.h, docs/panel.md): libmicrohttpd with a thread per connection,
 * one render worker with a generation counter, an undo history of edit lists. */
#include "panel/panel.h"

#include <errno.h>
#include <fcntl.h>
#include <libfyaml.h>
#include <math.h>
#include <microhttpd.h>
#include <netinet/in.h>
#include <arpa/inet.h>
#include <pthread.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "core/diag.h"
#include "io/image.h"
#include "lucerna/render.h"
#include "lucerna/scene.h"
#include "panel/assets.h"
#include "panel/edits.h"
#include "panel/json.h"
#include "scene/lamp_schema.h"
#include "scene/scene.h"
#include "scene/tree.h"

enum { HISTORY_MAX = 256, NAME_MAX_LEN = 256 };

typedef struct frame {
    unsigned char *rgba;
    int width, height;
    unsigned gen;
    int pass, passes;
    double ms;
} frame;

struct lc_panel {
    char *path, *output;
    char *text;           /* the scene file's bytes (as last loaded or saved) */
    size_t text_len;
    lc_scene *scene;      /* the file with the current edits; NULL if it failed to load */
    char error[2048];     /* why it failed (file:line:column: error: …) */
    lc_compat compat;
    int object_count;
    char **names;         /* object names, for --set paths */

    lc_edits history[HISTORY_MAX];
    int hist_count, hist_pos; /* history[hist_pos] is the current edit list */
    char last_group[64];

    pthread_mutex_t lock;
    pthread_cond_t wake;   /* the worker: a new generation or quit */
    pthread_cond_t events; /* SSE readers: state or frame changed, or quit */
    pthread_cond_t idle;
    unsigned rev, gen, done_gen;
    volatile sig_atomic_t cancel;
    bool quit;
    frame frame;
    pthread_t worker;
    bool worker_started;
    int threads;

    struct MHD_Daemon *daemon;
    int port;
    char token[40];
    char listen[64];
    size_t max_body;
};

/* ---- Scene state (under lock) ---- */

static lc_edits *current(lc_panel *p) { return &p->history[p->hist_pos]; }

static void free_names(lc_panel *p)
{
    for (int i = 0; i < p->object_count; i++)
        free(p->names[i]);
    free(p->names);
    p->names = NULL;
    p->object_count = 0;
}

/* Loads the file text with `edits` plus `extra` sets; *out NULL with diag on error. */
static lc_status load_with(lc_panel *p, const lc_edits *edits, const char *const *extra,
                           int extra_count, lc_scene **out, lc_diag *diag)
{
    int n = 0;
    char **sets = lc_edits_sets(edits, (const char *const *)p->names, &n);
    if (!sets)
        return lc_diag_set(diag, LC_ERROR_NOMEM, p->path, 0, 0, "", "out of memory");
    const char **all = calloc((size_t)(n + extra_count) + 1, sizeof *all);
    if (!all) {
        lc_sets_free(sets, n);
        return lc_diag_set(diag, LC_ERROR_NOMEM, p->path, 0, 0, "", "out of memory");
    }
    for (int i = 0; i < n; i++)
        all[i] = sets[i];
    for (int i = 0; i < extra_count; i++)
        all[n + i] = extra[i];
    lc_status st = lc_scene_load_string(p->text, p->path, all, n + extra_count, out, diag);
    free(all);
    lc_sets_free(sets, n);
    return st;
}

/* Re-reads the object names from a scene loaded without edits. */
static void take_names(lc_panel *p, const lc_scene *s)
{
    free_names(p);
    int n = lc_scene_object_count(s);
    p->names = calloc((size_t)n + 1, sizeof *p->names);
    if (!p->names)
        return;
    for (int i = 0; i < n; i++) {
        const char *name = lc_scene_object_name(s, i);
        size_t len = strlen(name) + 1;
        p->names[i] = malloc(len);
        if (!p->names[i])
            break;
        memcpy(p->names[i], name, len);
        p->object_count = i + 1;
    }
}

static void reset_history(lc_panel *p)
{
    for (int i = 0; i < p->hist_count; i++)
        lc_edits_free(&p->history[i]);
    p->hist_count = 1;
    p->hist_pos = 0;
    p->last_group[0] = '\0';
}

/* (Re)loads the file's text from disk, drops the edits. */
static void reload_file(lc_panel *p)
{
    lc_diag diag;
    lc_diag_init(&diag);
    free(p->text);
    p->text = NULL;
    lc_scene_destroy(p->scene);
    p->scene = NULL;
    p->error[0] = '\0';
    reset_history(p);
    free_names(p);
    lc_status st = lc_scene_read_file(p->path, &p->text, &p->text_len, &diag);
    if (st == LC_OK)
        st = lc_scene_load_string(p->text, p->path, NULL, 0, &p->scene, &diag);
    if (st != LC_OK) {
        lc_diag_format(&diag, p->error, sizeof p->error);
        return;
    }
    p->compat = lc_scene_compat(p->scene);
    take_names(p, p->scene);
}

/* ---- Values as JSON and as YAML ---- */

static int enum_index(const lc_lamp_ui_field *f, const lc_lamp *lamp)
{
    int v;
    memcpy(&v, (const char *)lamp + f->offset, sizeof v);
    return lc_lamp_enum_index(f->key, v);
}

static void curve_json(lc_buf *b, const lc_curve *c, const bool *selected, lc_compat compat)
{
    const char *const *hn = lc_lamp_enum_names("handle_types", LC_COMPAT_279);
    lc_buf_add(b, "{\"points\":[", 11);
    for (int i = 0; i < c->count; i++) {
        lc_buf_printf(b, "%s[", i ? "," : "");
        lc_buf_num(b, c->points[i].x);
        lc_buf_add(b, ",", 1);
        lc_buf_num(b, c->points[i].y);
        lc_buf_add(b, "]", 1);
    }
    lc_buf_add(b, "],\"handle_types\":[", 18);
    for (int i = 0; i < c->count; i++) {
        if (i)
            lc_buf_add(b, ",", 1);
        lc_buf_str(b, hn[c->points[i].handle]);
    }
    lc_buf_add(b, "]", 1);
    if (selected) {
        lc_buf_add(b, ",\"selected\":[", 13);
        for (int i = 0; i < c->count; i++)
            lc_buf_printf(b, "%s%s", i ? "," : "", selected[i] ? "true" : "false");
        lc_buf_add(b, "]", 1);
    }
    lc_buf_printf(b, ",\"extend\":");
    lc_buf_str(b, lc_lamp_enum_names("extend", compat)[c->extend]);
    lc_buf_printf(b, ",\"use_clip\":%s,\"table_min\":", c->use_clip ? "true" : "false");
    lc_buf_num(b, c->table_min);
    lc_buf_add(b, ",\"table_max\":", 13);
    lc_buf_num(b, c->table_max);
    lc_buf_add(b, ",\"ext_in\":[", 11);
    lc_buf_num(b, c->ext_in[0]);
    lc_buf_add(b, ",", 1);
    lc_buf_num(b, c->ext_in[1]);
    lc_buf_add(b, "],\"ext_out\":[", 13);
    lc_buf_num(b, c->ext_out[0]);
    lc_buf_add(b, ",", 1);
    lc_buf_num(b, c->ext_out[1]);
    lc_buf_add(b, "],\"table\":[", 11);
    for (int i = 0; i < LC_CURVE_TABLE_SIZE; i++) {
        if (i)
            lc_buf_add(b, ",", 1);
        lc_buf_num(b, c->table[i]);
    }
    lc_buf_add(b, "]}", 2);
}

static void value_json(lc_buf *b, const lc_lamp_ui_field *f, const lc_lamp *lamp, lc_compat compat)
{
    const char *at = (const char *)lamp + f->offset;
    switch (f->kind) {
    case LC_UI_FLOAT: {
        float v;
        memcpy(&v, at, sizeof v);
        lc_buf_num(b, v);
        break;
    }
    case LC_UI_INT: {
        int v;
        memcpy(&v, at, sizeof v);
        lc_buf_printf(b, "%d", v);
        break;
    }
    case LC_UI_BOOL: {
        bool v;
        memcpy(&v, at, sizeof v);
        lc_buf_printf(b, "%s", v ? "true" : "false");
        break;
    }
    case LC_UI_ENUM: {
        const char *const *names = lc_lamp_enum_names(f->key, LC_COMPAT_279);
        int i = enum_index(f, lamp);
        lc_buf_str(b, names && i >= 0 ? names[i] : "");
        break;
    }
    case LC_UI_COLOR: {
        float v[3];
        memcpy(v, at, sizeof v);
        lc_buf_printf(b, "[");
        for (int i = 0; i < 3; i++) {
            if (i)
                lc_buf_add(b, ",", 1);
            lc_buf_num(b, v[i]);
        }
        lc_buf_printf(b, "]");
        break;
    }
    case LC_UI_CURVE:
        curve_json(b, &lamp->falloff_curve, NULL, compat);
        break;
    }
}

/* The YAML text of a curve, as --set and Save write it. */
static void curve_yaml(lc_buf *b, const lc_curve *c, lc_compat compat)
{
    const char *const *hn = lc_lamp_enum_names("handle_types", LC_COMPAT_279);
    lc_buf_printf(b, "{points: [");
    for (int i = 0; i < c->count; i++)
        lc_buf_printf(b, "%s[%.9g, %.9g]", i ? ", " : "", (double)c->points[i].x,
                      (double)c->points[i].y);
    lc_buf_printf(b, "], handle_types: [");
    for (int i = 0; i < c->count; i++)
        lc_buf_printf(b, "%s%s", i ? ", " : "", hn[c->points[i].handle]);
    lc_buf_printf(b, "], extend: %s, use_clip: %s}", lc_lamp_enum_names("extend", compat)[c->extend],
                  c->use_clip ? "true" : "false");
}

static void lamp_json(lc_buf *b, const lc_lamp *lamp, lc_compat compat)
{
    int n;
    const lc_lamp_ui_field *fields = lc_lamp_ui_fields(&n);
    lc_buf_add(b, "{", 1);
    for (int i = 0; i < n; i++) {
        if (i)
            lc_buf_add(b, ",", 1);
        lc_buf_str(b, fields[i].key);
        lc_buf_add(b, ":", 1);
        value_json(b, &fields[i], lamp, compat);
    }
    lc_buf_add(b, "}", 1);
}

static const char *widget_names[] = {"number", "slider", "toggle", "menu", "row", "color", "curve"};
static const char *kind_names[] = {"float", "int", "bool", "enum", "color", "curve"};

/* An enum name as Blender's menus show it. */
static void enum_label(const char *name, lc_compat compat, char *out, size_t size)
{
    static const char *const special[][3] = {
        {"LINEAR_QUADRATIC_WEIGHTED", "Lin/Quad Weighted", "Lin/Quad Weighted"},
        {"NOSHADOW", "No Shadow", "No Shadow"},
        {"ADAPTIVE_QMC", "Adaptive QMC", "Adaptive QMC"},
        {"CONSTANT_QMC", "Constant QMC", "Constant QMC"},
        {"POINT", "Lamp", "Point"},
        {"RECTANGLE", "Rect", "Rectangle"},
    };
    for (size_t i = 0; i < sizeof special / sizeof special[0]; i++) {
        if (!strcmp(name, special[i][0])) {
            snprintf(out, size, "%s", special[i][compat == LC_COMPAT_249 ? 1 : 2]);
            return;
        }
    }
    size_t o = 0;
    bool start = true;
    for (const char *c = name; *c && o + 1 < size; c++) {
        if (*c == '_') {
            out[o++] = ' ';
            start = true;
        } else {
            out[o++] = start ? *c : (char)(*c >= 'A' && *c <= 'Z' ? *c - 'A' + 'a' : *c);
            start = false;
        }
    }
    out[o] = '\0';
}

static void schema_json(lc_buf *b, lc_compat compat)
{
    int n;
    const lc_lamp_ui_field *fields = lc_lamp_ui_fields(&n);
    lc_lamp def;
    lc_lamp_init(&def, compat);
    lc_buf_printf(b, "{\"compat\":\"%s\",\"fields\":[", compat == LC_COMPAT_249 ? "2.49" : "2.79");
    bool first = true;
    for (int i = 0; i < n; i++) {
        const lc_lamp_ui_field *f = &fields[i];
        const lc_field_ui *u = &f->ui[compat];
        if (!u->label)
            continue;
        lc_buf_printf(b, "%s{\"key\":", first ? "" : ",");
        first = false;
        lc_buf_str(b, f->key);
        lc_buf_printf(b, ",\"kind\":\"%s\",\"widget\":\"%s\",\"label\":", kind_names[f->kind],
                      widget_names[u->widget]);
        lc_buf_str(b, u->label);
        lc_buf_add(b, ",\"panel\":", 9);
        lc_buf_str(b, u->panel);
        lc_buf_printf(b, ",\"order\":%d,\"inverted\":%s,\"min\":", u->order, u->inverted ? "true" : "false");
        lc_buf_num(b, f->hard_min);
        lc_buf_printf(b, ",\"min_open\":%s,\"max\":", f->min_open ? "true" : "false");
        lc_buf_num(b, f->hard_max);
        lc_buf_add(b, ",\"soft_min\":", 12);
        lc_buf_num(b, u->soft_min);
        lc_buf_add(b, ",\"soft_max\":", 12);
        lc_buf_num(b, u->soft_max);
        lc_buf_add(b, ",\"step\":", 8);
        lc_buf_num(b, u->step);
        lc_buf_printf(b, ",\"decimals\":%d,\"show_if\":", u->decimals);
        if (u->show_if)
            lc_buf_str(b, u->show_if);
        else
            lc_buf_add(b, "null", 4);
        lc_buf_add(b, ",\"tip\":", 7);
        lc_buf_str(b, f->tip);
        /* the lamp types that show it, from the key table's masks */
        lc_buf_add(b, ",\"types\":[", 10);
        unsigned types = lc_lamp_key_types(f->key);
        const char *const *tn = lc_lamp_enum_names("type", compat);
        for (int t = 0, k = 0; tn[t]; t++) {
            if (!(types & (1u << t)))
                continue;
            if (k++)
                lc_buf_add(b, ",", 1);
            lc_buf_str(b, tn[t]);
        }
        lc_buf_add(b, "]", 1);
        lc_buf_printf(b, ",\"set\":\"objects.LAMP.lamp.%s=VALUE\",\"default\":", f->key);
        value_json(b, f, &def, compat);
        const char *const *names = lc_lamp_enum_names(f->key, compat);
        if (f->kind == LC_UI_ENUM && names) {
            lc_buf_add(b, ",\"options\":[", 12);
            for (int k = 0; names[k]; k++) {
                char label[64];
                enum_label(names[k], compat, label, sizeof label);
                lc_buf_printf(b, "%s{\"value\":", k ? "," : "");
                lc_buf_str(b, names[k]);
                lc_buf_add(b, ",\"label\":", 9);
                lc_buf_str(b, label);
                lc_buf_add(b, "}", 1);
            }
            lc_buf_add(b, "]", 1);
        }
        if (f->kind == LC_UI_CURVE) {
            const char *const *hn = lc_lamp_enum_names("handle_types", compat);
            lc_buf_add(b, ",\"handle_types\":[", 17);
            for (int k = 0; hn[k]; k++) {
                char label[64];
                enum_label(hn[k], compat, label, sizeof label);
                lc_buf_printf(b, "%s{\"value\":\"%s\",\"label\":", k ? "," : "", hn[k]);
                lc_buf_str(b, label);
                lc_buf_add(b, "}", 1);
            }
            lc_buf_printf(b, "%s", "],\"extend\":[{\"value\":\"EXTRAPOLATED\",\"label\":\"Extrapolated\"},"
                                   "{\"value\":\"HORIZONTAL\",\"label\":\"Horizontal\"}]");
        }
        lc_buf_add(b, "}", 1);
    }
    lc_buf_add(b, "]}", 2);
}

static void state_json(lc_panel *p, lc_buf *b)
{
    lc_buf_printf(b, "{\"rev\":%u,\"gen\":%u,\"file\":", p->rev, p->gen);
    lc_buf_str(b, p->path);
    lc_buf_printf(b, ",\"compat\":\"%s\",\"error\":", p->compat == LC_COMPAT_249 ? "2.49" : "2.79");
    if (p->error[0])
        lc_buf_str(b, p->error);
    else
        lc_buf_add(b, "null", 4);
    lc_buf_printf(b, ",\"can_undo\":%s,\"can_redo\":%s,\"edits\":%d,\"lamps\":[",
                  p->hist_pos > 0 ? "true" : "false",
                  p->hist_pos + 1 < p->hist_count ? "true" : "false", current(p)->count);
    bool first = true;
    if (p->scene) {
        for (int i = 0; i < p->scene->object_count; i++) {
            const lc_object *o = &p->scene->objects[i];
            if (o->type != LC_OBJECT_LAMP)
                continue;
            lc_buf_printf(b, "%s{\"name\":", first ? "" : ",");
            first = false;
            lc_buf_str(b, o->name);
            lc_buf_printf(b, ",\"object\":%d,\"location\":[", i);
            for (int k = 0; k < 3; k++) {
                if (k)
                    lc_buf_add(b, ",", 1);
                lc_buf_num(b, o->location[k]);
            }
            lc_buf_add(b, "],\"values\":", 11);
            lamp_json(b, &o->lamp, p->compat);
            lc_buf_add(b, "}", 1);
        }
    }
    lc_buf_add(b, "],\"objects\":[", 13);
    first = true;
    if (p->scene) {
        for (int i = 0; i < p->scene->object_count; i++) {
            const lc_object *o = &p->scene->objects[i];
            if (o->type != LC_OBJECT_MESH)
                continue;
            /* The primitive's radius (or a unit half-size) scaled: the views' footprint. */
            float r = 1.0f;
            if (o->mesh.source == LC_MESH_PRIMITIVE) {
                lc_primitive_type t = o->mesh.primitive.type;
                r = t == LC_PRIMITIVE_UV_SPHERE || t == LC_PRIMITIVE_ICO_SPHERE
                        ? o->mesh.primitive.size : o->mesh.primitive.radius;
                if (!(r > 0))
                    r = 1.0f;
            }
            lc_buf_printf(b, "%s{\"name\":", first ? "" : ",");
            first = false;
            lc_buf_str(b, o->name);
            bool flat = o->mesh.source == LC_MESH_PRIMITIVE && o->mesh.primitive.type == LC_PRIMITIVE_PLANE;
            for (int side = 0; side < 2; side++) {
                lc_buf_add(b, side ? "],\"max\":[" : ",\"min\":[", side ? 9 : 8);
                for (int k = 0; k < 3; k++) {
                    float s = k == 2 && flat ? 0.0f : fabsf(o->scale[k]) * r;
                    lc_buf_printf(b, "%s", k ? "," : "");
                    lc_buf_num(b, o->location[k] + (side ? s : -s));
                }
            }
            lc_buf_add(b, "]}", 2);
        }
    }
    lc_buf_add(b, "],\"sets\":[", 10);
    int n = 0;
    char **sets = lc_edits_sets(current(p), (const char *const *)p->names, &n);
    for (int i = 0; i < n; i++) {
        if (i)
            lc_buf_add(b, ",", 1);
        lc_buf_str(b, sets[i]);
    }
    lc_sets_free(sets, n);
    lc_buf_printf(b, "],\"frame\":{\"gen\":%u,\"pass\":%d,\"passes\":%d,\"width\":%d,\"height\":%d,\"ms\":",
                  p->frame.gen, p->frame.pass, p->frame.passes, p->frame.width, p->frame.height);
    lc_buf_num(b, p->frame.ms);
    lc_buf_add(b, "}}", 2);
}

/* ---- The render worker ---- */

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return 1e3 * (double)ts.tv_sec + 1e-6 * (double)ts.tv_nsec;
}

static unsigned char *to_rgba8(const lc_scene *s, const lc_image *img)
{
    int w = lc_render_image_width(img), h = lc_render_image_height(img);
    const float *px = lc_render_image_pixels(img);
    unsigned char *out = malloc((size_t)w * (size_t)h * 4);
    if (!out)
        return NULL;
    lc_image_color_management cm = s->render.color_management == LC_COLOR_MANAGEMENT_SRGB
                                       ? LC_IMAGE_CM_SRGB : LC_IMAGE_CM_NONE;
    for (int y = 0; y < h; y++) {
        for (int x = 0; x < w; x++) {
            size_t i = (size_t)y * (size_t)w + (size_t)x;
            float off = lc_image_dither_offset(s->render.seed, i, s->render.dither_intensity);
            for (int c = 0; c < 3; c++)
                out[4 * i + (size_t)c] = (unsigned char)lc_image_encode_value(px[4 * i + (size_t)c], cm, off, 8);
            out[4 * i + 3] = 255;
        }
    }
    return out;
}

/* The coarse pass: a quarter of the size, no OSA, one shadow ray per lamp. */
static char **coarse_sets(const lc_scene *s, const char *const *names, int *count)
{
    *count = 0;
    char **sets = calloc((size_t)s->object_count + 3, sizeof *sets);
    if (!sets)
        return NULL;
    char buf[512];
    int pct = s->render.resolution_percentage / 4;
    snprintf(buf, sizeof buf, "render.resolution_percentage=%d", pct < 1 ? 1 : pct);
    sets[(*count)++] = strdup(buf);
    sets[(*count)++] = strdup("render.use_antialiasing=false");
    for (int i = 0; i < s->object_count; i++) {
        if (s->objects[i].type != LC_OBJECT_LAMP)
            continue;
        if (strchr(names[i], '.') || strchr(names[i], '='))
            snprintf(buf, sizeof buf, "objects.%d.lamp.shadow_ray_samples=1", i);
        else
            snprintf(buf, sizeof buf, "objects.%s.lamp.shadow_ray_samples=1", names[i]);
        sets[(*count)++] = strdup(buf);
    }
    for (int i = 0; i < *count; i++)
        if (!sets[i]) {
            lc_sets_free(sets, *count);
            return NULL;
        }
    return sets;
}

static void *worker_main(void *arg)
{
    lc_panel *p = arg;
    pthread_mutex_lock(&p->lock);
    while (!p->quit) {
        if (p->done_gen == p->gen || !p->scene) {
            p->done_gen = p->gen;
            pthread_cond_broadcast(&p->idle);
            pthread_cond_wait(&p->wake, &p->lock);
            continue;
        }
        unsigned g = p->gen;
        p->cancel = 0;
        lc_edits edits;
        if (!lc_edits_copy(&edits, current(p))) {
            p->done_gen = g;
            continue;
        }
        int ncoarse = 0;
        char **coarse = coarse_sets(p->scene, (const char *const *)p->names, &ncoarse);
        double t0 = now_ms();
        for (int pass = 0; pass < 2 && coarse; pass++) {
            lc_scene *s = NULL;
            lc_diag diag;
            lc_diag_init(&diag);
            lc_status st = load_with(p, &edits, pass == 0 ? (const char *const *)coarse : NULL,
                                     pass == 0 ? ncoarse : 0, &s, &diag);
            pthread_mutex_unlock(&p->lock);
            lc_image *img = NULL;
            unsigned char *rgba = NULL;
            if (st == LC_OK) {
                lc_render_options opt;
                lc_render_options_init(&opt);
                opt.threads = p->threads;
                opt.cancel = &p->cancel;
                st = lc_render(s, &opt, &img, NULL, &diag);
                if (st == LC_OK)
                    rgba = to_rgba8(s, img);
            }
            double ms = now_ms() - t0;
            pthread_mutex_lock(&p->lock);
            if (st == LC_OK && rgba && g == p->gen) {
                free(p->frame.rgba);
                p->frame = (frame){rgba, lc_render_image_width(img), lc_render_image_height(img),
                                   g, pass + 1, 2, ms};
                rgba = NULL;
                pthread_cond_broadcast(&p->events);
            } else if (st != LC_OK && st != LC_ERROR_INTERRUPTED && g == p->gen) {
                lc_diag_format(&diag, p->error, sizeof p->error);
                p->rev++;
                pthread_cond_broadcast(&p->events);
            }
            free(rgba);
            lc_render_image_destroy(img);
            lc_scene_destroy(s);
            if (st != LC_OK || g != p->gen || p->quit)
                break;
        }
        lc_sets_free(coarse, ncoarse);
        lc_edits_free(&edits);
        if (g == p->gen)
            p->done_gen = g;
    }
    pthread_cond_broadcast(&p->idle);
    pthread_mutex_unlock(&p->lock);
    return NULL;
}

/* A new state (under lock): the events, a new generation, the running render cancelled. */
static void changed(lc_panel *p)
{
    p->rev++;
    p->gen++;
    p->cancel = 1;
    pthread_cond_broadcast(&p->wake);
    pthread_cond_broadcast(&p->events);
}

/* Applies `edits` as the new current list (under lock): validated by loading; on success
 * it becomes the next undo step (or replaces the current one for the same non-empty group). */
static lc_status commit(lc_panel *p, lc_edits *edits, const char *group, lc_diag *diag)
{
    lc_scene *s = NULL;
    lc_status st = load_with(p, edits, NULL, 0, &s, diag);
    if (st != LC_OK) {
        lc_edits_free(edits);
        return st;
    }
    lc_scene_destroy(p->scene);
    p->scene = s;
    p->error[0] = '\0';
    bool merge = group && group[0] && !strcmp(group, p->last_group) && p->hist_pos > 0;
    if (!merge) {
        for (int i = p->hist_pos + 1; i < p->hist_count; i++)
            lc_edits_free(&p->history[i]);
        p->hist_count = p->hist_pos + 1;
        if (p->hist_count == HISTORY_MAX) { /* drop the oldest step */
            lc_edits_free(&p->history[0]);
            memmove(p->history, p->history + 1, (HISTORY_MAX - 1) * sizeof p->history[0]);
            p->hist_count--;
            p->hist_pos--;
        }
        p->hist_pos++;
        p->hist_count = p->hist_pos + 1;
    } else {
        lc_edits_free(&p->history[p->hist_pos]);
    }
    p->history[p->hist_pos] = *edits;
    snprintf(p->last_group, sizeof p->last_group, "%s", group ? group : "");
    changed(p);
    return LC_OK;
}

static bool step_history(lc_panel *p, int delta)
{
    int to = p->hist_pos + delta;
    if (to < 0 || to >= p->hist_count)
        return false;
    lc_scene *s = NULL;
    lc_diag diag;
    lc_diag_init(&diag);
    if (load_with(p, &p->history[to], NULL, 0, &s, &diag) != LC_OK)
        return false;
    lc_scene_destroy(p->scene);
    p->scene = s;
    p->hist_pos = to;
    p->last_group[0] = '\0';
    changed(p);
    return true;
}

/* ---- HTTP ---- */

typedef struct request {
    lc_buf body;
    bool too_large;
    bool is_sse;
} request;

static enum MHD_Result send_buf(struct MHD_Connection *c, unsigned status, const char *type,
                                const void *data, size_t len, const char *extra_name,
                                const char *extra_value)
{
    struct MHD_Response *r = MHD_create_response_from_buffer(len, (void *)data, MHD_RESPMEM_MUST_COPY);
    if (!r)
        return MHD_NO;
    MHD_add_response_header(r, "Content-Type", type);
    MHD_add_response_header(r, "Cache-Control", "no-store");
    MHD_add_response_header(r, "X-Content-Type-Options", "nosniff");
    MHD_add_response_header(r, "Referrer-Policy", "no-referrer");
    if (extra_name)
        MHD_add_response_header(r, extra_name, extra_value);
    enum MHD_Result ret = MHD_queue_response(c, status, r);
    MHD_destroy_response(r);
    return ret;
}

static enum MHD_Result send_json(struct MHD_Connection *c, unsigned status, lc_buf *b)
{
    if (b->failed)
        return send_buf(c, 500, "application/json", "{\"error\":\"out of memory\"}", 25, NULL, NULL);
    return send_buf(c, status, "application/json", b->data ? b->data : "{}", b->data ? b->len : 2, NULL, NULL);
}

static enum MHD_Result send_error(struct MHD_Connection *c, unsigned status, const char *field,
                                  const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;
static enum MHD_Result send_error(struct MHD_Connection *c, unsigned status, const char *field,
                                  const char *fmt, ...)
{
    char msg[2048];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    lc_buf b = {0};
    lc_buf_add(&b, "{\"error\":", 9);
    lc_buf_str(&b, msg);
    lc_buf_add(&b, ",\"field\":", 9);
    if (field)
        lc_buf_str(&b, field);
    else
        lc_buf_add(&b, "null", 4);
    lc_buf_add(&b, "}", 1);
    enum MHD_Result r = send_json(c, status, &b);
    lc_buf_free(&b);
    return r;
}

static enum MHD_Result send_diag(struct MHD_Connection *c, unsigned status, const char *field,
                                 const lc_diag *d)
{
    char msg[2048];
    lc_diag_format(d, msg, sizeof msg);
    return send_error(c, status, field, "%s", msg);
}

static enum MHD_Result send_state(lc_panel *p, struct MHD_Connection *c)
{
    lc_buf b = {0};
    state_json(p, &b);
    enum MHD_Result r = send_json(c, 200, &b);
    lc_buf_free(&b);
    return r;
}

/* Host must name this server (against DNS rebinding); Origin, when sent, too. */
static bool host_ok(lc_panel *p, const char *host, bool origin)
{
    if (!host)
        return !origin ? false : true;
    const char *h = host;
    if (origin) {
        if (strncmp(h, "http://", 7))
            return false;
        h += 7;
    }
    char expect[3][128];
    snprintf(expect[0], sizeof expect[0], "127.0.0.1:%d", p->port);
    snprintf(expect[1], sizeof expect[1], "localhost:%d", p->port);
    snprintf(expect[2], sizeof expect[2], "%s:%d", p->listen, p->port);
    for (int i = 0; i < 3; i++)
        if (!strcmp(h, expect[i]))
            return true;
    return false;
}

static bool token_ok(lc_panel *p, struct MHD_Connection *c)
{
    const char *t = MHD_lookup_connection_value(c, MHD_HEADER_KIND, "X-Lucerna-Token");
    if (!t)
        t = MHD_lookup_connection_value(c, MHD_GET_ARGUMENT_KIND, "token");
    if (!t || strlen(t) != strlen(p->token))
        return false;
    unsigned diff = 0; /* constant time */
    for (size_t i = 0; t[i]; i++)
        diff |= (unsigned)(t[i] ^ p->token[i]);
    return diff == 0;
}

/* The lamp object named in a request body: its index, or -1 with an error sent. */
static int find_lamp(lc_panel *p, struct fy_node *root, char *name, size_t size)
{
    if (!lc_json_string(lc_json_get(root, "lamp"), name, size))
        return -2;
    if (!p->scene)
        return -3;
    for (int i = 0; i < p->scene->object_count; i++)
        if (p->scene->objects[i].type == LC_OBJECT_LAMP && !strcmp(p->scene->objects[i].name, name))
            return i;
    return -1;
}

static enum MHD_Result lamp_error(struct MHD_Connection *c, int code, const char *name, lc_panel *p)
{
    if (code == -2)
        return send_error(c, 400, "lamp", "expected \"lamp\": the name of a lamp (a string)");
    if (code == -3)
        return send_error(c, 409, NULL, "the scene did not load: %s", p->error);
    return send_error(c, 404, "lamp", "no lamp named \"%s\" in the scene", name);
}

/* The YAML text of a JSON value for field f, clamped to the hard range; false with msg. */
static bool value_yaml(const lc_lamp_ui_field *f, struct fy_node *v, lc_compat compat, lc_buf *out,
                       char *msg, size_t size)
{
    double d;
    bool bv;
    switch (f->kind) {
    case LC_UI_FLOAT:
    case LC_UI_INT:
        if (!lc_json_number(v, &d)) {
            snprintf(msg, size, "expected a number for %s", f->key);
            return false;
        }
        if (f->kind == LC_UI_INT)
            d = floor(d + 0.5);
        if (d < f->hard_min)
            d = f->hard_min;
        if (d > f->hard_max)
            d = f->hard_max;
        if (f->min_open && d <= f->hard_min) /* the smallest value the panel offers */
            d = f->ui[compat].soft_min > f->hard_min ? f->ui[compat].soft_min : f->hard_min + 1e-3;
        if (f->kind == LC_UI_INT)
            lc_buf_printf(out, "%d", (int)d);
        else
            lc_buf_printf(out, "%.9g", (double)(float)d);
        return true;
    case LC_UI_BOOL:
        if (!lc_json_bool(v, &bv)) {
            snprintf(msg, size, "expected true or false for %s", f->key);
            return false;
        }
        lc_buf_printf(out, "%s", bv ? "true" : "false");
        return true;
    case LC_UI_ENUM: {
        char name[64];
        const char *const *names = lc_lamp_enum_names(f->key, compat);
        if (lc_json_string(v, name, sizeof name))
            for (int i = 0; names && names[i]; i++)
                if (!strcmp(names[i], name)) {
                    lc_buf_printf(out, "%s", name);
                    return true;
                }
        size_t o = (size_t)snprintf(msg, size, "expected one of");
        for (int i = 0; names && names[i] && o < size; i++)
            o += (size_t)snprintf(msg + o, size - o, "%s %s", i ? "," : "", names[i]);
        if (o < size)
            snprintf(msg + o, size - o, " for %s", f->key);
        return false;
    }
    case LC_UI_COLOR: {
        if (!v || fy_node_get_type(v) != FYNT_SEQUENCE || fy_node_sequence_item_count(v) != 3) {
            snprintf(msg, size, "expected [r, g, b] for %s", f->key);
            return false;
        }
        double rgb[3];
        for (int i = 0; i < 3; i++) {
            if (!lc_json_number(fy_node_sequence_get_by_index(v, i), &rgb[i])) {
                snprintf(msg, size, "expected [r, g, b] numbers for %s", f->key);
                return false;
            }
            if (rgb[i] < 0)
                rgb[i] = 0;
        }
        lc_buf_printf(out, "[%.9g, %.9g, %.9g]", (double)(float)rgb[0], (double)(float)rgb[1],
                      (double)(float)rgb[2]);
        return true;
    }
    case LC_UI_CURVE:
        snprintf(msg, size, "falloff_curve is edited through /api/curve");
        return false;
    }
    return false;
}

static enum MHD_Result api_set(lc_panel *p, struct MHD_Connection *c, struct fy_node *root)
{
    char name[NAME_MAX_LEN], key[64], group[64] = "";
    int obj = find_lamp(p, root, name, sizeof name);
    if (obj < 0)
        return lamp_error(c, obj, name, p);
    if (!lc_json_string(lc_json_get(root, "key"), key, sizeof key))
        return send_error(c, 400, "key", "expected \"key\": a lamp key (a string)");
    const lc_lamp_ui_field *f = lc_lamp_ui_find(key);
    if (!f || !f->ui[p->compat].label)
        return send_error(c, 400, "key", "unknown lamp key \"%s\"", key);
    struct fy_node *v = lc_json_get(root, "value");
    if (!v)
        return send_error(c, 400, "value", "expected \"value\"");
    struct fy_node *g = lc_json_get(root, "group");
    if (g && !lc_json_string(g, group, sizeof group))
        return send_error(c, 400, "group", "expected \"group\" to be a short string");
    lc_buf text = {0};
    char msg[512];
    if (!value_yaml(f, v, p->compat, &text, msg, sizeof msg)) {
        lc_buf_free(&text);
        return send_error(c, 400, "value", "%s", msg);
    }
    lc_edits e;
    lc_diag diag;
    lc_diag_init(&diag);
    if (text.failed || !lc_edits_copy(&e, current(p)) || !lc_edits_put(&e, obj, key, text.data)) {
        lc_buf_free(&text);
        return send_error(c, 500, NULL, "out of memory");
    }
    lc_buf_free(&text);
    if (commit(p, &e, group, &diag) != LC_OK)
        return send_diag(c, 400, "value", &diag);
    return send_state(p, c);
}

/* Reads a curve from a request: points, handle_types, selected, extend, use_clip. */
static bool read_curve(struct fy_node *root, lc_compat compat, lc_curve *cv, bool *sel,
                       const lc_curve *base, char *field, char *msg, size_t size)
{
    *cv = *base;
    memset(sel, 0, LC_CURVE_MAX_POINTS * sizeof *sel);
    struct fy_node *pts = lc_json_get(root, "points");
    if (pts) {
        int n = fy_node_get_type(pts) == FYNT_SEQUENCE ? fy_node_sequence_item_count(pts) : -1;
        if (n < 2 || n > LC_CURVE_MAX_POINTS) {
            strcpy(field, "points");
            snprintf(msg, size, "expected 2..%d points [x, y]", LC_CURVE_MAX_POINTS);
            return false;
        }
        for (int i = 0; i < n; i++) {
            struct fy_node *pt = fy_node_sequence_get_by_index(pts, i);
            double x, y;
            if (!pt || fy_node_get_type(pt) != FYNT_SEQUENCE || fy_node_sequence_item_count(pt) != 2 ||
                !lc_json_number(fy_node_sequence_get_by_index(pt, 0), &x) ||
                !lc_json_number(fy_node_sequence_get_by_index(pt, 1), &y)) {
                strcpy(field, "points");
                snprintf(msg, size, "expected point %d as [x, y] numbers", i);
                return false;
            }
            cv->points[i] = (lc_curve_point){(float)x, (float)y, LC_HANDLE_AUTO};
        }
        cv->count = n;
    }
    struct fy_node *hs = lc_json_get(root, "handle_types");
    if (hs || pts) {
        const char *const *hn = lc_lamp_enum_names("handle_types", compat);
        int n = hs && fy_node_get_type(hs) == FYNT_SEQUENCE ? fy_node_sequence_item_count(hs) : -1;
        if (hs && n != cv->count) {
            strcpy(field, "handle_types");
            snprintf(msg, size, "expected %d handle types (one per point)", cv->count);
            return false;
        }
        for (int i = 0; hs && i < n; i++) {
            char h[32];
            int k = -1;
            if (lc_json_string(fy_node_sequence_get_by_index(hs, i), h, sizeof h))
                for (int j = 0; hn[j]; j++)
                    if (!strcmp(hn[j], h))
                        k = j;
            if (k < 0) {
                strcpy(field, "handle_types");
                snprintf(msg, size, "expected handle %d to be one of %s", i,
                         compat == LC_COMPAT_249 ? "AUTO, VECTOR" : "AUTO, VECTOR, AUTO_CLAMPED");
                return false;
            }
            cv->points[i].handle = (lc_handle)k;
        }
    }
    struct fy_node *ss = lc_json_get(root, "selected");
    if (ss) {
        int n = fy_node_get_type(ss) == FYNT_SEQUENCE ? fy_node_sequence_item_count(ss) : -1;
        if (n != cv->count) {
            strcpy(field, "selected");
            snprintf(msg, size, "expected %d selection flags (one per point)", cv->count);
            return false;
        }
        for (int i = 0; i < n; i++)
            if (!lc_json_bool(fy_node_sequence_get_by_index(ss, i), &sel[i])) {
                strcpy(field, "selected");
                snprintf(msg, size, "expected true or false for point %d", i);
                return false;
            }
    }
    struct fy_node *ex = lc_json_get(root, "extend");
    if (ex) {
        char e[32] = "";
        lc_json_string(ex, e, sizeof e);
        if (!strcmp(e, "EXTRAPOLATED"))
            cv->extend = LC_EXTEND_EXTRAPOLATED;
        else if (!strcmp(e, "HORIZONTAL"))
            cv->extend = LC_EXTEND_HORIZONTAL;
        else {
            strcpy(field, "extend");
            snprintf(msg, size, "expected EXTRAPOLATED or HORIZONTAL");
            return false;
        }
    }
    struct fy_node *uc = lc_json_get(root, "use_clip");
    if (uc && !lc_json_bool(uc, &cv->use_clip)) {
        strcpy(field, "use_clip");
        snprintf(msg, size, "expected true or false");
        return false;
    }
    return true;
}

static enum MHD_Result api_curve(lc_panel *p, struct MHD_Connection *c, struct fy_node *root)
{
    char name[NAME_MAX_LEN], op[32] = "changed", group[64] = "", field[32] = "", msg[256];
    int obj = find_lamp(p, root, name, sizeof name);
    if (obj < 0)
        return lamp_error(c, obj, name, p);
    struct fy_node *opn = lc_json_get(root, "op");
    if (opn && !lc_json_string(opn, op, sizeof op))
        return send_error(c, 400, "op", "expected \"op\" to be a string");
    struct fy_node *g = lc_json_get(root, "group");
    if (g && !lc_json_string(g, group, sizeof group))
        return send_error(c, 400, "group", "expected \"group\" to be a short string");
    lc_curve *cv = malloc(sizeof *cv);
    bool *sel = malloc(LC_CURVE_MAX_POINTS * sizeof *sel);
    if (!cv || !sel) {
        free(cv);
        free(sel);
        return send_error(c, 500, NULL, "out of memory");
    }
    enum MHD_Result ret;
    if (!read_curve(root, p->compat, cv, sel, &p->scene->objects[obj].lamp.falloff_curve, field, msg,
                    sizeof msg)) {
        ret = send_error(c, 400, field, "%s", msg);
        goto done;
    }
    double x = 0, y = 0, dx = 0, dy = 0;
    bool snap = false, rd = false, commit_it = true;
    struct fy_node *n;
    if ((n = lc_json_get(root, "x")) && !lc_json_number(n, &x)) { ret = send_error(c, 400, "x", "expected a number"); goto done; }
    if ((n = lc_json_get(root, "y")) && !lc_json_number(n, &y)) { ret = send_error(c, 400, "y", "expected a number"); goto done; }
    if ((n = lc_json_get(root, "dx")) && !lc_json_number(n, &dx)) { ret = send_error(c, 400, "dx", "expected a number"); goto done; }
    if ((n = lc_json_get(root, "dy")) && !lc_json_number(n, &dy)) { ret = send_error(c, 400, "dy", "expected a number"); goto done; }
    if ((n = lc_json_get(root, "snap")) && !lc_json_bool(n, &snap)) { ret = send_error(c, 400, "snap", "expected true or false"); goto done; }
    if ((n = lc_json_get(root, "commit")) && !lc_json_bool(n, &commit_it)) { ret = send_error(c, 400, "commit", "expected true or false"); goto done; }
    if (!strcmp(op, "insert")) {
        if (lc_curve_insert(cv, sel, (float)x, (float)y) < 0) {
            ret = send_error(c, 400, "points", "the curve is full (%d points)", LC_CURVE_MAX_POINTS);
            goto done;
        }
    } else if (!strcmp(op, "remove")) {
        lc_curve_remove_selected(cv, sel);
        rd = false;
    } else if (!strcmp(op, "move")) {
        lc_curve_move_selected(cv, sel, (float)dx, (float)dy, snap);
    } else if (!strcmp(op, "release")) {
        rd = true;
    } else if (!strcmp(op, "reset")) {
        lc_curve_reset(cv, p->compat);
        memset(sel, 0, LC_CURVE_MAX_POINTS * sizeof *sel);
    } else if (strcmp(op, "changed")) {
        ret = send_error(c, 400, "op", "expected op insert, remove, move, release, reset or changed; got \"%s\"", op);
        goto done;
    }
    lc_curve_changed(cv, sel, rd, p->compat);
    lc_buf b = {0};
    if (commit_it) {
        lc_buf text = {0};
        curve_yaml(&text, cv, p->compat);
        lc_edits e;
        lc_diag diag;
        lc_diag_init(&diag);
        if (text.failed || !lc_edits_copy(&e, current(p)) ||
            !lc_edits_put(&e, obj, "falloff_curve", text.data)) {
            lc_buf_free(&text);
            ret = send_error(c, 500, NULL, "out of memory");
            goto done;
        }
        lc_buf_free(&text);
        if (commit(p, &e, group, &diag) != LC_OK) {
            ret = send_diag(c, 400, "points", &diag);
            goto done;
        }
    }
    lc_buf_add(&b, "{\"curve\":", 9);
    curve_json(&b, cv, sel, p->compat);
    lc_buf_add(&b, ",\"state\":", 9);
    state_json(p, &b);
    lc_buf_add(&b, "}", 1);
    ret = send_json(c, 200, &b);
    lc_buf_free(&b);
done:
    free(cv);
    free(sel);
    return ret;
}

static enum MHD_Result api_falloff(lc_panel *p, struct MHD_Connection *c)
{
    const char *lamp = MHD_lookup_connection_value(c, MHD_GET_ARGUMENT_KIND, "lamp");
    const char *ns = MHD_lookup_connection_value(c, MHD_GET_ARGUMENT_KIND, "n");
    const char *rs = MHD_lookup_connection_value(c, MHD_GET_ARGUMENT_KIND, "rmax");
    if (!p->scene)
        return send_error(c, 409, NULL, "the scene did not load: %s", p->error);
    const lc_lamp *l = lamp ? lc_scene_find_lamp(p->scene, lamp) : NULL;
    if (!l)
        return send_error(c, 404, "lamp", "no lamp named \"%s\"", lamp ? lamp : "");
    char *end = NULL;
    long n = ns ? strtol(ns, &end, 10) : 256;
    if (ns && (*end || n < 2 || n > 4096))
        return send_error(c, 400, "n", "expected n in 2..4096");
    double rmax = rs ? strtod(rs, &end) : 2.0 * l->distance;
    if (rs && (*end || !(rmax > 0) || !isfinite(rmax)))
        return send_error(c, 400, "rmax", "expected rmax > 0");
    lc_buf b = {0};
    lc_buf_add(&b, "{\"r\":[", 6);
    for (long i = 0; i < n; i++) {
        if (i)
            lc_buf_add(&b, ",", 1);
        lc_buf_num(&b, (double)(float)(rmax * (double)i / (double)(n - 1)));
    }
    lc_buf_add(&b, "],\"v\":[", 7);
    for (long i = 0; i < n; i++) {
        float r = (float)(rmax * (double)i / (double)(n - 1));
        if (i)
            lc_buf_add(&b, ",", 1);
        lc_buf_num(&b, lc_lamp_visibility(l, p->compat, r));
    }
    lc_buf_printf(&b, "],\"distance\":");
    lc_buf_num(&b, l->distance);
    lc_buf_printf(&b, ",\"use_sphere\":%s}", l->use_sphere ? "true" : "false");
    enum MHD_Result r = send_json(c, 200, &b);
    lc_buf_free(&b);
    return r;
}

static enum MHD_Result api_frame(lc_panel *p, struct MHD_Connection *c)
{
    if (!p->frame.rgba)
        return send_error(c, 404, NULL, "no frame rendered yet");
    char hdr[128];
    snprintf(hdr, sizeof hdr, "%d", p->frame.width);
    struct MHD_Response *r = MHD_create_response_from_buffer(
        (size_t)p->frame.width * (size_t)p->frame.height * 4, p->frame.rgba, MHD_RESPMEM_MUST_COPY);
    if (!r)
        return MHD_NO;
    MHD_add_response_header(r, "Content-Type", "application/octet-stream");
    MHD_add_response_header(r, "Cache-Control", "no-store");
    MHD_add_response_header(r, "X-Width", hdr);
    snprintf(hdr, sizeof hdr, "%d", p->frame.height);
    MHD_add_response_header(r, "X-Height", hdr);
    snprintf(hdr, sizeof hdr, "%u", p->frame.gen);
    MHD_add_response_header(r, "X-Gen", hdr);
    snprintf(hdr, sizeof hdr, "%d/%d", p->frame.pass, p->frame.passes);
    MHD_add_response_header(r, "X-Pass", hdr);
    snprintf(hdr, sizeof hdr, "%.3f", p->frame.ms);
    MHD_add_response_header(r, "X-Ms", hdr);
    enum MHD_Result ret = MHD_queue_response(c, 200, r);
    MHD_destroy_response(r);
    return ret;
}

static lc_status write_atomic(const char *path, const char *data, size_t len, lc_diag *diag)
{
    size_t n = strlen(path) + 16;
    char *tmp = malloc(n);
    if (!tmp)
        return lc_diag_set(diag, LC_ERROR_NOMEM, path, 0, 0, "", "out of memory");
    snprintf(tmp, n, "%s.XXXXXX", path);
    int fd = mkstemp(tmp);
    if (fd < 0) {
        free(tmp);
        return lc_diag_set(diag, LC_ERROR_IO, path, 0, 0, "", "cannot write: %s", strerror(errno));
    }
    struct stat st;
    if (stat(path, &st) == 0)
        fchmod(fd, st.st_mode & 07777);
    size_t w = 0;
    while (w < len) {
        ssize_t k = write(fd, data + w, len - w);
        if (k <= 0)
            break;
        w += (size_t)k;
    }
    bool ok = w == len && fsync(fd) == 0;
    ok = close(fd) == 0 && ok;
    if (!ok || rename(tmp, path) != 0) {
        int err = errno;
        unlink(tmp);
        free(tmp);
        return lc_diag_set(diag, LC_ERROR_IO, path, 0, 0, "", "cannot write: %s", strerror(err));
    }
    free(tmp);
    return LC_OK;
}

static bool lamps_equal(const lc_scene *a, const lc_scene *b)
{
    if (a->object_count != b->object_count)
        return false;
    for (int i = 0; i < a->object_count; i++) {
        const lc_lamp *x = &a->objects[i].lamp, *y = &b->objects[i].lamp;
        if (a->objects[i].type != LC_OBJECT_LAMP)
            continue;
        if (memcmp(x->color, y->color, sizeof x->color) || x->energy != y->energy ||
            x->distance != y->distance || x->falloff_type != y->falloff_type ||
            x->falloff_curve.count != y->falloff_curve.count ||
            memcmp(x->falloff_curve.table, y->falloff_curve.table, sizeof x->falloff_curve.table) ||
            x->use_sphere != y->use_sphere || x->shadow_method != y->shadow_method ||
            x->shadow_ray_samples != y->shadow_ray_samples || x->shadow_soft_size != y->shadow_soft_size)
            return false;
    }
    return true;
}

static enum MHD_Result api_save(lc_panel *p, struct MHD_Connection *c)
{
    if (!p->scene)
        return send_error(c, 409, NULL, "the scene did not load: %s", p->error);
    char *out = NULL;
    size_t len = 0;
    lc_diag diag;
    lc_diag_init(&diag);
    lc_status st = lc_edits_splice(current(p), p->text, p->text_len, p->path, &out, &len, &diag);
    /* The spliced text must load to the same lamps before anything is written. */
    lc_scene *check = NULL;
    if (st == LC_OK)
        st = lc_scene_load_string(out, p->path, NULL, 0, &check, &diag);
    if (st == LC_OK && !lamps_equal(check, p->scene))
        st = lc_diag_set(&diag, LC_ERROR_INTERNAL, p->path, 0, 0, "",
                         "the saved text would not load to the edited lamps; nothing written");
    lc_scene_destroy(check);
    if (st == LC_OK)
        st = write_atomic(p->path, out, len, &diag);
    if (st != LC_OK) {
        free(out);
        return send_diag(c, st == LC_ERROR_IO ? 500 : 400, NULL, &diag);
    }
    free(p->text);
    p->text = out;
    p->text_len = len;
    /* The saved file is the new start: the edits are in it. */
    reset_history(p);
    lc_scene_destroy(p->scene);
    p->scene = NULL;
    lc_scene_load_string(p->text, p->path, NULL, 0, &p->scene, &diag);
    changed(p);
    lc_buf b = {0};
    lc_buf_add(&b, "{\"saved\":", 9);
    lc_buf_str(&b, p->path);
    lc_buf_printf(&b, ",\"bytes\":%zu,\"state\":", len);
    state_json(p, &b);
    lc_buf_add(&b, "}", 1);
    enum MHD_Result r = send_json(c, 200, &b);
    lc_buf_free(&b);
    return r;
}

static enum MHD_Result api_render(lc_panel *p, struct MHD_Connection *c)
{
    if (!p->scene)
        return send_error(c, 409, NULL, "the scene did not load: %s", p->error);
    lc_scene *s = NULL;
    lc_diag diag;
    lc_diag_init(&diag);
    lc_status st = load_with(p, current(p), NULL, 0, &s, &diag);
    pthread_mutex_unlock(&p->lock); /* the render runs without the lock */
    double t0 = now_ms();
    lc_image *img = NULL;
    if (st == LC_OK) {
        lc_render_options opt;
        lc_render_options_init(&opt);
        opt.threads = p->threads;
        st = lc_render(s, &opt, &img, NULL, &diag);
    }
    if (st == LC_OK)
        st = lc_render_write(s, img, p->output, 8, 0, 0, &diag);
    double ms = now_ms() - t0;
    lc_render_image_destroy(img);
    lc_scene_destroy(s);
    pthread_mutex_lock(&p->lock);
    if (st != LC_OK)
        return send_diag(c, st == LC_ERROR_INVALID ? 400 : 500, NULL, &diag);
    lc_buf b = {0};
    lc_buf_add(&b, "{\"written\":", 11);
    lc_buf_str(&b, p->output);
    lc_buf_add(&b, ",\"ms\":", 6);
    lc_buf_num(&b, ms);
    lc_buf_add(&b, "}", 1);
    enum MHD_Result r = send_json(c, 200, &b);
    lc_buf_free(&b);
    return r;
}

/* ---- Server-sent events ---- */

typedef struct sse {
    lc_panel *panel;
    unsigned rev, fgen;
    int fpass;
    bool started;
} sse;

static ssize_t sse_read(void *cls, uint64_t pos, char *buf, size_t max)
{
    (void)pos;
    sse *s = cls;
    lc_panel *p = s->panel;
    pthread_mutex_lock(&p->lock);
    if (!s->started) {
        s->started = true;
        int n = snprintf(buf, max, "retry: 500\nevent: state\ndata: {\"rev\":%u}\n\n", p->rev);
        s->rev = p->rev;
        pthread_mutex_unlock(&p->lock);
        return n;
    }
    struct timespec until;
    clock_gettime(CLOCK_REALTIME, &until);
    until.tv_sec += 15;
    while (!p->quit && s->rev == p->rev && (s->fgen == p->frame.gen && s->fpass == p->frame.pass)) {
        if (pthread_cond_timedwait(&p->events, &p->lock, &until) == ETIMEDOUT)
            break;
    }
    ssize_t n;
    if (p->quit) {
        n = MHD_CONTENT_READER_END_OF_STREAM;
    } else if (s->rev != p->rev) {
        s->rev = p->rev;
        n = snprintf(buf, max, "event: state\ndata: {\"rev\":%u}\n\n", p->rev);
    } else if (s->fgen != p->frame.gen || s->fpass != p->frame.pass) {
        s->fgen = p->frame.gen;
        s->fpass = p->frame.pass;
        n = snprintf(buf, max, "event: frame\ndata: {\"gen\":%u,\"pass\":%d,\"passes\":%d,\"w\":%d,\"h\":%d,\"ms\":%.3f}\n\n",
                     p->frame.gen, p->frame.pass, p->frame.passes, p->frame.width, p->frame.height, p->frame.ms);
    } else {
        n = snprintf(buf, max, ": heartbeat\n\n");
    }
    pthread_mutex_unlock(&p->lock);
    return n;
}

static enum MHD_Result api_events(lc_panel *p, struct MHD_Connection *c)
{
    sse *s = calloc(1, sizeof *s);
    if (!s)
        return send_error(c, 500, NULL, "out of memory");
    s->panel = p;
    s->fgen = p->frame.gen;
    s->fpass = 0; /* send the current frame at once */
    struct MHD_Response *r = MHD_create_response_from_callback(MHD_SIZE_UNKNOWN, 4096, sse_read, s, free);
    if (!r) {
        free(s);
        return MHD_NO;
    }
    MHD_add_response_header(r, "Content-Type", "text/event-stream");
    MHD_add_response_header(r, "Cache-Control", "no-store");
    enum MHD_Result ret = MHD_queue_response(c, 200, r);
    MHD_destroy_response(r);
    return ret;
}

/* ---- Routing ---- */

static enum MHD_Result route(lc_panel *p, struct MHD_Connection *c, const char *url,
                             const char *method, request *req)
{
    bool get = !strcmp(method, "GET") || !strcmp(method, "HEAD");
    bool post = !strcmp(method, "POST");
    const char *host = MHD_lookup_connection_value(c, MHD_HEADER_KIND, "Host");
    if (!host_ok(p, host, false))
        return send_error(c, 403, "Host", "expected the Host header to name this server (127.0.0.1:%d or localhost:%d)", p->port, p->port);
    const char *origin = MHD_lookup_connection_value(c, MHD_HEADER_KIND, "Origin");
    if (origin && !host_ok(p, origin, true))
        return send_error(c, 403, "Origin", "cross-site request from \"%s\" refused", origin);

    const lc_asset *asset = lc_panel_asset(!strcmp(url, "/") ? "/index.html" : url);
    if (asset) {
        if (!get)
            return send_error(c, 405, "method", "%s %s: expected GET", method, url);
        return send_buf(c, 200, asset->type, asset->data, asset->size,
                        "Content-Security-Policy", "default-src 'self'; img-src 'self' data: blob:");
    }
    if (strncmp(url, "/api/", 5))
        return send_error(c, 404, "url", "no such page: %s", url);
    if (!token_ok(p, c))
        return send_error(c, 403, "token", "expected the token of the printed URL (X-Lucerna-Token header or ?token=)");

    static const char *const gets[] = {"/api/schema", "/api/state", "/api/falloff", "/api/frame", "/api/events", NULL};
    static const char *const posts[] = {"/api/set", "/api/curve", "/api/undo", "/api/redo", "/api/save", "/api/render", NULL};
    bool is_get = false, is_post = false;
    for (int i = 0; gets[i]; i++)
        is_get |= !strcmp(url, gets[i]);
    for (int i = 0; posts[i]; i++)
        is_post |= !strcmp(url, posts[i]);
    if (!is_get && !is_post)
        return send_error(c, 404, "url", "no such API: %s", url);
    if (is_get && !get)
        return send_error(c, 405, "method", "%s %s: expected GET", method, url);
    if (is_post && !post)
        return send_error(c, 405, "method", "%s %s: expected POST", method, url);

    enum MHD_Result r;
    pthread_mutex_lock(&p->lock);
    if (is_get) {
        if (!strcmp(url, "/api/schema")) {
            lc_buf b = {0};
            schema_json(&b, p->compat);
            r = send_json(c, 200, &b);
            lc_buf_free(&b);
        } else if (!strcmp(url, "/api/state")) {
            r = send_state(p, c);
        } else if (!strcmp(url, "/api/falloff")) {
            r = api_falloff(p, c);
        } else if (!strcmp(url, "/api/frame")) {
            r = api_frame(p, c);
        } else {
            r = api_events(p, c);
        }
        pthread_mutex_unlock(&p->lock);
        return r;
    }
    const char *type = MHD_lookup_connection_value(c, MHD_HEADER_KIND, "Content-Type");
    if (!type || strncmp(type, "application/json", 16) || (type[16] && type[16] != ';')) {
        pthread_mutex_unlock(&p->lock);
        return send_error(c, 415, "Content-Type", "expected Content-Type: application/json; got %s", type ? type : "none");
    }
    char err[512];
    struct fy_document *doc = lc_json_parse(req->body.data ? req->body.data : "", req->body.len, err, sizeof err);
    if (!doc) {
        pthread_mutex_unlock(&p->lock);
        return send_error(c, 400, "body", "%s", err);
    }
    struct fy_node *root = fy_document_root(doc);
    if (!strcmp(url, "/api/set")) {
        r = api_set(p, c, root);
    } else if (!strcmp(url, "/api/curve")) {
        r = api_curve(p, c, root);
    } else if (!strcmp(url, "/api/undo") || !strcmp(url, "/api/redo")) {
        bool undo = !strcmp(url, "/api/undo");
        if (!step_history(p, undo ? -1 : 1))
            r = send_error(c, 409, NULL, "nothing to %s", undo ? "undo" : "redo");
        else
            r = send_state(p, c);
    } else if (!strcmp(url, "/api/save")) {
        r = api_save(p, c);
    } else {
        r = api_render(p, c);
    }
    pthread_mutex_unlock(&p->lock);
    fy_document_destroy(doc);
    return r;
}

static enum MHD_Result handler(void *cls, struct MHD_Connection *c, const char *url,
                               const char *method, const char *version, const char *upload,
                               size_t *upload_size, void **con_cls)
{
    (void)version;
    lc_panel *p = cls;
    request *req = *con_cls;
    if (!req) {
        req = calloc(1, sizeof *req);
        if (!req)
            return MHD_NO;
        *con_cls = req;
        const char *cl = MHD_lookup_connection_value(c, MHD_HEADER_KIND, "Content-Length");
        if (cl && strtoull(cl, NULL, 10) > p->max_body)
            req->too_large = true;
        return MHD_YES;
    }
    if (*upload_size) {
        if (!req->too_large && req->body.len + *upload_size <= p->max_body)
            lc_buf_add(&req->body, upload, *upload_size);
        else
            req->too_large = true;
        *upload_size = 0;
        return MHD_YES;
    }
    if (req->too_large)
        return send_error(c, 413, "body", "request body larger than %zu bytes", p->max_body);
    return route(p, c, url, method, req);
}

static void completed(void *cls, struct MHD_Connection *c, void **con_cls, enum MHD_RequestTerminationCode t)
{
    (void)cls, (void)c, (void)t;
    request *req = *con_cls;
    if (req) {
        lc_buf_free(&req->body);
        free(req);
    }
    *con_cls = NULL;
}

static void random_token(char *out)
{
    unsigned char raw[16] = {0};
    int fd = open("/dev/urandom", O_RDONLY);
    if (fd >= 0) {
        ssize_t n = read(fd, raw, sizeof raw);
        (void)n;
        close(fd);
    }
    for (int i = 0; i < 16; i++)
        sprintf(out + 2 * i, "%02x", raw[i]);
}

lc_status lc_panel_start(const lc_panel_options *o, lc_panel **out, lc_diag *diag)
{
    *out = NULL;
    lc_panel *p = calloc(1, sizeof *p);
    if (!p)
        return lc_diag_set(diag, LC_ERROR_NOMEM, "", 0, 0, "", "out of memory");
    p->path = strdup(o->scene_path);
    if (o->output) {
        p->output = strdup(o->output);
    } else if (p->path) {
        size_t n = strlen(p->path);
        p->output = malloc(n + 5);
        if (p->output) {
            memcpy(p->output, p->path, n + 1);
            char *dot = strrchr(p->output, '.'), *slash = strrchr(p->output, '/');
            if (dot && (!slash || dot > slash))
                *dot = '\0';
            strcat(p->output, ".png");
        }
    }
    snprintf(p->listen, sizeof p->listen, "%s", o->listen ? o->listen : "127.0.0.1");
    p->threads = o->threads;
    p->max_body = o->max_body ? o->max_body : 64 * 1024;
    if (o->token)
        snprintf(p->token, sizeof p->token, "%s", o->token);
    else
        random_token(p->token);
    pthread_mutex_init(&p->lock, NULL);
    pthread_cond_init(&p->wake, NULL);
    pthread_cond_init(&p->events, NULL);
    pthread_cond_init(&p->idle, NULL);
    p->hist_count = 1;
    if (!p->path || !p->output) {
        lc_panel_stop(p);
        return lc_diag_set(diag, LC_ERROR_NOMEM, "", 0, 0, "", "out of memory");
    }
    reload_file(p);
    p->gen = 1;

    struct sockaddr_in sin;
    memset(&sin, 0, sizeof sin);
    sin.sin_family = AF_INET;
    sin.sin_port = htons((uint16_t)o->port);
    if (inet_pton(AF_INET, p->listen, &sin.sin_addr) != 1) {
        lc_panel_stop(p);
        return lc_diag_set(diag, LC_ERROR_INVALID, "--listen", 0, 0, "", "expected an IPv4 address; got \"%s\"",
                           o->listen ? o->listen : "");
    }
    if (pthread_create(&p->worker, NULL, worker_main, p) != 0) {
        lc_panel_stop(p);
        return lc_diag_set(diag, LC_ERROR_INTERNAL, "", 0, 0, "", "cannot start the render thread");
    }
    p->worker_started = true;
    p->daemon = MHD_start_daemon(MHD_USE_THREAD_PER_CONNECTION | MHD_USE_INTERNAL_POLLING_THREAD,
                                 (uint16_t)o->port, NULL, NULL, handler, p,
                                 MHD_OPTION_SOCK_ADDR, (struct sockaddr *)&sin,
                                 MHD_OPTION_CONNECTION_LIMIT, (unsigned)16,
                                 MHD_OPTION_PER_IP_CONNECTION_LIMIT, (unsigned)16,
                                 MHD_OPTION_CONNECTION_TIMEOUT, (unsigned)120,
                                 MHD_OPTION_CONNECTION_MEMORY_LIMIT, (size_t)(128 * 1024),
                                 MHD_OPTION_NOTIFY_COMPLETED, completed, p, MHD_OPTION_END);
    if (!p->daemon) {
        int port = o->port;
        lc_panel_stop(p);
        return lc_diag_set(diag, LC_ERROR_IO, "", 0, 0, "", "cannot listen on %s:%d",
                           o->listen ? o->listen : "127.0.0.1", port);
    }
    const union MHD_DaemonInfo *info = MHD_get_daemon_info(p->daemon, MHD_DAEMON_INFO_BIND_PORT);
    p->port = info ? info->port : o->port;
    *out = p;
    return LC_OK;
}

int lc_panel_port(const lc_panel *p) { return p->port; }
const char *lc_panel_token(const lc_panel *p) { return p->token; }

void lc_panel_wait_idle(lc_panel *p)
{
    pthread_mutex_lock(&p->lock);
    while (!p->quit && p->done_gen != p->gen && p->scene)
        pthread_cond_wait(&p->idle, &p->lock);
    pthread_mutex_unlock(&p->lock);
}

void lc_panel_stop(lc_panel *p)
{
    if (!p)
        return;
    pthread_mutex_lock(&p->lock);
    p->quit = true;
    p->cancel = 1;
    pthread_cond_broadcast(&p->wake);
    pthread_cond_broadcast(&p->events);
    pthread_cond_broadcast(&p->idle);
    pthread_mutex_unlock(&p->lock);
    if (p->daemon)
        MHD_stop_daemon(p->daemon);
    if (p->worker_started)
        pthread_join(p->worker, NULL);
    for (int i = 0; i < p->hist_count; i++)
        lc_edits_free(&p->history[i]);
    free_names(p);
    lc_scene_destroy(p->scene);
    free(p->frame.rgba);
    free(p->text);
    free(p->path);
    free(p->output);
    pthread_mutex_destroy(&p->lock);
    pthread_cond_destroy(&p->wake);
    pthread_cond_destroy(&p->events);
    pthread_cond_destroy(&p->idle);
    free(p);
}
