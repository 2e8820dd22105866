/* SPDX-License-Identifier: MIT */
/* Frames and animation (anim.h, include/lucerna/anim.h, docs/animation.md): the `animation`
 * section's F-Curves, each resolved to the scene value it drives, evaluated per frame. */
#include "scene/anim.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/diag.h"
#include "lucerna/anim.h"
#include "scene/keys.h"

typedef struct lc_anim_channel {
    lc_fcurve curve;
    float *value;                   /* into the scene */
    lc_range range;                 /* the key's range in the scene format */
    char path[LC_DIAG_PATH_MAX];    /* animation[i].fcurves[j] */
    char name[192];                 /* OBJECT "Lamp" location[0] */
    int line, column;
} lc_anim_channel;

struct lc_anim {
    const char *file;               /* the scene's name, owned by the scene */
    int count;
    lc_anim_channel *channels;
    int warning_count;
    char **warnings;
};

enum { ID_OBJECT, ID_LAMP, ID_MATERIAL, ID_CAMERA, ID_WORLD };
static const char *const id_root_names[] = {"OBJECT", "LAMP", "MATERIAL", "CAMERA", "WORLD", NULL};
static const char *const interpolation_names[] = {"CONSTANT", "LINEAR", "BEZIER", NULL};
static const char *const extrapolation_names[] = {"CONSTANT", "LINEAR", NULL};
static const char *const action_keys[] = {"id_root", "id", "fcurves", NULL};
static const char *const fcurve_keys[] = {"data_path", "index", "extrapolation", "keyframes",
                                          "modifiers", "driver", "group", NULL};
static const char *const keyframe_keys[] = {"co", "handle_left", "handle_right", "interpolation",
                                            "handle_left_type", "handle_right_type", NULL};

/* The values Lucerna renders for each ID type: the float and float[3] keys of the section's
 * field table (fields.c), whose offsets and ranges the channel uses. */
static const lc_scene_key *const id_fields[] = {lc_keys_object, lc_keys_lamp, lc_keys_material,
                                            lc_keys_camera, lc_keys_world};

static const lc_scene_key *find_channel(int root, const char *data_path)
{
    for (const lc_scene_key *f = id_fields[root]; f->name; f++)
        if (!strcmp(f->name, data_path) && !(f->flags & LC_KEY_OWN_READ) &&
            (f->kind == LC_KEY_FLOAT || f->kind == LC_KEY_FLOAT3))
            return f;
    return NULL;
}

void lc_frame_defaults(lc_render_settings *r)
{
    r->frame_start = 1;
    r->frame_end = 250;
    r->frame_step = 1;
    r->frame_current = 1;
}

void lc_anim_free(lc_anim *a)
{
    if (!a)
        return;
    for (int i = 0; i < a->count; i++)
        free(a->channels[i].curve.keys);
    free(a->channels);
    for (int i = 0; i < a->warning_count; i++)
        free(a->warnings[i]);
    free(a->warnings);
    free(a);
}

static bool warn(lc_load_ctx *c, lc_anim *a, const lc_yaml_node *at, const char *path,
                 const char *fmt, const char *what)
{
    char msg[LC_DIAG_MESSAGE_MAX], line[LC_DIAG_MESSAGE_MAX + LC_DIAG_PATH_MAX + 64];
    snprintf(msg, sizeof msg, fmt, what);
    snprintf(line, sizeof line, "%s:%d:%d: warning: %s: %s", at->file, at->line, at->column, path,
             msg);
    char **w = realloc(a->warnings, (size_t)(a->warning_count + 1) * sizeof *w);
    if (!w)
        return lc_fail_nomem(c, at, path);
    a->warnings = w;
    size_t len = strlen(line) + 1;
    if (!(w[a->warning_count] = malloc(len)))
        return lc_fail_nomem(c, at, path);
    memcpy(w[a->warning_count++], line, len);
    return true;
}

/* The ID an action animates: its struct and a printable name; NULL after an error. */
static char *find_id(lc_load_ctx *c, const lc_yaml_node *map, const char *path, lc_scene *s,
                     int root, char *label, size_t label_size)
{
    if (root == ID_CAMERA || root == ID_WORLD) {
        snprintf(label, label_size, "%s", id_root_names[root]);
        return root == ID_CAMERA ? (char *)&s->camera : (char *)&s->world;
    }
    const lc_yaml_node *idn;
    const char *name;
    char p[LC_DIAG_PATH_MAX];
    lc_path_key(p, path, "id");
    if (!lc_require(c, map, path, "id", &idn) || !lc_read_name(c, idn, p, &name))
        return NULL;
    snprintf(label, label_size, "%s \"%s\"", id_root_names[root], name);
    if (root == ID_MATERIAL) {
        for (int i = 0; i < s->material_count; i++)
            if (!strcmp(s->material_names[i], name))
                return (char *)&s->materials[i];
        lc_fail(c, idn, p, "expected the name of a material; got \"%s\"", name);
        return NULL;
    }
    for (int i = 0; i < s->object_count; i++) {
        lc_object *o = &s->objects[i];
        if (strcmp(o->name, name))
            continue;
        if (root == ID_OBJECT)
            return (char *)o;
        if (o->type == LC_OBJECT_LAMP)
            return (char *)&o->lamp;
    }
    lc_fail(c, idn, p, "expected the name of %s; got \"%s\"",
            root == ID_OBJECT ? "an object" : "a LAMP object", name);
    return NULL;
}

