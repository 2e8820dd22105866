/* The `lamp` mapping of a LAMP object (scene-format.md §7), shared by the scene loader and
 * lc_lamp_apply_sets. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scene/values.h"

static const char *const lamp_keys[] = {
    "type", "color", "energy", "distance", "falloff_type", "linear_attenuation",
    "quadratic_attenuation", "constant_coefficient", "linear_coefficient",
    "quadratic_coefficient", "falloff_curve", "use_sphere", "use_negative", "use_own_layer",
    "use_diffuse", "use_specular", "shadow_method", "shadow_ray_sample_method",
    "shadow_ray_samples", "shadow_soft_size", "shadow_adaptive_threshold", "use_only_shadow",
    "use_shadow_layer", "shadow_color",
    /* spot */
    "spot_size", "spot_blend", "use_square", "use_halo", "halo_intensity", "halo_step",
    /* area */
    "shape", "size", "size_y", "gamma", "shadow_ray_samples_x", "shadow_ray_samples_y",
    "use_umbra", "use_dither", "use_jitter", NULL};

/* Which keys each type has (2.79 RNA's PointLamp, SpotLamp, SunLamp, HemiLamp, AreaLamp),
 * scene-format.md §7.1. Bit per group. */
enum {
    K_COMMON = 1, K_FALLOFF = 2, K_SHADOW = 4, K_SPOT = 8, K_AREA = 16,
    K_DISTANCE = 32,  /* distance: falloff lamps, area (its energy scale), hemi (kept, unused) */
    K_ONLY_SHADOW = 64 /* use_only_shadow: every shadow lamp, and hemi (the flag survives a
                        * type change and still drops the hemi's specular) */
};
static const struct { const char *key; unsigned group; } key_groups[] = {
    {"type", K_COMMON}, {"color", K_COMMON}, {"energy", K_COMMON}, {"use_negative", K_COMMON},
    {"use_own_layer", K_COMMON}, {"use_diffuse", K_COMMON}, {"use_specular", K_COMMON},
    {"distance", K_DISTANCE}, {"falloff_type", K_FALLOFF}, {"linear_attenuation", K_FALLOFF},
    {"quadratic_attenuation", K_FALLOFF}, {"constant_coefficient", K_FALLOFF},
    {"linear_coefficient", K_FALLOFF}, {"quadratic_coefficient", K_FALLOFF},
    {"falloff_curve", K_FALLOFF}, {"use_sphere", K_FALLOFF},
    {"shadow_method", K_SHADOW}, {"shadow_ray_sample_method", K_SHADOW},
    {"shadow_ray_samples", K_SHADOW}, {"shadow_soft_size", K_SHADOW},
    {"shadow_adaptive_threshold", K_SHADOW}, {"use_only_shadow", K_ONLY_SHADOW},
    {"use_shadow_layer", K_SHADOW}, {"shadow_color", K_SHADOW},
    {"spot_size", K_SPOT}, {"spot_blend", K_SPOT}, {"use_square", K_SPOT}, {"use_halo", K_SPOT},
    {"halo_intensity", K_SPOT}, {"halo_step", K_SPOT},
    {"shape", K_AREA}, {"size", K_AREA}, {"size_y", K_AREA}, {"gamma", K_AREA},
    {"shadow_ray_samples_x", K_AREA}, {"shadow_ray_samples_y", K_AREA}, {"use_umbra", K_AREA},
    {"use_dither", K_AREA}, {"use_jitter", K_AREA}};

static unsigned type_groups(lc_lamp_type t)
{
    switch (t) {
    case LC_LAMP_POINT: return K_COMMON | K_FALLOFF | K_DISTANCE | K_SHADOW | K_ONLY_SHADOW;
    case LC_LAMP_SPOT: return K_COMMON | K_FALLOFF | K_DISTANCE | K_SHADOW | K_ONLY_SHADOW | K_SPOT;
    case LC_LAMP_SUN: return K_COMMON | K_SHADOW | K_ONLY_SHADOW;
    case LC_LAMP_HEMI: return K_COMMON | K_DISTANCE | K_ONLY_SHADOW;
    case LC_LAMP_AREA: return K_COMMON | K_DISTANCE | K_SHADOW | K_ONLY_SHADOW | K_AREA;
    }
    return K_COMMON;
}

