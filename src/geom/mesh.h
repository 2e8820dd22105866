/* SPDX-License-Identifier: MIT */
/* A triangle/quad mesh in world space, ready for the accelerator and for shading.
 * Owned by whoever created it; free with lc_mesh_free.
 *
 * Life cycle: a source (lc_primitive_build, lc_mesh_from_polygons, lc_mesh_import_file) fills
 * positions and faces in object space; lc_mesh_finalize then moves it to world space and fills
 * face_normals, normals (when smooth) and smooth_threshold. */
#ifndef LC_GEOM_MESH_H
#define LC_GEOM_MESH_H

#include <stdbool.h>
#include <stdint.h>

#include "core/vec.h"
#include "lucerna/status.h"

typedef struct lc_mesh {
    uint32_t vertex_count;
    float *positions;        /* 3 floats per vertex */
    float *normals;          /* 3 floats per vertex (unit vertex normals); NULL if !smooth */
    uint32_t face_count;
    uint32_t *faces;         /* 4 indices per face, Blender order v1 v2 v3 v4; a triangle
                                has faces[4i+3] == faces[4i+2]. BI splits a quad into
                                (v1, v2, v3) and (v1, v3, v4). */
    bool smooth;             /* interpolated vertex normals */
    float smooth_threshold;  /* ob->smoothresh (set_phong_threshold); 0 if !smooth */
    float *face_normals;     /* 3 floats per face, unit, outward (right-hand rule on
                                v1 v2 v3 v4); the zero vector for a zero-area face. NULL
                                before lc_mesh_finalize. */
} lc_mesh;

/* Frees the arrays and zeroes the struct. NULL and an all-zero mesh are fine. */
void lc_mesh_free(lc_mesh *mesh);

static inline bool lc_mesh_face_is_quad(const lc_mesh *mesh, uint32_t face)
{
    return mesh->faces[4 * face + 3] != mesh->faces[4 * face + 2];
}

/* Allocates positions and faces for the given counts (zeroed) and clears the other fields.
 * LC_ERROR_NOMEM on failure (mesh left empty). */
lc_status lc_mesh_alloc(lc_mesh *mesh, uint32_t vertex_count, uint32_t face_count,
                        lc_diag *diag);

/* Polygon soup input for lc_mesh_from_polygons: `face_count` polygons whose sizes are
 * `face_sizes` (each ≥ 3) and whose vertex indices follow one another in `indices`. */
typedef struct lc_polygons {
    uint32_t vertex_count;
    const float *positions; /* 3 floats per vertex, object space */
    uint32_t face_count;
    const uint32_t *face_sizes;
    const int64_t *indices; /* sum(face_sizes) entries */
} lc_polygons;

/* Builds an object-space mesh: triangles and quads are kept, an n-gon (n > 4) is fanned from
 * its first vertex into n − 2 triangles (v1, v(k), v(k+1)). On a bad index, a face with fewer
 * than 3 vertices or a non-finite position: LC_ERROR_INVALID, a message naming the face and
 * corner, and *bad_face / *bad_corner (either may be NULL) set to the 0-based culprit
 * (bad_corner = UINT32_MAX when the face itself or a vertex is at fault; for a vertex,
 * *bad_face = UINT32_MAX and *bad_corner = the vertex). `out` is left empty on error. */
lc_status lc_mesh_from_polygons(const lc_polygons *in, lc_mesh *out, uint32_t *bad_face,
                                uint32_t *bad_corner, lc_diag *diag);

/* Moves an object-space mesh to world space in place and computes its normals:
 *   - positions ← world_from_object · p; a mirroring transform (det < 0) reverses every face
 *     (keeping v1 first) so face normals stay outward;
 *   - face_normals: BI's `normal_tri_v3` / `normal_quad_v3` (diagonal cross product) on the
 *     world positions; zero-area faces get the zero vector;
 *   - if smooth: normals = angle-weighted sums of the face normals at each corner, as BI's
 *     `calc_vertexnormals` (2.49) in render space; a vertex without any usable face gets the
 *     unweighted sum, else +Z;
 *   - smooth_threshold = BI's `set_phong_threshold`.
 * Fails with LC_ERROR_INVALID if the transform is singular or a world position is not finite,
 * LC_ERROR_NOMEM on allocation failure. */
lc_status lc_mesh_finalize(lc_mesh *mesh, const lc_mat4 *world_from_object, bool smooth,
                           lc_diag *diag);

/* Where smooth vertex normals come from. */
typedef enum lc_mesh_normals {
    /* Angle-weighted in render (world) space after the transform: BI 2.49's
     * calc_vertexnormals; what lc_mesh_finalize does. */
    LC_MESH_NORMALS_RENDER_SPACE,
    /* Blender 2.5+: the mesh's stored normals (angle-weighted in object space, kept as short
     * vectors: n·32767 truncated), which BI 2.79 multiplies by the normal matrix (inverse
     * transpose) and normalises. Differs from RENDER_SPACE under non-uniform scale. */
    LC_MESH_NORMALS_STORED,
} lc_mesh_normals;

/* As lc_mesh_finalize, with the vertex normals of `mode` (face normals are always computed
 * on the world positions, as BI does). */
lc_status lc_mesh_finalize_normals(lc_mesh *mesh, const lc_mat4 *world_from_object, bool smooth,
                                   lc_mesh_normals mode, lc_diag *diag);

/* BI `set_phong_threshold` over the mesh's faces (all smooth): average |dot(face_n,
 * vertex_n)| over the corners where it exceeds 0.9, then sqrt(1 − avg²); 0 if none.
 * Needs face_normals and normals. */
float lc_mesh_phong_threshold(const lc_mesh *mesh);

/* Appends src to dst (indices offset). LC_ERROR_NOMEM or LC_ERROR_INVALID (count overflow). */
lc_status lc_mesh_append(lc_mesh *dst, const lc_mesh *src, lc_diag *diag);

#endif
