/* The `lamp` mapping of a LAMP object (scene-format.md §7), shared by the scene loader and
 * lc_lamp_apply_sets. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scene/lamp_schema.h"
#include "scene/values.h"

static const char *const lamp_keys[] = {
    "type", "color", "energy", "distance", "falloff_type", "linear_attenuation",
    "quadratic_attenuation", "constant_coefficient", "linear_coefficient",
    "quadratic_coefficient", "falloff_curve", "use_sphere", "use_negative", "use_own_layer",
    "use_diffuse", "use_specular", "shadow_method", "shadow_ray_sample_method",
    "shadow_ray_samples", "shadow_soft_size", "shadow_adaptive_threshold", "use_only_shadow",
    "use_shadow_layer", "shadow_color", NULL};

static const char *const curve_keys[] = {"points", "handle_types", "extend", "use_clip", NULL};

/* Index order = lc_falloff values. */
static const char *const falloff_names[] = {
    "CONSTANT", "INVERSE_LINEAR", "INVERSE_SQUARE", "CUSTOM_CURVE",
    "LINEAR_QUADRATIC_WEIGHTED", "INVERSE_COEFFICIENTS", NULL};
static const char *const falloff_names_249[] = {
    "CONSTANT", "INVERSE_LINEAR", "INVERSE_SQUARE", "CUSTOM_CURVE",
    "LINEAR_QUADRATIC_WEIGHTED", NULL};
/* Index order = lc_handle values. */
static const char *const handle_names[] = {"AUTO", "VECTOR", "AUTO_CLAMPED", NULL};
static const char *const handle_names_249[] = {"AUTO", "VECTOR", NULL};
static const char *const extend_names[] = {"EXTRAPOLATED", "HORIZONTAL", NULL};
static const char *const lamp_type_names[] = {"POINT", NULL};
static const char *const shadow_method_names[] = {"NOSHADOW", "RAY_SHADOW", NULL};
static const char *const sample_method_names[] = {"ADAPTIVE_QMC", "CONSTANT_QMC", NULL};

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
    if (!lc_check_keys(c, map, path, curve_keys))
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
            if (!lc_read_enum(c, handles->items[i], pi, handle_names, &h))
                return false;
            if (h == LC_HANDLE_AUTO_CLAMPED && c->compat == LC_COMPAT_249)
                return compat_gated(c, handles->items[i], pi, handle_names_249, "AUTO_CLAMPED");
            curve->points[i].handle = (lc_handle)h;
        }
    }
    int extend = (int)curve->extend;
    if (!lc_get_enum(c, map, path, "extend", extend_names, &extend))
        return false;
    curve->extend = (lc_extend)extend;
    return lc_get_bool(c, map, path, "use_clip", &curve->use_clip);
}

