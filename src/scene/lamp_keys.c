/* SPDX-License-Identifier: MIT */
/* The `lamp` mapping of a LAMP object (scene-format.md §7), shared by the scene loader and
 * lc_lamp_apply_sets. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scene/keys.h"
#include "scene/lamp_schema.h"

static bool compat_gated(lc_load_ctx *c, const lc_yaml_node *node, const char *path,
                         const char *const *names_249, const char *what)
{
    char got[320];
    lc_describe(node, got, sizeof got);
    char list[512] = "";
    size_t o = 0;
    for (int i = 0; names_249[i]; i++)
        o += (size_t)snprintf(list + o, sizeof list - o, "%s%s", i ? ", " : "", names_249[i]);
    return lc_fail(c, node, path, "expected one of %s (%s needs compat \"2.79\"); got %s", list,
                   what, got);
}

static bool parse_points(lc_load_ctx *c, const lc_yaml_node *node, const char *path,
                         lc_curve *curve)
{
    char got[320];
    if (!node || node->kind != LC_YAML_SEQUENCE || node->count < 2 ||
        node->count > LC_CURVE_MAX_POINTS) {
        lc_describe(node, got, sizeof got);
        return lc_fail(c, node, path, "expected a list of 2..%d points [x, y]; got %s",
                       LC_CURVE_MAX_POINTS, got);
    }
    for (size_t i = 0; i < node->count; i++) {
        char p[LC_DIAG_PATH_MAX];
        float xy[2];
        lc_path_index(p, path, i);
        if (!lc_read_floats(c, node->items[i], p, 2, LC_RANGE_ANY, xy))
            return false;
        if (i > 0 && !(xy[0] > curve->points[i - 1].x)) {
            char px[LC_DIAG_PATH_MAX];
            lc_path_index(px, p, 0);
            lc_describe(node->items[i]->items[0], got, sizeof got);
            return lc_fail(c, node->items[i]->items[0], px,
                           "expected x ascending (greater than the previous point's %g); got %s",
                           (double)curve->points[i - 1].x, got);
        }
        curve->points[i].x = xy[0];
        curve->points[i].y = xy[1];
        curve->points[i].handle = LC_HANDLE_AUTO;
    }
    curve->count = (int)node->count;
    return true;
}

static bool parse_curve(lc_load_ctx *c, const lc_yaml_node *map, const char *path,
                        lc_curve *curve)
{
    if (!lc_check_key_table(c, map, path, lc_keys_curve, ~0u))
        return false;
    char p[LC_DIAG_PATH_MAX];
    const lc_yaml_node *points = lc_yaml_get(map, "points");
    lc_path_key(p, path, "points");
    if (points && !parse_points(c, points, p, curve))
        return false;
    const lc_yaml_node *handles = lc_yaml_get(map, "handle_types");
    lc_path_key(p, path, "handle_types");
    if (handles) {
        if (handles->kind != LC_YAML_SEQUENCE || handles->count != (size_t)curve->count) {
            char got[320];
            lc_describe(handles, got, sizeof got);
            return lc_fail(c, handles, p, "expected a list of %d handle types (one per point); got %s",
                           curve->count, got);
        }
        for (size_t i = 0; i < handles->count; i++) {
            char pi[LC_DIAG_PATH_MAX];
            int h;
            lc_path_index(pi, p, i);
            if (!lc_read_enum(c, handles->items[i], pi, lc_handle_names, &h))
                return false;
            if (h == LC_HANDLE_AUTO_CLAMPED && c->compat == LC_COMPAT_249)
                return compat_gated(c, handles->items[i], pi, lc_handle_names_249, "AUTO_CLAMPED");
            curve->points[i].handle = (lc_handle)h;
        }
    }
    int extend = (int)curve->extend;
    if (!lc_get_enum(c, map, path, "extend", lc_extend_names, &extend))
        return false;
    curve->extend = (lc_extend)extend;
    return lc_get_bool(c, map, path, "use_clip", &curve->use_clip);
}

/* Every key of `map` must belong to the lamp's type (the table's masks). */
static bool check_type_keys(lc_load_ctx *c, const lc_yaml_node *map, const char *path,
                            lc_lamp_type type)
{
    for (size_t i = 0; i < map->count; i++) {
        const lc_yaml_node *k = map->items[2 * i];
        bool own = false;
        for (const lc_scene_key *f = lc_keys_lamp; f->name; f++)
            own = own || (!strcmp(f->name, k->text) && (f->mask & (1u << type)));
        if (!own) {
            char p[LC_DIAG_PATH_MAX];
            lc_path_key(p, path, k->text);
            return lc_fail(c, k, p, "%s lamps have no %s", lc_lamp_type_name(type), k->text);
        }
    }
    return true;
}

/* Two names of one DNA field (area: size / shadow_soft_size, shadow_ray_samples_x /
 * shadow_ray_samples): giving both is ambiguous; the alias is read here. */
static bool read_alias(lc_load_ctx *c, const lc_yaml_node *map, const char *path,
                       const char *name, const char *alias, bool is_int, void *out)
{
    const lc_yaml_node *na = lc_yaml_get(map, alias);
    if (!na)
        return true;
    char p[LC_DIAG_PATH_MAX];
    lc_path_key(p, path, alias);
    if (lc_yaml_get(map, name))
        return lc_fail(c, na, p, "expected either %s or %s (the same setting); got both", name, alias);
    return is_int ? lc_get_int(c, map, path, alias, 1, 16, out)
                  : lc_get_float(c, map, path, alias, (lc_range){0, 100, false, false}, out);
}

