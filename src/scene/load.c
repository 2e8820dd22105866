/* SPDX-License-Identifier: MIT */
/* The scene loader: YAML tree → --set grafts → validation into struct lc_scene
 * (scene-format.md §1–§7). */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "blend/blend.h"
#include "core/diag.h"
#include "scene/anim.h"
#include "scene/keys.h"
#include "scene/scene.h"
#include "scene/values.h"

enum { LC_SCENE_FILE_MAX = 1 << 30, LC_SCENE_MESH_MAX_VERTICES = 1 << 24 };

/* strdup is POSIX, not C11. */
static char *copy_string(const char *text)
{
    size_t n = strlen(text) + 1;
    char *copy = malloc(n);
    if (copy)
        memcpy(copy, text, n);
    return copy;
}

lc_status lc_compat_parse(const char *text, lc_compat *out)
{
    if (!text)
        return LC_ERROR_INVALID;
    lc_yaml_node n = {.kind = LC_YAML_SCALAR, .text = (char *)text, .length = strlen(text),
                      .plain = true};
    double v;
    if (!lc_scalar_number(&n, &v))
        return LC_ERROR_INVALID;
    /* Both spellings are decimal fractions: compare with a tolerance. */
    if (fabs(v - 2.49) < 1e-9)
        *out = LC_COMPAT_249;
    else if (fabs(v - 2.79) < 1e-9)
        *out = LC_COMPAT_279;
    else
        return LC_ERROR_INVALID;
    return LC_OK;
}

static void render_defaults(lc_render_settings *r, lc_compat compat)
{
    bool new = compat == LC_COMPAT_279;
    memset(r, 0, sizeof *r);
    r->resolution_x = new ? 1920 : 800;
    r->resolution_y = new ? 1080 : 600;
    r->resolution_percentage = new ? 50 : 100;
    r->use_antialiasing = true;
    r->antialiasing_samples = 8;
    r->pixel_filter_type = new ? LC_PIXEL_FILTER_MITCHELL : LC_PIXEL_FILTER_GAUSSIAN;
    r->filter_size = 1.0f;
    r->use_shadows = true;
    r->use_raytrace = true;
    r->layers = 1u;
    r->color_management = new ? LC_COLOR_MANAGEMENT_SRGB : LC_COLOR_MANAGEMENT_NONE;
    lc_frame_defaults(r);
}

static void world_defaults(lc_world *w, lc_compat compat)
{
    memset(w, 0, sizeof *w);
    if (compat == LC_COMPAT_279) {
        w->horizon_color[0] = w->horizon_color[1] = w->horizon_color[2] = 0.0509f;
        w->zenith_color[0] = w->zenith_color[1] = w->zenith_color[2] = 0.01f;
    } else {
        w->horizon_color[0] = 0.0566f;
        w->horizon_color[1] = 0.2208f;
        w->horizon_color[2] = 0.4f;
        w->zenith_color[0] = w->zenith_color[1] = w->zenith_color[2] = 0.1f;
    }
}

static void camera_defaults(lc_scene_camera *cam)
{
    memset(cam, 0, sizeof *cam);
    cam->type = LC_CAMERA_PERSP;
    cam->lens = 35.0f;
    cam->sensor_width = 32.0f;
    cam->sensor_height = 18.0f;
    cam->sensor_fit = LC_SENSOR_FIT_AUTO;
    cam->ortho_scale = 6.0f;
    cam->clip_start = 0.1f;
    cam->clip_end = 100.0f;
    /* The startup scene's camera. */
    cam->location[0] = 7.4811f;
    cam->location[1] = -6.5076f;
    cam->location[2] = 5.3437f;
    cam->rotation_euler[0] = 1.1093f;
    cam->rotation_euler[1] = 0.0108f;
    cam->rotation_euler[2] = 0.8149f;
}

/* Output size per axis: max(1, floor(resolution × percentage / 100)). */
static int scaled(int resolution, int percentage)
{
    long long v = (long long)resolution * percentage / 100;
    return v < 1 ? 1 : (int)v;
}

