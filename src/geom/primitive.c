/* SPDX-License-Identifier: MIT */
#include "geom/primitive.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/diag.h"

#define LC_GEOM_PI 3.14159265358979323846

lc_primitive lc_primitive_default(lc_primitive_type type)
{
    lc_primitive p;
    memset(&p, 0, sizeof p);
    p.type = type;
    p.radius = 1.0f;
    p.size = 1.0f;
    p.depth = 2.0f;
    p.segments = 32;
    p.ring_count = 16;
    p.subdivisions = 2;
    p.vertices = 32;
    p.x_subdivisions = 10;
    p.y_subdivisions = 10;
    return p;
}

static void set_vertex(lc_mesh *m, uint32_t i, double x, double y, double z)
{
    m->positions[3 * (size_t)i] = (float)x;
    m->positions[3 * (size_t)i + 1] = (float)y;
    m->positions[3 * (size_t)i + 2] = (float)z;
}

static void set_face(lc_mesh *m, uint32_t f, uint32_t a, uint32_t b, uint32_t c, uint32_t d)
{
    uint32_t *v = m->faces + 4 * (size_t)f;
    v[0] = a, v[1] = b, v[2] = c, v[3] = d;
}

static lc_status too_big(lc_diag *diag, uint64_t faces)
{
    return lc_diag_set(diag, LC_ERROR_INVALID, NULL, 0, 0, NULL,
                       "primitive would have %llu faces; at most %u are allowed",
                       (unsigned long long)faces, LC_PRIMITIVE_MAX_FACES);
}

/* `bmo_create_grid_exec`: vertex (x, y) = (2x/(X−1) − 1, 2y/(Y−1) − 1)·r, row-major;
 * quad (x−1, y−1), (x, y−1), (x, y), (x−1, y) faces +Z. */
static lc_status build_grid(int xs, int ys, double r, lc_mesh *m, lc_diag *diag)
{
    uint32_t xt = xs < 2 ? 2u : (uint32_t)xs, yt = ys < 2 ? 2u : (uint32_t)ys;
    uint64_t faces = (uint64_t)(xt - 1) * (yt - 1);
    if (faces > LC_PRIMITIVE_MAX_FACES || (uint64_t)xt * yt > 4ull * LC_PRIMITIVE_MAX_FACES)
        return too_big(diag, faces);
    lc_status st = lc_mesh_alloc(m, xt * yt, (uint32_t)faces, diag);
    if (st != LC_OK)
        return st;
    double dx = 2.0 / (xt - 1), dy = 2.0 / (yt - 1);
    uint32_t i = 0;
    for (uint32_t y = 0; y < yt; y++)
        for (uint32_t x = 0; x < xt; x++)
            set_vertex(m, i++, (x * dx - 1.0) * r, (y * dy - 1.0) * r, 0.0);
    uint32_t f = 0;
    for (uint32_t y = 1; y < yt; y++)
        for (uint32_t x = 1; x < xt; x++)
            set_face(m, f++, (x - 1) + (y - 1) * xt, x + (y - 1) * xt, x + y * xt,
                     (x - 1) + y * xt);
    return LC_OK;
}

/* `bmo_create_cube_exec`: vertex i = 4·[x > 0] + 2·[y > 0] + [z > 0]. */
static lc_status build_cube(double r, lc_mesh *m, lc_diag *diag)
{
    static const uint32_t quads[6][4] = {{0, 1, 3, 2}, {2, 3, 7, 6}, {6, 7, 5, 4},
                                         {4, 5, 1, 0}, {2, 6, 4, 0}, {7, 3, 1, 5}};
    if (r == 0.0)
        r = 0.5; /* the operator's `if (!off) off = 0.5f` */
    lc_status st = lc_mesh_alloc(m, 8, 6, diag);
    if (st != LC_OK)
        return st;
    for (uint32_t i = 0; i < 8; i++)
        set_vertex(m, i, (i & 4) ? r : -r, (i & 2) ? r : -r, (i & 1) ? r : -r);
    for (uint32_t f = 0; f < 6; f++)
        set_face(m, f, quads[f][0], quads[f][1], quads[f][2], quads[f][3]);
    return LC_OK;
}

