/* SPDX-License-Identifier: MIT */
#include "geom/mesh.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/alloc.h"
#include "core/diag.h"
#include "geom/transform.h"

#define LC_GEOM_PI 3.14159265358979323846

void lc_mesh_free(lc_mesh *mesh)
{
    if (!mesh)
        return;
    free(mesh->positions);
    free(mesh->normals);
    free(mesh->faces);
    free(mesh->face_normals);
    memset(mesh, 0, sizeof *mesh);
}

lc_status lc_mesh_alloc(lc_mesh *mesh, uint32_t vertex_count, uint32_t face_count,
                        lc_diag *diag)
{
    memset(mesh, 0, sizeof *mesh);
    /* calloc(0) may return NULL; allocate at least one element so NULL means failure. */
    mesh->positions = lc_alloc_big_zeroed((size_t)vertex_count * 3 + 1, sizeof(float));
    mesh->faces = lc_alloc_big_zeroed((size_t)face_count * 4 + 1, sizeof(uint32_t));
    if (!mesh->positions || !mesh->faces) {
        lc_mesh_free(mesh);
        return lc_diag_set(diag, LC_ERROR_NOMEM, NULL, 0, 0, NULL,
                           "out of memory for a mesh of %u vertices and %u faces",
                           (unsigned)vertex_count, (unsigned)face_count);
    }
    mesh->vertex_count = vertex_count;
    mesh->face_count = face_count;
    return LC_OK;
}

static void set_bad(uint32_t *bad_face, uint32_t *bad_corner, uint32_t face, uint32_t corner)
{
    if (bad_face)
        *bad_face = face;
    if (bad_corner)
        *bad_corner = corner;
}

lc_status lc_mesh_from_polygons(const lc_polygons *in, lc_mesh *out, uint32_t *bad_face,
                                uint32_t *bad_corner, lc_diag *diag)
{
    memset(out, 0, sizeof *out);
    for (uint32_t v = 0; v < in->vertex_count; v++)
        for (int k = 0; k < 3; k++)
            if (!isfinite(in->positions[3 * v + k])) {
                set_bad(bad_face, bad_corner, UINT32_MAX, v);
                return lc_diag_set(diag, LC_ERROR_INVALID, NULL, 0, 0, NULL,
                                   "vertex %u has a non-finite coordinate", (unsigned)v);
            }
    /* Validate and count the output faces (an n-gon becomes n − 2 triangles). */
    uint64_t out_faces = 0, offset = 0;
    for (uint32_t f = 0; f < in->face_count; f++) {
        uint32_t n = in->face_sizes[f];
        if (n < 3) {
            set_bad(bad_face, bad_corner, f, UINT32_MAX);
            return lc_diag_set(diag, LC_ERROR_INVALID, NULL, 0, 0, NULL,
                               "face %u has %u vertices; expected at least 3", (unsigned)f,
                               (unsigned)n);
        }
        for (uint32_t c = 0; c < n; c++) {
            int64_t i = in->indices[offset + c];
            if (i < 0 || i >= (int64_t)in->vertex_count) {
                set_bad(bad_face, bad_corner, f, c);
                return lc_diag_set(diag, LC_ERROR_INVALID, NULL, 0, 0, NULL,
                                   "face %u: vertex index %lld is out of range 0..%lld",
                                   (unsigned)f, (long long)i,
                                   (long long)in->vertex_count - 1);
            }
        }
        offset += n;
        out_faces += n <= 4 ? 1 : n - 2;
    }
    if (out_faces > UINT32_MAX / 4)
        return lc_diag_set(diag, LC_ERROR_INVALID, NULL, 0, 0, NULL, "too many faces");
    lc_status st = lc_mesh_alloc(out, in->vertex_count, (uint32_t)out_faces, diag);
    if (st != LC_OK)
        return st;
    memcpy(out->positions, in->positions, (size_t)in->vertex_count * 3 * sizeof(float));
    uint32_t *dst = out->faces;
    offset = 0;
    for (uint32_t f = 0; f < in->face_count; f++) {
        uint32_t n = in->face_sizes[f];
        const int64_t *idx = in->indices + offset;
        if (n <= 4) {
            dst[0] = (uint32_t)idx[0];
            dst[1] = (uint32_t)idx[1];
            dst[2] = (uint32_t)idx[2];
            dst[3] = (uint32_t)idx[n == 4 ? 3 : 2];
            dst += 4;
        } else {
            for (uint32_t k = 1; k + 1 < n; k++) {
                dst[0] = (uint32_t)idx[0];
                dst[1] = (uint32_t)idx[k];
                dst[2] = dst[3] = (uint32_t)idx[k + 1];
                dst += 4;
            }
        }
        offset += n;
    }
    return LC_OK;
}