static bool parse_render(lc_load_ctx *c, const lc_yaml_node *map, lc_render_settings *r)
{
    bool ok = !map || (lc_check_key_table(c, map, "render", lc_keys_render, ~0u) &&
                       lc_get_keys(c, map, "render", lc_keys_render, ~0u, r));
    if (ok && map) {
        const lc_yaml_node *n = lc_yaml_get(map, "antialiasing_samples");
        if (n) {
            long long s;
            double v;
            if (!lc_scalar_number(n, &v) || (v != 5 && v != 8 && v != 11 && v != 16)) {
                char got[320];
                lc_describe(n, got, sizeof got);
                ok = lc_fail(c, n, "render.antialiasing_samples",
                             "expected one of 5, 8, 11, 16; got %s", got);
            } else if (lc_read_int(c, n, "render.antialiasing_samples", 5, 16, &s)) {
                r->antialiasing_samples = (int)s;
            } else {
                ok = false;
            }
        }
    }
    if (!ok)
        return false;
    r->width = scaled(r->resolution_x, r->resolution_percentage);
    r->height = scaled(r->resolution_y, r->resolution_percentage);
    if ((long long)r->width * r->height > LC_SCENE_MAX_PIXELS) {
        const lc_yaml_node *at = lc_yaml_get(map, "resolution_x");
        if (!at)
            at = lc_yaml_get(map, "resolution_y");
        if (!at)
            at = map;
        return lc_fail(c, at, "render.resolution_x",
                       "expected an output frame of at most 2^28 pixels; got %d x %d = %lld",
                       r->width, r->height, (long long)r->width * r->height);
    }
    return true;
}

static bool parse_world(lc_load_ctx *c, const lc_yaml_node *map, lc_world *w)
{
    return !map || (lc_check_key_table(c, map, "world", lc_keys_world, ~0u) &&
                    lc_get_keys(c, map, "world", lc_keys_world, ~0u, w));
}

/* look_at replaces rotation_euler; giving both is ambiguous. */
static bool parse_look_at(lc_load_ctx *c, const lc_yaml_node *map, const char *path,
                          const float location[3], bool *has, float out[3])
{
    const lc_yaml_node *n = lc_yaml_get(map, "look_at");
    if (!n)
        return true;
    char p[LC_DIAG_PATH_MAX];
    lc_path_key(p, path, "look_at");
    if (lc_yaml_get(map, "rotation_euler"))
        return lc_fail(c, n, p, "expected either rotation_euler or look_at; got both");
    if (!lc_read_floats(c, n, p, 3, LC_RANGE_ANY, out))
        return false;
    if (out[0] == location[0] && out[1] == location[1] && out[2] == location[2])
        return lc_fail(c, n, p, "expected a target other than the location; got [%g, %g, %g]",
                       (double)out[0], (double)out[1], (double)out[2]);
    *has = true;
    return true;
}

static bool parse_camera(lc_load_ctx *c, const lc_yaml_node *map, lc_scene_camera *cam)
{
    if (!map)
        return true;
    bool ok = lc_check_key_table(c, map, "camera", lc_keys_camera, ~0u) &&
              lc_get_keys(c, map, "camera", lc_keys_camera, ~0u, cam) &&
              parse_look_at(c, map, "camera", cam->location, &cam->has_look_at, cam->look_at);
    if (!ok)
        return false;
    if (!(cam->clip_start < cam->clip_end)) {
        const lc_yaml_node *at = lc_yaml_get(map, "clip_end");
        const char *p = "camera.clip_end";
        if (!at) {
            at = lc_yaml_get(map, "clip_start");
            p = "camera.clip_start";
        }
        return lc_fail(c, at, p, "expected clip_start < clip_end; got clip_start %g, clip_end %g",
                       (double)cam->clip_start, (double)cam->clip_end);
    }
    return true;
}

/* The name at `map.name`, unique among names[0 … count). */
static bool parse_unique_name(lc_load_ctx *c, const lc_yaml_node *map, const char *path,
                              char *const *names, int count, const char *what, char **out)
{
    const lc_yaml_node *n;
    char p[LC_DIAG_PATH_MAX];
    const char *name;
    lc_path_key(p, path, "name");
    if (!lc_require(c, map, path, "name", &n) || !lc_read_name(c, n, p, &name))
        return false;
    for (int i = 0; i < count; i++)
        if (!strcmp(names[i], name))
            return lc_fail(c, n, p, "expected a unique %s name; got \"%s\" a second time", what,
                           name);
    if (!(*out = copy_string(name)))
        return lc_fail_nomem(c, n, p);
    return true;
}

static bool parse_material(lc_load_ctx *c, const lc_yaml_node *map, const char *path,
                           lc_material *m)
{
    return lc_get_keys(c, map, path, lc_keys_material, ~0u, m);
}