/* A named enum value that the lamp's type does not have. */
static bool type_value_error(lc_load_ctx *c, const lc_yaml_node *map, const char *path,
                             const char *key, lc_lamp_type type, const char *why)
{
    char p[LC_DIAG_PATH_MAX];
    lc_path_key(p, path, key);
    return lc_fail(c, lc_yaml_get(map, key), p, "%s lamps have no %s", lc_lamp_type_name(type), why);
}

bool lc_parse_lamp(lc_load_ctx *c, const lc_yaml_node *map, const char *path, lc_lamp *lamp)
{
    if (!lc_check_key_table(c, map, path, lc_keys_lamp, ~0u))
        return false;
    /* Work on a copy so that *lamp is untouched on failure (lc_lamp_apply_sets). */
    lc_lamp *l = malloc(sizeof *l);
    if (!l)
        return lc_fail_nomem(c, map, path);
    *l = *lamp;
    int type = (int)l->type;
    bool ok = lc_get_enum(c, map, path, "type", lc_lamp_type_names, &type) &&
              check_type_keys(c, map, path, (lc_lamp_type)type);
    if (ok && (lc_lamp_type)type != l->type) {
        /* A new spot has buffer shadows on (mode = LA_SHAD_BUF, inert for the other types). */
        if (type == LC_LAMP_SPOT && l->shadow_method == LC_SHADOW_NONE)
            l->shadow_method = LC_SHADOW_BUFFER;
        else if (type != LC_LAMP_SPOT && l->shadow_method == LC_SHADOW_BUFFER)
            l->shadow_method = LC_SHADOW_NONE;
        l->type = (lc_lamp_type)type;
    }
    ok = ok && lc_get_keys(c, map, path, lc_keys_lamp, 1u << type, l);
    if (ok && type == LC_LAMP_AREA)
        ok = read_alias(c, map, path, "size", "shadow_soft_size", false, &l->shadow_soft_size) &&
             read_alias(c, map, path, "shadow_ray_samples_x", "shadow_ray_samples", true, &l->shadow_ray_samples);
    if (ok && type != LC_LAMP_SPOT && l->shadow_method == LC_SHADOW_BUFFER)
        ok = type_value_error(c, map, path, "shadow_method", (lc_lamp_type)type,
                              "BUFFER_SHADOW (only SPOT lamps have shadow buffers); expected NOSHADOW or RAY_SHADOW");
    if (ok && type != LC_LAMP_AREA && l->shadow_ray_sample_method == LC_SHADOW_CONSTANT_JITTERED)
        ok = type_value_error(c, map, path, "shadow_ray_sample_method", (lc_lamp_type)type,
                              "CONSTANT_JITTERED (AREA lamps only); expected ADAPTIVE_QMC or CONSTANT_QMC");
    if (ok && l->falloff_type == LC_FALLOFF_INVERSE_COEFFICIENTS && c->compat == LC_COMPAT_249) {
        char p[LC_DIAG_PATH_MAX];
        lc_path_key(p, path, "falloff_type");
        ok = compat_gated(c, lc_yaml_get(map, "falloff_type"), p, lc_falloff_names_249,
                          "INVERSE_COEFFICIENTS");
    }
    if (ok) {
        const lc_yaml_node *curve = lc_yaml_get(map, "falloff_curve");
        char p[LC_DIAG_PATH_MAX];
        lc_path_key(p, path, "falloff_curve");
        ok = !curve || parse_curve(c, curve, p, &l->falloff_curve);
    }
    if (ok) {
        if (!lc_curve_update(&l->falloff_curve, c->compat))
            ok = lc_fail(c, map, path, "expected a usable falloff_curve; got one that cannot be built");
    }
    if (ok)
        *lamp = *l;
    free(l);
    return ok;
}

/* For the panel's schema (lamp_schema.h): the key names and enum names of lc_keys_lamp. */
const char *const *lc_lamp_key_names(void)
{
    static const char *names[LC_KEYS_MAX + 1];
    if (!names[0]) {
        /* each name once: the area aliases repeat shadow_ray_samples and shadow_soft_size */
        const char *all[LC_KEYS_MAX + 1];
        lc_key_names(lc_keys_lamp, ~0u, all);
        int n = 0;
        for (int i = 0; all[i]; i++) {
            bool seen = false;
            for (int j = 0; j < i && !seen; j++)
                seen = !strcmp(all[j], all[i]);
            if (!seen)
                names[n++] = all[i];
        }
        names[n] = NULL;
    }
    return names;
}

const char *const *lc_lamp_enum_names(const char *key, lc_compat compat)
{
    bool old = compat == LC_COMPAT_249;
    if (!strcmp(key, "falloff_type") && old)
        return lc_falloff_names_249;
    if (!strcmp(key, "handle_types"))
        return old ? lc_handle_names_249 : lc_handle_names;
    if (!strcmp(key, "extend"))
        return lc_extend_names;
    for (int i = 0; lc_keys_lamp[i].name; i++)
        if (lc_keys_lamp[i].kind == LC_KEY_ENUM && !strcmp(lc_keys_lamp[i].name, key))
            return lc_keys_lamp[i].names;
    return NULL;
}

unsigned lc_lamp_key_types(const char *key)
{
    unsigned own = 0, plain = 0;
    for (const lc_scene_key *f = lc_keys_lamp; f->name; f++)
        if (!strcmp(f->name, key))
            *(f->flags & LC_KEY_OWN_READ ? &own : &plain) |= f->mask;
    return plain ? plain : own;
}

int lc_lamp_enum_index(const char *key, int value)
{
    for (const lc_scene_key *f = lc_keys_lamp; f->name; f++)
        if (f->kind == LC_KEY_ENUM && !strcmp(f->name, key)) {
            for (int i = 0; f->names[i]; i++)
                if ((f->values ? f->values[i] : i) == value)
                    return i;
            return -1;
        }
    return value;
}
