/* SPDX-License-Identifier: MIT */
/* Mesh import through assimp from small files written here. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "geom/import.h"

static char dir[256];

static const char *write_file(const char *name, const void *data, size_t size)
{
    static char path[512];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *f = fopen(path, "wb");
    if (f) {
        fwrite(data, 1, size, f);
        fclose(f);
    }
    return path;
}

static const char *write_text(const char *name, const char *text)
{
    return write_file(name, text, strlen(text));
}

static lc_status import(const char *path, lc_mesh *m, lc_diag *d)
{
    lc_diag_init(d);
    return lc_mesh_import_file(path, m, d);
}

static int has_vertex(const lc_mesh *m, float x, float y, float z)
{
    for (uint32_t i = 0; i < m->vertex_count; i++) {
        const float *p = m->positions + 3 * i;
        if (fabsf(p[0] - x) < 1e-6f && fabsf(p[1] - y) < 1e-6f && fabsf(p[2] - z) < 1e-6f)
            return 1;
    }
    return 0;
}

static void test_obj(void)
{
    lc_mesh m;
    lc_diag d;
    /* A Y-up OBJ floor quad (y = 0) becomes the z = 0 plane: (x, y, z) → (x, −z, y). */
    const char *p = write_text("quad.obj", "# quad\nv -1 0 1\nv 1 0 1\nv 1 0 -1\nv -1 0 -1\n"
                                           "f 1 2 3 4\n");
    CHECK(import(p, &m, &d) == LC_OK);
    CHECK(m.vertex_count == 4);
    CHECK(m.face_count == 1);
    CHECK(m.face_count == 1 && lc_mesh_face_is_quad(&m, 0));
    CHECK(has_vertex(&m, -1, -1, 0));
    CHECK(has_vertex(&m, 1, 1, 0));
    lc_mat4 id = lc_mat4_identity();
    CHECK(lc_mesh_finalize(&m, &id, false, &d) == LC_OK);
    CHECK_NEAR(m.face_normals[2], 1, 1e-7); /* the OBJ's +Y normal is Blender's +Z */
    lc_mesh_free(&m);

    /* two objects, a triangle and a pentagon (fanned into 3 triangles), merged */
    p = write_text("two.obj", "o A\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"
                              "o B\nv 5 0 0\nv 6 0 0\nv 7 1 0\nv 6 2 0\nv 5 1 0\n"
                              "f 4 5 6 7 8\n");
    CHECK(import(p, &m, &d) == LC_OK);
    CHECK(m.vertex_count == 8);
    CHECK(m.face_count == 4);
    int quads = 0;
    for (uint32_t f = 0; f < m.face_count; f++)
        quads += lc_mesh_face_is_quad(&m, f);
    CHECK(quads == 0);
    CHECK(has_vertex(&m, 7, 0, 1));
    lc_mesh_free(&m);

    /* shared vertices stay shared (welded), so smooth normals interpolate */
    p = write_text("strip.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 0 -1\nv 1 0 -1\nv 2 0 -1\n"
                                "f 1 2 5 4\nf 2 3 6 5\n");
    CHECK(import(p, &m, &d) == LC_OK);
    CHECK(m.vertex_count == 6);
    CHECK(m.face_count == 2);
    lc_mesh_free(&m);
}

static void test_ply_stl(void)
{
    lc_mesh m;
    lc_diag d;
    const char *p = write_text("mix.ply",
                               "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\n"
                               "property float y\nproperty float z\nelement face 2\n"
                               "property list uchar int vertex_indices\nend_header\n"
                               "0 0 0\n1 0 0\n1 1 0\n0 1 0\n2 0 0\n4 0 1 2 3\n3 1 4 2\n");
    CHECK(import(p, &m, &d) == LC_OK);
    CHECK(m.vertex_count == 5);
    CHECK(m.face_count == 2);
    CHECK(m.face_count == 2 && lc_mesh_face_is_quad(&m, 0) && !lc_mesh_face_is_quad(&m, 1));
    CHECK(has_vertex(&m, 2, 0, 0)); /* PLY is Z-up: no axis change */
    lc_mesh_free(&m);

    /* two STL triangles sharing an edge: the 6 corners weld into 4 vertices */
    p = write_text("two.stl", "solid t\n"
                              "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                              "vertex 1 1 0\nendloop\nendfacet\n"
                              "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 1 0\n"
                              "vertex 0 1 3\nendloop\nendfacet\nendsolid t\n");
    CHECK(import(p, &m, &d) == LC_OK);
    CHECK(m.vertex_count == 4);
    CHECK(m.face_count == 2);
    CHECK(has_vertex(&m, 0, 1, 3));
    lc_mesh_free(&m);

    /* binary STL with a NaN coordinate: rejected */
    unsigned char buf[84 + 50];
    memset(buf, 0, sizeof buf);
    uint32_t one = 1;
    memcpy(buf + 80, &one, 4);
    float tri[12] = {0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0};
    tri[7] = NAN;
    memcpy(buf + 84, tri, sizeof tri);
    p = write_file("nan.stl", buf, sizeof buf);
    CHECK(import(p, &m, &d) == LC_ERROR_INVALID);
    CHECK_STR_CONTAINS(d.message, "non-finite");
    CHECK(m.positions == NULL);
}