/* A top-level list section ("materials", "objects") of at most `max` items. */
static bool expect_section_list(lc_load_ctx *c, const lc_yaml_node *seq, const char *what,
                                size_t max)
{
    if (seq->kind != LC_YAML_SEQUENCE) {
        char got[320];
        lc_describe(seq, got, sizeof got);
        return lc_fail(c, seq, what, "expected a list of %s; got %s", what, got);
    }
    if (seq->count > max)
        return lc_fail(c, seq, what, "expected at most %zu %s; got %zu", max, what, seq->count);
    return true;
}

static bool parse_materials(lc_load_ctx *c, const lc_yaml_node *seq, lc_scene *s)
{
    if (!seq)
        return true;
    if (!expect_section_list(c, seq, "materials", 65536))
        return false;
    s->materials = calloc(seq->count ? seq->count : 1, sizeof *s->materials);
    s->material_names = calloc(seq->count ? seq->count : 1, sizeof *s->material_names);
    if (!s->materials || !s->material_names)
        return lc_fail_nomem(c, seq, "materials");
    for (size_t i = 0; i < seq->count; i++) {
        char p[LC_DIAG_PATH_MAX];
        lc_path_index(p, "materials", i);
        const lc_yaml_node *map = seq->items[i];
        if (!lc_check_key_table(c, map, p, lc_keys_material, ~0u) ||
            !parse_unique_name(c, map, p, s->material_names, s->material_count, "material",
                               &s->material_names[i]))
            return false;
        s->material_count++;
        lc_material_init(&s->materials[i], c->compat);
        if (!parse_material(c, map, p, &s->materials[i]))
            return false;
    }
    return true;
}

static bool is_absolute(const char *path)
{
    return path[0] == '/';
}

static bool parse_mesh_file(lc_load_ctx *c, const lc_yaml_node *map, const char *path,
                            const char *folder, lc_scene_mesh *mesh)
{
    char p[LC_DIAG_PATH_MAX];
    const char *name;
    const lc_yaml_node *n = lc_yaml_get(map, "file");
    lc_path_key(p, path, "file");
    if (!lc_read_name(c, n, p, &name))
        return false;
    size_t len = strlen(folder) + strlen(name) + 2;
    mesh->file = malloc(len);
    if (!mesh->file)
        return lc_fail_nomem(c, n, p);
    if (is_absolute(name) || !folder[0])
        snprintf(mesh->file, len, "%s", name);
    else
        snprintf(mesh->file, len, "%s/%s", folder, name);
    /* Only check that it reads (a folder opens but does not read); importing is io's job. */
    errno = 0;
    FILE *f = fopen(mesh->file, "rb");
    int err = errno;
    if (f) {
        (void)fgetc(f);
        if (ferror(f))
            err = errno ? errno : EIO;
        else
            err = 0;
        fclose(f);
    }
    if (!f || err) {
        char got[320];
        lc_describe(n, got, sizeof got);
        return lc_fail(c, n, p, "expected a readable mesh file; got %s (%s: %s)", got,
                       mesh->file, strerror(err ? err : ENOENT));
    }
    mesh->source = LC_MESH_FILE;
    return true;
}