/* `bmo_create_uvsphere_exec`: a profile of rings+1 vertices (0, R sin φ, R cos φ), φ = kπ/rings,
 * extruded `segments` times with a rotation of −2π/segments about Z, then remove_doubles
 * merges the poles and the seam. Vertex order: top pole, column 0 rings 1..rings−1, bottom
 * pole, then columns 1..segments−1. Faces column by column from the top. */
static lc_status build_uv_sphere(int segs, int rings, double R, lc_mesh *m, lc_diag *diag)
{
    if (segs < 3 || rings < 3)
        return lc_diag_set(diag, LC_ERROR_INVALID, NULL, 0, 0, NULL,
                           "UV sphere needs segments >= 3 and ring_count >= 3; got %d, %d",
                           segs, rings);
    uint64_t faces = (uint64_t)segs * (uint64_t)rings;
    if (faces > LC_PRIMITIVE_MAX_FACES)
        return too_big(diag, faces);
    uint32_t S = (uint32_t)segs, T = (uint32_t)rings;
    uint32_t top = 0, bottom = T;
    lc_status st = lc_mesh_alloc(m, S * (T - 1) + 2, S * T, diag);
    if (st != LC_OK)
        return st;
    /* index of column s, ring r (1 ≤ r ≤ T − 1) */
#define UVV(s, r) ((s) == 0 ? (r) : T + 1 + ((s) - 1) * (T - 1) + ((r) - 1))
    set_vertex(m, top, 0.0, 0.0, R);
    set_vertex(m, bottom, 0.0, 0.0, -R);
    for (uint32_t s = 0; s < S; s++) {
        double theta = 2.0 * LC_GEOM_PI * s / S;
        for (uint32_t r = 1; r < T; r++) {
            double phi = LC_GEOM_PI * r / T;
            double rho = R * sin(phi);
            set_vertex(m, UVV(s, r), rho * sin(theta), rho * cos(theta), R * cos(phi));
        }
    }
    uint32_t f = 0;
    for (uint32_t s = 0; s < S; s++) {
        uint32_t n = (s + 1) % S;
        /* Blender's corners and first corners (2.79 primitive_uv_sphere_add, read with bpy):
         * the quads run (s, r+1), (s, r), (s+1, r), (s+1, r+1), so BI splits them along
         * (s, r+1)–(s+1, r); the pole triangles are (s, top, s+1) and (bottom, s, s+1). */
        set_face(m, f++, UVV(s, 1), top, UVV(n, 1), UVV(n, 1));
        for (uint32_t r = 1; r + 1 < T; r++)
            set_face(m, f++, UVV(s, r + 1), UVV(s, r), UVV(n, r), UVV(n, r + 1));
        set_face(m, f++, bottom, UVV(s, T - 1), UVV(n, T - 1), UVV(n, T - 1));
    }
#undef UVV
    return LC_OK;
}

/* Blender's icosahedron (`icovert`): poles on ±Z, two rings at z = ±R/√5 of radius 2R/√5;
 * lower ring (1..5) at azimuths −36° − 72°k, upper ring (6..10) at −72° − 72°k. */
static void icosahedron_vertex(uint32_t i, double R, double out[3])
{
    /* Blender's `icovert` table (in units of 1/200 of the radius, given to three decimals,
     * so the ring vertices lie up to 1e-5 off the exact icosahedron); the operator scales it
     * by size / 200 in float. Read off 2.79's primitive_ico_sphere_add(subdivisions=1). */
    static const float icovert[12][3] = {
        {0.0f, 0.0f, -200.0f},          {144.72f, -105.144f, -89.443f},
        {-55.277f, -170.128f, -89.443f}, {-178.885f, 0.0f, -89.443f},
        {-55.277f, 170.128f, -89.443f},  {144.72f, 105.144f, -89.443f},
        {55.277f, -170.128f, 89.443f},   {-144.72f, -105.144f, 89.443f},
        {-144.72f, 105.144f, 89.443f},   {55.277f, 170.128f, 89.443f},
        {178.885f, 0.0f, 89.443f},       {0.0f, 0.0f, 200.0f}};
    float k = (float)R / 200.0f;
    for (int c = 0; c < 3; c++)
        out[c] = (double)(icovert[i][c] * k);
}

