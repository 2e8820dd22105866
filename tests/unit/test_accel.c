/* SPDX-License-Identifier: MIT */
/* The Embree wrapper: hits, BI quad split, shadow rules, packets. Expected values are
 * worked out by hand from the geometry in each case. */
#include "accel/accel.h"

#include <pthread.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"

static lc_mesh make_mesh(uint32_t nv, float *pos, uint32_t nf, uint32_t *faces)
{
    lc_mesh m;
    memset(&m, 0, sizeof m);
    m.vertex_count = nv;
    m.positions = pos;
    m.face_count = nf;
    m.faces = faces;
    return m;
}

static lc_accel *build(const lc_accel_mesh *meshes, uint32_t n)
{
    lc_accel *a = NULL;
    lc_diag d;
    lc_diag_init(&d);
    lc_status st = lc_accel_create(meshes, n, &a, &d);
    CHECK(st == LC_OK);
    if (st != LC_OK)
        fprintf(stderr, "create failed: %s\n", d.message);
    return a;
}

/* lc_accel_occluded16 for rays given as arrays of vectors: fills the batch rows. */
static uint32_t occluded16(const lc_accel *a, uint32_t count, const lc_vec3 *o, const lc_vec3 *d,
                           const float *tf, const lc_accel_skip *skip, uint32_t layers)
{
    lc_ray_batch b;
    memset(&b, 0, sizeof b);
    for (uint32_t i = 0; i < count && i < 16; i++)
        lc_ray_batch_set(&b, i, o[i], d[i], tf[i]);
    return lc_accel_occluded16(a, count, &b, skip, layers);
}

static const lc_vec3 DOWN = {0.0f, 0.0f, -1.0f};

/* Point of the BI triangle named by hit, from the barycentrics. */
static lc_vec3 bary_point(const lc_mesh *m, const lc_accel_hit *h)
{
    const uint32_t *f = &m->faces[4 * h->face];
    uint32_t ia = f[0], ib = h->triangle == 0 ? f[1] : f[2], ic = h->triangle == 0 ? f[2] : f[3];
    const float *pa = &m->positions[3 * ia], *pb = &m->positions[3 * ib], *pc = &m->positions[3 * ic];
    float w = 1.0f - h->u - h->v;
    return lc_v3(w * pa[0] + h->u * pb[0] + h->v * pc[0], w * pa[1] + h->u * pb[1] + h->v * pc[1],
                 w * pa[2] + h->u * pb[2] + h->v * pc[2]);
}

/* Unit quad at z = 0: v1 (0,0), v2 (1,0), v3 (1,1), v4 (0,1). BI triangle 0 (v1,v2,v3) is
 * y < x, triangle 1 (v1,v3,v4) is y > x. Triangle 0: P = (u + v, v); triangle 1:
 * P = (u, u + v). Both normals (1,0,0)×(1,1,0) = (1,1,0)×(0,1,0) = +z. */