static bool parse_mesh_inline(lc_load_ctx *c, const lc_yaml_node *map, const char *path,
                              lc_scene_mesh *mesh)
{
    const lc_yaml_node *verts, *faces;
    char pv[LC_DIAG_PATH_MAX], pf[LC_DIAG_PATH_MAX], got[320];
    if (!lc_require(c, map, path, "vertices", &verts) || !lc_require(c, map, path, "faces", &faces))
        return false;
    lc_path_key(pv, path, "vertices");
    lc_path_key(pf, path, "faces");
    if (verts->kind != LC_YAML_SEQUENCE || verts->count > LC_SCENE_MESH_MAX_VERTICES) {
        lc_describe(verts, got, sizeof got);
        return lc_fail(c, verts, pv, "expected a list of at most %d vertices [x, y, z]; got %s",
                       LC_SCENE_MESH_MAX_VERTICES, got);
    }
    if (faces->kind != LC_YAML_SEQUENCE || faces->count > LC_SCENE_MESH_MAX_VERTICES) {
        lc_describe(faces, got, sizeof got);
        return lc_fail(c, faces, pf, "expected a list of at most %d faces [i, j, k, ...]; got %s",
                       LC_SCENE_MESH_MAX_VERTICES, got);
    }
    mesh->source = LC_MESH_INLINE;
    mesh->positions = malloc((verts->count ? verts->count : 1) * 3 * sizeof(float));
    mesh->face_starts = malloc((faces->count + 1) * sizeof(uint32_t));
    if (!mesh->positions || !mesh->face_starts)
        return lc_fail_nomem(c, map, path);
    for (size_t i = 0; i < verts->count; i++) {
        char p[LC_DIAG_PATH_MAX];
        lc_path_index(p, pv, i);
        if (!lc_read_floats(c, verts->items[i], p, 3, LC_RANGE_ANY, &mesh->positions[3 * i]))
            return false;
    }
    mesh->vertex_count = (uint32_t)verts->count;
    size_t total = 0;
    for (size_t f = 0; f < faces->count; f++) {
        const lc_yaml_node *face = faces->items[f];
        if (face->kind != LC_YAML_SEQUENCE || face->count < 3) {
            char p[LC_DIAG_PATH_MAX];
            lc_path_index(p, pf, f);
            lc_describe(face, got, sizeof got);
            return lc_fail(c, face, p, "expected a list of 3 or more vertex indices; got %s", got);
        }
        total += face->count;
        if (total > (size_t)LC_SCENE_MESH_MAX_VERTICES * 4)
            return lc_fail(c, face, pf, "expected at most %d face corners in all; got more",
                           LC_SCENE_MESH_MAX_VERTICES * 4);
    }
    mesh->face_indices = malloc((total ? total : 1) * sizeof(uint32_t));
    if (!mesh->face_indices)
        return lc_fail_nomem(c, faces, pf);
    size_t k = 0;
    for (size_t f = 0; f < faces->count; f++) {
        const lc_yaml_node *face = faces->items[f];
        char p[LC_DIAG_PATH_MAX];
        lc_path_index(p, pf, f);
        mesh->face_starts[f] = (uint32_t)k;
        for (size_t j = 0; j < face->count; j++) {
            char pj[LC_DIAG_PATH_MAX];
            long long idx;
            lc_path_index(pj, p, j);
            if (mesh->vertex_count == 0) {
                lc_describe(face->items[j], got, sizeof got);
                return lc_fail(c, face->items[j], pj, "expected a vertex index; got %s (the mesh has no vertices)", got);
            }
            if (!lc_read_int(c, face->items[j], pj, 0, (long long)mesh->vertex_count - 1, &idx))
                return false;
            mesh->face_indices[k++] = (uint32_t)idx;
        }
    }
    mesh->face_starts[faces->count] = (uint32_t)k;
    mesh->face_count = (uint32_t)faces->count;
    return true;
}

static bool parse_primitive(lc_load_ctx *c, const lc_yaml_node *map, const char *path,
                            lc_scene_mesh *mesh)
{
    int kind;
    lc_primitive *q = &mesh->primitive;
    if (!lc_get_enum(c, map, path, "primitive", lc_primitive_names, &kind) ||
        !lc_check_key_table(c, map, path, lc_keys_primitive, 1u << kind))
        return false;
    mesh->source = LC_MESH_PRIMITIVE;
    *q = lc_primitive_default((lc_primitive_type)kind);
    bool ok = lc_get_keys(c, map, path, lc_keys_primitive, 1u << kind, q);
    double vertices = 0;
    switch (q->type) {
    case LC_PRIMITIVE_PLANE:
    case LC_PRIMITIVE_CUBE:
        break;
    case LC_PRIMITIVE_UV_SPHERE:
        vertices = (double)q->segments * (q->ring_count - 1) + 2;
        break;
    case LC_PRIMITIVE_ICO_SPHERE:
        vertices = 10.0 * pow(4.0, q->subdivisions - 1) + 2;
        break;
    case LC_PRIMITIVE_CYLINDER:
        vertices = 2.0 * q->vertices;
        break;
    case LC_PRIMITIVE_GRID:
        vertices = (double)q->x_subdivisions * q->y_subdivisions;
        break;
    }
    if (ok && vertices > LC_SCENE_MESH_MAX_VERTICES)
        return lc_fail(c, map, path, "expected a mesh of at most %d vertices; got %.0f",
                       LC_SCENE_MESH_MAX_VERTICES, vertices);
    return ok;
}

static bool parse_mesh(lc_load_ctx *c, const lc_yaml_node *map, const char *path,
                       const char *folder, lc_scene_mesh *mesh)
{
    if (!lc_expect_map(c, map, path))
        return false;
    mesh->line = map->line;
    mesh->column = map->column;
    if (lc_yaml_get(map, "primitive"))
        return parse_primitive(c, map, path, mesh);
    if (lc_yaml_get(map, "file"))
        return lc_check_keys(c, map, path, lc_file_mesh_keys) &&
               parse_mesh_file(c, map, path, folder, mesh);
    if (lc_yaml_get(map, "vertices") || lc_yaml_get(map, "faces"))
        return lc_check_keys(c, map, path, lc_inline_mesh_keys) &&
               parse_mesh_inline(c, map, path, mesh);
    if (!lc_check_keys(c, map, path, lc_any_mesh_keys))
        return false;
    return lc_fail(c, map, path, "expected a mesh given by `primitive`, `vertices` and `faces`, or `file`; got %s",
                   map->count ? "none of them" : "an empty mapping");
}

