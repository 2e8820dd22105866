/* The shadow-shaft test (see shaft.h): a median-split hierarchy per mesh, traversed with the
 * planes of the pyramid from the origin over the region polygon, each pushed outward by a
 * margin; leaves test each BI triangle exactly (clipped by those planes, in double). */
#include "accel/shaft.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/diag.h"

enum { LEAF_MAX = 12, STACK_MAX = 64, PLANES_MAX = LC_SHAFT_REGION_MAX + 1 };

/* A node: its box; a leaf when count > 0 (faces order[first .. first + count)), else an
 * inner node whose children are the next node and node `first`. 32 bytes. */
typedef struct shaft_node {
    float lo[3], hi[3];
    uint32_t first, count;
} shaft_node;

typedef struct shaft_mesh {
    const float *positions;
    const uint32_t *faces;
    shaft_node *nodes;    /* nodes[0] is the root; NULL for a mesh without faces */
    uint32_t *order;      /* face indices, leaf by leaf */
    uint32_t node_count, face_count;
    uint32_t layer_mask;
    bool casts_shadows;
} shaft_mesh;

struct lc_shaft {
    shaft_mesh *meshes;
    uint32_t mesh_count;
    size_t bytes;
};

/* ---- build ---------------------------------------------------------------------------- */

typedef struct build_item {
    float c[3];           /* the face's box centre */
    uint32_t face;
} build_item;

typedef struct builder {
    const shaft_mesh *m;
    build_item *items;
    shaft_node *nodes;
    uint32_t used;
} builder;

static void face_box(const shaft_mesh *m, uint32_t f, float lo[3], float hi[3])
{
    const uint32_t *q = &m->faces[4 * (size_t)f];
    for (int k = 0; k < 3; k++)
        lo[k] = hi[k] = m->positions[3 * (size_t)q[0] + k];
    for (int i = 1; i < 4; i++)
        for (int k = 0; k < 3; k++) {
            float x = m->positions[3 * (size_t)q[i] + k];
            lo[k] = x < lo[k] ? x : lo[k];
            hi[k] = x > hi[k] ? x : hi[k];
        }
}

/* Puts the item of rank `kth` (by centre along `axis`) at index kth, smaller ones before
 * it and larger ones after (quickselect, Hoare partition). */
static void select_kth(build_item *a, uint32_t n, uint32_t kth, int axis)
{
    uint32_t lo = 0, hi = n - 1;
    while (lo < hi) {
        float pivot = a[lo + (hi - lo) / 2].c[axis];
        uint32_t i = lo, j = hi;
        for (;;) {
            while (a[i].c[axis] < pivot)
                i++;
            while (a[j].c[axis] > pivot)
                j--;
            if (i >= j)
                break;
            build_item t = a[i];
            a[i] = a[j];
            a[j] = t;
            i++;
            j--;
        }
        /* [lo, j] ≤ pivot ≤ [j + 1, hi] */
        if (kth <= j)
            hi = j;
        else
            lo = j + 1;
    }
}

