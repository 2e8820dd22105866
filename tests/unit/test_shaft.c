/* The shadow-shaft test (accel/shaft.h) against the ray caster it must agree with: whenever
 * lc_shaft_clear says a shaft is clear, every ray from its origin to points of its region —
 * the polygon's corners, its edge points, its centre and random inner points — must come out
 * unoccluded from lc_accel_occluded16 with the same skip face and layer mask. Seeded random
 * scenes (triangle and quad soups, with origins on their faces as shading points are), plus
 * constructed cases: geometry touching the origin and the region, slivers, coplanar and
 * back-facing faces, layers and the cast flag; and hand-worked answers. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "accel/accel.h"
#include "accel/shaft.h"
#include "check.h"
#include "core/ray_batch.h"
#include "geom/mesh.h"

static uint64_t rng_state = 0x9E3779B97F4A7C15ull;

static double urand(void) /* [0, 1) */
{
    rng_state ^= rng_state << 13;
    rng_state ^= rng_state >> 7;
    rng_state ^= rng_state << 17;
    return (double)(rng_state >> 11) * (1.0 / 9007199254740992.0);
}

static double srand1(void) { return 2.0 * urand() - 1.0; }

typedef struct world {
    lc_mesh mesh[4];
    lc_accel_mesh am[4];
    int count;
    lc_accel *accel;
    lc_shaft *shaft;
} world;

static void mesh_init(lc_mesh *m, uint32_t verts, uint32_t faces)
{
    memset(m, 0, sizeof *m);
    m->vertex_count = verts;
    m->face_count = faces;
    m->positions = calloc(3 * (size_t)(verts ? verts : 1), sizeof(float));
    m->faces = calloc(4 * (size_t)(faces ? faces : 1), sizeof(uint32_t));
}

static void world_build(world *w)
{
    lc_diag d;
    lc_diag_init(&d);
    for (int i = 0; i < w->count; i++)
        w->am[i].mesh = &w->mesh[i];
    CHECK(lc_accel_create(w->am, (uint32_t)w->count, &w->accel, &d) == LC_OK);
    CHECK(lc_shaft_create(w->am, (uint32_t)w->count, &w->shaft, &d) == LC_OK);
}

static void world_free(world *w)
{
    lc_shaft_destroy(w->shaft);
    lc_accel_destroy(w->accel);
    for (int i = 0; i < w->count; i++) {
        free(w->mesh[i].positions);
        free(w->mesh[i].faces);
    }
    memset(w, 0, sizeof *w);
}

static lc_vec3 vtx(const lc_mesh *m, uint32_t i)
{
    return lc_v3(m->positions[3 * i], m->positions[3 * i + 1], m->positions[3 * i + 2]);
}

/* A regular n-gon of radius r around c, perpendicular to axis a (unit). */
static void polygon(lc_vec3 c, lc_vec3 a, double r, int n, double turn, lc_vec3 *out)
{
    lc_vec3 t = fabsf(a.x) < 0.6f ? lc_v3(1, 0, 0) : lc_v3(0, 1, 0);
    lc_vec3 u = lc_v3_normalize(lc_v3_cross(a, t)), v = lc_v3_cross(a, u);
    for (int k = 0; k < n; k++) {
        double ang = turn + 2.0 * 3.14159265358979323846 * k / n;
        out[k] = lc_v3((float)(c.x + r * (cos(ang) * u.x + sin(ang) * v.x)),
                       (float)(c.y + r * (cos(ang) * u.y + sin(ang) * v.y)),
                       (float)(c.z + r * (cos(ang) * u.z + sin(ang) * v.z)));
    }
}

static long rays_checked, clear_count, query_count, violations;

/* The rays from o to the region's points; returns the occluded count. */
static int trace_region(const world *w, lc_vec3 o, const lc_vec3 *reg, int n, const lc_accel_skip *skip,
                        uint32_t layers)
{
    lc_vec3 pts[64];
    int np = 0;
    lc_vec3 c = lc_v3(0, 0, 0);
    for (int k = 0; k < n; k++) {
        pts[np++] = reg[k];
        lc_vec3 m = lc_v3_scale(lc_v3_add(reg[k], reg[(k + 1) % n]), 0.5f);
        pts[np++] = m;
        c = lc_v3_add(c, lc_v3_scale(reg[k], 1.0f / (float)n));
    }
    pts[np++] = c;
    while (np < 48) { /* random inner points: convex combinations of three corners */
        double a = urand(), b = urand() * (1 - a);
        int i = (int)(urand() * n), j = (int)(urand() * n), k = (int)(urand() * n);
        double g = 1 - a - b;
        pts[np++] = lc_v3((float)(a * reg[i].x + b * reg[j].x + g * reg[k].x),
                          (float)(a * reg[i].y + b * reg[j].y + g * reg[k].y),
                          (float)(a * reg[i].z + b * reg[j].z + g * reg[k].z));
    }
    int blocked = 0;
    for (int s = 0; s < np; s += 16) {
        lc_ray_batch b;
        int cnt = np - s < 16 ? np - s : 16;
        for (int l = 0; l < cnt; l++) {
            lc_vec3 d = lc_v3_sub(pts[s + l], o);
            float len = lc_v3_length(d);
            lc_ray_batch_set(&b, (uint32_t)l, o, lc_v3_scale(d, 1.0f / len), len);
        }
        blocked += __builtin_popcount(lc_accel_occluded16(w->accel, (uint32_t)cnt, &b, skip, layers));
    }
    rays_checked += np;
    return blocked;
}

