/* SPDX-License-Identifier: MIT */
/* The key tables of a scene file (keys.h), shared by the loader and the scene writer. */
#include "scene/keys.h"

#include <math.h>
#include <string.h>

#include "scene/scene.h"

/* Enum fields are read and written through an int. */
_Static_assert(sizeof(lc_pixel_filter) == sizeof(int) && sizeof(lc_color_management) == sizeof(int) &&
                   sizeof(lc_camera_type) == sizeof(int) && sizeof(lc_sensor_fit) == sizeof(int) &&
                   sizeof(lc_diffuse_shader) == sizeof(int) &&
                   sizeof(lc_specular_shader) == sizeof(int) && sizeof(lc_lamp_type) == sizeof(int) &&
                   sizeof(lc_falloff) == sizeof(int) && sizeof(lc_shadow_method) == sizeof(int) &&
                   sizeof(lc_shadow_sampling) == sizeof(int) && sizeof(lc_area_shape) == sizeof(int),
               "enum fields are int-sized");

#define ANY {-HUGE_VAL, HUGE_VAL, false, false}
#define NONNEG {0.0, HUGE_VAL, false, false}
#define POS {0.0, HUGE_VAL, true, false}
#define CLOSED(lo, hi) {lo, hi, false, false}

#define OWN(key, m) {key, LC_KEY_OTHER, LC_KEY_OWN, m, 0, ANY, 0, 0, NULL, NULL}
#define FLOAT(key, m, type, member, range) \
    {key, LC_KEY_FLOAT, 0, m, offsetof(type, member), range, 0, 0, NULL, NULL}
#define FLOAT3(key, m, type, member, range, flags) \
    {key, LC_KEY_FLOAT3, flags, m, offsetof(type, member), range, 0, 0, NULL, NULL}
#define INT(key, m, type, member, lo, hi, flags) \
    {key, LC_KEY_INT, flags, m, offsetof(type, member), ANY, lo, hi, NULL, NULL}
#define BOOL(key, m, type, member) \
    {key, LC_KEY_BOOL, 0, m, offsetof(type, member), ANY, 0, 0, NULL, NULL}
#define ENUM(key, m, type, member, names, values) \
    {key, LC_KEY_ENUM, 0, m, offsetof(type, member), ANY, 0, 0, names, values}
#define END {NULL, LC_KEY_OTHER, 0, 0, 0, ANY, 0, 0, NULL, NULL}
#define ALL (~0u)

static const char *const filter_names[] = {"BOX", "TENT", "QUADRATIC", "CUBIC",
                                           "CATMULLROM", "GAUSSIAN", "MITCHELL", NULL};
static const char *const color_management_names[] = {"NONE", "SRGB", NULL};
static const char *const shadow_culling_names[] = {"ON", "OFF", "VERIFY", NULL};
static const char *const camera_type_names[] = {"PERSP", "ORTHO", NULL};
static const char *const sensor_fit_names[] = {"AUTO", "HORIZONTAL", "VERTICAL", NULL};
static const char *const diffuse_shader_names[] = {"LAMBERT", "OREN_NAYAR", "TOON", "MINNAERT",
                                                   "FRESNEL", NULL};
static const char *const specular_shader_names[] = {"COOKTORR", "PHONG", "BLINN", "TOON",
                                                    "WARDISO", NULL};
const char *const lc_object_type_names[] = {"MESH", "LAMP", NULL};
const char *const lc_primitive_names[] = {"PLANE", "CUBE", "UV_SPHERE", "ICO_SPHERE",
                                          "CYLINDER", "GRID", NULL};
static const char *const falloff_names[] = {
    "CONSTANT", "INVERSE_LINEAR", "INVERSE_SQUARE", "CUSTOM_CURVE",
    "LINEAR_QUADRATIC_WEIGHTED", "INVERSE_COEFFICIENTS", NULL};
const char *const lc_falloff_names_249[] = {
    "CONSTANT", "INVERSE_LINEAR", "INVERSE_SQUARE", "CUSTOM_CURVE",
    "LINEAR_QUADRATIC_WEIGHTED", NULL};