static bool parse_keyframe(lc_load_ctx *c, const lc_yaml_node *map, const char *path,
                           lc_keyframe *k)
{
    const lc_yaml_node *co;
    char p[LC_DIAG_PATH_MAX];
    lc_path_key(p, path, "co");
    if (!lc_expect_map(c, map, path) || !lc_check_keys(c, map, path, keyframe_keys) ||
        !lc_require(c, map, path, "co", &co) || !lc_read_floats(c, co, p, 2, LC_RANGE_ANY, k->co))
        return false;
    memcpy(k->handle_left, k->co, sizeof k->co);
    memcpy(k->handle_right, k->co, sizeof k->co);
    int ipo = LC_FCURVE_BEZIER;
    if (!lc_get_floats(c, map, path, "handle_left", 2, LC_RANGE_ANY, k->handle_left) ||
        !lc_get_floats(c, map, path, "handle_right", 2, LC_RANGE_ANY, k->handle_right) ||
        !lc_get_enum(c, map, path, "interpolation", interpolation_names, &ipo))
        return false;
    k->interpolation = (lc_fcurve_interpolation)ipo;
    return true;
}

static bool add_channel(lc_load_ctx *c, lc_anim *a, const lc_anim_channel *ch)
{
    lc_anim_channel *more = realloc(a->channels, (size_t)(a->count + 1) * sizeof *more);
    if (!more)
        return false;
    a->channels = more;
    a->channels[a->count++] = *ch;
    (void)c;
    return true;
}

static bool parse_fcurve(lc_load_ctx *c, lc_anim *a, const lc_yaml_node *map, const char *path,
                         char *id, int root, const char *label)
{
    const lc_yaml_node *dp, *keys;
    const char *data_path;
    char p[LC_DIAG_PATH_MAX];
    lc_path_key(p, path, "data_path");
    if (!lc_expect_map(c, map, path) || !lc_check_keys(c, map, path, fcurve_keys) ||
        !lc_require(c, map, path, "data_path", &dp) || !lc_read_name(c, dp, p, &data_path))
        return false;
    int index = 0, extrap = LC_FCURVE_EXTRAPOLATE_CONSTANT;
    if (!lc_get_int(c, map, path, "index", 0, 1 << 20, &index) ||
        !lc_get_enum(c, map, path, "extrapolation", extrapolation_names, &extrap) ||
        !lc_require(c, map, path, "keyframes", &keys))
        return false;
    lc_path_key(p, path, "keyframes");
    if (keys->kind != LC_YAML_SEQUENCE || keys->count == 0) {
        char got[320];
        lc_describe(keys, got, sizeof got);
        return lc_fail(c, keys, p, "expected a non-empty list of keyframes; got %s", got);
    }
    lc_anim_channel ch;
    memset(&ch, 0, sizeof ch);
    snprintf(ch.path, sizeof ch.path, "%s", path);
    snprintf(ch.name, sizeof ch.name, "%s %s[%d]", label, data_path, index);
    ch.line = map->line;
    ch.column = map->column;
    ch.curve.extrapolation = (lc_fcurve_extrapolation)extrap;
    if (!(ch.curve.keys = calloc(keys->count, sizeof *ch.curve.keys)))
        return lc_fail_nomem(c, map, path);
    for (size_t i = 0; i < keys->count; i++) {
        char pk[LC_DIAG_PATH_MAX];
        lc_path_index(pk, p, i);
        if (!parse_keyframe(c, keys->items[i], pk, &ch.curve.keys[i]))
            break;
        if (i > 0 && !(ch.curve.keys[i].co[0] > ch.curve.keys[i - 1].co[0])) {
            lc_fail(c, keys->items[i], pk, "expected keyframes in increasing frame order; got frame %g after %g",
                    (double)ch.curve.keys[i].co[0], (double)ch.curve.keys[i - 1].co[0]);
            break;
        }
        ch.curve.count = (int)i + 1;
    }
    if (ch.curve.count != (int)keys->count) {
        free(ch.curve.keys);
        return false;
    }
    const lc_yaml_node *driver = lc_yaml_get(map, "driver"), *mods = lc_yaml_get(map, "modifiers");
    const lc_scene_key *def = find_channel(root, data_path);
    bool ok = true;
    if (driver && !lc_yaml_is_null(driver)) {
        ok = warn(c, a, map, path, "%s: drivers are not supported; the channel is ignored", ch.name);
        def = NULL;
    } else if (!def || index >= (def->kind == LC_KEY_FLOAT3 ? 3 : 1)) {
        ok = warn(c, a, map, path, "%s: not a value Lucerna renders; the channel is ignored", ch.name);
        def = NULL;
    } else if (mods && !lc_yaml_is_null(mods) && !(mods->kind == LC_YAML_SEQUENCE && mods->count == 0)) {
        ok = warn(c, a, map, path, "%s: F-Curve modifiers are not supported; evaluated without them", ch.name);
    }
    if (!ok || !def) {
        free(ch.curve.keys);
        return ok;
    }
    ch.value = (float *)(void *)(id + def->offset) + index;
    ch.range = def->range;
    if (!add_channel(c, a, &ch)) {
        free(ch.curve.keys);
        return lc_fail_nomem(c, map, path);
    }
    return true;
}