/* Builds the subtree over items[first .. first + n) into node `at` (pre-order). */
static void build_node(builder *b, uint32_t at, uint32_t first, uint32_t n)
{
    shaft_node *node = &b->nodes[at];
    build_item *it = b->items + first;
    if (n <= LEAF_MAX) {
        float lo[3], hi[3];
        face_box(b->m, it[0].face, node->lo, node->hi);
        for (uint32_t i = 1; i < n; i++) {
            face_box(b->m, it[i].face, lo, hi);
            for (int k = 0; k < 3; k++) {
                node->lo[k] = lo[k] < node->lo[k] ? lo[k] : node->lo[k];
                node->hi[k] = hi[k] > node->hi[k] ? hi[k] : node->hi[k];
            }
        }
        node->first = first;
        node->count = n;
        return;
    }
    float clo[3], chi[3];
    for (int k = 0; k < 3; k++)
        clo[k] = chi[k] = it[0].c[k];
    for (uint32_t i = 1; i < n; i++)
        for (int k = 0; k < 3; k++) {
            clo[k] = it[i].c[k] < clo[k] ? it[i].c[k] : clo[k];
            chi[k] = it[i].c[k] > chi[k] ? it[i].c[k] : chi[k];
        }
    int axis = 0;
    for (int k = 1; k < 3; k++)
        if (chi[k] - clo[k] > chi[axis] - clo[axis])
            axis = k;
    uint32_t half = n / 2;
    select_kth(it, n, half, axis);
    uint32_t left = b->used++;
    build_node(b, left, first, half);
    uint32_t right = b->used++;
    build_node(b, right, first + half, n - half);
    node = &b->nodes[at]; /* (the array does not move; re-read for clarity) */
    const shaft_node *l = &b->nodes[left], *r = &b->nodes[right];
    for (int k = 0; k < 3; k++) {
        node->lo[k] = l->lo[k] < r->lo[k] ? l->lo[k] : r->lo[k];
        node->hi[k] = l->hi[k] > r->hi[k] ? l->hi[k] : r->hi[k];
    }
    node->first = right;
    node->count = 0;
}

/* Nodes of the tree over n faces: a leaf for n ≤ LEAF_MAX, else 1 + both halves. */
static uint32_t node_total(uint32_t n)
{
    return n <= LEAF_MAX ? 1 : 1 + node_total(n / 2) + node_total(n - n / 2);
}

static lc_status build_mesh(shaft_mesh *m, lc_diag *diag)
{
    uint32_t n = m->face_count;
    m->node_count = node_total(n);
    m->nodes = malloc((size_t)m->node_count * sizeof *m->nodes);
    m->order = malloc((size_t)n * sizeof *m->order);
    build_item *items = malloc((size_t)n * sizeof *items);
    if (!m->nodes || !m->order || !items) {
        free(items);
        return lc_diag_set(diag, LC_ERROR_NOMEM, "", 0, 0, "", "shadow shaft: out of memory");
    }
    for (uint32_t f = 0; f < n; f++) {
        float lo[3], hi[3];
        face_box(m, f, lo, hi);
        for (int k = 0; k < 3; k++)
            items[f].c[k] = 0.5f * lo[k] + 0.5f * hi[k];
        items[f].face = f;
    }
    builder b = {m, items, m->nodes, 1};
    build_node(&b, 0, 0, n);
    for (uint32_t i = 0; i < n; i++)
        m->order[i] = items[i].face;
    free(items);
    return LC_OK;
}

lc_status lc_shaft_create(const lc_accel_mesh *meshes, uint32_t mesh_count, lc_shaft **out,
                          lc_diag *diag)
{
    *out = NULL;
    if (mesh_count > 0 && !meshes)
        return lc_diag_set(diag, LC_ERROR_INVALID, "", 0, 0, "", "shadow shaft: %u meshes but no array",
                           mesh_count);
    lc_shaft *s = calloc(1, sizeof *s);
    if (s)
        s->meshes = calloc(mesh_count ? mesh_count : 1, sizeof *s->meshes);
    if (!s || !s->meshes) {
        free(s);
        return lc_diag_set(diag, LC_ERROR_NOMEM, "", 0, 0, "", "shadow shaft: out of memory");
    }
    s->mesh_count = mesh_count;
    s->bytes = sizeof *s + mesh_count * sizeof *s->meshes;
    for (uint32_t i = 0; i < mesh_count; i++) {
        const lc_mesh *src = meshes[i].mesh;
        shaft_mesh *m = &s->meshes[i];
        m->layer_mask = meshes[i].layer_mask;
        m->casts_shadows = meshes[i].casts_shadows;
        if (!src || src->face_count == 0)
            continue;
        if (!src->faces || !src->positions) {
            lc_shaft_destroy(s);
            return lc_diag_set(diag, LC_ERROR_INVALID, "", 0, 0, "", "shadow shaft: mesh %u has no arrays", i);
        }
        for (size_t k = 0; k < 4 * (size_t)src->face_count; k++)
            if (src->faces[k] >= src->vertex_count) {
                lc_shaft_destroy(s);
                return lc_diag_set(diag, LC_ERROR_INVALID, "", 0, 0, "",
                                   "shadow shaft: mesh %u face %zu index %u is out of range", i,
                                   k / 4, src->faces[k]);
            }
        m->positions = src->positions;
        m->faces = src->faces;
        m->face_count = src->face_count;
        lc_status st = build_mesh(m, diag);
        if (st != LC_OK) {
            lc_shaft_destroy(s);
            return st;
        }
        s->bytes += (size_t)m->node_count * sizeof *m->nodes + (size_t)m->face_count * sizeof *m->order;
    }
    *out = s;
    return LC_OK;
}

