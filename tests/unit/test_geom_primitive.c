/* SPDX-License-Identifier: MIT */
/* Primitives: counts, positions, orientation and closedness of Blender 2.79's operators. */
#include <math.h>
#include <stdlib.h>

#include "check.h"
#include "geom/mesh.h"
#include "geom/primitive.h"

#define PI 3.14159265358979323846

static const float *pos(const lc_mesh *m, uint32_t i) { return m->positions + 3 * (size_t)i; }

static int count_triangles(const lc_mesh *m)
{
    int n = 0;
    for (uint32_t f = 0; f < m->face_count; f++)
        n += !lc_mesh_face_is_quad(m, f);
    return n;
}

static lc_mesh build(lc_primitive p)
{
    lc_mesh m;
    lc_diag d;
    lc_diag_init(&d);
    CHECK(lc_primitive_build(&p, &m, &d) == LC_OK);
    lc_mat4 id = lc_mat4_identity();
    CHECK(lc_mesh_finalize(&m, &id, false, &d) == LC_OK);
    return m;
}

/* Every face's normal points away from the origin (convex primitives centred there) and is
 * unit length; indices are in range. */
static void check_outward(const lc_mesh *m)
{
    int bad = 0;
    for (uint32_t f = 0; f < m->face_count; f++) {
        const uint32_t *v = m->faces + 4 * f;
        int n = lc_mesh_face_is_quad(m, f) ? 4 : 3;
        double c[3] = {0, 0, 0};
        for (int k = 0; k < n; k++) {
            if (v[k] >= m->vertex_count) { bad++; continue; }
            for (int a = 0; a < 3; a++) c[a] += pos(m, v[k])[a] / n;
        }
        const float *fn = m->face_normals + 3 * f;
        double len = sqrt(fn[0] * fn[0] + fn[1] * fn[1] + fn[2] * fn[2]);
        if (fabs(len - 1.0) > 1e-5 || fn[0] * c[0] + fn[1] * c[1] + fn[2] * c[2] <= 0.0)
            bad++;
    }
    CHECK(bad == 0);
}

static int cmp_u64(const void *a, const void *b)
{
    uint64_t x = *(const uint64_t *)a, y = *(const uint64_t *)b;
    return x < y ? -1 : x > y;
}

/* Closed, consistently oriented surface: every directed edge appears once and its reverse
 * once; V − E + F = 2 for a sphere-like surface. */
static void check_closed(const lc_mesh *m)
{
    size_t cap = 4 * (size_t)m->face_count, n = 0;
    uint64_t *e = malloc(cap * sizeof *e);
    for (uint32_t f = 0; f < m->face_count; f++) {
        const uint32_t *v = m->faces + 4 * f;
        int k = lc_mesh_face_is_quad(m, f) ? 4 : 3;
        for (int i = 0; i < k; i++)
            e[n++] = ((uint64_t)v[i] << 32) | v[(i + 1) % k];
    }
    qsort(e, n, sizeof *e, cmp_u64);
    int dup = 0, unmatched = 0;
    for (size_t i = 0; i + 1 < n; i++)
        dup += e[i] == e[i + 1];
    for (size_t i = 0; i < n; i++) {
        uint64_t r = (e[i] << 32) | (e[i] >> 32);
        if (!bsearch(&r, e, n, sizeof *e, cmp_u64))
            unmatched++;
    }
    CHECK(dup == 0);
    CHECK(unmatched == 0);
    CHECK((long)m->vertex_count - (long)(n / 2) + (long)m->face_count == 2);
    free(e);
}