static bool parse_object(lc_load_ctx *c, const lc_yaml_node *map, const char *path,
                         lc_scene *s, const char *folder, lc_object *o)
{
    const lc_yaml_node *tn;
    int type;
    char p[LC_DIAG_PATH_MAX];
    if (!lc_check_key_table(c, map, path, lc_keys_object, ~0u))
        return false;
    char **names = malloc((size_t)(s->object_count ? s->object_count : 1) * sizeof *names);
    if (!names)
        return lc_fail_nomem(c, map, path);
    for (int i = 0; i < s->object_count; i++)
        names[i] = s->objects[i].name;
    bool ok = parse_unique_name(c, map, path, names, s->object_count, "object", &o->name);
    free(names);
    if (!ok)
        return false;
    lc_path_key(p, path, "type");
    if (!lc_require(c, map, path, "type", &tn) || !lc_read_enum(c, tn, p, lc_object_type_names, &type))
        return false;
    o->type = (lc_object_type)type;
    /* Keys of the other type are reported as unknown for this one. */
    const char *own[LC_KEYS_MAX + 1];
    lc_key_names(lc_keys_object, 1u << o->type, own);
    for (size_t i = 0; i < map->count; i++) {
        const lc_yaml_node *k = map->items[2 * i];
        bool found = false;
        for (int j = 0; own[j]; j++)
            found = found || !strcmp(own[j], k->text);
        if (!found) {
            lc_path_key(p, path, k->text);
            return lc_fail(c, k, p, "unknown key `%s` for a %s object (it belongs to %s objects)",
                           k->text, lc_object_type_names[type], lc_object_type_names[1 - type]);
        }
    }
    if (!lc_check_keys(c, map, path, own))
        return false;
    o->scale[0] = o->scale[1] = o->scale[2] = 1.0f;
    o->layers = 1u;
    o->material = -1;
    if (!lc_get_keys(c, map, path, lc_keys_object, 1u << o->type, o) ||
        !parse_look_at(c, map, path, o->location, &o->has_look_at, o->look_at))
        return false;
    for (int i = 0; i < 3; i++) {
        if (o->scale[i] == 0.0f) {
            const lc_yaml_node *sc = lc_yaml_get(map, "scale");
            char ps[LC_DIAG_PATH_MAX], pi[LC_DIAG_PATH_MAX];
            lc_path_key(ps, path, "scale");
            lc_path_index(pi, ps, (size_t)i);
            return lc_fail(c, sc->items[i], pi, "expected a nonzero number; got 0");
        }
    }
    if (o->type == LC_OBJECT_LAMP) {
        lc_lamp_init(&o->lamp, c->compat);
        const lc_yaml_node *lm = lc_yaml_get(map, "lamp");
        lc_path_key(p, path, "lamp");
        if (lm && !lc_yaml_is_null(lm)) /* an empty `lamp:` is a default lamp */
            return lc_parse_lamp(c, lm, p, &o->lamp);
        if (!lc_curve_update(&o->lamp.falloff_curve, c->compat))
            return lc_fail(c, map, p, "expected a usable default falloff curve");
        return true;
    }
    const lc_yaml_node *mat = lc_yaml_get(map, "material");
    if (mat) {
        const char *name = NULL;
        lc_path_key(p, path, "material");
        if (!lc_read_name(c, mat, p, &name))
            return false;
        for (int i = 0; i < s->material_count; i++)
            if (!strcmp(s->material_names[i], name))
                o->material = i;
        if (o->material < 0) {
            char got[320];
            lc_describe(mat, got, sizeof got);
            return lc_fail(c, mat, p, "expected the name of a material in `materials`; got %s%s",
                           got, s->material_count ? "" : " (the scene has no materials)");
        }
    }
    const lc_yaml_node *mesh;
    lc_path_key(p, path, "mesh");
    return lc_require(c, map, path, "mesh", &mesh) && parse_mesh(c, mesh, p, folder, &o->mesh);
}

