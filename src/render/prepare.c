/* SPDX-License-Identifier: MIT */
/* Scene → render state: meshes to world space, the accelerator, camera, lamps, OSA. */
#include "render/prepare.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <unistd.h>

#include "core/diag.h"
#include "geom/import.h"
#include "geom/primitive.h"
#include "geom/transform.h"
#include "lucerna/render.h"

lc_status lc_render_object_matrix(const float location[3], const float rotation_euler[3],
                                  const float scale[3], bool has_look_at,
                                  const float look_at[3], lc_mat4 *out, lc_diag *diag)
{
    lc_vec3 loc = lc_v3(location[0], location[1], location[2]);
    lc_mat4 rot;
    if (has_look_at) {
        lc_status st = lc_transform_look_at(loc, lc_v3(look_at[0], look_at[1], look_at[2]), &rot, diag);
        if (st != LC_OK)
            return st;
    } else {
        rot = lc_transform_euler_xyz(lc_v3(rotation_euler[0], rotation_euler[1], rotation_euler[2]));
    }
    *out = lc_transform_compose(loc, &rot, lc_v3(scale[0], scale[1], scale[2]));
    return LC_OK;
}

/* Re-anchors a mesh error at the object's `mesh` node of the scene file. */
static lc_status mesh_error(const lc_scene *scene, int index, const lc_object *obj,
                            lc_status st, lc_diag *diag)
{
    if (diag) {
        char message[LC_DIAG_MESSAGE_MAX];
        snprintf(message, sizeof message, "%s", diag->message);
        lc_diag_init(diag);
        char path[64];
        snprintf(path, sizeof path, "objects[%d].mesh", index);
        lc_diag_set(diag, st, scene->file, obj->mesh.line, obj->mesh.column, path, "%s", message);
    }
    return st;
}

static lc_status build_inline(const lc_scene_mesh *src, lc_mesh *out, lc_diag *diag)
{
    uint32_t total = src->face_starts[src->face_count];
    uint32_t *sizes = malloc((size_t)(src->face_count ? src->face_count : 1) * sizeof *sizes);
    int64_t *indices = malloc((size_t)(total ? total : 1) * sizeof *indices);
    if (!sizes || !indices) {
        free(sizes);
        free(indices);
        return lc_diag_set(diag, LC_ERROR_NOMEM, NULL, 0, 0, NULL, "out of memory");
    }
    for (uint32_t f = 0; f < src->face_count; f++)
        sizes[f] = src->face_starts[f + 1] - src->face_starts[f];
    for (uint32_t i = 0; i < total; i++)
        indices[i] = src->face_indices[i];
    lc_polygons poly = {src->vertex_count, src->positions, src->face_count, sizes, indices};
    lc_status st = lc_mesh_from_polygons(&poly, out, NULL, NULL, diag);
    free(sizes);
    free(indices);
    return st;
}

/* Embree silently drops a primitive with a world coordinate beyond ±1.844e18 (FLT_LARGE in
 * its primitive bounds checks), so such a mesh would vanish from the image: refuse it. */
static lc_status check_coordinate_range(const lc_mesh *m, lc_diag *diag)
{
    const float max = 1.844e18f;
    for (uint32_t i = 0; i < m->vertex_count; i++) {
        const float *p = m->positions + 3 * (size_t)i;
        if (fabsf(p[0]) > max || fabsf(p[1]) > max || fabsf(p[2]) > max)
            return lc_diag_set(diag, LC_ERROR_INVALID, NULL, 0, 0, NULL,
                               "vertex %u is at (%g, %g, %g) in world space; expected every "
                               "coordinate within -1.844e18..1.844e18 (the ray library's range)",
                               (unsigned)i, (double)p[0], (double)p[1], (double)p[2]);
    }
    return LC_OK;
}

static lc_status build_mesh(const lc_scene *scene, int index, lc_render_mesh *rm, lc_diag *diag)
{
    const lc_object *obj = &scene->objects[index];
    lc_status st = LC_OK;
    switch (obj->mesh.source) {
    case LC_MESH_PRIMITIVE:
        st = lc_primitive_build(&obj->mesh.primitive, &rm->mesh, diag);
        break;
    case LC_MESH_INLINE:
        st = build_inline(&obj->mesh, &rm->mesh, diag);
        break;
    case LC_MESH_FILE:
        st = lc_mesh_import_file(obj->mesh.file, &rm->mesh, diag);
        break;
    }
    lc_mat4 m;
    if (st == LC_OK)
        st = lc_render_object_matrix(obj->location, obj->rotation_euler, obj->scale,
                                     obj->has_look_at, obj->look_at, &m, diag);
    if (st == LC_OK)
        st = lc_mesh_finalize_normals(&rm->mesh, &m, obj->use_smooth,
                                      scene->compat == LC_COMPAT_279 ? LC_MESH_NORMALS_STORED
                                                                     : LC_MESH_NORMALS_RENDER_SPACE,
                                      diag);
    if (st == LC_OK)
        st = check_coordinate_range(&rm->mesh, diag);
    if (st != LC_OK) {
        lc_mesh_free(&rm->mesh);
        return mesh_error(scene, index, obj, st, diag);
    }
    rm->object = obj;
    rm->material = obj->material >= 0 ? &scene->materials[obj->material] : &scene->default_material;
    return LC_OK;
}