static void test_uv_sphere(void)
{
    lc_primitive p = lc_primitive_default(LC_PRIMITIVE_UV_SPHERE);
    lc_mesh m = build(p);
    CHECK(m.vertex_count == 482);
    CHECK(m.face_count == 512);
    CHECK(count_triangles(&m) == 64);
    double worst = 0;
    for (uint32_t i = 0; i < m.vertex_count; i++) {
        const float *q = pos(&m, i);
        worst = fmax(worst, fabs(sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]) - 1.0));
    }
    CHECK(worst < 1e-6);
    /* the poles on ±Z, the first meridian at +Y (Blender's profile) */
    CHECK_NEAR(pos(&m, 0)[2], 1, 0);
    CHECK_NEAR(pos(&m, 16)[2], -1, 0);
    CHECK_NEAR(pos(&m, 1)[0], 0, 1e-7);
    CHECK_NEAR(pos(&m, 1)[1], sin(PI / 16), 1e-7);
    CHECK_NEAR(pos(&m, 1)[2], cos(PI / 16), 1e-7);
    /* each triangle touches a pole */
    int pole_tris = 0;
    for (uint32_t f = 0; f < m.face_count; f++)
        if (!lc_mesh_face_is_quad(&m, f)) {
            const uint32_t *v = m.faces + 4 * f;
            pole_tris += v[0] == 0 || v[1] == 0 || v[2] == 0 || v[0] == 16 || v[1] == 16 ||
                         v[2] == 16;
        }
    CHECK(pole_tris == 64);
    check_outward(&m);
    check_closed(&m);
    lc_mesh_free(&m);
    p.segments = 5, p.ring_count = 3, p.size = 2.5f;
    m = build(p);
    CHECK(m.vertex_count == 12);
    CHECK(m.face_count == 15);
    CHECK(count_triangles(&m) == 10);
    CHECK_NEAR(pos(&m, 0)[2], 2.5, 0);
    check_outward(&m);
    check_closed(&m);
    lc_mesh_free(&m);
}

static void test_ico_sphere(void)
{
    lc_primitive p = lc_primitive_default(LC_PRIMITIVE_ICO_SPHERE);
    static const unsigned verts[4] = {12, 42, 162, 642}, faces[4] = {20, 80, 320, 1280};
    for (int s = 1; s <= 4; s++) {
        p.subdivisions = s;
        p.size = 1.5f;
        lc_mesh m = build(p);
        CHECK(m.vertex_count == verts[s - 1]);
        CHECK(m.face_count == faces[s - 1]);
        CHECK(count_triangles(&m) == (int)faces[s - 1]);
        /* The 12 icosahedron vertices are Blender's `icovert` table (three decimals in units
         * of size/200: Blender 2.79's operator puts them there, the bi279 primitive data
         * shows it), up to 1.2e-5 off the sphere; the subdivision's are projected onto it. */
        double worst = 0, worst_base = 0;
        for (uint32_t i = 0; i < m.vertex_count; i++) {
            const float *q = pos(&m, i);
            double d = fabs(sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]) - 1.5);
            if (i < 12) worst_base = fmax(worst_base, d);
            else worst = fmax(worst, d);
        }
        CHECK(worst < 2e-6);
        CHECK(worst_base < 1.5 * 1.2e-5);
        check_outward(&m);
        check_closed(&m);
        if (s == 3) {
            /* Blender cuts each edge once into 4 equal chord pieces, then projects: the
             * point a quarter of the way from the bottom pole (0,0,−1) to the lower-ring
             * vertex at azimuth −36° is a vertex. */
            double az = -36.0 * PI / 180.0, rr = 2 / sqrt(5.0), zr = -1 / sqrt(5.0);
            double q[3] = {0.25 * rr * cos(az), 0.25 * rr * sin(az), -1 + 0.25 * (zr + 1)};
            double l = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
            int found = 0;
            for (uint32_t i = 0; i < m.vertex_count; i++) {
                const float *v = pos(&m, i);
                double dd = 0;
                for (int a = 0; a < 3; a++) dd += pow(v[a] - 1.5 * q[a] / l, 2);
                found += dd < 1e-10;
            }
            CHECK(found == 1);
        }
        lc_mesh_free(&m);
    }
    /* subdivisions 1: the poles and a lower-ring vertex of Blender's icosahedron */
    p.subdivisions = 1;
    p.size = 1;
    lc_mesh m = build(p);
    int poles = 0, lower36 = 0;
    for (uint32_t i = 0; i < 12; i++) {
        const float *v = pos(&m, i);
        poles += fabs(v[0]) < 1e-7 && fabs(v[1]) < 1e-7 && fabs(fabs(v[2]) - 1) < 1e-7;
        lower36 += fabs(v[0] - 0.7236) < 1e-4 && fabs(v[1] + 0.52572) < 1e-4 &&
                   fabs(v[2] + 0.44721) < 1e-4; /* (144.72, −105.144, −89.443)/200 */
    }
    CHECK(poles == 2);
    CHECK(lower36 == 1);
    lc_mesh_free(&m);
}