/* Every key of `map` must belong to the lamp's type. */
static bool check_type_keys(lc_load_ctx *c, const lc_yaml_node *map, const char *path,
                            lc_lamp_type type)
{
    unsigned own = type_groups(type);
    for (size_t i = 0; i < map->count; i++) {
        const lc_yaml_node *k = map->items[2 * i];
        for (size_t j = 0; j < sizeof key_groups / sizeof key_groups[0]; j++) {
            if (strcmp(k->text, key_groups[j].key) || (key_groups[j].group & own))
                continue;
            char p[LC_DIAG_PATH_MAX];
            lc_path_key(p, path, k->text);
            return lc_fail(c, k, p, "%s lamps have no %s", lc_lamp_type_name(type), k->text);
        }
    }
    return true;
}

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
/* Index order = lc_lamp_type values (DNA). */
static const char *const lamp_type_names[] = {"POINT", "SUN", "SPOT", "HEMI", "AREA", NULL};
static const char *const shadow_method_names[] = {"NOSHADOW", "RAY_SHADOW", "BUFFER_SHADOW", NULL};
static const char *const sample_method_names[] = {"ADAPTIVE_QMC", "CONSTANT_QMC", "CONSTANT_JITTERED", NULL};
static const char *const shape_names[] = {"SQUARE", "RECTANGLE", NULL};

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

/* Two names of one DNA field (size / shadow_soft_size, shadow_ray_samples_x /
 * shadow_ray_samples): giving both is ambiguous. */