/* The 20 faces, outward, in Blender's `icoface` order and corners (read off 2.79's
 * primitive_ico_sphere_add(subdivisions=1) with bpy). */
static void icosahedron_faces(uint32_t tri[20][3])
{
    static const uint8_t icoface[20][3] = {
        {0, 1, 2},  {1, 0, 5},  {0, 2, 3},  {0, 3, 4},  {0, 4, 5},  {1, 5, 10}, {2, 1, 6},
        {3, 2, 7},  {4, 3, 8},  {5, 4, 9},  {1, 10, 6}, {2, 6, 7},  {3, 7, 8},  {4, 8, 9},
        {5, 9, 10}, {6, 10, 11}, {7, 6, 11}, {8, 7, 11}, {9, 8, 11}, {10, 9, 11}};
    for (int f = 0; f < 20; f++)
        for (int k = 0; k < 3; k++)
            tri[f][k] = icoface[f][k];
}

static void set_on_sphere(lc_mesh *m, uint32_t i, const double p[3], double R)
{
    double len = sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    double k = len > 0.0 ? R / len : 0.0;
    set_vertex(m, i, p[0] * k, p[1] * k, p[2] * k);
}

/* `bmo_create_icosphere_exec` + `subdivide_edges cuts=N−1 use_grid_fill use_sphere`: the
 * cut and grid-fill vertices are placed linearly on the flat face (Blender keeps the
 * linear position in v->co while subdividing) and then scaled to radius R. */
static lc_status build_ico_sphere(int subdivisions, double R, lc_mesh *m, lc_diag *diag)
{
    if (subdivisions < 1 || subdivisions > 14)
        return lc_diag_set(diag, LC_ERROR_INVALID, NULL, 0, 0, NULL,
                           "ICO_SPHERE subdivisions must be 1..14; got %d", subdivisions);
    uint32_t N = 1u << (subdivisions - 1);
    uint64_t faces = 20ull * N * N;
    if (faces > LC_PRIMITIVE_MAX_FACES)
        return too_big(diag, faces);
    uint32_t tri[20][3];
    icosahedron_faces(tri);
    double base[12][3];
    for (uint32_t i = 0; i < 12; i++)
        icosahedron_vertex(i, R, base[i]);
    /* The 30 edges, each with N − 1 cut vertices numbered from its lower-index end. */
    uint32_t edge_a[30], edge_b[30], edges = 0;
    for (uint32_t f = 0; f < 20; f++)
        for (int k = 0; k < 3; k++) {
            uint32_t a = tri[f][k], b = tri[f][(k + 1) % 3];
            if (a > b) {
                uint32_t t = a;
                a = b;
                b = t;
            }
            uint32_t e = 0;
            while (e < edges && !(edge_a[e] == a && edge_b[e] == b))
                e++;
            if (e == edges) {
                edge_a[e] = a, edge_b[e] = b;
                edges++;
            }
        }
    uint32_t interior_per_face = N >= 3 ? (N - 1) * (N - 2) / 2 : 0;
    uint32_t nv = 12 + 30 * (N - 1) + 20 * interior_per_face;
    lc_status st = lc_mesh_alloc(m, nv, (uint32_t)faces, diag);
    if (st != LC_OK)
        return st;
    for (uint32_t i = 0; i < 12; i++)
        set_vertex(m, i, base[i][0], base[i][1], base[i][2]);
    for (uint32_t e = 0; e < 30; e++)
        for (uint32_t k = 1; k < N; k++) {
            double t = (double)k / N, p[3];
            for (int c = 0; c < 3; c++)
                p[c] = base[edge_a[e]][c] + (base[edge_b[e]][c] - base[edge_a[e]][c]) * t;
            set_on_sphere(m, 12 + e * (N - 1) + (k - 1), p, R);
        }
    uint32_t *grid = malloc(sizeof(uint32_t) * (size_t)(N + 1) * (N + 1));
    if (!grid) {
        lc_mesh_free(m);
        return lc_diag_set(diag, LC_ERROR_NOMEM, NULL, 0, 0, NULL, "out of memory");
    }
    uint32_t next_interior = 12 + 30 * (N - 1), fo = 0;
    for (uint32_t f = 0; f < 20; f++) {
        const uint32_t a = tri[f][0], b = tri[f][1], c = tri[f][2];
        /* grid[i·(N+1) + j] = vertex at a + (b − a)·i/N + (c − a)·j/N, i + j ≤ N */
        for (uint32_t i = 0; i <= N; i++)
            for (uint32_t j = 0; i + j <= N; j++) {
                uint32_t *g = &grid[i * (N + 1) + j];
                if (i == 0 && j == 0) *g = a;
                else if (i == N) *g = b;
                else if (j == N) *g = c;
                else if (j == 0 || i == 0 || i + j == N) {
                    /* on an edge: from its two corners and the step count from the first */
                    uint32_t p, q, k;
                    if (j == 0) p = a, q = b, k = i;
                    else if (i == 0) p = a, q = c, k = j;
                    else p = b, q = c, k = j;
                    if (p > q) {
                        uint32_t t = p;
                        p = q;
                        q = t;
                        k = N - k;
                    }
                    uint32_t e = 0;
                    while (!(edge_a[e] == p && edge_b[e] == q))
                        e++;
                    *g = 12 + e * (N - 1) + (k - 1);
                } else {
                    double pt[3];
                    for (int d = 0; d < 3; d++)
                        pt[d] = base[a][d] + (base[b][d] - base[a][d]) * i / N +
                                (base[c][d] - base[a][d]) * j / N;
                    set_on_sphere(m, next_interior, pt, R);
                    *g = next_interior++;
                }
            }
#define G(i, j) grid[(i) * (N + 1) + (j)]
        for (uint32_t i = 0; i < N; i++)
            for (uint32_t j = 0; i + j < N; j++) {
                set_face(m, fo++, G(i, j), G(i + 1, j), G(i, j + 1), G(i, j + 1));
                if (i + j + 1 < N)
                    set_face(m, fo++, G(i + 1, j), G(i + 1, j + 1), G(i, j + 1), G(i, j + 1));
            }
#undef G
    }
    free(grid);
    return LC_OK;
}