bool lc_parse_lamp(lc_load_ctx *c, const lc_yaml_node *map, const char *path, lc_lamp *lamp)
{
    if (!lc_check_keys(c, map, path, lamp_keys))
        return false;
    /* Work on a copy so that *lamp is untouched on failure (lc_lamp_apply_sets). */
    lc_lamp *l = malloc(sizeof *l);
    if (!l)
        return lc_fail_nomem(c, map, path);
    *l = *lamp;
    int type = (int)l->type, falloff = (int)l->falloff_type, method = (int)l->shadow_method;
    int sampling = l->shadow_ray_sample_method == LC_SHADOW_CONSTANT_QMC ? 1 : 0;
    bool ok = lc_get_enum(c, map, path, "type", lamp_type_names, &type) &&
              lc_get_floats(c, map, path, "color", 3, LC_RANGE_NONNEG, l->color) &&
              lc_get_float(c, map, path, "energy", LC_RANGE_NONNEG, &l->energy) &&
              lc_get_float(c, map, path, "distance", LC_RANGE_POS, &l->distance) &&
              lc_get_enum(c, map, path, "falloff_type", falloff_names, &falloff);
    if (ok && falloff == LC_FALLOFF_INVERSE_COEFFICIENTS && c->compat == LC_COMPAT_249) {
        char p[LC_DIAG_PATH_MAX];
        lc_path_key(p, path, "falloff_type");
        ok = compat_gated(c, lc_yaml_get(map, "falloff_type"), p, falloff_names_249,
                          "INVERSE_COEFFICIENTS");
    }
    ok = ok && lc_get_float(c, map, path, "linear_attenuation", LC_RANGE_UNIT, &l->linear_attenuation) &&
         lc_get_float(c, map, path, "quadratic_attenuation", LC_RANGE_UNIT, &l->quadratic_attenuation) &&
         lc_get_float(c, map, path, "constant_coefficient", LC_RANGE_NONNEG, &l->constant_coefficient) &&
         lc_get_float(c, map, path, "linear_coefficient", LC_RANGE_NONNEG, &l->linear_coefficient) &&
         lc_get_float(c, map, path, "quadratic_coefficient", LC_RANGE_NONNEG, &l->quadratic_coefficient);
    if (ok) {
        const lc_yaml_node *curve = lc_yaml_get(map, "falloff_curve");
        char p[LC_DIAG_PATH_MAX];
        lc_path_key(p, path, "falloff_curve");
        ok = !curve || parse_curve(c, curve, p, &l->falloff_curve);
    }
    ok = ok && lc_get_bool(c, map, path, "use_sphere", &l->use_sphere) &&
         lc_get_bool(c, map, path, "use_negative", &l->use_negative) &&
         lc_get_bool(c, map, path, "use_own_layer", &l->use_own_layer) &&
         lc_get_bool(c, map, path, "use_diffuse", &l->use_diffuse) &&
         lc_get_bool(c, map, path, "use_specular", &l->use_specular) &&
         lc_get_enum(c, map, path, "shadow_method", shadow_method_names, &method) &&
         lc_get_enum(c, map, path, "shadow_ray_sample_method", sample_method_names, &sampling) &&
         lc_get_int(c, map, path, "shadow_ray_samples", 1, 16, &l->shadow_ray_samples) &&
         lc_get_float(c, map, path, "shadow_soft_size", (lc_range){0, 100, false, false}, &l->shadow_soft_size) &&
         lc_get_float(c, map, path, "shadow_adaptive_threshold", LC_RANGE_UNIT, &l->shadow_adaptive_threshold) &&
         lc_get_bool(c, map, path, "use_only_shadow", &l->use_only_shadow) &&
         lc_get_bool(c, map, path, "use_shadow_layer", &l->use_shadow_layer) &&
         lc_get_floats(c, map, path, "shadow_color", 3, LC_RANGE_NONNEG, l->shadow_color);
    if (ok) {
        l->type = (lc_lamp_type)type;
        l->falloff_type = (lc_falloff)falloff;
        l->shadow_method = method ? LC_SHADOW_RAY : LC_SHADOW_NONE;
        l->shadow_ray_sample_method = sampling ? LC_SHADOW_CONSTANT_QMC : LC_SHADOW_ADAPTIVE_QMC;
        if (!lc_curve_update(&l->falloff_curve, c->compat))
            ok = lc_fail(c, map, path, "expected a usable falloff_curve; got one that cannot be built");
    }
    if (ok)
        *lamp = *l;
    free(l);
    return ok;
}

const char *const *lc_lamp_key_names(void)
{
    return lamp_keys;
}

const char *const *lc_lamp_enum_names(const char *key, lc_compat compat)
{
    bool old = compat == LC_COMPAT_249;
    if (!strcmp(key, "type"))
        return lamp_type_names;
    if (!strcmp(key, "falloff_type"))
        return old ? falloff_names_249 : falloff_names;
    if (!strcmp(key, "shadow_method"))
        return shadow_method_names;
    if (!strcmp(key, "shadow_ray_sample_method"))
        return sample_method_names;
    if (!strcmp(key, "handle_types"))
        return old ? handle_names_249 : handle_names;
    if (!strcmp(key, "extend"))
        return extend_names;
    return NULL;
}