static void test_unit_quad(void)
{
    float pos[] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
    uint32_t faces[] = {0, 1, 2, 3};
    lc_mesh m = make_mesh(4, pos, 1, faces);
    lc_accel_mesh am = {&m, 1, true};
    lc_accel *a = build(&am, 1);
    if (!a)
        return;
    lc_accel_hit h;

    CHECK(lc_accel_intersect(a, lc_v3(0.7f, 0.2f, 2.0f), DOWN, 0.0f, INFINITY, &h));
    CHECK(h.mesh == 0 && h.face == 0 && h.triangle == 0);
    CHECK_NEAR(h.t, 2.0, 1e-6);
    CHECK_NEAR(h.u, 0.5, 1e-6);
    CHECK_NEAR(h.v, 0.2, 1e-6);
    CHECK_NEAR(h.ng.x, 0.0, 1e-7);
    CHECK_NEAR(h.ng.y, 0.0, 1e-7);
    CHECK_NEAR(h.ng.z, 1.0, 1e-7);
    lc_vec3 p = bary_point(&m, &h);
    CHECK_NEAR(p.x, 0.7, 1e-6);
    CHECK_NEAR(p.y, 0.2, 1e-6);

    CHECK(lc_accel_intersect(a, lc_v3(0.25f, 0.6f, 2.0f), DOWN, 0.0f, INFINITY, &h));
    CHECK(h.face == 0 && h.triangle == 1);
    CHECK_NEAR(h.t, 2.0, 1e-6);
    CHECK_NEAR(h.u, 0.25, 1e-6);
    CHECK_NEAR(h.v, 0.35, 1e-6);
    CHECK_NEAR(h.ng.z, 1.0, 1e-7);
    p = bary_point(&m, &h);
    CHECK_NEAR(p.x, 0.25, 1e-6);
    CHECK_NEAR(p.y, 0.6, 1e-6);

    /* From below, with a non-unit direction: t = 3 / 2; ng is geometric, still +z. */
    CHECK(lc_accel_intersect(a, lc_v3(0.9f, 0.1f, -3.0f), lc_v3(0, 0, 2), 0.0f, INFINITY, &h));
    CHECK_NEAR(h.t, 1.5, 1e-6);
    CHECK(h.triangle == 0);
    CHECK_NEAR(h.ng.z, 1.0, 1e-7);
    CHECK_NEAR(h.u, 0.8, 1e-6);
    CHECK_NEAR(h.v, 0.1, 1e-6);

    /* Misses: outside the square, beyond tfar, before tnear, bad rays. */
    CHECK(!lc_accel_intersect(a, lc_v3(1.5f, 0.5f, 2.0f), DOWN, 0.0f, INFINITY, &h));
    CHECK(!lc_accel_intersect(a, lc_v3(-0.1f, 0.5f, 2.0f), DOWN, 0.0f, INFINITY, &h));
    CHECK(!lc_accel_intersect(a, lc_v3(0.5f, 1.01f, 2.0f), DOWN, 0.0f, INFINITY, &h));
    CHECK(!lc_accel_intersect(a, lc_v3(0.5f, 0.5f, 2.0f), DOWN, 0.0f, 1.9f, &h));
    CHECK(!lc_accel_intersect(a, lc_v3(0.5f, 0.5f, 2.0f), DOWN, 2.1f, INFINITY, &h));
    CHECK(!lc_accel_intersect(a, lc_v3(0.5f, 0.5f, 2.0f), lc_v3(0, 0, 1), 0.0f, INFINITY, &h));
    CHECK(!lc_accel_intersect(a, lc_v3(NAN, 0.5f, 2.0f), DOWN, 0.0f, INFINITY, &h));
    CHECK(!lc_accel_intersect(a, lc_v3(0.5f, 0.5f, 2.0f), lc_v3(0, 0, 0), 0.0f, INFINITY, &h));
    CHECK(lc_accel_memory_bytes(a) > 0);
    lc_accel_destroy(a);
}

/* Two quads side by side and a triangle, in one mesh: face indices; the triangle
 * (v1,v2,v3) = (2,0), (3,0), (3,1) covers y < x − 2 and reports triangle 0 only. */
static void test_faces_and_triangles(void)
{
    float pos[] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 2, 0, 0, 2, 1, 0, 3, 0, 0, 3, 1, 0};
    uint32_t faces[] = {0, 1, 2, 3, 1, 4, 5, 2, 4, 6, 7, 7};
    lc_mesh m = make_mesh(8, pos, 3, faces);
    lc_accel_mesh am = {&m, 1, true};
    lc_accel *a = build(&am, 1);
    if (!a)
        return;
    lc_accel_hit h;
    CHECK(lc_accel_intersect(a, lc_v3(1.5f, 0.5f, 1.0f), DOWN, 0.0f, INFINITY, &h));
    CHECK(h.face == 1);
    CHECK(lc_accel_intersect(a, lc_v3(0.5f, 0.5f, 1.0f), lc_v3(0.1f, 0.0f, -1.0f), 0.0f,
                             INFINITY, &h));
    CHECK(h.face == 0);
    CHECK_NEAR(h.t, 1.0, 1e-6);

    /* Triangle point (2.75, 0.25): P = (2 + u + v, v) → v = 0.25, u = 0.5. */
    CHECK(lc_accel_intersect(a, lc_v3(2.75f, 0.25f, 1.0f), DOWN, 0.0f, INFINITY, &h));
    CHECK(h.face == 2 && h.triangle == 0);
    CHECK_NEAR(h.u, 0.5, 1e-6);
    CHECK_NEAR(h.v, 0.25, 1e-6);
    lc_vec3 p = bary_point(&m, &h);
    CHECK_NEAR(p.x, 2.75, 1e-6);
    CHECK_NEAR(p.y, 0.25, 1e-6);
    CHECK_NEAR(h.ng.z, 1.0, 1e-7);
    /* Above the hypotenuse of the triangle: nothing (the quad slot's second half is empty). */
    CHECK(!lc_accel_intersect(a, lc_v3(2.25f, 0.75f, 1.0f), DOWN, 0.0f, INFINITY, &h));
    lc_accel_destroy(a);
}

