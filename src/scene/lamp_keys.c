/* SPDX-License-Identifier: MIT */
/* The `lamp` mapping of a LAMP object (scene-format.md §7), shared by the scene loader and
 * lc_lamp_apply_sets. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scene/keys.h"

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

bool lc_parse_lamp(lc_load_ctx *c, const lc_yaml_node *map, const char *path, lc_lamp *lamp)
{
    if (!lc_check_key_table(c, map, path, lc_keys_lamp, ~0u))
        return false;
    /* Work on a copy so that *lamp is untouched on failure (lc_lamp_apply_sets). */
    lc_lamp *l = malloc(sizeof *l);
    if (!l)
        return lc_fail_nomem(c, map, path);
    *l = *lamp;
    bool ok = lc_get_keys(c, map, path, lc_keys_lamp, ~0u, l);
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
