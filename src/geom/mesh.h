/* A triangle/quad mesh in world space, ready for the accelerator and for shading.
 * Owned by whoever created it; free with lc_mesh_free. */
#ifndef LC_GEOM_MESH_H
#define LC_GEOM_MESH_H

#include <stdbool.h>
#include <stdint.h>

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
} lc_mesh;

void lc_mesh_free(lc_mesh *mesh);

#endif