/* v4 lifted: v1 (0,0,0), v2 (1,0,0), v3 (1,1,0), v4 (0,1,1). Split along v1–v3 (BI):
 * triangle 0 lies in z = 0, triangle 1 in x − y + z = 0, normal (1,−1,1)/√3. The other
 * diagonal would give z = 1 − x on (v2,v3,v4) and z = y on (v1,v2,v4), so t tells them
 * apart. */
static void test_nonplanar_split(void)
{
    float pos[] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 1};
    uint32_t faces[] = {0, 1, 2, 3};
    lc_mesh m = make_mesh(4, pos, 1, faces);
    lc_accel_mesh am = {&m, 1, true};
    lc_accel *a = build(&am, 1);
    if (!a)
        return;
    const float s = 1.0f / sqrtf(3.0f);
    struct { float x, y, z; uint32_t tri; } cases[] = {
        {0.7f, 0.2f, 0.0f, 0}, {0.8f, 0.6f, 0.0f, 0}, {0.2f, 0.7f, 0.5f, 1}, {0.3f, 0.4f, 0.1f, 1},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        lc_accel_hit h;
        bool hit = lc_accel_intersect(a, lc_v3(cases[i].x, cases[i].y, 2.0f), DOWN, 0.0f,
                                      INFINITY, &h);
        CHECK(hit);
        if (!hit)
            continue;
        CHECK(h.triangle == cases[i].tri);
        CHECK_NEAR(h.t, 2.0f - cases[i].z, 1e-6);
        lc_vec3 p = bary_point(&m, &h);
        CHECK_NEAR(p.x, cases[i].x, 1e-6);
        CHECK_NEAR(p.y, cases[i].y, 1e-6);
        CHECK_NEAR(p.z, cases[i].z, 1e-6);
        if (h.triangle == 0) {
            CHECK_NEAR(p.z, 0.0, 1e-6);
            CHECK_NEAR(h.ng.z, 1.0, 1e-6);
        } else {
            CHECK_NEAR(p.x - p.y + p.z, 0.0, 1e-6);
            CHECK_NEAR(h.ng.x, s, 1e-6);
            CHECK_NEAR(h.ng.y, -s, 1e-6);
            CHECK_NEAR(h.ng.z, s, 1e-6);
        }
    }
    lc_accel_destroy(a);
}