static bool clear1(const world *w, lc_vec3 o, const lc_vec3 *reg, int n, const lc_accel_skip *skip,
                   uint32_t layers)
{
    return lc_shaft_clear(w->shaft, &o, 1, reg, (uint32_t)n, skip, layers);
}

/* One query: if the shaft is clear, no ray may be blocked. */
static void query(const world *w, lc_vec3 o, const lc_vec3 *reg, int n, const lc_accel_skip *skip,
                  uint32_t layers)
{
    query_count++;
    if (!lc_shaft_clear(w->shaft, &o, 1, reg, (uint32_t)n, skip, layers))
        return;
    clear_count++;
    int b = trace_region(w, o, reg, n, skip, layers);
    if (b) {
        violations++;
        fprintf(stderr, "shaft said clear, %d rays blocked: origin (%.9g %.9g %.9g)\n", b, o.x, o.y, o.z);
    }
}

/* Several origins (an OSA call: points near each other on one face plane), each with its
 * own region: if the joint shaft is clear, no ray of any origin may be blocked. */
static void query_many(const world *w, const lc_vec3 *o, int count, const lc_vec3 *regs, int n,
                       const lc_accel_skip *skip, uint32_t layers)
{
    query_count++;
    if (!lc_shaft_clear(w->shaft, o, (uint32_t)count, regs, (uint32_t)n, skip, layers))
        return;
    clear_count++;
    for (int i = 0; i < count; i++) {
        int b = trace_region(w, o[i], regs + i * n, n, skip, layers);
        if (b) {
            violations++;
            fprintf(stderr, "joint shaft said clear, origin %d: %d rays blocked\n", i, b);
        }
    }
}