const char *const lc_handle_names[] = {"AUTO", "VECTOR", "AUTO_CLAMPED", NULL};
const char *const lc_handle_names_249[] = {"AUTO", "VECTOR", NULL};
const char *const lc_extend_names[] = {"EXTRAPOLATED", "HORIZONTAL", NULL};
/* Index order = lc_lamp_type values (DNA). */
const char *const lc_lamp_type_names[] = {"POINT", "SUN", "SPOT", "HEMI", "AREA", NULL};
static const char *const shadow_method_names[] = {"NOSHADOW", "RAY_SHADOW", "BUFFER_SHADOW", NULL};
static const char *const sample_method_names[] = {"ADAPTIVE_QMC", "CONSTANT_QMC", "CONSTANT_JITTERED", NULL};
static const int sample_method_values[] = {LC_SHADOW_ADAPTIVE_QMC, LC_SHADOW_CONSTANT_QMC,
                                           LC_SHADOW_CONSTANT_JITTERED};
static const int shadow_method_values[] = {LC_SHADOW_NONE, LC_SHADOW_RAY, LC_SHADOW_BUFFER};
static const char *const area_shape_names[] = {"SQUARE", "RECTANGLE", NULL};

const lc_scene_key lc_keys_top[] = {
    OWN("format", ALL), OWN("compat", ALL), OWN("render", ALL), OWN("world", ALL),
    OWN("camera", ALL), OWN("materials", ALL), OWN("objects", ALL), OWN("animation", ALL), END};

#define R lc_render_settings
const lc_scene_key lc_keys_render[] = {
    INT("resolution_x", ALL, R, resolution_x, 1, 65536, 0),
    INT("resolution_y", ALL, R, resolution_y, 1, 65536, 0),
    INT("resolution_percentage", ALL, R, resolution_percentage, 1, 100, 0),
    BOOL("use_antialiasing", ALL, R, use_antialiasing),
    /* one of 5, 8, 11, 16: load.c reads it */
    INT("antialiasing_samples", ALL, R, antialiasing_samples, 5, 16, LC_KEY_OWN_READ),
    ENUM("pixel_filter_type", ALL, R, pixel_filter_type, filter_names, NULL),
    FLOAT("filter_size", ALL, R, filter_size, CLOSED(0.5, 1.5)),
    BOOL("use_shadows", ALL, R, use_shadows),
    BOOL("use_raytrace", ALL, R, use_raytrace),
    {"layers", LC_KEY_LAYERS, 0, ALL, offsetof(R, layers), ANY, 0, 0, NULL, NULL},
    ENUM("color_management", ALL, R, color_management, color_management_names, NULL),
    FLOAT("dither_intensity", ALL, R, dither_intensity, CLOSED(0, 2)),
    {"seed", LC_KEY_UINT32, 0, ALL, offsetof(R, seed), ANY, 0, 4294967295LL, NULL, NULL},
    INT("threads", ALL, R, threads, 0, 2147483647LL, 0),
    ENUM("shadow_culling", ALL, R, shadow_culling, shadow_culling_names, NULL),
    /* Blender's frame range (anim.c); MAXFRAME = 1048574 */
    INT("frame_start", ALL, R, frame_start, 0, 1048574, 0),
    INT("frame_end", ALL, R, frame_end, 0, 1048574, 0),
    INT("frame_step", ALL, R, frame_step, 1, 1048574, 0),
    INT("frame_current", ALL, R, frame_current, -1048574, 1048574, 0),
    END};
#undef R

const lc_scene_key lc_keys_world[] = {
    FLOAT3("horizon_color", ALL, lc_world, horizon_color, NONNEG, 0),
    FLOAT3("zenith_color", ALL, lc_world, zenith_color, NONNEG, 0),
    BOOL("use_sky_blend", ALL, lc_world, use_sky_blend),
    FLOAT3("ambient_color", ALL, lc_world, ambient_color, NONNEG, 0),
    END};

#define C lc_scene_camera
const lc_scene_key lc_keys_camera[] = {
    ENUM("type", ALL, C, type, camera_type_names, NULL),
    FLOAT("lens", ALL, C, lens, CLOSED(1, 5000)),
    FLOAT("sensor_width", ALL, C, sensor_width, POS),
    FLOAT("sensor_height", ALL, C, sensor_height, POS),
    ENUM("sensor_fit", ALL, C, sensor_fit, sensor_fit_names, NULL),
    FLOAT("ortho_scale", ALL, C, ortho_scale, POS),
    FLOAT("shift_x", ALL, C, shift_x, ANY),
    FLOAT("shift_y", ALL, C, shift_y, ANY),
    FLOAT("clip_start", ALL, C, clip_start, POS),
    FLOAT("clip_end", ALL, C, clip_end, POS),
    FLOAT3("location", ALL, C, location, ANY, 0),
    /* not written when look_at replaces it */
    FLOAT3("rotation_euler", ALL, C, rotation_euler, ANY, LC_KEY_OWN_WRITE),
    OWN("look_at", ALL),
    END};