static bool parse_objects(lc_load_ctx *c, const lc_yaml_node *seq, lc_scene *s,
                          const char *folder)
{
    if (!seq)
        return true;
    if (!expect_section_list(c, seq, "objects", 1000000))
        return false;
    s->objects = calloc(seq->count ? seq->count : 1, sizeof *s->objects);
    if (!s->objects)
        return lc_fail_nomem(c, seq, "objects");
    for (size_t i = 0; i < seq->count; i++) {
        char p[LC_DIAG_PATH_MAX];
        lc_path_index(p, "objects", i);
        bool ok = parse_object(c, seq->items[i], p, s, folder, &s->objects[i]);
        s->object_count++; /* counted even on failure, so that destroy frees its parts */
        if (!ok)
            return false;
    }
    return true;
}

static bool parse_header(lc_load_ctx *c, const lc_yaml_node *root)
{
    char got[320];
    if (!root || root->kind != LC_YAML_MAPPING) {
        lc_describe(root, got, sizeof got);
        return lc_fail(c, root, "", "expected a mapping with `format: lucerna/1`; got %s",
                       root ? got : "an empty document");
    }
    const lc_yaml_node *fmt, *compat;
    if (!lc_check_key_table(c, root, "", lc_keys_top, ~0u) || !lc_require(c, root, "", "format", &fmt))
        return false;
    if (fmt->kind != LC_YAML_SCALAR || strcmp(fmt->text, "lucerna/1") != 0) {
        lc_describe(fmt, got, sizeof got);
        return lc_fail(c, fmt, "format", "expected \"lucerna/1\"; got %s", got);
    }
    c->compat = LC_COMPAT_249;
    compat = lc_yaml_get(root, "compat");
    if (compat && (compat->kind != LC_YAML_SCALAR || compat->length != strlen(compat->text) ||
                   lc_compat_parse(compat->text, &c->compat) != LC_OK)) {
        lc_describe(compat, got, sizeof got);
        return lc_fail(c, compat, "compat", "expected \"2.49\" or \"2.79\"; got %s", got);
    }
    return true;
}

void lc_scene_destroy(lc_scene *s)
{
    if (!s)
        return;
    for (int i = 0; i < s->material_count; i++)
        free(s->material_names[i]);
    free(s->material_names);
    free(s->materials);
    for (int i = 0; i < s->object_count; i++) {
        lc_object *o = &s->objects[i];
        free(o->name);
        free(o->mesh.positions);
        free(o->mesh.face_starts);
        free(o->mesh.face_indices);
        free(o->mesh.file);
    }
    free(s->objects);
    lc_anim_free(s->anim);
    for (int i = 0; i < s->warning_count; i++)
        free(s->warnings[i]);
    free(s->warnings);
    free(s->blend_summary);
    free(s->file);
    free(s->folder);
    lc_scene_free_source(s);
    free(s);
}

static char *folder_of(const char *name)
{
    const char *slash = strrchr(name, '/');
    if (!slash)
        return copy_string("");
    size_t len = slash == name ? 1 : (size_t)(slash - name);
    char *f = malloc(len + 1);
    if (f) {
        memcpy(f, name, len);
        f[len] = '\0';
    }
    return f;
}

/* A top-level section; an empty one (`render:` with every key commented out) is absent. */
static const lc_yaml_node *section(const lc_yaml_node *root, const char *key)
{
    const lc_yaml_node *n = lc_yaml_get(root, key);
    return lc_yaml_is_null(n) ? NULL : n;
}

static lc_status build(lc_load_ctx *c, const lc_yaml_node *root, const char *name,
                       lc_scene **out)
{
    if (!parse_header(c, root))
        return c->status;
    lc_scene *s = calloc(1, sizeof *s);
    if (!s || !(s->file = copy_string(name)) || !(s->folder = folder_of(name))) {
        lc_scene_destroy(s);
        lc_fail_nomem(c, root, "");
        return c->status;
    }
    s->compat = c->compat;
    render_defaults(&s->render, s->compat);
    world_defaults(&s->world, s->compat);
    camera_defaults(&s->camera);
    lc_material_init(&s->default_material, s->compat);
    if (!parse_render(c, section(root, "render"), &s->render) ||
        !parse_world(c, section(root, "world"), &s->world) ||
        !parse_camera(c, section(root, "camera"), &s->camera) ||
        !parse_materials(c, section(root, "materials"), s) ||
        !parse_objects(c, section(root, "objects"), s, s->folder) ||
        !lc_parse_animation(c, section(root, "animation"), s)) {
        lc_scene_destroy(s);
        return c->status;
    }
    *out = s;
    return LC_OK;
}