lc_status lc_mesh_append(lc_mesh *dst, const lc_mesh *src, lc_diag *diag)
{
    uint64_t nv = (uint64_t)dst->vertex_count + src->vertex_count;
    uint64_t nf = (uint64_t)dst->face_count + src->face_count;
    if (nv > UINT32_MAX / 3 || nf > UINT32_MAX / 4)
        return lc_diag_set(diag, LC_ERROR_INVALID, NULL, 0, 0, NULL,
                           "mesh too large: %llu vertices, %llu faces", (unsigned long long)nv,
                           (unsigned long long)nf);
    float *p = realloc(dst->positions, (size_t)(nv * 3 + 1) * sizeof(float));
    if (!p)
        return lc_diag_set(diag, LC_ERROR_NOMEM, NULL, 0, 0, NULL, "out of memory");
    dst->positions = p;
    uint32_t *f = realloc(dst->faces, (size_t)(nf * 4 + 1) * sizeof(uint32_t));
    if (!f)
        return lc_diag_set(diag, LC_ERROR_NOMEM, NULL, 0, 0, NULL, "out of memory");
    dst->faces = f;
    memcpy(dst->positions + (size_t)dst->vertex_count * 3, src->positions,
           (size_t)src->vertex_count * 3 * sizeof(float));
    for (size_t i = 0; i < (size_t)src->face_count * 4; i++)
        dst->faces[(size_t)dst->face_count * 4 + i] = src->faces[i] + dst->vertex_count;
    dst->vertex_count = (uint32_t)nv;
    dst->face_count = (uint32_t)nf;
    return LC_OK;
}

/* Double-precision helpers: positions may be huge, and products must not overflow to Inf. */
typedef struct { double x, y, z; } dvec3;

