/* SPDX-License-Identifier: MIT */
/* Object transforms: Blender's XYZ Euler rotation, T·R·S, look_at, affine inverse and the
 * normal matrix. All functions are pure (thread safe) and work on lc_mat4 (column-major,
 * m[col][row], points transform as m·(x, y, z, 1)). */
#ifndef LC_GEOM_TRANSFORM_H
#define LC_GEOM_TRANSFORM_H

#include <stdbool.h>

#include "core/vec.h"
#include "lucerna/status.h"

/* Distance of the unit view direction from ±Z below which look_at keeps local +Y = world +Y. */
#define LC_TRANSFORM_LOOK_AT_POLE_EPS 1e-6

/* Blender's XYZ Euler: Rz(c)·Ry(b)·Rx(a) (X applied first), as `eulO_to_mat3` with
 * EULER_ORDER_XYZ. Angles in radians. */
lc_mat4 lc_transform_euler_xyz(lc_vec3 rotation_euler);

/* world_from_object = T·R·S (Blender `loc_eul_size_to_mat4`). `rotation` supplies the upper
 * 3×3; its translation is ignored. */
lc_mat4 lc_transform_compose(lc_vec3 location, const lc_mat4 *rotation, lc_vec3 scale);

/* The rotation whose local −Z points from `location` to `target` and whose local +Y lies in
 * the plane of that direction and world +Z, on the +Z side. When the unit direction is within
 * LC_TRANSFORM_LOOK_AT_POLE_EPS of ±Z, local +Y is world +Y (looking straight down is the
 * identity). Fails with LC_ERROR_INVALID when location == target or either is not finite. */
lc_status lc_transform_look_at(lc_vec3 location, lc_vec3 target, lc_mat4 *rotation,
                               lc_diag *diag);

/* Inverse of an affine matrix (last row 0 0 0 1). Returns false (and leaves *out untouched)
 * when the 3×3 part is singular or not finite. */
bool lc_transform_inverse(const lc_mat4 *m, lc_mat4 *out);

/* The normal matrix of m: inverse transpose of its 3×3 part, no translation. Returns false
 * when m is singular. Apply with lc_transform_normal. */
bool lc_transform_normal_matrix(const lc_mat4 *m, lc_mat4 *out);

/* normal_matrix · n, normalised (the zero vector stays zero). */
lc_vec3 lc_transform_normal(const lc_mat4 *normal_matrix, lc_vec3 n);

/* Determinant of the 3×3 part (negative for a mirroring transform). */
double lc_transform_det3(const lc_mat4 *m);

#endif