static void test_cube_plane_grid(void)
{
    lc_primitive p = lc_primitive_default(LC_PRIMITIVE_CUBE);
    p.radius = 2;
    lc_mesh m = build(p);
    CHECK(m.vertex_count == 8);
    CHECK(m.face_count == 6);
    CHECK(count_triangles(&m) == 0);
    for (uint32_t i = 0; i < 8; i++)
        for (int a = 0; a < 3; a++)
            CHECK_NEAR(fabs(pos(&m, i)[a]), 2, 0);
    for (uint32_t f = 0; f < 6; f++) {
        const float *n = m.face_normals + 3 * f;
        CHECK_NEAR(fabs(n[0]) + fabs(n[1]) + fabs(n[2]), 1, 1e-7);
    }
    check_outward(&m);
    check_closed(&m);
    lc_mesh_free(&m);

    p = lc_primitive_default(LC_PRIMITIVE_PLANE);
    p.radius = 3;
    m = build(p);
    CHECK(m.vertex_count == 4);
    CHECK(m.face_count == 1);
    CHECK(lc_mesh_face_is_quad(&m, 0));
    CHECK_NEAR(m.face_normals[2], 1, 0);
    /* Blender's order: (−r,−r) (r,−r) (r,r) (−r,r) */
    const uint32_t *v = m.faces;
    CHECK_NEAR(pos(&m, v[0])[0], -3, 0);
    CHECK_NEAR(pos(&m, v[0])[1], -3, 0);
    CHECK_NEAR(pos(&m, v[1])[0], 3, 0);
    CHECK_NEAR(pos(&m, v[1])[1], -3, 0);
    CHECK_NEAR(pos(&m, v[2])[0], 3, 0);
    CHECK_NEAR(pos(&m, v[2])[1], 3, 0);
    CHECK_NEAR(pos(&m, v[3])[0], -3, 0);
    CHECK_NEAR(pos(&m, v[3])[1], 3, 0);
    CHECK_NEAR(pos(&m, v[3])[2], 0, 0);
    lc_mesh_free(&m);

    p = lc_primitive_default(LC_PRIMITIVE_GRID);
    m = build(p);
    CHECK(m.vertex_count == 100);
    CHECK(m.face_count == 81);
    CHECK(count_triangles(&m) == 0);
    CHECK_NEAR(pos(&m, 0)[0], -1, 0);
    CHECK_NEAR(pos(&m, 0)[1], -1, 0);
    CHECK_NEAR(pos(&m, 1)[0], -1 + 2.0 / 9, 1e-7);
    CHECK_NEAR(pos(&m, 99)[0], 1, 1e-7);
    CHECK_NEAR(pos(&m, 99)[1], 1, 1e-7);
    for (uint32_t f = 0; f < m.face_count; f++)
        CHECK_NEAR(m.face_normals[3 * f + 2], 1, 1e-6);
    lc_mesh_free(&m);
    p.x_subdivisions = 3, p.y_subdivisions = 2;
    m = build(p);
    CHECK(m.vertex_count == 6);
    CHECK(m.face_count == 2);
    lc_mesh_free(&m);
}

