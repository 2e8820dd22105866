/* SPDX-License-Identifier: MIT */
/* Fuzz target: mesh import through assimp (lc_mesh_import_file), then lc_mesh_finalize.
 * assimp picks its importer by the file name's extension, so byte 0 chooses it. */
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "fuzz.h"
#include "geom/import.h"
#include "geom/mesh.h"

static const char target[] = "fuzz_mesh";

static const char *const extensions[] = {"obj", "ply", "stl", "gltf", "fbx", "off"};
enum { EXTENSION_COUNT = sizeof extensions / sizeof extensions[0] };

const char *lc_fuzz_mesh_extension(uint8_t first_byte)
{
    return extensions[first_byte % EXTENSION_COUNT];
}

/* One private folder per process, removed at exit. */
static char folder[256];
static char file[sizeof folder + 16];

static void remove_folder(void)
{
    if (file[0])
        remove(file);
    if (folder[0])
        rmdir(folder);
}

static bool make_folder(void)
{
    if (folder[0])
        return true;
    const char *tmp = getenv("TMPDIR");
    snprintf(folder, sizeof folder, "%s/lc-fuzz-mesh-XXXXXX", tmp && tmp[0] ? tmp : "/tmp");
    if (!mkdtemp(folder)) {
        folder[0] = '\0';
        return false;
    }
    atexit(remove_folder);
    return true;
}

static bool all_finite(const float *v, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (!isfinite(v[i]))
            return false;
    return true;
}

/* An imported mesh has faces, indices in range and finite positions; finalizing it with the
 * identity succeeds and gives finite normals. */
static void check_mesh(lc_mesh *m, bool smooth)
{
    if (m->vertex_count == 0 || m->face_count == 0 || !m->positions || !m->faces)
        lc_fuzz_violation(target, "an imported mesh without vertices or faces");
    for (size_t i = 0; i < 4 * (size_t)m->face_count; i++)
        if (m->faces[i] >= m->vertex_count)
            lc_fuzz_violation(target, "a face index out of range");
    if (!all_finite(m->positions, 3 * (size_t)m->vertex_count))
        lc_fuzz_violation(target, "a non-finite imported position");
    lc_mat4 identity = lc_mat4_identity();
    lc_diag diag;
    lc_diag_init(&diag);
    lc_status st = lc_mesh_finalize(m, &identity, smooth, &diag);
    if (st == LC_ERROR_NOMEM)
        return;
    if (st != LC_OK)
        lc_fuzz_violation(target, "lc_mesh_finalize failed on an imported mesh");
    if (!m->face_normals || !all_finite(m->face_normals, 3 * (size_t)m->face_count))
        lc_fuzz_violation(target, "non-finite face normals");
    if (smooth && (!m->normals || !all_finite(m->normals, 3 * (size_t)m->vertex_count) ||
                   !isfinite(m->smooth_threshold)))
        lc_fuzz_violation(target, "non-finite vertex normals or phong threshold");
}

int lc_fuzz_mesh(const uint8_t *data, size_t size)
{
    if (size < 1 || !make_folder())
        return (int)LC_OK;
    snprintf(file, sizeof file, "%s/in.%s", folder, lc_fuzz_mesh_extension(data[0]));
    bool smooth = data[0] >= 128;
    FILE *f = fopen(file, "wb");
    if (!f)
        return (int)LC_ERROR_IO;
    bool written = fwrite(data + 1, 1, size - 1, f) == size - 1;
    if (fclose(f) != 0 || !written) {
        remove(file);
        return (int)LC_ERROR_IO;
    }
    lc_mesh m;
    lc_diag diag;
    lc_diag_init(&diag);
    lc_status st = lc_mesh_import_file(file, &m, &diag);
    if (st == LC_OK) {
        check_mesh(&m, smooth);
    } else {
        if (st != LC_ERROR_INVALID && st != LC_ERROR_NOMEM)
            lc_fuzz_violation(target, "an import failed with a status other than invalid or "
                                      "out of memory");
        if (!diag.message[0])
            lc_fuzz_violation(target, "a failed import left no message");
        if (m.positions || m.faces || m.vertex_count || m.face_count)
            lc_fuzz_violation(target, "a failed import left a mesh");
    }
    lc_mesh_free(&m);
    remove(file);
    return (int)st;
}

#ifdef LC_FUZZ_MAIN
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    lc_fuzz_mesh(data, size);
    return 0;
}
#endif