/* Random soups: triangles and quads in a box, a lamp region above; origins on faces. */
static void random_soups(void)
{
    for (int scene = 0; scene < 60; scene++) {
        world w;
        memset(&w, 0, sizeof w);
        w.count = 3;
        double scale = scene % 3 == 0 ? 1.0 : scene % 3 == 1 ? 1e5 : 1e-4;
        for (int mi = 0; mi < 3; mi++) {
            uint32_t faces = 6 + (uint32_t)(urand() * 40);
            lc_mesh *m = &w.mesh[mi];
            mesh_init(m, 4 * faces, faces);
            for (uint32_t f = 0; f < faces; f++) {
                double cx = 4 * srand1(), cy = 4 * srand1(), cz = 2 * urand();
                double sz = f % 5 == 0 ? 0.05 : 0.6 * urand() + 0.01;
                /* a planar quad (or a triangle) around (cx, cy, cz) */
                double ux = srand1(), uy = srand1(), uz = srand1() * 0.3;
                double vx = srand1(), vy = srand1(), vz = srand1() * 0.3;
                double pts[4][3] = {{cx, cy, cz},
                                    {cx + sz * ux, cy + sz * uy, cz + sz * uz},
                                    {cx + sz * (ux + vx), cy + sz * (uy + vy), cz + sz * (uz + vz)},
                                    {cx + sz * vx, cy + sz * vy, cz + sz * vz}};
                if (f % 7 == 3) /* a sliver */
                    for (int k = 0; k < 3; k++)
                        pts[2][k] = pts[1][k] + 1e-6 * (pts[3][k] - pts[1][k]);
                for (int v = 0; v < 4; v++)
                    for (int k = 0; k < 3; k++)
                        m->positions[3 * (4 * f + v) + k] = (float)(scale * pts[v][k]);
                bool tri = f % 3 == 0;
                m->faces[4 * f + 0] = 4 * f;
                m->faces[4 * f + 1] = 4 * f + 1;
                m->faces[4 * f + 2] = 4 * f + 2;
                m->faces[4 * f + 3] = tri ? 4 * f + 2 : 4 * f + 3;
            }
            w.am[mi].layer_mask = mi == 2 ? 2u : 1u;
            w.am[mi].casts_shadows = !(mi == 1 && scene % 4 == 0);
        }
        world_build(&w);
        for (int qi = 0; qi < 150; qi++) {
            /* an origin on a random face of mesh 0 (skip it) or in free space */
            int mi = (int)(urand() * 3);
            const lc_mesh *m = &w.mesh[mi];
            uint32_t f = (uint32_t)(urand() * m->face_count);
            lc_vec3 a = vtx(m, m->faces[4 * f]), b = vtx(m, m->faces[4 * f + 1]), c = vtx(m, m->faces[4 * f + 2]);
            double s = urand(), t = urand() * (1 - s);
            if (qi % 10 == 0) /* on a vertex or an edge */
                s = qi % 20 == 0 ? 0 : 0.5, t = 0;
            lc_vec3 o = lc_v3((float)(a.x + s * (b.x - a.x) + t * (c.x - a.x)),
                              (float)(a.y + s * (b.y - a.y) + t * (c.y - a.y)),
                              (float)(a.z + s * (b.z - a.z) + t * (c.z - a.z)));
            lc_accel_skip skip = {(uint32_t)mi, f};
            lc_vec3 lamp = lc_v3((float)(scale * 3 * srand1()), (float)(scale * 3 * srand1()),
                                 (float)(scale * (3 + 3 * urand())));
            lc_vec3 axis = lc_v3_normalize(lc_v3_sub(o, lamp));
            lc_vec3 reg[16];
            int n = qi % 4 == 0 ? 4 : 8;
            polygon(lamp, axis, scale * (0.05 + 0.6 * urand()), n, urand(), reg);
            uint32_t layers = qi % 5 == 0 ? 2u : qi % 5 == 1 ? 1u : 0xFFFFFFFFu;
            query(&w, o, reg, n, qi % 6 == 0 ? NULL : &skip, layers);
            /* the same with 2 … 8 origins spread over the face's plane around o */
            lc_vec3 os[8], regs[8 * 8];
            int count = 2 + qi % 7;
            lc_vec3 e1 = lc_v3_sub(b, a), e2 = lc_v3_sub(c, a);
            double spread = 0.02 * urand();
            for (int i = 0; i < count; i++) {
                double p = spread * srand1(), r = spread * srand1();
                os[i] = lc_v3((float)(o.x + p * e1.x + r * e2.x), (float)(o.y + p * e1.y + r * e2.y),
                              (float)(o.z + p * e1.z + r * e2.z));
                polygon(lamp, lc_v3_normalize(lc_v3_sub(os[i], lamp)), scale * 0.3, 8, 0.1 * i, regs + 8 * i);
            }
            query_many(&w, os, count, regs, 8, &skip, layers);
        }
        world_free(&w);
    }
    printf("random soups: %ld queries, %ld clear, %ld rays checked, %ld violations\n", query_count,
           clear_count, rays_checked, violations);
    CHECK(violations == 0);
    /* not vacuous: a good share of the shafts are proved clear */
    CHECK(clear_count > query_count / 5);
}