/* Quad A (mesh 0) at z = 0 and quad B (mesh 1) at z = 1, both covering [0,1]². */
static void test_occluded_parallel(void)
{
    float pa[] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
    float pb[] = {0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1};
    uint32_t faces[] = {0, 1, 2, 3};
    lc_mesh ma = make_mesh(4, pa, 1, faces), mb = make_mesh(4, pb, 1, faces);
    lc_accel_mesh am[2] = {{&ma, 1, true}, {&mb, 1, true}};
    lc_accel *a = build(am, 2);
    if (!a)
        return;
    const lc_accel_skip skip_a = {0, 0};
    const lc_vec3 up = {0, 0, 1};
    const uint32_t all = 0xFFFFFFFFu;
    lc_vec3 o = lc_v3(0.5f, 0.3f, 0.0f);

    CHECK(lc_accel_occluded(a, o, up, 2.0f, &skip_a, all));
    CHECK(!lc_accel_occluded(a, o, up, 0.5f, &skip_a, all));
    /* Open far end: B at exactly t = tfar does not occlude; just past it does. */
    CHECK(!lc_accel_occluded(a, o, up, 1.0f, &skip_a, all));
    CHECK(lc_accel_occluded(a, o, up, 1.001f, &skip_a, all));
    /* Non-unit direction: B is at t = 0.5. */
    CHECK(lc_accel_occluded(a, o, lc_v3(0, 0, 2), 0.6f, &skip_a, all));
    CHECK(!lc_accel_occluded(a, o, lc_v3(0, 0, 2), 0.4f, &skip_a, all));
    /* Between the quads, no skip: up hits B, down hits A. */
    CHECK(lc_accel_occluded(a, lc_v3(0.5f, 0.5f, 0.5f), up, 1.0f, NULL, all));
    CHECK(lc_accel_occluded(a, lc_v3(0.5f, 0.5f, 0.5f), DOWN, 1.0f, NULL, all));
    /* Outside the quads' footprint: clear. */
    CHECK(!lc_accel_occluded(a, lc_v3(1.5f, 0.5f, -1.0f), up, 5.0f, NULL, all));
    CHECK(!lc_accel_occluded(a, o, up, 2.0f, &skip_a, 0));
    CHECK(!lc_accel_occluded(a, lc_v3(NAN, 0, 0), up, 2.0f, NULL, all));

    /* The origin face is skipped: a ray from on A (either BI triangle) going down through
     * A, and one from just above A going down through it. */
    CHECK(!lc_accel_occluded(a, o, DOWN, 10.0f, &skip_a, all));
    CHECK(!lc_accel_occluded(a, lc_v3(0.2f, 0.7f, 0.0f), DOWN, 10.0f, &skip_a, all));
    CHECK(!lc_accel_occluded(a, lc_v3(0.5f, 0.3f, 1e-3f), DOWN, 10.0f, &skip_a, all));
    CHECK(lc_accel_occluded(a, lc_v3(0.5f, 0.3f, 1e-3f), DOWN, 10.0f, NULL, all));
    const lc_accel_skip skip_b = {1, 0}, skip_other = {0, 1};
    CHECK(lc_accel_occluded(a, lc_v3(0.5f, 0.3f, 1e-3f), DOWN, 10.0f, &skip_b, all));
    CHECK(lc_accel_occluded(a, lc_v3(0.5f, 0.3f, 1e-3f), DOWN, 10.0f, &skip_other, all));
    /* Skipping B (the ray starts on B going down) still finds A. */
    CHECK(lc_accel_occluded(a, lc_v3(0.5f, 0.3f, 1.0f), DOWN, 10.0f, &skip_b, all));
    lc_accel_destroy(a);
}

/* A quad folded along v1–v3: v2 lifted to z = 1. A ray from triangle 0's centroid
 * (2/3, 1/3, 1/3) to triangle 1's centroid (1/3, 2/3, 0) leaves triangle 0 and hits
 * triangle 1 at t = 1: skipping the face must ignore both halves. */
static void test_skip_both_triangles(void)
{
    float pos[] = {0, 0, 0, 1, 0, 1, 1, 1, 0, 0, 1, 0};
    uint32_t faces[] = {0, 1, 2, 3};
    lc_mesh m = make_mesh(4, pos, 1, faces);
    lc_accel_mesh am = {&m, 1, true};
    lc_accel *a = build(&am, 1);
    if (!a)
        return;
    lc_vec3 o = lc_v3(2.0f / 3, 1.0f / 3, 1.0f / 3), d = lc_v3(-1.0f / 3, 1.0f / 3, -1.0f / 3);
    const lc_accel_skip self = {0, 0}, other = {0, 7};
    CHECK(!lc_accel_occluded(a, o, d, 2.0f, &self, 1));
    CHECK(lc_accel_occluded(a, o, d, 2.0f, &other, 1));
    CHECK(!lc_accel_occluded(a, o, d, 0.9f, &other, 1));
    lc_accel_destroy(a);
}

/* BI accepts occluders at 0 < t only: a face through the ray origin (a wall B at x = 0.5
 * standing on floor A, the ray starting on their common line and leaving B) does not
 * occlude. The same ray going into the wall's other side at t > 0 does. */