static lc_status build_camera(lc_render_state *state, const lc_scene *scene, lc_diag *diag)
{
    const lc_scene_camera *c = &scene->camera;
    lc_camera_params p;
    lc_camera_params_default(&p);
    p.type = c->type;
    p.lens = c->lens;
    p.sensor_width = c->sensor_width;
    p.sensor_height = c->sensor_height;
    p.sensor_fit = c->sensor_fit;
    p.ortho_scale = c->ortho_scale;
    p.shift_x = c->shift_x;
    p.shift_y = c->shift_y;
    p.clip_start = c->clip_start;
    p.clip_end = c->clip_end;
    p.width = state->width;
    p.height = state->height;
    p.shift_unit = scene->compat == LC_COMPAT_279 ? LC_CAMERA_SHIFT_VIEWFAC : LC_CAMERA_SHIFT_MAX_SIZE;
    const float one[3] = {1, 1, 1};
    lc_status st = lc_render_object_matrix(c->location, c->rotation_euler, one, c->has_look_at,
                                           c->look_at, &p.world_from_camera, diag);
    if (st != LC_OK)
        return st;
    return lc_camera_init(&state->camera, &p, diag);
}

lc_status lc_render_triangle_counts(const lc_scene *scene, uint64_t *counts, lc_diag *diag)
{
    for (int i = 0; i < scene->object_count; i++) {
        counts[i] = 0;
        if (scene->objects[i].type != LC_OBJECT_MESH)
            continue;
        lc_render_mesh rm;
        memset(&rm, 0, sizeof rm);
        lc_status st = build_mesh(scene, i, &rm, diag);
        if (st != LC_OK)
            return st;
        for (uint32_t f = 0; f < rm.mesh.face_count; f++)
            counts[i] += lc_mesh_face_is_quad(&rm.mesh, f) ? 2 : 1;
        lc_mesh_free(&rm.mesh);
    }
    return LC_OK;
}

void lc_render_state_free(lc_render_state *state)
{
    lc_shaft_destroy(state->shaft);
    lc_accel_destroy(state->accel);
    for (int i = 0; i < state->mesh_count; i++)
        lc_mesh_free(&state->meshes[i].mesh);
    free(state->meshes);
    free(state->lamps);
    free(state->lamp_names);
    memset(state, 0, sizeof *state);
}

/* Memory the renderer needs per face and per vertex of a mesh: the world-space mesh, normals
 * and the Embree copy and BVH. Measured at about 200 bytes per quad (a 2001 × 2001 GRID peaks
 * at 792 MB for 4 M quads and 4 M vertices, docs/performance.md); rounded up. */
enum { EST_BYTES_PER_FACE = 200, EST_BYTES_PER_VERTEX = 32 };

/* The memory a render may use: physical memory, or less under an address-space or data
 * limit. */
static uint64_t available_memory(void)
{
    long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
    uint64_t avail = pages > 0 && page > 0 ? (uint64_t)pages * (uint64_t)page : UINT64_MAX;
    const int limits[] = {RLIMIT_AS, RLIMIT_DATA};
    for (int i = 0; i < 2; i++) {
        struct rlimit rl;
        if (getrlimit(limits[i], &rl) == 0 && rl.rlim_cur != RLIM_INFINITY && (uint64_t)rl.rlim_cur < avail)
            avail = (uint64_t)rl.rlim_cur;
    }
    return avail;
}

/* Refuses, before building anything, a scene whose meshes would not fit in memory: the
 * running estimate over the visible objects, naming the object that tips it over. Mesh files
 * are counted after import (their size is unknown before). */