/* `bmo_create_cone_exec` with diameter1 = diameter2 = radius, cap_ends, no cap_tris: ring
 * vertex k at (r sin φk, r cos φk, ∓depth/2), φk = 2πk/n, bottom and top alternating; side
 * quad (b(k−1), t(k−1), t(k), b(k)); the caps' fans are dissolved into n-gons, which BI
 * tessellates — here fanned from the first vertex. */
static lc_status build_cylinder(int verts, double r, double depth, lc_mesh *m, lc_diag *diag)
{
    if (verts < 3)
        return lc_diag_set(diag, LC_ERROR_INVALID, NULL, 0, 0, NULL,
                           "CYLINDER needs vertices >= 3; got %d", verts);
    uint64_t faces = (uint64_t)verts + 2ull * ((uint64_t)verts - 2);
    if (faces > LC_PRIMITIVE_MAX_FACES)
        return too_big(diag, faces);
    uint32_t n = (uint32_t)verts;
    lc_status st = lc_mesh_alloc(m, 2 * n, (uint32_t)faces, diag);
    if (st != LC_OK)
        return st;
    double h = depth * 0.5;
    for (uint32_t k = 0; k < n; k++) {
        double phi = 2.0 * LC_GEOM_PI * k / n;
        set_vertex(m, 2 * k, r * sin(phi), r * cos(phi), -h);
        set_vertex(m, 2 * k + 1, r * sin(phi), r * cos(phi), h);
    }
    uint32_t f = 0;
    for (uint32_t k = 1; k <= n; k++) {
        uint32_t p = k - 1, c = k % n;
        set_face(m, f++, 2 * p, 2 * p + 1, 2 * c + 1, 2 * c);
    }
    /* bottom n-gon b0 b1 … b(n−1) (normal −Z); top n-gon t0 t(n−1) … t1 (normal +Z) */
    for (uint32_t k = 1; k + 1 < n; k++)
        set_face(m, f++, 0, 2 * k, 2 * (k + 1), 2 * (k + 1));
    for (uint32_t k = 1; k + 1 < n; k++)
        set_face(m, f++, 1, 2 * (n - k) + 1, 2 * (n - k - 1) + 1, 2 * (n - k - 1) + 1);
    return LC_OK;
}