static void test_open_near_end(void)
{
    float pa[] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
    float pb[] = {0.5f, 0, -1, 0.5f, 1, -1, 0.5f, 1, 1, 0.5f, 0, 1};
    uint32_t faces[] = {0, 1, 2, 3};
    lc_mesh ma = make_mesh(4, pa, 1, faces), mb = make_mesh(4, pb, 1, faces);
    lc_accel_mesh am[2] = {{&ma, 1, true}, {&mb, 1, true}};
    lc_accel *a = build(am, 2);
    if (!a)
        return;
    const lc_accel_skip skip_a = {0, 0};
    lc_vec3 o = lc_v3(0.5f, 0.25f, 0.0f);
    CHECK(!lc_accel_occluded(a, o, lc_v3(1, 0, 1), 5.0f, &skip_a, 1));
    CHECK(!lc_accel_occluded(a, o, lc_v3(-1, 0, 1), 5.0f, &skip_a, 1));
    lc_vec3 d = lc_v3(1, 0, 1);
    float tf = 5.0f;
    CHECK(occluded16(a, 1, &o, &d, &tf, &skip_a, 1) == 0);
    CHECK(lc_accel_occluded(a, lc_v3(0.25f, 0.25f, 0.0f), lc_v3(1, 0, 1), 5.0f, &skip_a, 1));
    lc_accel_destroy(a);
}

/* Occluder B on layer bit 1 only, C does not cast shadows; both above A. */
static void test_layers_and_casting(void)
{
    float pa[] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
    float pb[] = {0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1};
    float pc[] = {2, 0, 1, 3, 0, 1, 3, 1, 1, 2, 1, 1};
    uint32_t faces[] = {0, 1, 2, 3};
    lc_mesh ma = make_mesh(4, pa, 1, faces), mb = make_mesh(4, pb, 1, faces),
            mc = make_mesh(4, pc, 1, faces);
    lc_accel_mesh am[3] = {{&ma, 1, true}, {&mb, 2, true}, {&mc, 0xFFFFFFFFu, false}};
    lc_accel *a = build(am, 3);
    if (!a)
        return;
    const lc_vec3 up = {0, 0, 1};
    CHECK(!lc_accel_occluded(a, lc_v3(0.5f, 0.5f, 0.5f), up, 2.0f, NULL, 1));
    CHECK(lc_accel_occluded(a, lc_v3(0.5f, 0.5f, 0.5f), up, 2.0f, NULL, 2));
    CHECK(lc_accel_occluded(a, lc_v3(0.5f, 0.5f, 0.5f), up, 2.0f, NULL, 3));
    CHECK(!lc_accel_occluded(a, lc_v3(2.5f, 0.5f, 0.5f), up, 2.0f, NULL, 0xFFFFFFFFu));
    /* The camera query sees all of them. */
    lc_accel_hit h;
    CHECK(lc_accel_intersect(a, lc_v3(0.5f, 0.5f, 0.5f), up, 0.0f, INFINITY, &h) && h.mesh == 1);
    CHECK(lc_accel_intersect(a, lc_v3(2.5f, 0.5f, 0.5f), up, 0.0f, INFINITY, &h) && h.mesh == 2);
    /* Packets follow the same rules. */
    lc_vec3 o[2] = {{0.5f, 0.5f, 0.5f}, {2.5f, 0.5f, 0.5f}}, d[2] = {up, up};
    float tf[2] = {2.0f, 2.0f};
    CHECK(occluded16(a, 2, o, d, tf, NULL, 1) == 0);
    CHECK(occluded16(a, 2, o, d, tf, NULL, 2) == 1);
    lc_accel_destroy(a);
}

static uint32_t rng_state = 12345u;
static float frand(void) /* xorshift32 → [0, 1) */
{
    rng_state ^= rng_state << 13;
    rng_state ^= rng_state >> 17;
    rng_state ^= rng_state << 5;
    return (float)(rng_state >> 8) / 16777216.0f;
}

typedef struct random_scene {
    float pos[3][4 * 3 * 20];
    uint32_t faces[3][4 * 20];
    lc_mesh mesh[3];
    lc_accel_mesh am[3];
} random_scene;