static bool check_alias(lc_load_ctx *c, const lc_yaml_node *map, const char *path,
                        const char *a, const char *b)
{
    const lc_yaml_node *nb = lc_yaml_get(map, b);
    if (!lc_yaml_get(map, a) || !nb)
        return true;
    char p[LC_DIAG_PATH_MAX];
    lc_path_key(p, path, b);
    return lc_fail(c, nb, p, "expected either %s or %s (the same setting); got both", a, b);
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
    int sampling = l->shadow_ray_sample_method == LC_SHADOW_CONSTANT_QMC       ? 1
                   : l->shadow_ray_sample_method == LC_SHADOW_CONSTANT_JITTERED ? 2
                                                                                : 0;
    int shape = (int)l->shape;
    bool ok = lc_get_enum(c, map, path, "type", lamp_type_names, &type) &&
              check_type_keys(c, map, path, (lc_lamp_type)type) &&
              check_alias(c, map, path, "size", "shadow_soft_size") &&
              check_alias(c, map, path, "shadow_ray_samples_x", "shadow_ray_samples");
    /* A new spot has buffer shadows on (mode = LA_SHAD_BUF, inert for the other types). */
    if (ok && type == LC_LAMP_SPOT && l->type != LC_LAMP_SPOT && method == LC_SHADOW_NONE)
        method = LC_SHADOW_BUFFER;
    if (ok && type != LC_LAMP_SPOT && method == LC_SHADOW_BUFFER)
        method = LC_SHADOW_NONE;
    ok = ok && lc_get_floats(c, map, path, "color", 3, LC_RANGE_NONNEG, l->color) &&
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
    const lc_range size_range = {0, 100, false, false};
    ok = ok && lc_get_bool(c, map, path, "use_sphere", &l->use_sphere) &&
         lc_get_bool(c, map, path, "use_negative", &l->use_negative) &&
         lc_get_bool(c, map, path, "use_own_layer", &l->use_own_layer) &&
         lc_get_bool(c, map, path, "use_diffuse", &l->use_diffuse) &&
         lc_get_bool(c, map, path, "use_specular", &l->use_specular) &&
         lc_get_enum(c, map, path, "shadow_method", shadow_method_names, &method);
    if (ok && method == LC_SHADOW_BUFFER && type != LC_LAMP_SPOT && lc_yaml_get(map, "shadow_method")) {
        char p[LC_DIAG_PATH_MAX];
        lc_path_key(p, path, "shadow_method");
        ok = lc_fail(c, lc_yaml_get(map, "shadow_method"), p,
                     "%s lamps have no BUFFER_SHADOW (only SPOT lamps have shadow buffers); "
                     "expected NOSHADOW or RAY_SHADOW", lc_lamp_type_name((lc_lamp_type)type));
    }
    ok = ok && lc_get_enum(c, map, path, "shadow_ray_sample_method", sample_method_names, &sampling);
    if (ok && sampling == 2 && type != LC_LAMP_AREA) {
        char p[LC_DIAG_PATH_MAX];
        lc_path_key(p, path, "shadow_ray_sample_method");
        ok = lc_fail(c, lc_yaml_get(map, "shadow_ray_sample_method"), p,
                     "%s lamps have no CONSTANT_JITTERED (AREA lamps only); expected ADAPTIVE_QMC "
                     "or CONSTANT_QMC", lc_lamp_type_name((lc_lamp_type)type));
    }
    ok = ok && lc_get_int(c, map, path, "shadow_ray_samples", 1, 16, &l->shadow_ray_samples) &&
         lc_get_int(c, map, path, "shadow_ray_samples_x", 1, 16, &l->shadow_ray_samples) &&
         lc_get_int(c, map, path, "shadow_ray_samples_y", 1, 16, &l->shadow_ray_samples_y) &&
         lc_get_float(c, map, path, "shadow_soft_size", size_range, &l->shadow_soft_size) &&
         lc_get_float(c, map, path, "size", size_range, &l->shadow_soft_size) &&
         lc_get_float(c, map, path, "shadow_adaptive_threshold", LC_RANGE_UNIT, &l->shadow_adaptive_threshold) &&
         lc_get_bool(c, map, path, "use_only_shadow", &l->use_only_shadow) &&
         lc_get_bool(c, map, path, "use_shadow_layer", &l->use_shadow_layer) &&
         lc_get_floats(c, map, path, "shadow_color", 3, LC_RANGE_NONNEG, l->shadow_color) &&
         lc_get_float(c, map, path, "spot_size",
                      (lc_range){1.0 * 3.14159265358979323846 / 180.0 - 1e-7, 3.14159265358979323846 + 1e-7, false, false},
                      &l->spot_size) &&
         lc_get_float(c, map, path, "spot_blend", LC_RANGE_UNIT, &l->spot_blend) &&
         lc_get_bool(c, map, path, "use_square", &l->use_square) &&
         lc_get_bool(c, map, path, "use_halo", &l->use_halo) &&
         lc_get_float(c, map, path, "halo_intensity", LC_RANGE_NONNEG, &l->halo_intensity) &&
         lc_get_int(c, map, path, "halo_step", 0, 12, &l->halo_step) &&
         lc_get_enum(c, map, path, "shape", shape_names, &shape) &&
         lc_get_float(c, map, path, "size_y", size_range, &l->size_y) &&
         lc_get_float(c, map, path, "gamma", LC_RANGE_POS, &l->gamma) &&
         lc_get_bool(c, map, path, "use_umbra", &l->use_umbra) &&
         lc_get_bool(c, map, path, "use_dither", &l->use_dither) &&
         lc_get_bool(c, map, path, "use_jitter", &l->use_jitter);
    if (ok) {
        l->type = (lc_lamp_type)type;
        l->falloff_type = (lc_falloff)falloff;
        l->shadow_method = (lc_shadow_method)method;
        l->shadow_ray_sample_method = sampling == 1   ? LC_SHADOW_CONSTANT_QMC
                                      : sampling == 2 ? LC_SHADOW_CONSTANT_JITTERED
                                                      : LC_SHADOW_ADAPTIVE_QMC;
        l->shape = (lc_area_shape)shape;
        if (!lc_curve_update(&l->falloff_curve, c->compat))
            ok = lc_fail(c, map, path, "expected a usable falloff_curve; got one that cannot be built");
    }
    if (ok)
        *lamp = *l;
    free(l);
    return ok;
}
