/* SPDX-License-Identifier: MIT */
/* Mesh files through assimp: OBJ, PLY, STL, glTF/GLB, FBX and whatever else assimp reads. */
#ifndef LC_GEOM_IMPORT_H
#define LC_GEOM_IMPORT_H

#include "geom/mesh.h"

/* Reads every mesh of the file into one object-space lc_mesh (call lc_mesh_finalize next):
 *   - each mesh instance of the node tree with its node transforms applied;
 *   - the axis conversion of Blender's own importer defaults: OBJ and glTF are Y-up and map
 *     (x, y, z) → (x, −z, y); FBX follows its UpAxis setting (Y-up likewise); STL, PLY and
 *     the rest are taken as Z-up;
 *   - within a mesh instance, vertices at bit-identical positions are welded (Blender's OBJ
 *     and STL importers share vertices by position/index; assimp does not), so smooth
 *     shading works;
 *   - triangles and quads are kept, n-gons fanned from their first vertex, points and lines
 *     dropped; a file without a face is an error;
 *   - OFF files are refused, and PLY headers checked, before assimp sees them;
 *   - assimp runs in a forked child process that sends the mesh back through a pipe, so a
 *     crash of assimp on a damaged file, or a read that takes over 120 s, is an error here,
 *     never a crash or hang of the caller.
 * Errors (message only; the caller adds file:line:col): LC_ERROR_IO when the file cannot be
 * opened (or pipe/fork fail), LC_ERROR_INVALID when assimp cannot import it, crashes or hangs
 * on it, or a coordinate is NaN or infinite, LC_ERROR_NOMEM. `out` is empty on error.
 * Thread safety: safe concurrently (each import is its own process). */
lc_status lc_mesh_import_file(const char *path, lc_mesh *out, lc_diag *diag);

#endif