/* Three meshes of 20 random quads/triangles each in [0,4]³, mixed layers and casting. */
static void make_random_scene(random_scene *s)
{
    for (int k = 0; k < 3; k++) {
        for (int f = 0; f < 20; f++) {
            float cx = 4 * frand(), cy = 4 * frand(), cz = 4 * frand();
            for (int v = 0; v < 4; v++)
                for (int c = 0; c < 3; c++)
                    s->pos[k][12 * f + 3 * v + c] = (c == 0 ? cx : c == 1 ? cy : cz) + frand() - 0.5f;
            for (int v = 0; v < 4; v++)
                s->faces[k][4 * f + v] = (uint32_t)(4 * f + v);
            if (f % 3 == 0)
                s->faces[k][4 * f + 3] = s->faces[k][4 * f + 2];
        }
        s->mesh[k] = make_mesh(80, s->pos[k], 20, s->faces[k]);
        s->am[k].mesh = &s->mesh[k];
    }
    s->am[0].layer_mask = 1, s->am[0].casts_shadows = true;
    s->am[1].layer_mask = 2, s->am[1].casts_shadows = true;
    s->am[2].layer_mask = 3, s->am[2].casts_shadows = false;
}

static void random_rays(lc_vec3 *o, lc_vec3 *d, float *tf, int n)
{
    for (int i = 0; i < n; i++) {
        o[i] = lc_v3(4 * frand(), 4 * frand(), 4 * frand());
        d[i] = lc_v3(frand() - 0.5f, frand() - 0.5f, frand() - 0.5f);
        tf[i] = 0.5f + 8 * frand();
    }
}

static void test_occluded16_agrees(void)
{
    static random_scene s;
    make_random_scene(&s);
    lc_accel *a = build(s.am, 3);
    if (!a)
        return;
    int occluded = 0, clear = 0, mismatches = 0;
    for (int batch = 0; batch < 400; batch++) {
        lc_vec3 o[16], d[16];
        float tf[16];
        random_rays(o, d, tf, 16);
        lc_accel_skip skip = {(uint32_t)(batch % 3), (uint32_t)(batch % 20)};
        uint32_t layers = (uint32_t)(batch % 4);
        uint32_t count = batch % 5 == 0 ? (uint32_t)(batch % 16) : 16;
        uint32_t mask = occluded16(a, count, o, d, tf, &skip, layers);
        for (uint32_t i = 0; i < 16; i++) {
            bool single = i < count && lc_accel_occluded(a, o[i], d[i], tf[i], &skip, layers);
            if (single != ((mask >> i & 1u) != 0))
                mismatches++;
            if (i < count)
                single ? occluded++ : clear++;
        }
    }
    CHECK(mismatches == 0);
    CHECK(occluded > 100);
    CHECK(clear > 100);
    lc_accel_destroy(a);
}

/* The packet intersect returns exactly what 16 single queries return. */
static void test_intersect16_agrees(void)
{
    static random_scene s;
    make_random_scene(&s);
    lc_accel *a = build(s.am, 3);
    if (!a)
        return;
    int hits = 0, misses = 0, mismatches = 0;
    for (int batch = 0; batch < 200; batch++) {
        lc_vec3 o[16], d[16];
        float tf[16];
        random_rays(o, d, tf, 16);
        uint32_t count = batch % 7 == 0 ? (uint32_t)(batch % 16) : 16;
        float tnear = batch % 2 ? 0.0f : 0.25f, tfar = batch % 3 ? INFINITY : 3.0f;
        lc_accel_hit h16[16], h1;
        uint32_t mask = lc_accel_intersect16(a, count, o, d, tnear, tfar, h16);
        for (uint32_t i = 0; i < 16; i++) {
            bool single = i < count && lc_accel_intersect(a, o[i], d[i], tnear, tfar, &h1);
            bool packet = (mask >> i & 1u) != 0;
            if (single != packet)
                mismatches++;
            else if (single && (h1.mesh != h16[i].mesh || h1.face != h16[i].face ||
                                h1.triangle != h16[i].triangle || fabsf(h1.t - h16[i].t) > 1e-5f ||
                                fabsf(h1.u - h16[i].u) > 1e-5f || fabsf(h1.v - h16[i].v) > 1e-5f))
                mismatches++;
            if (i < count)
                single ? hits++ : misses++;
        }
    }
    CHECK(mismatches == 0);
    CHECK(hits > 100);
    CHECK(misses > 100);
    lc_accel_destroy(a);
}