/* One quad at z = 0 (mesh 0) and hand-worked shafts. */
static void worked_cases(void)
{
    world w;
    memset(&w, 0, sizeof w);
    w.count = 2;
    /* mesh 0: ground quad [-1, 1]^2 at z = 0; mesh 1: occluder square [0, 1]^2 at z = 1 */
    mesh_init(&w.mesh[0], 4, 1);
    mesh_init(&w.mesh[1], 4, 1);
    const float g[12] = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};
    const float oc[12] = {0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1};
    memcpy(w.mesh[0].positions, g, sizeof g);
    memcpy(w.mesh[1].positions, oc, sizeof oc);
    for (int i = 0; i < 2; i++) {
        for (int k = 0; k < 4; k++)
            w.mesh[i].faces[k] = (uint32_t)k;
        w.am[i].layer_mask = 1;
        w.am[i].casts_shadows = true;
    }
    world_build(&w);
    lc_accel_skip skip = {0, 0};
    lc_vec3 reg[8];
    /* Lamp straight above (−0.5, −0.5, 2), disc radius 0.1: the shaft from (−0.5, −0.5, 0)
     * stays within 0.1 of x = −0.5, far from the occluder (x ≥ 0): clear. */
    polygon(lc_v3(-0.5f, -0.5f, 2), lc_v3(0, 0, -1), 0.1, 8, 0, reg);
    CHECK(clear1(&w, lc_v3(-0.5f, -0.5f, 0), reg, 8, &skip, 1));
    /* Without the skip face the origin lies on the ground quad itself: not clear. */
    CHECK(!clear1(&w, lc_v3(-0.5f, -0.5f, 0), reg, 8, NULL, 1));
    /* The same shaft moved over the occluder's edge x = 0: at z = 1 it spans x within
     * ±0.05 of 0, so it meets the occluder: not clear. */
    polygon(lc_v3(0, 0.5f, 2), lc_v3(0, 0, -1), 0.1, 8, 0, reg);
    CHECK(!clear1(&w, lc_v3(0, 0.5f, 0), reg, 8, &skip, 1));
    /* An origin at x = −0.06 under that lamp: halfway up, at z = 1, the shaft reaches
     * x = −0.06/2 + 0.1/2 = 0.02 > 0: it meets the occluder: not clear. From x = −0.2 it
     * reaches −0.1 + 0.05 = −0.05 < 0 (the margin is 1e-5 of the size, 2e-5): clear. */
    CHECK(!clear1(&w, lc_v3(-0.06f, 0.5f, 0), reg, 8, &skip, 1));
    CHECK(clear1(&w, lc_v3(-0.2f, 0.5f, 0), reg, 8, &skip, 1));
    /* The occluder on another layer, or not casting: clear again. */
    CHECK(clear1(&w, lc_v3(0, 0.5f, 0), reg, 8, &skip, 2));
    /* Degenerate input: too few points, NaN; the origin in the region's plane. */
    CHECK(!clear1(&w, lc_v3(-0.5f, -0.5f, 0), reg, 2, &skip, 1));
    query(&w, lc_v3(0.05f, 0.5f, 2), reg, 8, &skip, 1); /* in the region's plane: checked rays */
    CHECK(!clear1(&w, lc_v3(NAN, 0.5f, 0), reg, 8, &skip, 1));
    /* An occluder touching the region: a region polygon at z = 1 whose corner lies on the
     * occluder's edge: not clear (the far end is open for rays, but the test is conservative). */
    polygon(lc_v3(-0.1f, 0.5f, 1), lc_v3(0, 0, -1), 0.1, 8, 0, reg);
    CHECK(!clear1(&w, lc_v3(-0.1f, 0.5f, 0), reg, 8, &skip, 1));
    CHECK(lc_shaft_memory_bytes(w.shaft) > 0);
    world_free(&w);

    /* Coplanar neighbours: a 3 × 3 grid at z = 0, origins on the centre face near its edge. */
    memset(&w, 0, sizeof w);
    w.count = 1;
    mesh_init(&w.mesh[0], 16, 9);
    for (int y = 0; y < 4; y++)
        for (int x = 0; x < 4; x++) {
            w.mesh[0].positions[3 * (4 * y + x)] = (float)x;
            w.mesh[0].positions[3 * (4 * y + x) + 1] = (float)y;
        }
    for (int y = 0; y < 3; y++)
        for (int x = 0; x < 3; x++) {
            uint32_t *f = &w.mesh[0].faces[4 * (3 * y + x)];
            f[0] = (uint32_t)(4 * y + x), f[1] = f[0] + 1, f[2] = f[0] + 5, f[3] = f[0] + 4;
        }
    w.am[0].layer_mask = 1;
    w.am[0].casts_shadows = true;
    world_build(&w);
    lc_accel_skip centre = {0, 4};
    polygon(lc_v3(1.5f, 1.5f, 3), lc_v3(0, 0, -1), 0.3, 8, 0, reg);
    CHECK(clear1(&w, lc_v3(1.5f, 1.5f, 0), reg, 8, &centre, 1));
    /* exactly on the shared edge x = 1: the neighbour touches the origin: not clear */
    CHECK(!clear1(&w, lc_v3(1.0f, 1.5f, 0), reg, 8, &centre, 1));
    /* rays grazing along the grid (lamp at the horizon): not clear */
    polygon(lc_v3(10, 1.5f, 0), lc_v3(-1, 0, 0), 0.3, 8, 0, reg);
    CHECK(!clear1(&w, lc_v3(1.5f, 1.5f, 0), reg, 8, &centre, 1));
    /* random origins all over the grid, lamp high and low: every clear answer checked */
    for (int i = 0; i < 400; i++) {
        float x = (float)(3 * urand()), y = (float)(3 * urand());
        if (i % 8 == 0) x = (float)(int)(x + 0.5f);
        lc_accel_skip s = {0, (uint32_t)(3 * (int)fminf(y, 2.999f) + (int)fminf(x, 2.999f))};
        lc_vec3 lamp = lc_v3((float)(4 * srand1() + 1.5), (float)(4 * srand1() + 1.5), (float)(0.05 + 3 * urand()));
        lc_vec3 o = lc_v3(x, y, i % 3 == 0 ? (float)(1e-7 * srand1()) : 0.0f);
        polygon(lamp, lc_v3_normalize(lc_v3_sub(o, lamp)), 0.4 * urand() + 0.01, 8, urand(), reg);
        query(&w, o, reg, 8, &s, 1);
    }
    CHECK(violations == 0);
    world_free(&w);
}

int main(void)
{
    worked_cases();
    random_soups();
    return lc_check_finish();
}