/* "--set:N" names, one per option, alive until validation ends. */
typedef char set_name[24];

/* The nodes of the N-th --set value carry the file name "--set:N" and positions inside that
 * value (line 1). The contract cites them as "--set:N:COL": file "--set", line N. */
static lc_status cite_set_position(lc_status st, lc_diag *diag)
{
    int n;
    if (st != LC_OK && diag && sscanf(diag->file, "--set:%d", &n) == 1) {
        snprintf(diag->file, sizeof diag->file, "--set");
        diag->line = n;
        if (diag->column < 1)
            diag->column = 1;
    }
    return st;
}

static lc_status load(const char *data, size_t size, const char *name, const char *blend_scene,
                      const char *const *sets, int set_count, lc_scene **out, lc_diag *diag)
{
    lc_yaml_node *root = NULL;
    lc_blend_doc doc = {0};
    /* A .blend is recognised by its bytes and read into the same document (docs/blend.md). */
    bool blend = lc_blend_detect(data, size);
    lc_status st;
    if (blend) {
        st = lc_blend_read(data, size, name, blend_scene, &doc, diag);
        root = doc.root;
        doc.root = NULL;
    } else if (blend_scene) {
        st = lc_diag_set(diag, LC_ERROR_INVALID, name, 0, 0, "",
                         "--scene %s: only a .blend file has scenes to choose from", blend_scene);
    } else {
        st = lc_yaml_parse(data, size, name, &root, diag);
    }
    if (st != LC_OK) {
        lc_blend_doc_free(&doc);
        return st;
    }
    set_name *names = NULL;
    if (set_count > 0 && !(names = calloc((size_t)set_count, sizeof *names))) {
        lc_yaml_free(root);
        lc_blend_doc_free(&doc);
        return lc_diag_set(diag, LC_ERROR_NOMEM, name, 0, 0, "", "out of memory");
    }
    for (int i = 0; i < set_count && st == LC_OK; i++) {
        snprintf(names[i], sizeof names[i], "--set:%d", i + 1);
        st = lc_apply_set(&root, sets[i] ? sets[i] : "", names[i], diag);
    }
    if (st == LC_OK) {
        lc_load_ctx c = {diag, name, LC_COMPAT_249, LC_OK};
        st = build(&c, root, name, out);
    }
    if (st == LC_OK && (st = lc_scene_keep_source(*out, data, size, sets, set_count, diag)) != LC_OK) {
        lc_scene_destroy(*out);
        *out = NULL;
    }
    if (st == LC_OK && blend) {
        (*out)->blend_summary = doc.summary;
        (*out)->warnings = doc.warnings;
        (*out)->warning_count = doc.warning_count;
        doc.summary = NULL;
        doc.warnings = NULL;
        doc.warning_count = 0;
    }
    if (st == LC_OK && !lc_anim_take_warnings((*out)->anim, &(*out)->warnings, &(*out)->warning_count)) {
        lc_scene_destroy(*out);
        *out = NULL;
        st = lc_diag_set(diag, LC_ERROR_NOMEM, name, 0, 0, "", "out of memory");
    }
    lc_yaml_free(root);
    lc_blend_doc_free(&doc);
    free(names);
    return cite_set_position(st, diag);
}

lc_status lc_scene_load_memory(const void *data, size_t size, const char *name_for_diags,
                               const char *const *sets, int set_count, lc_scene **out,
                               lc_diag *diag)
{
    *out = NULL;
    const char *name = name_for_diags ? name_for_diags : "<string>";
    return load(data, size, name, NULL, sets, set_count, out, diag);
}

lc_status lc_scene_load_string(const char *text, const char *name_for_diags,
                               const char *const *sets, int set_count, lc_scene **out,
                               lc_diag *diag)
{
    return lc_scene_load_memory(text, text ? strlen(text) : 0, name_for_diags, sets, set_count,
                                out, diag);
}