static lc_status check_memory(const lc_scene *scene, uint64_t extra_faces, uint64_t extra_vertices,
                              int upto, lc_diag *diag)
{
    const uint64_t avail = available_memory();
    uint64_t faces = extra_faces, vertices = extra_vertices;
    for (int i = 0; i < scene->object_count && i <= upto; i++) {
        const lc_object *obj = &scene->objects[i];
        if (obj->type != LC_OBJECT_MESH || !(obj->layers & scene->render.layers))
            continue;
        uint64_t v = 0, f = 0;
        if (obj->mesh.source == LC_MESH_PRIMITIVE)
            lc_primitive_counts(&obj->mesh.primitive, &v, &f);
        else if (obj->mesh.source == LC_MESH_INLINE)
            v = obj->mesh.vertex_count, f = obj->mesh.face_count;
        faces += f;
        vertices += v;
        double need = (double)faces * EST_BYTES_PER_FACE + (double)vertices * EST_BYTES_PER_VERTEX;
        if (need > (double)avail) {
            char path[64];
            snprintf(path, sizeof path, "objects[%d].mesh", i);
            return lc_diag_set(diag, LC_ERROR_NOMEM, scene->file, obj->mesh.line, obj->mesh.column, path,
                               "the meshes up to object \"%s\" need about %.1f GiB (%llu faces, %llu vertices); "
                               "%.1f GiB of memory are available",
                               obj->name, need / 1073741824.0, (unsigned long long)faces,
                               (unsigned long long)vertices, (double)avail / 1073741824.0);
        }
    }
    return LC_OK;
}

lc_accel_mesh *lc_render_accel_meshes(const lc_render_state *state)
{
    lc_accel_mesh *am = calloc((size_t)(state->mesh_count ? state->mesh_count : 1), sizeof *am);
    for (int i = 0; am && i < state->mesh_count; i++) {
        am[i].mesh = &state->meshes[i].mesh;
        am[i].layer_mask = state->meshes[i].object->layers;
        am[i].casts_shadows = state->meshes[i].material->use_cast_shadows;
    }
    return am;
}

lc_status lc_render_state_build(lc_render_state *state, const lc_scene *scene, lc_diag *diag)
{
    memset(state, 0, sizeof *state);
    state->scene = scene;
    state->width = scene->render.width;
    state->height = scene->render.height;
    const uint32_t visible = scene->render.layers;
    lc_status st = build_camera(state, scene, diag);
    if (st == LC_OK)
        st = check_memory(scene, 0, 0, scene->object_count, diag);
    if (st != LC_OK)
        return st;
    uint64_t file_faces = 0, file_vertices = 0; /* of the mesh files imported so far */

    state->use_osa = scene->render.use_antialiasing;
    if (state->use_osa) {
        if (!lc_osa_pattern_init(&state->osa, scene->render.antialiasing_samples))
            return lc_diag_set(diag, LC_ERROR_INVALID, scene->file, 0, 0, "render.antialiasing_samples",
                               "expected one of 5, 8, 11, 16");
        st = lc_filter_table_init(&state->filter, &state->osa,
                                  scene->render.pixel_filter_type,
                                  scene->render.filter_size, diag);
        if (st != LC_OK)
            return st;
    }

    int n = scene->object_count;
    state->meshes = calloc((size_t)(n ? n : 1), sizeof *state->meshes);
    state->lamps = calloc((size_t)(n ? n : 1), sizeof *state->lamps);
    state->lamp_names = calloc((size_t)(n ? n : 1), sizeof *state->lamp_names);
    if (!state->meshes || !state->lamps || !state->lamp_names) {
        lc_render_state_free(state);
        return lc_diag_set(diag, LC_ERROR_NOMEM, NULL, 0, 0, NULL, "out of memory");
    }
    /* BI converts only objects on a visible scene layer (database_init_objects). */
    for (int i = 0; i < n; i++) {
        const lc_object *obj = &scene->objects[i];
        if (!(obj->layers & visible))
            continue;
        if (obj->type == LC_OBJECT_LAMP) {
            lc_vec3 pos = lc_v3(obj->location[0], obj->location[1], obj->location[2]);
            lc_shade_lamp_prepare(&state->lamps[state->lamp_count], &obj->lamp, pos, obj->layers & 0xFFFFFFu);
            state->lamp_names[state->lamp_count++] = obj->name;
            continue;
        }
        st = build_mesh(scene, i, &state->meshes[state->mesh_count], diag);
        if (st != LC_OK) {
            lc_render_state_free(state);
            return st;
        }
        const lc_mesh *m = &state->meshes[state->mesh_count].mesh;
        for (uint32_t f = 0; f < m->face_count; f++)
            state->triangles += lc_mesh_face_is_quad(m, f) ? 2 : 1;
        state->mesh_count++;
        if (obj->mesh.source == LC_MESH_FILE) {
            file_faces += m->face_count;
            file_vertices += m->vertex_count;
            st = check_memory(scene, file_faces, file_vertices, i, diag);
            if (st != LC_OK) {
                lc_render_state_free(state);
                return st;
            }
        }
    }

    lc_accel_mesh *am = lc_render_accel_meshes(state);
    if (!am) {
        lc_render_state_free(state);
        return lc_diag_set(diag, LC_ERROR_NOMEM, NULL, 0, 0, NULL, "out of memory");
    }
    st = lc_accel_create(am, (uint32_t)state->mesh_count, &state->accel, diag);
    free(am);
    if (st != LC_OK) {
        lc_render_state_free(state);
        return st;
    }
    return LC_OK;
}