#undef C

#define M lc_material
const lc_scene_key lc_keys_material[] = {
    OWN("name", ALL),
    FLOAT3("diffuse_color", ALL, M, diffuse_color, NONNEG, 0),
    FLOAT("diffuse_intensity", ALL, M, diffuse_intensity, CLOSED(0, 1)),
    ENUM("diffuse_shader", ALL, M, diffuse_shader, diffuse_shader_names, NULL),
    FLOAT("roughness", ALL, M, roughness, CLOSED(0, 3.14)),
    FLOAT("diffuse_toon_size", ALL, M, diffuse_toon_size, CLOSED(0, 3.14)),
    FLOAT("diffuse_toon_smooth", ALL, M, diffuse_toon_smooth, CLOSED(0, 1)),
    FLOAT("darkness", ALL, M, darkness, CLOSED(0, 2)),
    FLOAT("diffuse_fresnel", ALL, M, diffuse_fresnel, CLOSED(0, 5)),
    FLOAT("diffuse_fresnel_factor", ALL, M, diffuse_fresnel_factor, CLOSED(0, 5)),
    FLOAT3("specular_color", ALL, M, specular_color, NONNEG, 0),
    FLOAT("specular_intensity", ALL, M, specular_intensity, CLOSED(0, 2)),
    INT("specular_hardness", ALL, M, specular_hardness, 1, 511, 0),
    ENUM("specular_shader", ALL, M, specular_shader, specular_shader_names, NULL),
    FLOAT("specular_ior", ALL, M, specular_ior, CLOSED(1, 10)),
    FLOAT("specular_toon_size", ALL, M, specular_toon_size, CLOSED(0, 1.53)),
    FLOAT("specular_toon_smooth", ALL, M, specular_toon_smooth, CLOSED(0, 1)),
    FLOAT("specular_slope", ALL, M, specular_slope, CLOSED(0, 0.4)),
    FLOAT("ambient", ALL, M, ambient, CLOSED(0, 1)),
    FLOAT("emit", ALL, M, emit, NONNEG),
    BOOL("use_shadeless", ALL, M, use_shadeless),
    BOOL("use_shadows", ALL, M, use_shadows),
    BOOL("use_cast_shadows", ALL, M, use_cast_shadows),
    BOOL("use_ray_shadow_bias", ALL, M, use_ray_shadow_bias),
    BOOL("use_full_oversampling", ALL, M, use_full_oversampling),
    END};
#undef M

#define O lc_object
#define MESH (1u << LC_OBJECT_MESH)
#define LAMP (1u << LC_OBJECT_LAMP)
const lc_scene_key lc_keys_object[] = {
    OWN("name", ALL),
    OWN("type", ALL),
    FLOAT3("location", ALL, O, location, ANY, 0),
    FLOAT3("rotation_euler", ALL, O, rotation_euler, ANY, LC_KEY_OWN_WRITE),
    /* no component 0: load.c checks */
    FLOAT3("scale", ALL, O, scale, ANY, 0),
    OWN("look_at", ALL),
    {"layers", LC_KEY_LAYERS, 0, ALL, offsetof(O, layers), ANY, 0, 0, NULL, NULL},
    OWN("material", MESH),
    {"use_smooth", LC_KEY_BOOL, 0, MESH, offsetof(O, use_smooth), ANY, 0, 0, NULL, NULL},
    OWN("mesh", MESH),
    OWN("lamp", LAMP),
    END};
#undef O