/* glTF: node transforms apply (a parent scale 2 and a child translation), and Y-up maps to
 * Blender's Z-up: (x, y, z) → (x, −z, y). */
static void test_gltf(void)
{
    lc_mesh m;
    lc_diag d;
    const char *p = write_text(
        "tri.gltf",
        "{\"asset\":{\"version\":\"2.0\"},\"scene\":0,\"scenes\":[{\"nodes\":[0]}],"
        "\"nodes\":[{\"scale\":[2,2,2],\"children\":[1]},"
        "{\"translation\":[10,0,3],\"mesh\":0}],"
        "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0}}]}],"
        "\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":3,"
        "\"type\":\"VEC3\",\"min\":[0,0,0],\"max\":[1,1,0]}],"
        "\"bufferViews\":[{\"buffer\":0,\"byteLength\":36}],"
        "\"buffers\":[{\"byteLength\":36,\"uri\":\"data:application/octet-stream;base64,"
        "AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA\"}]}");
    CHECK(import(p, &m, &d) == LC_OK);
    CHECK(m.vertex_count == 3);
    CHECK(m.face_count == 1);
    /* glTF points 2·((0,0,0), (1,0,0), (0,1,0)) + 2·(10, 0, 3) */
    CHECK(has_vertex(&m, 20, -6, 0));
    CHECK(has_vertex(&m, 22, -6, 0));
    CHECK(has_vertex(&m, 20, -6, 2));
    lc_mesh_free(&m);
}

static void test_errors_and_empty(void)
{
    lc_mesh m;
    lc_diag d;
    char missing[512];
    snprintf(missing, sizeof missing, "%s/none.obj", dir);
    CHECK(import(missing, &m, &d) == LC_ERROR_IO);
    CHECK_STR_CONTAINS(d.message, "none.obj");
    const char *p = write_text("junk.xyz", "this is not a mesh\n");
    CHECK(import(p, &m, &d) == LC_ERROR_INVALID);
    CHECK_STR_CONTAINS(d.message, "junk.xyz");
    /* text that is no mesh at all, under a mesh extension: an error, not an empty mesh */
    p = write_text("garbage.obj", "this is not a mesh\nat all\n");
    CHECK(import(p, &m, &d) == LC_ERROR_INVALID);
    CHECK_STR_CONTAINS(d.message, "no faces");
    /* an OBJ with vertices but no faces: nothing to render, an error too */
    p = write_text("points.obj", "v 0 0 0\nv 1 0 0\n");
    CHECK(import(p, &m, &d) == LC_ERROR_INVALID);
    CHECK_STR_CONTAINS(d.message, "no faces");
}

int main(void)
{
    snprintf(dir, sizeof dir, "/tmp/lc_geom_import_XXXXXX");
    if (!mkdtemp(dir)) {
        perror("mkdtemp");
        return 1;
    }
    test_obj();
    test_ply_stl();
    test_gltf();
    test_errors_and_empty();
    const char *names[] = {"quad.obj", "two.obj", "strip.obj", "mix.ply", "two.stl",
                           "nan.stl", "junk.xyz", "points.obj", "tri.gltf"};
    for (size_t i = 0; i < sizeof names / sizeof *names; i++) {
        char path[512];
        snprintf(path, sizeof path, "%s/%s", dir, names[i]);
        remove(path);
    }
    rmdir(dir);
    return lc_check_finish();
}
