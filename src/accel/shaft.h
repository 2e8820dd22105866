/* Conservative shadow-shaft test: can any shadow ray from one origin to a lamp's sample
 * region be blocked at all?
 *
 * The shaft is the convex hull of a ray origin O and a convex, planar sample region given as
 * its polygon (points in order); every ray the shadow estimator traces from O ends inside the
 * polygon (a disc lamp passes a polygon circumscribing its disc). lc_shaft_clear answers
 * "provably clear" only when no face that the accelerator's occlusion test could report —
 * the same meshes (cast-shadow flag, layer mask), every face but the skip face, both BI
 * triangles of a quad — comes within a margin of the shaft. Anything in doubt (geometry
 * touching the origin or the region, a sliver triangle near the shaft, an input out of
 * range) answers "not clear", and the caller traces the rays as usual. So "clear" implies
 * that each ray lc_accel_occluded16 would trace is unoccluded.
 *
 * The structure is a read-only bounding-volume hierarchy per mesh over its faces (nodes of
 * 32 bytes over leaves of at most 12 faces, plus a 4-byte face index a face: under 14 bytes
 * a face, 7 per triangle of a quad mesh). It borrows the meshes' positions and faces. */
#ifndef LC_ACCEL_SHAFT_H
#define LC_ACCEL_SHAFT_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "accel/accel.h"
#include "core/vec.h"
#include "lucerna/status.h"

typedef struct lc_shaft lc_shaft;

enum { LC_SHAFT_REGION_MAX = 16 }; /* points of a region polygon, at most */

/* Builds the hierarchy over meshes[0 .. mesh_count) (index = the accelerator's mesh index).
 * The meshes' arrays are borrowed: they must outlive the shaft and not change. Returns LC_OK,
 * LC_ERROR_INVALID (a face index out of range, a NULL array) or LC_ERROR_NOMEM.
 * Thread safety: independent calls are safe. */
lc_status lc_shaft_create(const lc_accel_mesh *meshes, uint32_t mesh_count, lc_shaft **out,
                          lc_diag *diag);

/* Frees the structure (NULL is ignored). */
void lc_shaft_destroy(lc_shaft *shaft);

/* Bytes the structure keeps (nodes and face indices; the borrowed meshes not counted). */
size_t lc_shaft_memory_bytes(const lc_shaft *shaft);

/* True when provably no face blocks any segment from origins[i] to a point of its region,
 * the convex polygon regions[i·region_count .. (i + 1)·region_count) (3 … LC_SHAFT_REGION_MAX
 * points in order around it; origin_count ≥ 1), under the rules of lc_accel_occluded16 with
 * `skip` (may be NULL) and `layer_mask`. All origins are tested in one pass over a shaft
 * holding every segment: the planes of the first origin's pyramid, each moved out over every
 * origin and region point. False whenever that cannot be shown, including bad input.
 * Thread safety: safe concurrently. */
bool lc_shaft_clear(const lc_shaft *shaft, const lc_vec3 *origins, uint32_t origin_count,
                    const lc_vec3 *regions, uint32_t region_count, const lc_accel_skip *skip,
                    uint32_t layer_mask);

#endif
