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
 *     dropped; a file without faces gives an empty mesh (0 vertices, 0 faces).
 * Errors (message only; the caller adds file:line:col): LC_ERROR_IO when the file cannot be
 * opened, LC_ERROR_INVALID when assimp cannot import it or a coordinate is NaN or infinite,
 * LC_ERROR_NOMEM. `out` is empty on error. Thread safety: assimp's last-error string is
 * global, so concurrent failing imports may report each other's message. */
lc_status lc_mesh_import_file(const char *path, lc_mesh *out, lc_diag *diag);

#endif