static lc_status check_size(const char *name, float v, lc_diag *diag)
{
    if (!isfinite(v) || v < 0.0f)
        return lc_diag_set(diag, LC_ERROR_INVALID, NULL, 0, 0, NULL,
                           "%s must be a finite number >= 0; got %g", name, (double)v);
    return LC_OK;
}

void lc_primitive_counts(const lc_primitive *p, uint64_t *vertices, uint64_t *faces)
{
    uint64_t v = 0, f = 0;
    switch (p->type) {
    case LC_PRIMITIVE_PLANE: v = 4, f = 1; break;
    case LC_PRIMITIVE_CUBE: v = 8, f = 6; break;
    case LC_PRIMITIVE_UV_SPHERE: {
        uint64_t s = p->segments > 0 ? (uint64_t)p->segments : 0, r = p->ring_count > 1 ? (uint64_t)p->ring_count : 1;
        v = s * (r - 1) + 2, f = s * r;
        break;
    }
    case LC_PRIMITIVE_ICO_SPHERE: {
        int sub = p->subdivisions < 1 ? 1 : (p->subdivisions > 20 ? 20 : p->subdivisions);
        uint64_t n = (uint64_t)1 << (sub - 1);
        v = 10 * n * n + 2, f = 20 * n * n;
        break;
    }
    case LC_PRIMITIVE_CYLINDER: {
        uint64_t n = p->vertices > 2 ? (uint64_t)p->vertices : 3;
        v = 2 * n, f = n + 2 * (n - 2);
        break;
    }
    case LC_PRIMITIVE_GRID: {
        uint64_t x = p->x_subdivisions < 2 ? 2 : (uint64_t)p->x_subdivisions;
        uint64_t y = p->y_subdivisions < 2 ? 2 : (uint64_t)p->y_subdivisions;
        v = x * y, f = (x - 1) * (y - 1);
        break;
    }
    }
    *vertices = v;
    *faces = f;
}

lc_status lc_primitive_build(const lc_primitive *p, lc_mesh *out, lc_diag *diag)
{
    memset(out, 0, sizeof *out);
    lc_status st;
    switch (p->type) {
    case LC_PRIMITIVE_PLANE:
        if ((st = check_size("radius", p->radius, diag)) != LC_OK)
            return st;
        return build_grid(2, 2, p->radius, out, diag);
    case LC_PRIMITIVE_CUBE:
        if ((st = check_size("radius", p->radius, diag)) != LC_OK)
            return st;
        return build_cube(p->radius, out, diag);
    case LC_PRIMITIVE_UV_SPHERE:
        if ((st = check_size("size", p->size, diag)) != LC_OK)
            return st;
        return build_uv_sphere(p->segments, p->ring_count, p->size, out, diag);
    case LC_PRIMITIVE_ICO_SPHERE:
        if ((st = check_size("size", p->size, diag)) != LC_OK)
            return st;
        return build_ico_sphere(p->subdivisions, p->size, out, diag);
    case LC_PRIMITIVE_CYLINDER:
        if ((st = check_size("radius", p->radius, diag)) != LC_OK ||
            (st = check_size("depth", p->depth, diag)) != LC_OK)
            return st;
        return build_cylinder(p->vertices, p->radius, p->depth, out, diag);
    case LC_PRIMITIVE_GRID:
        if ((st = check_size("radius", p->radius, diag)) != LC_OK)
            return st;
        return build_grid(p->x_subdivisions, p->y_subdivisions, p->radius, out, diag);
    }
    return lc_diag_set(diag, LC_ERROR_INVALID, NULL, 0, 0, NULL, "unknown primitive type %d",
                       (int)p->type);
}