static bool parse_action(lc_load_ctx *c, lc_anim *a, const lc_yaml_node *map, const char *path,
                         lc_scene *s)
{
    const lc_yaml_node *rootn, *fcurves;
    int root;
    char p[LC_DIAG_PATH_MAX], label[160];
    lc_path_key(p, path, "id_root");
    if (!lc_expect_map(c, map, path) || !lc_check_keys(c, map, path, action_keys) ||
        !lc_require(c, map, path, "id_root", &rootn) ||
        !lc_read_enum(c, rootn, p, id_root_names, &root))
        return false;
    char *id = find_id(c, map, path, s, root, label, sizeof label);
    if (!id || !lc_require(c, map, path, "fcurves", &fcurves))
        return false;
    lc_path_key(p, path, "fcurves");
    if (fcurves->kind != LC_YAML_SEQUENCE) {
        char got[320];
        lc_describe(fcurves, got, sizeof got);
        return lc_fail(c, fcurves, p, "expected a list of F-Curves; got %s", got);
    }
    for (size_t i = 0; i < fcurves->count; i++) {
        char pf[LC_DIAG_PATH_MAX];
        lc_path_index(pf, p, i);
        if (!parse_fcurve(c, a, fcurves->items[i], pf, id, root, label))
            return false;
    }
    return true;
}

static lc_status apply(lc_anim *a, int frame, lc_diag *diag)
{
    for (int i = 0; i < a->count; i++) {
        lc_anim_channel *ch = &a->channels[i];
        float v = lc_fcurve_evaluate(&ch->curve, (float)frame);
        lc_range r = ch->range;
        if (!isfinite(v) || v < r.lo || v > r.hi || (r.lo_open && v == r.lo) ||
            (r.hi_open && v == r.hi)) {
            char rt[96];
            lc_range_text(r, rt, sizeof rt);
            return lc_diag_set(diag, LC_ERROR_INVALID, a->file, ch->line, ch->column, ch->path,
                               "%s: expected a value%s; got %g at frame %d", ch->name, rt,
                               (double)v, frame);
        }
        *ch->value = v;
    }
    return LC_OK;
}

bool lc_parse_animation(lc_load_ctx *c, const lc_yaml_node *seq, lc_scene *s)
{
    if (!seq)
        return true;
    if (seq->kind != LC_YAML_SEQUENCE) {
        char got[320];
        lc_describe(seq, got, sizeof got);
        return lc_fail(c, seq, "animation", "expected a list of actions; got %s", got);
    }
    lc_anim *a = calloc(1, sizeof *a);
    if (!a)
        return lc_fail_nomem(c, seq, "animation");
    a->file = s->file;
    s->anim = a;
    for (size_t i = 0; i < seq->count; i++) {
        char p[LC_DIAG_PATH_MAX];
        lc_path_index(p, "animation", i);
        if (!parse_action(c, a, seq->items[i], p, s))
            return false;
    }
    lc_status st = apply(a, s->render.frame_current, c->diag);
    if (st != LC_OK)
        c->status = st;
    return st == LC_OK;
}

void lc_scene_frame_range(const lc_scene *s, int *start, int *end, int *step, int *current)
{
    if (start)
        *start = s->render.frame_start;
    if (end)
        *end = s->render.frame_end;
    if (step)
        *step = s->render.frame_step;
    if (current)
        *current = s->render.frame_current;
}

bool lc_scene_is_animated(const lc_scene *s)
{
    return s->anim && s->anim->count > 0;
}

bool lc_anim_take_warnings(lc_anim *a, char ***list, int *count)
{
    if (!a || a->warning_count == 0)
        return true;
    char **w = realloc(*list, (size_t)(*count + a->warning_count) * sizeof *w);
    if (!w)
        return false;
    memcpy(w + *count, a->warnings, (size_t)a->warning_count * sizeof *w);
    *list = w;
    *count += a->warning_count;
    free(a->warnings);
    a->warnings = NULL;
    a->warning_count = 0;
    return true;
}

lc_status lc_scene_set_frame(lc_scene *s, int frame, lc_diag *diag)
{
    return s->anim ? apply(s->anim, frame, diag) : LC_OK;
}