typedef struct thread_job {
    const lc_accel *a;
    const lc_vec3 *o, *d;
    const float *tf;
    int n;
    bool *out;
} thread_job;

static void *thread_main(void *p)
{
    thread_job *j = p;
    for (int i = 0; i < j->n; i++)
        j->out[i] = lc_accel_occluded(j->a, j->o[i], j->d[i], j->tf[i], NULL, 0xFFFFFFFFu);
    return NULL;
}

/* Two threads querying the same accel get the serial answers. */
static void test_threads(void)
{
    static random_scene s;
    make_random_scene(&s);
    lc_accel *a = build(s.am, 3);
    if (!a)
        return;
    enum { N = 2000 };
    static lc_vec3 o[N], d[N];
    static float tf[N];
    static bool serial[N], par[2][N];
    random_rays(o, d, tf, N);
    for (int i = 0; i < N; i++)
        serial[i] = lc_accel_occluded(a, o[i], d[i], tf[i], NULL, 0xFFFFFFFFu);
    thread_job jobs[2] = {{a, o, d, tf, N, par[0]}, {a, o, d, tf, N, par[1]}};
    pthread_t th[2];
    for (int t = 0; t < 2; t++)
        CHECK(pthread_create(&th[t], NULL, thread_main, &jobs[t]) == 0);
    for (int t = 0; t < 2; t++)
        pthread_join(th[t], NULL);
    int diff = 0;
    for (int i = 0; i < N; i++)
        diff += (par[0][i] != serial[i]) + (par[1][i] != serial[i]);
    CHECK(diff == 0);
    lc_accel_destroy(a);
}

static void test_empty_and_invalid(void)
{
    lc_accel *a = build(NULL, 0);
    if (a) {
        lc_accel_hit h;
        lc_vec3 o = {0, 0, 0}, d = {0, 0, 1};
        float tf = 1.0f;
        CHECK(!lc_accel_intersect(a, o, d, 0.0f, INFINITY, &h));
        CHECK(!lc_accel_occluded(a, o, d, 10.0f, NULL, 0xFFFFFFFFu));
        CHECK(occluded16(a, 1, &o, &d, &tf, NULL, 0xFFFFFFFFu) == 0);
        lc_accel_destroy(a);
    }

    /* A mesh with no faces next to a real one. */
    float pos[] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
    uint32_t faces[] = {0, 1, 2, 3};
    lc_mesh none = make_mesh(0, NULL, 0, NULL), one = make_mesh(4, pos, 1, faces);
    lc_accel_mesh am[2] = {{&none, 1, true}, {&one, 1, true}};
    a = build(am, 2);
    if (a) {
        lc_accel_hit h;
        CHECK(lc_accel_intersect(a, lc_v3(0.5f, 0.5f, 1), DOWN, 0.0f, INFINITY, &h) && h.mesh == 1);
        lc_accel_destroy(a);
    }

    lc_diag diag;
    lc_diag_init(&diag);
    uint32_t bad[] = {0, 1, 2, 4};
    lc_mesh mbad = make_mesh(4, pos, 1, bad);
    lc_accel_mesh ambad = {&mbad, 1, true};
    a = (lc_accel *)&diag;
    CHECK(lc_accel_create(&ambad, 1, &a, &diag) == LC_ERROR_INVALID);
    CHECK(a == NULL);
    CHECK_STR_CONTAINS(diag.message, "index 3 is 4");
    CHECK_STR_CONTAINS(diag.path, "meshes[0]");
    lc_diag_init(&diag);
    CHECK(lc_accel_create(NULL, 2, &a, &diag) == LC_ERROR_INVALID);
    lc_accel_destroy(NULL);
}

int main(void)
{
    test_unit_quad();
    test_faces_and_triangles();
    test_nonplanar_split();
    test_occluded_parallel();
    test_skip_both_triangles();
    test_open_near_end();
    test_layers_and_casting();
    test_occluded16_agrees();
    test_intersect16_agrees();
    test_threads();
    test_empty_and_invalid();
    return lc_check_finish();
}