void lc_shaft_destroy(lc_shaft *shaft)
{
    if (!shaft)
        return;
    for (uint32_t i = 0; i < shaft->mesh_count; i++) {
        free(shaft->meshes[i].nodes);
        free(shaft->meshes[i].order);
    }
    free(shaft->meshes);
    free(shaft);
}

size_t lc_shaft_memory_bytes(const lc_shaft *shaft)
{
    return shaft ? shaft->bytes : 0;
}

/* ---- query ---------------------------------------------------------------------------- */

typedef struct dvec { double x, y, z; } dvec;

static dvec dv(double x, double y, double z) { dvec r = {x, y, z}; return r; }
static dvec dv_f(lc_vec3 a) { return dv(a.x, a.y, a.z); }
static dvec dsub(dvec a, dvec b) { return dv(a.x - b.x, a.y - b.y, a.z - b.z); }
static double ddot(dvec a, dvec b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static dvec dcross(dvec a, dvec b)
{
    return dv(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}
static double dlen(dvec a) { return sqrt(ddot(a, a)); }

/* A half-space n·x ≤ c (the margin already in c), n unit. */
typedef struct plane { double nx, ny, nz, c; } plane;

typedef struct shaft_query {
    plane p[PLANES_MAX];
    int count;
    double lo[3], hi[3];  /* the pyramid's box, grown by the margin */
    double margin;
} shaft_query;

static double plane_eval(const plane *p, dvec x)
{
    return p->nx * x.x + p->ny * x.y + p->nz * x.z - p->c;
}

/* The box [lo, hi] lies wholly outside the query (outside its box or one plane). */
static bool box_outside(const shaft_query *q, const float lo[3], const float hi[3])
{
    for (int k = 0; k < 3; k++)
        if ((double)lo[k] > q->hi[k] || (double)hi[k] < q->lo[k])
            return true;
    for (int i = 0; i < q->count; i++) {
        const plane *p = &q->p[i];
        double m = (p->nx > 0 ? p->nx * lo[0] : p->nx * hi[0]) +
                   (p->ny > 0 ? p->ny * lo[1] : p->ny * hi[1]) +
                   (p->nz > 0 ? p->nz * lo[2] : p->nz * hi[2]);
        if (m > p->c)
            return true;
    }
    return false;
}

enum { POLY_MAX = 3 + PLANES_MAX + 1 };

/* Triangle (a, b, c) meets the query's planes (Sutherland–Hodgman clipping in double). */
static bool triangle_meets(const shaft_query *q, dvec a, dvec b, dvec c)
{
    /* A sliver is decided by its box alone (its box already passed): the ray caster's
     * answer on a near-degenerate triangle is not worth a proof. */
    dvec e0 = dsub(b, a), e1 = dsub(c, a), e2 = dsub(c, b);
    double l0 = ddot(e0, e0), l1 = ddot(e1, e1), l2 = ddot(e2, e2);
    double longest = l0 > l1 ? (l0 > l2 ? l0 : l2) : (l1 > l2 ? l1 : l2);
    double area2 = dlen(dcross(e0, e1));
    if (!(area2 > 1e-3 * longest))
        return true;
    dvec buf[2][POLY_MAX];
    int n = 3;
    buf[0][0] = a, buf[0][1] = b, buf[0][2] = c;
    int cur = 0;
    for (int i = 0; i < q->count; i++) {
        const plane *p = &q->p[i];
        const dvec *in = buf[cur];
        dvec *out = buf[cur ^ 1];
        int m = 0;
        double dprev = plane_eval(p, in[n - 1]);
        dvec prev = in[n - 1];
        for (int k = 0; k < n; k++) {
            double d = plane_eval(p, in[k]);
            if ((d <= 0) != (dprev <= 0)) {
                double t = dprev / (dprev - d);
                out[m++] = dv(prev.x + t * (in[k].x - prev.x), prev.y + t * (in[k].y - prev.y),
                              prev.z + t * (in[k].z - prev.z));
            }
            if (d <= 0)
                out[m++] = in[k];
            prev = in[k];
            dprev = d;
        }
        if (m == 0)
            return false;
        n = m;
        cur ^= 1;
    }
    return true;
}

static dvec vertex(const shaft_mesh *m, uint32_t i)
{
    const float *p = &m->positions[3 * (size_t)i];
    return dv(p[0], p[1], p[2]);
}

/* Face f of m meets the query: either of its BI triangles (v1, v2, v3), (v1, v3, v4). */
static bool face_meets(const shaft_query *q, const shaft_mesh *m, uint32_t f)
{
    float lo[3], hi[3];
    face_box(m, f, lo, hi);
    if (box_outside(q, lo, hi))
        return false;
    const uint32_t *v = &m->faces[4 * (size_t)f];
    dvec a = vertex(m, v[0]), b = vertex(m, v[1]), c = vertex(m, v[2]);
    if (triangle_meets(q, a, b, c))
        return true;
    return v[3] != v[2] && triangle_meets(q, a, c, vertex(m, v[3]));
}

static bool mesh_meets(const shaft_query *q, const shaft_mesh *m, uint32_t skip_face)
{
    uint32_t stack[STACK_MAX];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const shaft_node *node = &m->nodes[stack[--top]];
        for (;;) {
            if (box_outside(q, node->lo, node->hi))
                break;
            if (node->count > 0) {
                for (uint32_t i = 0; i < node->count; i++) {
                    uint32_t f = m->order[node->first + i];
                    if (f != skip_face && face_meets(q, m, f))
                        return true;
                }
                break;
            }
            if (top == STACK_MAX)
                return true; /* cannot happen (median splits): stay conservative */
            stack[top++] = node->first;
            node = node + 1;
        }
    }
    return false;
}

/* Embree's coordinate range (accel.c): rays beyond it are not traced, so no proof either. */
static bool in_range(double x)
{
    return fabs(x) <= 1.844e18;
}

#define MAXD(a, b) ((a) > (b) ? (a) : (b))
#define MIND(a, b) ((a) < (b) ? (a) : (b))

/* The query's half-spaces. Their normals are those of the pyramid from origins[0] over the
 * first region (its base plane and one plane through each edge); each offset is the largest
 * value over every origin and every region point, plus the margin. So each half-space holds
 * all those points, and their intersection holds the convex hull of them all: every segment
 * from an origin to a point of its region, whatever the shapes. False on bad input. */
static bool query_init(shaft_query *q, const lc_vec3 *origins, uint32_t origin_count,
                       const lc_vec3 *regions, uint32_t n)
{
    if (!origins || !regions || origin_count == 0 || n < 3 || n > LC_SHAFT_REGION_MAX)
        return false;
    /* every point of the hull: the origins, then the region points */
    enum { POINTS_MAX = 16 * (LC_SHAFT_REGION_MAX + 1) };
    if (origin_count > 16)
        return false;
    uint32_t total = origin_count * (n + 1);
    double px[POINTS_MAX], py[POINTS_MAX], pz[POINTS_MAX];
    for (uint32_t i = 0; i < total; i++) {
        lc_vec3 p = i < origin_count ? origins[i] : regions[i - origin_count];
        px[i] = p.x, py[i] = p.y, pz[i] = p.z;
    }
    double scale = 0.0;
    double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    for (uint32_t i = 0; i < total; i++) {
        if (!in_range(px[i]) || !in_range(py[i]) || !in_range(pz[i]))
            return false;
        double c[3] = {px[i], py[i], pz[i]};
        for (int a = 0; a < 3; a++) {
            lo[a] = MIND(lo[a], c[a]);
            hi[a] = MAXD(hi[a], c[a]);
            scale = MAXD(scale, fabs(c[a]));
        }
    }
    for (int a = 0; a < 3; a++)
        scale = MAXD(scale, hi[a] - lo[a]);
    /* The margin covers float rounding of the rays (origin, unit direction, end point) and
     * of the ray caster's own arithmetic, all relative to the coordinates' size: 1e-5 of it
     * is about a hundred float ulps. */
    double margin = 1e-5 * scale;
    q->margin = margin;
    for (int a = 0; a < 3; a++)
        q->lo[a] = lo[a] - margin, q->hi[a] = hi[a] + margin;

    dvec o = dv_f(origins[0]), r[LC_SHAFT_REGION_MAX], centre = dv(0, 0, 0);
    for (uint32_t k = 0; k < n; k++) {
        r[k] = dv_f(regions[k]);
        centre = dv(centre.x + r[k].x / n, centre.y + r[k].y / n, centre.z + r[k].z / n);
    }
    /* The base normal (Newell's), facing away from the origin. */
    dvec nb = dv(0, 0, 0);
    for (uint32_t k = 0; k < n; k++) {
        dvec a = dsub(r[k], centre), b = dsub(r[(k + 1) % n], centre);
        nb = dv(nb.x + (a.y * b.z - a.z * b.y), nb.y + (a.z * b.x - a.x * b.z),
                nb.z + (a.x * b.y - a.y * b.x));
    }
    double l = dlen(nb);
    if (!(l > 0) || !isfinite(l))
        return false;
    if (ddot(nb, dsub(centre, o)) < 0)
        l = -l;
    int c = 0;
    q->p[c++] = (plane){nb.x / l, nb.y / l, nb.z / l, 0};
    for (uint32_t k = 0; k < n; k++) {
        dvec s = dcross(dsub(r[k], o), dsub(r[(k + 1) % n], o));
        double sl = dlen(s);
        if (!(sl > 0) || !isfinite(sl))
            return false;
        if (ddot(s, dsub(centre, o)) > 0)
            sl = -sl;
        q->p[c++] = (plane){s.x / sl, s.y / sl, s.z / sl, 0};
    }
    q->count = c;
    for (int i = 0; i < c; i++) {
        plane *p = &q->p[i];
        double m = -HUGE_VAL;
        for (uint32_t j = 0; j < total; j++) {
            double v = p->nx * px[j] + p->ny * py[j] + p->nz * pz[j];
            m = MAXD(m, v);
        }
        p->c = m + margin;
    }
    return true;
}

bool lc_shaft_clear(const lc_shaft *shaft, const lc_vec3 *origins, uint32_t origin_count,
                    const lc_vec3 *regions, uint32_t region_count, const lc_accel_skip *skip,
                    uint32_t layer_mask)
{
    if (!shaft)
        return false;
    shaft_query q;
    if (!query_init(&q, origins, origin_count, regions, region_count))
        return false;
    uint32_t skip_mesh = skip ? skip->mesh : LC_ACCEL_NONE;
    uint32_t skip_face = skip ? skip->face : LC_ACCEL_NONE;
    for (uint32_t i = 0; i < shaft->mesh_count; i++) {
        const shaft_mesh *m = &shaft->meshes[i];
        /* The occlusion filter's rules: these meshes are never reported. */
        if (!m->nodes || !m->casts_shadows || (m->layer_mask & layer_mask) == 0)
            continue;
        if (mesh_meets(&q, m, i == skip_mesh ? skip_face : LC_ACCEL_NONE))
            return false;
    }
    return true;
}