/* One order that is each primitive's own order (scene-format.md, the primitive table). */
#define P lc_primitive
#define PT(t) (1u << LC_PRIMITIVE_##t)
const lc_scene_key lc_keys_primitive[] = {
    OWN("primitive", ALL),
    INT("segments", PT(UV_SPHERE), P, segments, 3, 100000, 0),
    INT("ring_count", PT(UV_SPHERE), P, ring_count, 3, 100000, 0),
    INT("subdivisions", PT(ICO_SPHERE), P, subdivisions, 1, 10, 0),
    FLOAT("size", PT(UV_SPHERE) | PT(ICO_SPHERE), P, size, POS),
    INT("vertices", PT(CYLINDER), P, vertices, 3, 10000000, 0),
    INT("x_subdivisions", PT(GRID), P, x_subdivisions, 2, 10000000, 0),
    INT("y_subdivisions", PT(GRID), P, y_subdivisions, 2, 10000000, 0),
    FLOAT("radius", PT(PLANE) | PT(CUBE) | PT(CYLINDER) | PT(GRID), P, radius, POS),
    FLOAT("depth", PT(CYLINDER), P, depth, POS),
    END};
#undef P

#define L lc_lamp
/* Masks are lamp types: a key belongs to the types of 2.79's RNA structs (PointLamp, SunLamp,
 * SpotLamp, HemiLamp, AreaLamp; scene-format.md "Keys by lamp type"). */
#define LT(t) (1u << LC_LAMP_##t)
#define FALLOFF_LAMPS (LT(POINT) | LT(SPOT))
#define SHADOW_LAMPS (LT(POINT) | LT(SPOT) | LT(SUN) | LT(AREA))
const lc_scene_key lc_keys_lamp[] = {
    ENUM("type", ALL, L, type, lc_lamp_type_names, NULL),
    FLOAT3("color", ALL, L, color, NONNEG, 0),
    FLOAT("energy", ALL, L, energy, NONNEG),
    /* hemi: kept and unused (BI shows Dist for it); area: the energy scale */
    FLOAT("distance", FALLOFF_LAMPS | LT(AREA) | LT(HEMI), L, distance, POS),
    /* INVERSE_COEFFICIENTS needs compat 2.79: lamp_keys.c checks */
    ENUM("falloff_type", FALLOFF_LAMPS, L, falloff_type, falloff_names, NULL),
    FLOAT("linear_attenuation", FALLOFF_LAMPS, L, linear_attenuation, CLOSED(0, 1)),
    FLOAT("quadratic_attenuation", FALLOFF_LAMPS, L, quadratic_attenuation, CLOSED(0, 1)),
    FLOAT("constant_coefficient", FALLOFF_LAMPS, L, constant_coefficient, NONNEG),
    FLOAT("linear_coefficient", FALLOFF_LAMPS, L, linear_coefficient, NONNEG),
    FLOAT("quadratic_coefficient", FALLOFF_LAMPS, L, quadratic_coefficient, NONNEG),
    OWN("falloff_curve", FALLOFF_LAMPS),
    BOOL("use_sphere", FALLOFF_LAMPS, L, use_sphere),
    BOOL("use_negative", ALL, L, use_negative),
    BOOL("use_own_layer", ALL, L, use_own_layer),
    BOOL("use_diffuse", ALL, L, use_diffuse),
    BOOL("use_specular", ALL, L, use_specular),
    /* BUFFER_SHADOW only for spots, CONSTANT_JITTERED only for area lamps: lamp_keys.c */
    ENUM("shadow_method", SHADOW_LAMPS, L, shadow_method, shadow_method_names, shadow_method_values),
    ENUM("shadow_ray_sample_method", SHADOW_LAMPS, L, shadow_ray_sample_method, sample_method_names,
         sample_method_values),
    INT("shadow_ray_samples", SHADOW_LAMPS & ~LT(AREA), L, shadow_ray_samples, 1, 16, 0),
    /* AREA: the same field as shadow_ray_samples_x (lamp_keys.c reads the alias) */
    OWN("shadow_ray_samples", LT(AREA)),
    FLOAT("shadow_soft_size", SHADOW_LAMPS & ~LT(AREA), L, shadow_soft_size, CLOSED(0, 100)),
    /* AREA: the same field as size (lamp_keys.c reads the alias) */
    OWN("shadow_soft_size", LT(AREA)),
    FLOAT("shadow_adaptive_threshold", SHADOW_LAMPS, L, shadow_adaptive_threshold, CLOSED(0, 1)),
    /* hemi: the flag survives a type change and still removes the hemi's specular */
    BOOL("use_only_shadow", SHADOW_LAMPS | LT(HEMI), L, use_only_shadow),
    BOOL("use_shadow_layer", SHADOW_LAMPS, L, use_shadow_layer),
    FLOAT3("shadow_color", SHADOW_LAMPS, L, shadow_color, NONNEG, 0),
    /* spot: RNA spot_size is radians, hard 1° … 180° */
    FLOAT("spot_size", LT(SPOT), L, spot_size, CLOSED(0.017453292, 3.1415927410125732)), /* float(π) */
    FLOAT("spot_blend", LT(SPOT), L, spot_blend, CLOSED(0, 1)),
    BOOL("use_square", LT(SPOT), L, use_square),
    BOOL("use_halo", LT(SPOT), L, use_halo),
    FLOAT("halo_intensity", LT(SPOT), L, halo_intensity, NONNEG),
    INT("halo_step", LT(SPOT), L, halo_step, 0, 12, 0),
    /* area */
    ENUM("shape", LT(AREA), L, shape, area_shape_names, NULL),
    FLOAT("size", LT(AREA), L, shadow_soft_size, CLOSED(0, 100)),
    FLOAT("size_y", LT(AREA), L, size_y, CLOSED(0, 100)),
    FLOAT("gamma", LT(AREA), L, gamma, POS),
    INT("shadow_ray_samples_x", LT(AREA), L, shadow_ray_samples, 1, 16, 0),
    INT("shadow_ray_samples_y", LT(AREA), L, shadow_ray_samples_y, 1, 16, 0),
    BOOL("use_umbra", LT(AREA), L, use_umbra),
    BOOL("use_dither", LT(AREA), L, use_dither),
    BOOL("use_jitter", LT(AREA), L, use_jitter),
    END};
