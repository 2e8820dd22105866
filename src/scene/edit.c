/* SPDX-License-Identifier: MIT */
/* The embedding API's scene half (lucerna/api.h): format detection and lc_scene_open, typed
 * getters, and changes, which rebuild the scene from the text it was loaded from with the
 * change as one more --set — so a change is validated by the loader itself, exactly as the
 * same key in the file would be. */
#include <inttypes.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/diag.h"
#include "lucerna/api.h"
#include "scene/scene.h"

const char *lc_version(void)
{
#ifdef LC_VERSION
    return LC_VERSION;
#else
    return "unknown";
#endif
}

size_t lc_sizeof(const char *name)
{
#define LC_SIZE(t)                  \
    if (name && !strcmp(name, #t)) \
        return sizeof(t);
    LC_SIZE(lc_diag)
    LC_SIZE(lc_curve)
    LC_SIZE(lc_lamp)
    LC_SIZE(lc_material)
    LC_SIZE(lc_render_options)
    LC_SIZE(lc_render_stats)
    LC_SIZE(lc_scene_object_info)
    LC_SIZE(lc_scene_render_info)
#undef LC_SIZE
    return 0;
}

lc_status lc_scene_keep_source(lc_scene *s, const char *data, size_t size,
                               const char *const *sets, int set_count, lc_diag *diag)
{
    s->source = malloc(size + 1);
    s->sets = set_count > 0 ? calloc((size_t)set_count, sizeof *s->sets) : NULL;
    bool ok = s->source && (set_count <= 0 || s->sets);
    if (ok) {
        memcpy(s->source, data, size);
        s->source[size] = '\0';
        s->source_size = size;
    }
    for (int i = 0; ok && i < set_count; i++) {
        const char *t = sets[i] ? sets[i] : "";
        if ((s->sets[i] = malloc(strlen(t) + 1)))
            memcpy(s->sets[i], t, strlen(t) + 1);
        else
            ok = false;
        s->set_count = i + 1;
    }
    if (!ok) {
        lc_scene_free_source(s);
        return lc_diag_set(diag, LC_ERROR_NOMEM, s->file, 0, 0, "", "out of memory");
    }
    return LC_OK;
}

void lc_scene_free_source(lc_scene *s)
{
    for (int i = 0; i < s->set_count; i++)
        free(s->sets[i]);
    free(s->sets);
    free(s->source);
    s->sets = NULL;
    s->source = NULL;
    s->set_count = 0;
    s->source_size = 0;
}

lc_scene_format lc_scene_detect_format(const void *data, size_t size)
{
    const unsigned char *p = data;
    if (!p || size == 0)
        return LC_SCENE_FORMAT_UNKNOWN;
    if (size >= 7 && !memcmp(p, "BLENDER", 7))
        return LC_SCENE_FORMAT_BLEND;
    size_t i = 0;
    if (size >= 3 && p[0] == 0xEF && p[1] == 0xBB && p[2] == 0xBF)
        i = 3; /* UTF-8 byte order mark */
    while (i < size && (p[i] == ' ' || p[i] == '\t' || p[i] == '\r' || p[i] == '\n'))
        i++;
    if (i < size && (p[i] == '{' || p[i] == '['))
        return LC_SCENE_FORMAT_JSON;
    return LC_SCENE_FORMAT_YAML;
}

/* lc_scene_load reads every format itself (a .blend is recognised by its bytes, docs/blend.md):
 * these entries are the API's names for it. */
lc_status lc_scene_open(const char *path, const char *const *sets, int set_count,
                        lc_scene **out, lc_diag *diag)
{
    return lc_scene_load(path, sets, set_count, out, diag);
}

lc_status lc_scene_open_memory(const void *data, size_t size, const char *name_for_diags,
                               const char *const *sets, int set_count, lc_scene **out,
                               lc_diag *diag)
{
    return lc_scene_load_memory(data, size, name_for_diags, sets, set_count, out, diag);
}

int lc_scene_find_object(const lc_scene *s, const char *name)
{
    for (int i = 0; name && i < s->object_count; i++)
        if (!strcmp(s->objects[i].name, name))
            return i;
    return -1;
}

lc_status lc_scene_get_object(const lc_scene *s, int index, lc_scene_object_info *out,
                              lc_diag *diag)
{
    if (index < 0 || index >= s->object_count)
        return lc_diag_set(diag, LC_ERROR_INVALID, s->file, 0, 0, "objects",
                           "expected an object index 0..%d; got %d", s->object_count - 1, index);
    const lc_object *o = &s->objects[index];
    memset(out, 0, sizeof *out);
    out->name = o->name;
    out->type = o->type == LC_OBJECT_LAMP ? LC_SCENE_OBJECT_LAMP : LC_SCENE_OBJECT_MESH;
    memcpy(out->location, o->location, sizeof out->location);
    memcpy(out->rotation_euler, o->rotation_euler, sizeof out->rotation_euler);
    memcpy(out->scale, o->scale, sizeof out->scale);
    out->has_look_at = o->has_look_at;
    memcpy(out->look_at, o->look_at, sizeof out->look_at);
    out->layers = o->layers;
    out->material = o->type == LC_OBJECT_MESH ? o->material : -1;
    out->use_smooth = o->type == LC_OBJECT_MESH && o->use_smooth;
    return LC_OK;
}

lc_status lc_scene_get_lamp(const lc_scene *s, const char *name, lc_lamp *out, lc_diag *diag)
{
    const lc_lamp *l = lc_scene_find_lamp(s, name);
    if (!l)
        return lc_diag_set(diag, LC_ERROR_INVALID, s->file, 0, 0, "objects",
                           "expected the name of a LAMP object; got \"%s\"", name ? name : "");
    *out = *l;
    return LC_OK;
}

int lc_scene_material_count(const lc_scene *s) { return s->material_count; }

const char *lc_scene_material_name(const lc_scene *s, int index)
{
    return index >= 0 && index < s->material_count ? s->material_names[index] : NULL;
}

lc_status lc_scene_get_material(const lc_scene *s, const char *name, lc_material *out,
                                lc_diag *diag)
{
    if (!name || !name[0]) {
        *out = s->default_material;
        return LC_OK;
    }
    for (int i = 0; i < s->material_count; i++)
        if (!strcmp(s->material_names[i], name)) {
            *out = s->materials[i];
            return LC_OK;
        }
    return lc_diag_set(diag, LC_ERROR_INVALID, s->file, 0, 0, "materials",
                       "expected the name of a material; got \"%s\"", name);
}

void lc_scene_get_render(const lc_scene *s, lc_scene_render_info *out)
{
    const lc_render_settings *r = &s->render;
    memset(out, 0, sizeof *out);
    out->resolution_x = r->resolution_x;
    out->resolution_y = r->resolution_y;
    out->resolution_percentage = r->resolution_percentage;
    out->width = r->width;
    out->height = r->height;
    out->use_antialiasing = r->use_antialiasing;
    out->antialiasing_samples = r->antialiasing_samples;
    out->filter_size = r->filter_size;
    out->use_shadows = r->use_shadows;
    out->use_raytrace = r->use_raytrace;
    out->layers = r->layers;
    out->dither_intensity = r->dither_intensity;
    out->seed = r->seed;
    out->threads = r->threads;
}

lc_status lc_scene_apply_sets(lc_scene *s, const char *const *sets, int set_count,
                              lc_diag *diag)
{
    if (!s->source)
        return lc_diag_set(diag, LC_ERROR_INVALID, s->file, 0, 0, "",
                           "this scene was not loaded from text: it cannot be changed");
    if (set_count <= 0)
        return LC_OK;
    int total = s->set_count + set_count;
    const char **all = malloc((size_t)total * sizeof *all);
    if (!all)
        return lc_diag_set(diag, LC_ERROR_NOMEM, s->file, 0, 0, "", "out of memory");
    for (int i = 0; i < s->set_count; i++)
        all[i] = s->sets[i];
    for (int i = 0; i < set_count; i++)
        all[s->set_count + i] = sets[i] ? sets[i] : "";
    lc_scene *fresh = NULL;
    lc_status st = lc_scene_load_memory(s->source, s->source_size, s->file, all, total, &fresh,
                                        diag);
    free(all);
    if (st != LC_OK)
        return st;
    /* The fresh scene takes the place of the old one; the caller's pointer stays valid. */
    lc_scene old = *s;
    *s = *fresh;
    *fresh = old;
    lc_scene_destroy(fresh);
    return LC_OK;
}

/* "KEY=VALUE" in a new string, or NULL (out of memory, reported). */
static lc_status set_text(lc_scene *s, const char *key, const char *value, lc_diag *diag)
{
    size_t n = strlen(key ? key : "") + strlen(value) + 2;
    char *t = malloc(n);
    if (!t)
        return lc_diag_set(diag, LC_ERROR_NOMEM, s->file, 0, 0, "", "out of memory");
    snprintf(t, n, "%s=%s", key ? key : "", value);
    const char *one[1] = {t};
    lc_status st = lc_scene_apply_sets(s, one, 1, diag);
    free(t);
    return st;
}

lc_status lc_scene_set_float(lc_scene *s, const char *key, double value, lc_diag *diag)
{
    char v[64];
    if (isnan(value))
        snprintf(v, sizeof v, ".nan");
    else if (isinf(value))
        snprintf(v, sizeof v, "%s.inf", value < 0 ? "-" : "");
    else
        snprintf(v, sizeof v, "%.17g", value);
    return set_text(s, key, v, diag);
}

lc_status lc_scene_set_int(lc_scene *s, const char *key, long long value, lc_diag *diag)
{
    char v[32];
    snprintf(v, sizeof v, "%lld", value);
    return set_text(s, key, v, diag);
}

lc_status lc_scene_set_bool(lc_scene *s, const char *key, bool value, lc_diag *diag)
{
    return set_text(s, key, value ? "true" : "false", diag);
}

lc_status lc_scene_set_string(lc_scene *s, const char *key, const char *value, lc_diag *diag)
{
    const char *in = value ? value : "";
    size_t n = strlen(in);
    char *q = malloc(n * 4 + 3);
    if (!q)
        return lc_diag_set(diag, LC_ERROR_NOMEM, s->file, 0, 0, "", "out of memory");
    size_t o = 0;
    q[o++] = '"';
    for (size_t i = 0; i < n; i++) {
        unsigned char c = (unsigned char)in[i];
        if (c == '"' || c == '\\') {
            q[o++] = '\\';
            q[o++] = (char)c;
        } else if (c < 0x20) {
            o += (size_t)snprintf(q + o, 5, "\\x%02x", c);
        } else {
            q[o++] = (char)c;
        }
    }
    q[o++] = '"';
    q[o] = '\0';
    lc_status st = set_text(s, key, q, diag);
    free(q);
    return st;
}

lc_status lc_scene_set_floats(lc_scene *s, const char *key, const float *values, int n,
                              lc_diag *diag)
{
    if (n < 0 || n > 1 << 20 || (n > 0 && !values))
        return lc_diag_set(diag, LC_ERROR_INVALID, s->file, 0, 0, key ? key : "",
                           "expected 0..1048576 values; got %d", n);
    char *v = malloc((size_t)n * 32 + 3);
    if (!v)
        return lc_diag_set(diag, LC_ERROR_NOMEM, s->file, 0, 0, "", "out of memory");
    size_t o = 0;
    v[o++] = '[';
    for (int i = 0; i < n; i++) {
        float x = values[i];
        if (isnan(x))
            o += (size_t)snprintf(v + o, 32, "%s.nan", i ? ", " : "");
        else if (isinf(x))
            o += (size_t)snprintf(v + o, 32, "%s%s.inf", i ? ", " : "", x < 0 ? "-" : "");
        else
            o += (size_t)snprintf(v + o, 32, "%s%.9g", i ? ", " : "", (double)x);
    }
    v[o++] = ']';
    v[o] = '\0';
    lc_status st = set_text(s, key, v, diag);
    free(v);
    return st;
}