lc_status lc_scene_read_file(const char *path, char **out, size_t *out_size, lc_diag *diag)
{
    *out = NULL;
    *out_size = 0;
    errno = 0;
    FILE *f = fopen(path, "rb");
    if (!f)
        return lc_diag_set(diag, LC_ERROR_IO, path, 0, 0, "", "cannot open the scene: %s",
                           strerror(errno ? errno : ENOENT));
    size_t cap = 1 << 16, size = 0;
    char *data = malloc(cap);
    lc_status st = LC_OK;
    while (data) {
        size_t got = fread(data + size, 1, cap - size, f);
        size += got;
        if (got == 0 || size < cap) {
            if (ferror(f))
                st = lc_diag_set(diag, LC_ERROR_IO, path, 0, 0, "", "cannot read the scene: %s",
                                 strerror(errno ? errno : EIO));
            if (feof(f) || ferror(f))
                break;
            continue;
        }
        if (cap >= LC_SCENE_FILE_MAX) {
            st = lc_diag_set(diag, LC_ERROR_INVALID, path, 0, 0, "",
                             "expected a scene file of at most 1 GiB; got more");
            break;
        }
        char *bigger = realloc(data, cap * 2);
        if (!bigger) {
            free(data);
            data = NULL;
            break;
        }
        data = bigger;
        cap *= 2;
    }
    fclose(f);
    if (data && size == cap) { /* room for the terminating NUL */
        char *bigger = realloc(data, cap + 1);
        if (!bigger)
            free(data);
        data = bigger;
    }
    if (!data)
        return lc_diag_set(diag, LC_ERROR_NOMEM, path, 0, 0, "", "out of memory");
    if (st != LC_OK) {
        free(data);
        return st;
    }
    data[size] = '\0';
    *out = data;
    *out_size = size;
    return LC_OK;
}

lc_status lc_scene_load(const char *path, const char *const *sets, int set_count,
                        lc_scene **out, lc_diag *diag)
{
    return lc_scene_load_named(path, NULL, sets, set_count, out, diag);
}

lc_status lc_scene_load_named(const char *path, const char *blend_scene,
                              const char *const *sets, int set_count, lc_scene **out,
                              lc_diag *diag)
{
    *out = NULL;
    char *data = NULL;
    size_t size = 0;
    lc_status st = lc_scene_read_file(path, &data, &size, diag);
    if (st == LC_OK)
        st = load(data, size, path, blend_scene, sets, set_count, out, diag);
    free(data);
    return st;
}

lc_status lc_lamp_apply_sets(lc_lamp *lamp, lc_compat compat, const char *const *sets,
                             int set_count, lc_diag *diag)
{
    lc_yaml_node *root = NULL;
    set_name *names = NULL;
    lc_status st = LC_OK;
    if (set_count > 0 && !(names = calloc((size_t)set_count, sizeof *names)))
        return lc_diag_set(diag, LC_ERROR_NOMEM, "", 0, 0, "", "out of memory");
    for (int i = 0; i < set_count && st == LC_OK; i++) {
        snprintf(names[i], sizeof names[i], "--set:%d", i + 1);
        st = lc_apply_set(&root, sets[i] ? sets[i] : "", names[i], diag);
    }
    if (st == LC_OK && root) {
        lc_load_ctx c = {diag, "--set:1", compat, LC_OK};
        st = lc_parse_lamp(&c, root, "", lamp) ? LC_OK : c.status;
    } else if (st == LC_OK && !lc_curve_update(&lamp->falloff_curve, compat)) {
        st = lc_diag_set(diag, LC_ERROR_INVALID, "", 0, 0, "falloff_curve",
                         "expected a usable curve; got one that cannot be built");
    }
    lc_yaml_free(root);
    free(names);
    return cite_set_position(st, diag);
}

lc_compat lc_scene_compat(const lc_scene *scene)
{
    return scene->compat;
}

void lc_scene_output_size(const lc_scene *scene, int *width, int *height)
{
    *width = scene->render.width;
    *height = scene->render.height;
}

int lc_scene_threads(const lc_scene *scene)
{
    return scene->render.threads;
}

int lc_scene_object_count(const lc_scene *scene)
{
    return scene->object_count;
}

const char *lc_scene_object_name(const lc_scene *scene, int index)
{
    return index >= 0 && index < scene->object_count ? scene->objects[index].name : NULL;
}

const lc_lamp *lc_scene_find_lamp(const lc_scene *scene, const char *name)
{
    if (!scene || !name)
        return NULL;
    for (int i = 0; i < scene->object_count; i++)
        if (scene->objects[i].type == LC_OBJECT_LAMP && !strcmp(scene->objects[i].name, name))
            return &scene->objects[i].lamp;
    return NULL;
}

const char *lc_scene_source(const lc_scene *scene)
{
    return scene->blend_summary;
}

int lc_scene_warning_count(const lc_scene *scene)
{
    return scene->warning_count;
}

const char *lc_scene_warning(const lc_scene *scene, int index)
{
    return index >= 0 && index < scene->warning_count ? scene->warnings[index] : NULL;
}