#undef LT
#undef FALLOFF_LAMPS
#undef SHADOW_LAMPS
#undef L

const lc_scene_key lc_keys_curve[] = {OWN("points", ALL), OWN("handle_types", ALL),
                                    OWN("extend", ALL), OWN("use_clip", ALL), END};

const char *const lc_inline_mesh_keys[] = {"vertices", "faces", NULL};
const char *const lc_file_mesh_keys[] = {"file", NULL};
const char *const lc_any_mesh_keys[] = {"primitive", "vertices", "faces", "file", NULL};

void lc_key_names(const lc_scene_key *fields, unsigned mask, const char **names)
{
    int n = 0;
    for (const lc_scene_key *f = fields; f->name && n < LC_KEYS_MAX; f++)
        if (f->mask & mask)
            names[n++] = f->name;
    names[n] = NULL;
}

bool lc_check_key_table(lc_load_ctx *c, const lc_yaml_node *map, const char *path,
                        const lc_scene_key *fields, unsigned mask)
{
    const char *names[LC_KEYS_MAX + 1];
    lc_key_names(fields, mask, names);
    return lc_check_keys(c, map, path, names);
}

bool lc_get_keys(lc_load_ctx *c, const lc_yaml_node *map, const char *path,
                 const lc_scene_key *fields, unsigned mask, void *base)
{
    char *b = base;
    for (const lc_scene_key *f = fields; f->name; f++) {
        if (!(f->mask & mask) || (f->flags & LC_KEY_OWN_READ))
            continue;
        void *at = b + f->offset;
        bool ok = true;
        switch (f->kind) {
        case LC_KEY_FLOAT:
            ok = lc_get_float(c, map, path, f->name, f->range, at);
            break;
        case LC_KEY_FLOAT3:
            ok = lc_get_floats(c, map, path, f->name, 3, f->range, at);
            break;
        case LC_KEY_INT:
            ok = lc_get_int(c, map, path, f->name, f->lo, f->hi, at);
            break;
        case LC_KEY_UINT32: {
            const lc_yaml_node *v = lc_yaml_get(map, f->name);
            long long x;
            char p[LC_DIAG_PATH_MAX];
            lc_path_key(p, path, f->name);
            if (v && (ok = lc_read_int(c, v, p, f->lo, f->hi, &x)))
                *(uint32_t *)at = (uint32_t)x;
            break;
        }
        case LC_KEY_BOOL:
            ok = lc_get_bool(c, map, path, f->name, at);
            break;
        case LC_KEY_ENUM: {
            int i = -1;
            ok = lc_get_enum(c, map, path, f->name, f->names, &i);
            if (ok && i >= 0)
                *(int *)at = f->values ? f->values[i] : i;
            break;
        }
        case LC_KEY_LAYERS:
            ok = lc_get_layers(c, map, path, f->name, at);
            break;
        case LC_KEY_OTHER:
            break;
        }
        if (!ok)
            return false;
    }
    return true;
}