static dvec3 dv_load(const float *p) { dvec3 r = {p[0], p[1], p[2]}; return r; }
static dvec3 dv_sub(dvec3 a, dvec3 b) { dvec3 r = {a.x - b.x, a.y - b.y, a.z - b.z}; return r; }
static dvec3 dv_cross(dvec3 a, dvec3 b)
{
    dvec3 r = {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
    return r;
}
static double dv_dot(dvec3 a, dvec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
/* Unit vector, or zero for a zero or non-finite length (Blender `normalize_v3`). */
static dvec3 dv_normalize(dvec3 a)
{
    double len = sqrt(dv_dot(a, a));
    dvec3 zero = {0, 0, 0};
    if (!(len > 0.0) || !isfinite(len))
        return zero;
    dvec3 r = {a.x / len, a.y / len, a.z / len};
    return r;
}
/* Blender `saacos`: acos clamped to [−1, 1]. */
static double saacos(double x) { return x <= -1.0 ? LC_GEOM_PI : (x >= 1.0 ? 0.0 : acos(x)); }

/* Face normal as BI: `normal_tri_v3` = (v1 − v2) × (v2 − v3); `normal_quad_v3` =
 * (v1 − v3) × (v2 − v4). Both are outward for counter-clockwise (right-handed) order. */
static dvec3 face_normal(const lc_mesh *m, uint32_t f)
{
    const uint32_t *v = m->faces + 4 * (size_t)f;
    dvec3 p1 = dv_load(m->positions + 3 * (size_t)v[0]);
    dvec3 p2 = dv_load(m->positions + 3 * (size_t)v[1]);
    dvec3 p3 = dv_load(m->positions + 3 * (size_t)v[2]);
    if (v[3] != v[2]) {
        dvec3 p4 = dv_load(m->positions + 3 * (size_t)v[3]);
        return dv_normalize(dv_cross(dv_sub(p1, p3), dv_sub(p2, p4)));
    }
    return dv_normalize(dv_cross(dv_sub(p1, p2), dv_sub(p2, p3)));
}

/* BI `calc_vertexnormals`: each corner adds the face normal weighted by the corner angle
 * acos(−e_in·e_out) of the normalised incoming and outgoing edges. A zero-length edge
 * normalises to zero and so weighs π/2, as in BI; zero-area faces add nothing. */
static void vertex_normals(const lc_mesh *m, double *acc, double *plain)
{
    for (uint32_t f = 0; f < m->face_count; f++) {
        const float *fn = m->face_normals + 3 * (size_t)f;
        if (fn[0] == 0.0f && fn[1] == 0.0f && fn[2] == 0.0f)
            continue;
        const uint32_t *v = m->faces + 4 * (size_t)f;
        int n = v[3] != v[2] ? 4 : 3;
        dvec3 edge[4]; /* edge[k] = p(k+1) − p(k), normalised */
        for (int k = 0; k < n; k++)
            edge[k] = dv_normalize(dv_sub(dv_load(m->positions + 3 * (size_t)v[(k + 1) % n]),
                                          dv_load(m->positions + 3 * (size_t)v[k])));
        for (int k = 0; k < n; k++) {
            double w = saacos(-dv_dot(edge[(k + n - 1) % n], edge[k]));
            double *a = acc + 3 * (size_t)v[k], *p = plain + 3 * (size_t)v[k];
            for (int c = 0; c < 3; c++) {
                a[c] += w * fn[c];
                p[c] += fn[c];
            }
        }
    }
}

float lc_mesh_phong_threshold(const lc_mesh *m)
{
    /* `set_phong_threshold` sums in float; with thousands of corners near 1 that sum drifts
     * by ~1e-5, which t = sqrt(1 − avg²) amplifies by avg/t (~16 for a 32×16 sphere). The
     * drift depends on BI's face order, which we do not reproduce, so sum in double. */
    double thresh = 0.0;
    int tot = 0;
    for (uint32_t f = 0; f < m->face_count; f++) {
        const uint32_t *v = m->faces + 4 * (size_t)f;
        const float *fn = m->face_normals + 3 * (size_t)f;
        int n = v[3] != v[2] ? 4 : 3;
        for (int k = 0; k < n; k++) {
            const float *vn = m->normals + 3 * (size_t)v[k];
            float dot = fabsf(fn[0] * vn[0] + fn[1] * vn[1] + fn[2] * vn[2]);
            if (dot > 0.9f) {
                thresh += dot;
                tot++;
            }
        }
    }
    if (tot == 0)
        return 0.0f;
    thresh /= tot;
    /* cos(π/2 − acos(avg)) = sqrt(1 − avg²) */
    return (float)cos(0.5 * LC_GEOM_PI - saacos(thresh));
}

/* face_normals from the current positions (allocated here). */
static lc_status fill_face_normals(lc_mesh *m, lc_diag *diag)
{
    free(m->face_normals);
    m->face_normals = lc_alloc_big(((size_t)m->face_count * 3 + 1) * sizeof(float));
    if (!m->face_normals)
        return lc_diag_set(diag, LC_ERROR_NOMEM, NULL, 0, 0, NULL, "out of memory");
    for (uint32_t f = 0; f < m->face_count; f++) {
        dvec3 n = face_normal(m, f);
        float *fn = m->face_normals + 3 * (size_t)f;
        fn[0] = (float)n.x, fn[1] = (float)n.y, fn[2] = (float)n.z;
    }
    return LC_OK;
}

/* Unit angle-weighted vertex normals of the current positions and face_normals into `out`
 * (3 floats per vertex). */
static lc_status fill_vertex_normals(const lc_mesh *m, float *out, lc_diag *diag)
{
    double *acc = lc_alloc_big_zeroed((size_t)m->vertex_count * 6 + 1, sizeof(double));
    if (!acc)
        return lc_diag_set(diag, LC_ERROR_NOMEM, NULL, 0, 0, NULL, "out of memory");
    double *plain = acc + (size_t)m->vertex_count * 3;
    vertex_normals(m, acc, plain);
    for (uint32_t i = 0; i < m->vertex_count; i++) {
        dvec3 a = {acc[3 * (size_t)i], acc[3 * (size_t)i + 1], acc[3 * (size_t)i + 2]};
        dvec3 n = dv_normalize(a);
        if (n.x == 0.0 && n.y == 0.0 && n.z == 0.0) {
            dvec3 b = {plain[3 * (size_t)i], plain[3 * (size_t)i + 1], plain[3 * (size_t)i + 2]};
            n = dv_normalize(b);
            if (n.x == 0.0 && n.y == 0.0 && n.z == 0.0)
                n.z = 1.0;
        }
        float *vn = out + 3 * (size_t)i;
        vn[0] = (float)n.x, vn[1] = (float)n.y, vn[2] = (float)n.z;
    }
    free(acc);
    return LC_OK;
}

lc_status lc_mesh_finalize(lc_mesh *m, const lc_mat4 *world_from_object, bool smooth,
                           lc_diag *diag)
{
    return lc_mesh_finalize_normals(m, world_from_object, smooth, LC_MESH_NORMALS_RENDER_SPACE,
                                    diag);
}

lc_status lc_mesh_finalize_normals(lc_mesh *m, const lc_mat4 *world_from_object, bool smooth,
                                   lc_mesh_normals mode, lc_diag *diag)
{
    double det = lc_transform_det3(world_from_object);
    if (det == 0.0 || !isfinite(det))
        return lc_diag_set(diag, LC_ERROR_INVALID, NULL, 0, 0, NULL,
                           "object transform is singular (a scale component is 0)");
    free(m->normals);
    m->normals = NULL;
    float *stored = NULL; /* object-space vertex normals, as Blender stores them */
    if (smooth && mode == LC_MESH_NORMALS_STORED) {
        stored = lc_alloc_big(((size_t)m->vertex_count * 3 + 1) * sizeof(float));
        lc_status st = stored ? fill_face_normals(m, diag)
                              : lc_diag_set(diag, LC_ERROR_NOMEM, NULL, 0, 0, NULL, "out of memory");
        if (st == LC_OK)
            st = fill_vertex_normals(m, stored, diag);
        if (st != LC_OK) {
            free(stored);
            return st;
        }
        /* MVert.no is a short vector: normal_float_to_short_v3 truncates n·32767, and
         * normal_short_to_float_v3 reads it back as s / 32767. */
        for (size_t i = 0; i < (size_t)m->vertex_count * 3; i++)
            stored[i] = (float)(short)(stored[i] * 32767.0f) * (1.0f / 32767.0f);
    }
    for (uint32_t i = 0; i < m->vertex_count; i++) {
        float *p = m->positions + 3 * (size_t)i;
        lc_vec3 w = lc_mat4_point(world_from_object, lc_v3(p[0], p[1], p[2]));
        if (!isfinite(w.x) || !isfinite(w.y) || !isfinite(w.z)) {
            free(stored);
            return lc_diag_set(diag, LC_ERROR_INVALID, NULL, 0, 0, NULL,
                               "vertex %u is not finite in world space", (unsigned)i);
        }
        p[0] = w.x, p[1] = w.y, p[2] = w.z;
    }
    if (det < 0.0) {
        /* A mirror flips the winding; reverse each face (v1 v4 v3 v2, triangle v1 v3 v2) so
         * the right-hand rule still gives the outward side. */
        for (uint32_t f = 0; f < m->face_count; f++) {
            uint32_t *v = m->faces + 4 * (size_t)f;
            if (v[3] != v[2]) {
                uint32_t t = v[1];
                v[1] = v[3];
                v[3] = t;
            } else {
                uint32_t t = v[1];
                v[1] = v[2];
                v[2] = v[3] = t;
            }
        }
    }
    lc_status st = fill_face_normals(m, diag);
    m->smooth = smooth;
    m->smooth_threshold = 0.0f;
    if (st != LC_OK || !smooth) {
        free(stored);
        return st;
    }
    if (stored) {
        /* BI's init_render_mesh: the stored normal times the normal matrix (the inverse
         * transpose), normalised in float; outward stays outward under a mirror too. */
        lc_mat4 nm;
        if (!lc_transform_normal_matrix(world_from_object, &nm)) {
            free(stored);
            return lc_diag_set(diag, LC_ERROR_INVALID, NULL, 0, 0, NULL,
                               "object transform is singular (a scale component is 0)");
        }
        for (uint32_t i = 0; i < m->vertex_count; i++) {
            float *vn = stored + 3 * (size_t)i;
            lc_vec3 n = lc_mat4_dir(&nm, lc_v3(vn[0], vn[1], vn[2]));
            float len = sqrtf(n.x * n.x + n.y * n.y + n.z * n.z);
            if (len > 0.0f && isfinite(len))
                n = lc_v3(n.x / len, n.y / len, n.z / len);
            vn[0] = n.x, vn[1] = n.y, vn[2] = n.z;
        }
        m->normals = stored;
    } else {
        m->normals = lc_alloc_big(((size_t)m->vertex_count * 3 + 1) * sizeof(float));
        if (!m->normals)
            return lc_diag_set(diag, LC_ERROR_NOMEM, NULL, 0, 0, NULL, "out of memory");
        st = fill_vertex_normals(m, m->normals, diag);
        if (st != LC_OK) {
            free(m->normals);
            m->normals = NULL;
            return st;
        }
    }
    m->smooth_threshold = lc_mesh_phong_threshold(m);
    return LC_OK;
}