static void test_cylinder(void)
{
    lc_primitive p = lc_primitive_default(LC_PRIMITIVE_CYLINDER);
    lc_mesh m = build(p);
    CHECK(m.vertex_count == 64);
    CHECK(m.face_count == 32 + 2 * 30);
    int quads = 0, up = 0, down = 0;
    for (uint32_t f = 0; f < m.face_count; f++) {
        if (lc_mesh_face_is_quad(&m, f)) {
            quads++;
            CHECK_NEAR(m.face_normals[3 * f + 2], 0, 1e-6);
        } else {
            up += m.face_normals[3 * f + 2] > 0.999999f;
            down += m.face_normals[3 * f + 2] < -0.999999f;
        }
    }
    CHECK(quads == 32);
    CHECK(up == 30);
    CHECK(down == 30);
    for (uint32_t i = 0; i < m.vertex_count; i++) {
        const float *v = pos(&m, i);
        CHECK_NEAR(hypot(v[0], v[1]), 1, 1e-6);
        CHECK_NEAR(fabs(v[2]), 1, 0);
    }
    /* vertex 0 is Blender's first bottom vertex (0, r, −depth/2) */
    CHECK_NEAR(pos(&m, 0)[1], 1, 0);
    CHECK_NEAR(pos(&m, 0)[2], -1, 0);
    check_outward(&m);
    check_closed(&m);
    lc_mesh_free(&m);
}

static void test_errors(void)
{
    lc_mesh m;
    lc_diag d;
    lc_primitive p = lc_primitive_default(LC_PRIMITIVE_UV_SPHERE);
    p.segments = 2;
    lc_diag_init(&d);
    CHECK(lc_primitive_build(&p, &m, &d) == LC_ERROR_INVALID);
    CHECK_STR_CONTAINS(d.message, "segments");
    CHECK(m.positions == NULL);
    p = lc_primitive_default(LC_PRIMITIVE_CYLINDER);
    p.radius = NAN;
    lc_diag_init(&d);
    CHECK(lc_primitive_build(&p, &m, &d) == LC_ERROR_INVALID);
    CHECK_STR_CONTAINS(d.message, "radius");
    p = lc_primitive_default(LC_PRIMITIVE_ICO_SPHERE);
    p.subdivisions = 0;
    lc_diag_init(&d);
    CHECK(lc_primitive_build(&p, &m, &d) == LC_ERROR_INVALID);
    p = lc_primitive_default(LC_PRIMITIVE_GRID);
    p.x_subdivisions = 100000, p.y_subdivisions = 100000;
    lc_diag_init(&d);
    CHECK(lc_primitive_build(&p, &m, &d) == LC_ERROR_INVALID);
    CHECK_STR_CONTAINS(d.message, "faces");
}

/* lc_primitive_counts predicts exactly what lc_primitive_build makes. */
static void test_counts(void)
{
    lc_primitive ps[] = {lc_primitive_default(LC_PRIMITIVE_PLANE), lc_primitive_default(LC_PRIMITIVE_CUBE),
                         lc_primitive_default(LC_PRIMITIVE_UV_SPHERE), lc_primitive_default(LC_PRIMITIVE_ICO_SPHERE),
                         lc_primitive_default(LC_PRIMITIVE_CYLINDER), lc_primitive_default(LC_PRIMITIVE_GRID),
                         lc_primitive_default(LC_PRIMITIVE_UV_SPHERE), lc_primitive_default(LC_PRIMITIVE_ICO_SPHERE),
                         lc_primitive_default(LC_PRIMITIVE_CYLINDER), lc_primitive_default(LC_PRIMITIVE_GRID)};
    ps[6].segments = 7, ps[6].ring_count = 5;
    ps[7].subdivisions = 4;
    ps[8].vertices = 5;
    ps[9].x_subdivisions = 3, ps[9].y_subdivisions = 17;
    for (unsigned i = 0; i < sizeof ps / sizeof ps[0]; i++) {
        uint64_t v, f;
        lc_primitive_counts(&ps[i], &v, &f);
        lc_mesh m;
        CHECK(lc_primitive_build(&ps[i], &m, NULL) == LC_OK);
        CHECK(v == m.vertex_count);
        CHECK(f == m.face_count);
        lc_mesh_free(&m);
    }
    uint64_t v, f;
    lc_primitive_counts(&ps[2], &v, &f);
    CHECK(v == 482 && f == 512);
}

int main(void)
{
    test_counts();
    test_uv_sphere();
    test_ico_sphere();
    test_cube_plane_grid();
    test_cylinder();
    test_errors();
    return lc_check_finish();
}
