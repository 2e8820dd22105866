/* SPDX-License-Identifier: MIT */
/* Blender 2.79's mesh primitives (`bpy.ops.mesh.primitive_*_add`, bmesh `bmo_create_*`),
 * centred on the origin, in object space. Pure functions; thread safe. */
#ifndef LC_GEOM_PRIMITIVE_H
#define LC_GEOM_PRIMITIVE_H

#include "geom/mesh.h"

typedef enum lc_primitive_type {
    LC_PRIMITIVE_PLANE,
    LC_PRIMITIVE_CUBE,
    LC_PRIMITIVE_UV_SPHERE,
    LC_PRIMITIVE_ICO_SPHERE,
    LC_PRIMITIVE_CYLINDER,
    LC_PRIMITIVE_GRID
} lc_primitive_type;

/* The operator parameters (Blender RNA names). Each type reads only its own fields. */
typedef struct lc_primitive {
    lc_primitive_type type;
    float radius;            /* PLANE, CUBE, CYLINDER, GRID: half the side / circle radius */
    float size;              /* UV_SPHERE, ICO_SPHERE: sphere radius */
    float depth;             /* CYLINDER: height along Z */
    int segments;            /* UV_SPHERE: meridians */
    int ring_count;          /* UV_SPHERE: rings (pole to pole) */
    int subdivisions;        /* ICO_SPHERE: 1 = the 20-face icosahedron */
    int vertices;            /* CYLINDER: vertices per cap circle */
    int x_subdivisions;      /* GRID: vertices along X */
    int y_subdivisions;      /* GRID: vertices along Y */
} lc_primitive;

/* Upper bound on the faces a primitive may have (so counts cannot overflow). */
#define LC_PRIMITIVE_MAX_FACES (1u << 27)

/* The operator defaults: radius 1, size 1, depth 2, segments 32, ring_count 16,
 * subdivisions 2, vertices 32, x/y_subdivisions 10. */
lc_primitive lc_primitive_default(lc_primitive_type type);

/* Builds the primitive's object-space mesh (positions, faces; no normals yet: call
 * lc_mesh_finalize). Layouts (v = vertices, f = faces):
 *   PLANE      4 v, 1 quad: the square [−r, r]² at z = 0, normal +Z (a 2×2 GRID).
 *   CUBE       8 v, 6 quads: [−r, r]³ (radius 0 gives 0.5, as Blender).
 *   UV_SPHERE  segments·(rings − 1) + 2 v; segments·rings faces, 2·segments of them the
 *              pole triangles. Poles at ±Z; meridian s at azimuth (sin, cos)(2π s/segments).
 *   ICO_SPHERE the icosahedron of `bmo_create_icosphere_exec`, each face cut into an
 *              N×N triangle grid (N = 2^(subdivisions − 1), Blender's one-pass
 *              `subdivide_edges` with use_sphere) and the new vertices pushed to radius
 *              size: 10·N² + 2 v, 20·N² triangles.
 *   CYLINDER   2·vertices v (bottom, top alternating), `vertices` side quads then the
 *              bottom and top n-gon caps fanned from their first vertex (n − 2 triangles
 *              each; Blender's default NGON cap fill).
 *   GRID       x·y v, row by row from (−r, −r); (x − 1)(y − 1) quads; counts below 2 are
 *              raised to 2 as the operator does.
 * Every face is ordered counter-clockwise seen from outside. Within each face the vertex
 * order follows Blender's operator; the UV sphere's and cylinder's global vertex and face
 * numbering is Blender's construction order before its remove_doubles / dissolve steps.
 * Errors: LC_ERROR_INVALID for a non-finite or negative size, too few segments, rings,
 * vertices or subdivisions, or more than LC_PRIMITIVE_MAX_FACES faces; LC_ERROR_NOMEM. */
lc_status lc_primitive_build(const lc_primitive *prim, lc_mesh *out, lc_diag *diag);

/* The vertex and face counts lc_primitive_build would produce (the layouts above), without
 * building anything: for estimating memory before a scene is built. Parameters out of range
 * give counts of what they describe (they are not validated here). */
void lc_primitive_counts(const lc_primitive *prim, uint64_t *vertices, uint64_t *faces);

#endif
