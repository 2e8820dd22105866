/* SPDX-License-Identifier: MIT */
/* The ray accelerator: an Embree 3 BVH over world-space meshes, built once and then
 * read-only. Nothing outside src/accel sees Embree; this header is plain C.
 *
 * Faces follow BI: a quad (v1, v2, v3, v4) is the two triangles (v1, v2, v3) and
 * (v1, v3, v4), split along the v1–v3 diagonal; a triangle has v4 == v3 and only the
 * first. Hits report which of the two BI triangles was hit, with barycentrics relative to
 * it, so the caller can interpolate vertex normals and use the exact triangle plane. */
#ifndef LC_ACCEL_ACCEL_H
#define LC_ACCEL_ACCEL_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "core/ray_batch.h"
#include "core/vec.h"
#include "geom/mesh.h"
#include "lucerna/status.h"

typedef struct lc_accel lc_accel;

/* One mesh and the per-object attributes the shadow test needs. */
typedef struct lc_accel_mesh {
    const lc_mesh *mesh;     /* read during lc_accel_create only; the accel keeps a copy */
    uint32_t layer_mask;     /* the object's ob->lay (bit i = scene layer i) */
    bool casts_shadows;      /* 2.79: traceable and MA_CASTSHADOW; 2.49: MA_TRACEBLE */
} lc_accel_mesh;

enum { LC_ACCEL_NONE = 0xFFFFFFFFu }; /* "no mesh" in lc_accel_skip */

/* The face a shadow ray starts on; both of its BI triangles are ignored, as BI rejects
 * `is->orig.face == face` in `intersect_rayface` (no geometric ray offset). */
typedef struct lc_accel_skip {
    uint32_t mesh; /* index into the lc_accel_create array, or LC_ACCEL_NONE */
    uint32_t face; /* face index within that mesh */
} lc_accel_skip;

/* A ray hit. With (A, B, C) the hit BI triangle — (v1, v2, v3) when triangle == 0,
 * (v1, v3, v4) when triangle == 1 — the hit point is (1 − u − v)·A + u·B + v·C. */
typedef struct lc_accel_hit {
    uint32_t mesh;     /* index into the lc_accel_create array */
    uint32_t face;     /* face index within that mesh */
    uint32_t triangle; /* 0 or 1, see above; always 0 for a triangle face */
    float u, v;        /* barycentrics of B and C */
    float t;           /* hit point = origin + t·dir (dir need not be unit) */
    lc_vec3 ng;        /* unit geometric normal, normalize((B − A) × (C − A)): the winding
                          v1→v2→v3 is counter-clockwise seen from the side ng points to */
} lc_accel_hit;

/* Builds the accelerator over meshes[0 .. mesh_count). The mesh data are copied, so the
 * caller may free them afterwards; meshes may be NULL when mesh_count == 0 (an empty scene,
 * where every ray misses). Meshes with no faces are allowed and never hit.
 * Returns LC_OK and sets *out, or fills diag and returns LC_ERROR_INVALID (a face index
 * out of range, a NULL array), LC_ERROR_NOMEM or LC_ERROR_INTERNAL (Embree failed; the
 * message carries Embree's text). Thread safety: independent calls are safe. */
lc_status lc_accel_create(const lc_accel_mesh *meshes, uint32_t mesh_count, lc_accel **out,
                          lc_diag *diag);

/* Frees the accelerator (NULL is ignored). No query may be running. */
void lc_accel_destroy(lc_accel *accel);

/* Finds the closest hit with t in (tnear, tfar] on any mesh, regardless of layer and
 * shadow flags. Returns false on a miss, or when the ray is not finite, dir is zero or
 * tnear > tfar; *hit is written only on a hit. Thread safety: safe concurrently. */
bool lc_accel_intersect(const lc_accel *accel, lc_vec3 origin, lc_vec3 dir, float tnear,
                        float tfar, lc_accel_hit *hit);

/* lc_accel_intersect for up to 16 rays sharing tnear and tfar, traced as one coherent
 * Embree packet (camera rays of a pixel block). Ray i uses origins[i], dirs[i]; on a hit
 * bit i of the result is set and hits[i] written (hits has room for count entries).
 * count above 16 is treated as 16. Thread safety: safe concurrently. */
uint32_t lc_accel_intersect16(const lc_accel *accel, uint32_t count, const lc_vec3 *origins,
                              const lc_vec3 *dirs, float tnear, float tfar, lc_accel_hit *hits);

/* Shadow test: true if some face hits the ray at t in (0, tfar) (both ends open, as BI
 * 2.79 `0 < t < dist`), on a mesh that casts shadows and whose layer mask shares a bit
 * with layer_mask (pass 0xFFFFFFFF for BI's "all layers", isec.lay = −1), other than
 * the skip face (skip may be NULL). Matches the occluder test of `vlr_check_intersect`.
 * False for a non-finite ray or zero dir. Thread safety: safe concurrently. */
bool lc_accel_occluded(const lc_accel *accel, lc_vec3 origin, lc_vec3 dir, float tfar,
                       const lc_accel_skip *skip, uint32_t layer_mask);

/* The same test for up to 16 rays (ray i: the batch's row i, tfar[i] the distance) sharing
 * skip and layer_mask, traced as one Embree packet. Returns a bitmask: bit i set when ray i
 * is occluded. Rows at index ≥ count are not traced (count above 16 is treated as 16); a
 * row that lc_accel_occluded would refuse (not finite, zero dir, tfar ≤ 0) is not either.
 * Thread safety: safe concurrently. */
uint32_t lc_accel_occluded16(const lc_accel *accel, uint32_t count, const lc_ray_batch *rays,
                             const lc_accel_skip *skip, uint32_t layer_mask);

/* Bytes Embree currently holds for this accelerator (its memory monitor). */
size_t lc_accel_memory_bytes(const lc_accel *accel);

#endif
