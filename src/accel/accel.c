/* SPDX-License-Identifier: MIT */
#include "accel/accel.h"

#include <embree3/rtcore.h>
#include <math.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/diag.h"

/* Per mesh, what queries need after the build. The arrays are Embree's own buffers
 * (owned by the geometry, which the scene keeps alive). */
typedef struct accel_mesh {
    const float *positions; /* 3 floats per vertex */
    const uint32_t *quads;  /* Embree order, see quad_from_bi */
    uint32_t face_count;
    uint32_t layer_mask;
    bool casts_shadows;
} accel_mesh;

struct lc_accel {
    RTCDevice device;
    RTCScene scene;
    accel_mesh *meshes;
    uint32_t mesh_count;
    atomic_flag error_claimed;     /* the error callback keeps the first message only */
    char error_message[256];
    atomic_llong memory_bytes;
};

/* The occlusion query's context: Embree hands the context to the filter, so the filter
 * parameters ride behind it (the documented way to pass per-query data). */
typedef struct occlusion_context {
    struct RTCIntersectContext base; /* first member: the filter casts back from it */
    const lc_accel *accel;
    uint32_t skip_mesh, skip_face;
    uint32_t layer_mask;
} occlusion_context;

/* Embree splits quad (p0, p1, p2, p3) into (p0, p1, p3) and (p2, p3, p1), diagonal p1–p3,
 * and reports the second triangle's u', v' as u = 1 − u', v = 1 − v' (Embree 3 manual,
 * RTC_GEOMETRY_TYPE_QUAD). BI splits (v1, v2, v3, v4) along v1–v3. With
 * (p0, p1, p2, p3) = (v2, v3, v4, v1) Embree's triangles are (v2, v3, v1) and (v4, v1, v3):
 * cyclic rotations of BI's (v1, v2, v3) and (v1, v3, v4), so the diagonal and the winding
 * both match. A BI triangle (v4 == v3) becomes (v2, v3, v3, v1), whose second triangle
 * (v3, v1, v3) is degenerate and never hit. */
static void quad_from_bi(const uint32_t bi[4], uint32_t q[4])
{
    q[0] = bi[1];
    q[1] = bi[2];
    q[2] = bi[3];
    q[3] = bi[0];
}

static const char *rtc_error_name(enum RTCError code)
{
    switch (code) {
    case RTC_ERROR_NONE: return "no error";
    case RTC_ERROR_UNKNOWN: return "unknown error";
    case RTC_ERROR_INVALID_ARGUMENT: return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION: return "invalid operation";
    case RTC_ERROR_OUT_OF_MEMORY: return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU: return "unsupported CPU";
    case RTC_ERROR_CANCELLED: return "cancelled";
    }
    return "unrecognised error";
}

/* May run on any of Embree's threads: the atomic flag lets exactly one writer in. */
static void on_rtc_error(void *user, enum RTCError code, const char *str)
{
    lc_accel *a = user;
    if (atomic_flag_test_and_set(&a->error_claimed))
        return;
    snprintf(a->error_message, sizeof a->error_message, "%s", str ? str : "");
}

static bool on_rtc_memory(void *user, ssize_t bytes, bool post)
{
    lc_accel *a = user;
    atomic_fetch_add(&a->memory_bytes, (long long)bytes);
    return true;
}

/* Turns a pending Embree error (from rtcGetDeviceError, with the callback's message when
 * it has one) into a status. Returns LC_OK when there is none. */
static lc_status check_rtc(lc_accel *a, const char *what, lc_diag *diag)
{
    enum RTCError code = rtcGetDeviceError(a->device);
    if (code == RTC_ERROR_NONE)
        return LC_OK;
    const char *msg = atomic_flag_test_and_set(&a->error_claimed) ? a->error_message : "";
    lc_status st = code == RTC_ERROR_OUT_OF_MEMORY ? LC_ERROR_NOMEM : LC_ERROR_INTERNAL;
    return lc_diag_set(diag, st, "", 0, 0, "", "Embree %s failed: %s%s%s", what,
                       rtc_error_name(code), msg[0] ? ": " : "", msg);
}

static lc_status validate(const lc_accel_mesh *meshes, uint32_t mesh_count, lc_diag *diag)
{
    if (mesh_count > 0 && !meshes)
        return lc_diag_set(diag, LC_ERROR_INVALID, "", 0, 0, "", "accel: %u meshes but no array",
                           mesh_count);
    for (uint32_t i = 0; i < mesh_count; i++) {
        const lc_mesh *m = meshes[i].mesh;
        char path[64];
        snprintf(path, sizeof path, "meshes[%u]", i);
        if (!m)
            return lc_diag_set(diag, LC_ERROR_INVALID, "", 0, 0, path, "accel: mesh is NULL");
        if (m->face_count == 0)
            continue;
        if (!m->faces || !m->positions)
            return lc_diag_set(diag, LC_ERROR_INVALID, "", 0, 0, path,
                               "accel: %u faces but no face or position array", m->face_count);
        for (uint32_t f = 0; f < m->face_count; f++)
            for (int k = 0; k < 4; k++)
                if (m->faces[4 * (size_t)f + k] >= m->vertex_count)
                    return lc_diag_set(diag, LC_ERROR_INVALID, "", 0, 0, path,
                                       "accel: face %u index %u is %u; expected < %u", f, k,
                                       m->faces[4 * (size_t)f + k], m->vertex_count);
    }
    return LC_OK;
}

static lc_status add_mesh(lc_accel *a, uint32_t id, const lc_accel_mesh *in, lc_diag *diag)
{
    const lc_mesh *m = in->mesh;
    accel_mesh *out = &a->meshes[id];
    out->layer_mask = in->layer_mask;
    out->casts_shadows = in->casts_shadows;
    out->face_count = m->face_count;
    if (m->face_count == 0)
        return LC_OK;

    RTCGeometry g = rtcNewGeometry(a->device, RTC_GEOMETRY_TYPE_QUAD);
    lc_status st = check_rtc(a, "rtcNewGeometry", diag);
    if (st != LC_OK)
        return st;
    float *pos = rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                         3 * sizeof(float), m->vertex_count);
    uint32_t *quads = rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT4,
                                              4 * sizeof(uint32_t), m->face_count);
    st = check_rtc(a, "rtcSetNewGeometryBuffer", diag);
    if (st == LC_OK && (!pos || !quads))
        st = lc_diag_set(diag, LC_ERROR_NOMEM, "", 0, 0, "", "Embree returned no buffer");
    if (st != LC_OK) {
        rtcReleaseGeometry(g);
        return st;
    }
    memcpy(pos, m->positions, 3 * sizeof(float) * m->vertex_count);
    for (uint32_t f = 0; f < m->face_count; f++)
        quad_from_bi(&m->faces[4 * (size_t)f], &quads[4 * (size_t)f]);
    out->positions = pos;
    out->quads = quads;

    rtcCommitGeometry(g);
    rtcAttachGeometryByID(a->scene, g, id); /* geomID == mesh index */
    rtcReleaseGeometry(g);                  /* the scene holds the reference now */
    return check_rtc(a, "geometry commit", diag);
}

lc_status lc_accel_create(const lc_accel_mesh *meshes, uint32_t mesh_count, lc_accel **out,
                          lc_diag *diag)
{
    *out = NULL;
    lc_status st = validate(meshes, mesh_count, diag);
    if (st != LC_OK)
        return st;

    lc_accel *a = calloc(1, sizeof *a);
    if (!a)
        return lc_diag_set(diag, LC_ERROR_NOMEM, "", 0, 0, "", "accel: out of memory");
    atomic_flag_clear(&a->error_claimed);
    atomic_init(&a->memory_bytes, 0);
    a->mesh_count = mesh_count;
    a->meshes = calloc(mesh_count ? mesh_count : 1, sizeof *a->meshes);
    if (!a->meshes) {
        free(a);
        return lc_diag_set(diag, LC_ERROR_NOMEM, "", 0, 0, "", "accel: out of memory");
    }

    /* LC_EMBREE_CONFIG passes Embree's device configuration through (docs/cli.md
     * § Environment), e.g. "isa=avx2" under valgrind, which cannot run AVX-512. */
    const char *config = getenv("LC_EMBREE_CONFIG");
    a->device = rtcNewDevice(config && config[0] ? config : NULL);
    if (!a->device) {
        enum RTCError code = rtcGetDeviceError(NULL);
        lc_accel_destroy(a);
        return lc_diag_set(diag,
                           code == RTC_ERROR_OUT_OF_MEMORY ? LC_ERROR_NOMEM : LC_ERROR_INTERNAL,
                           "", 0, 0, "", "Embree rtcNewDevice failed: %s", rtc_error_name(code));
    }
    rtcSetDeviceErrorFunction(a->device, on_rtc_error, a);
    rtcSetDeviceMemoryMonitorFunction(a->device, on_rtc_memory, a);
    if (!rtcGetDeviceProperty(a->device, RTC_DEVICE_PROPERTY_FILTER_FUNCTION_SUPPORTED) ||
        !rtcGetDeviceProperty(a->device, RTC_DEVICE_PROPERTY_QUAD_GEOMETRY_SUPPORTED)) {
        lc_accel_destroy(a);
        return lc_diag_set(diag, LC_ERROR_INTERNAL, "", 0, 0, "",
                           "Embree was built without filter functions or quad geometry");
    }

    /* ROBUST: shadow rays start exactly on a surface and graze shared edges; Embree's
     * robust mode ("robust traversal, avoids optimizations that reduce arithmetic
     * accuracy ... rays shooting through edges of neighboring primitives") is the closest
     * to BI 2.79's watertight `isect_ray_tri_watertight_v3`; it cost about 10-30 % in a
     * shadow micro-benchmark.
     * CONTEXT_FILTER_FUNCTION: the occlusion rules (skip face, layers, casting) are per
     * query, so they live in the context filter, not per geometry. HIGH quality: the
     * scene is committed once and then traced millions of times. */
    a->scene = rtcNewScene(a->device);
    st = check_rtc(a, "rtcNewScene", diag);
    if (st == LC_OK) {
        rtcSetSceneFlags(a->scene, RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
        rtcSetSceneBuildQuality(a->scene, RTC_BUILD_QUALITY_HIGH);
        st = check_rtc(a, "scene setup", diag);
    }
    for (uint32_t i = 0; st == LC_OK && i < mesh_count; i++)
        st = add_mesh(a, i, &meshes[i], diag);
    if (st == LC_OK) {
        rtcCommitScene(a->scene);
        st = check_rtc(a, "rtcCommitScene", diag);
    }
    if (st != LC_OK) {
        lc_accel_destroy(a);
        return st;
    }
    *out = a;
    return LC_OK;
}

void lc_accel_destroy(lc_accel *accel)
{
    if (!accel)
        return;
    if (accel->scene)
        rtcReleaseScene(accel->scene);
    if (accel->device)
        rtcReleaseDevice(accel->device);
    free(accel->meshes);
    free(accel);
}

size_t lc_accel_memory_bytes(const lc_accel *accel)
{
    long long b = atomic_load(&((lc_accel *)accel)->memory_bytes);
    return b > 0 ? (size_t)b : 0;
}

/* Embree takes ray origin and direction components within ±1.844e18 only (FLT_LARGE in its
 * RayK::valid; the Debian build asserts it and aborts): a camera placed farther out than that
 * would crash it. Such a ray is not traced: it hits nothing (render/prepare.c refuses a mesh
 * vertex outside the same range). */
static const float LC_ACCEL_COORD_MAX = 1.844e18f;

static inline bool in_range(float x)
{
    return fabsf(x) <= LC_ACCEL_COORD_MAX; /* false for NaN and ±inf too */
}

/* Branch-free (`&`, not `&&`): it runs for every lane of every packet. */
static inline bool ray_ok(lc_vec3 o, lc_vec3 d)
{
    return in_range(o.x) & in_range(o.y) & in_range(o.z) & in_range(d.x) & in_range(d.y) &
           in_range(d.z) & ((d.x != 0.0f) | (d.y != 0.0f) | (d.z != 0.0f));
}

static lc_vec3 vertex(const accel_mesh *m, uint32_t i)
{
    const float *p = &m->positions[3 * (size_t)i];
    return lc_v3(p[0], p[1], p[2]);
}

/* Maps Embree's quad parametrization to the BI triangle; see quad_from_bi for the layout
 * (v1, v2, v3, v4) = (p3, p0, p1, p2).
 * Triangle 0 is Embree's (p0, p1, p3) = (v2, v3, v1) with point (1−u−v)·v2 + u·v3 + v·v1,
 * hit when u + v ≤ 1: relative to (v1, v2, v3) the weights of v2, v3 are 1−u−v, u.
 * Triangle 1 is (p2, p3, p1) = (v4, v1, v3) with u' = 1−u, v' = 1−v and point
 * (1−u'−v')·v4 + u'·v1 + v'·v3: relative to (v1, v3, v4) the weights of v3, v4 are
 * 1−v, u+v−1. */
static void fill_hit(const lc_accel *a, unsigned geom_id, unsigned prim_id, float u, float v,
                     float t, lc_vec3 embree_ng, lc_accel_hit *hit)
{
    const accel_mesh *m = &a->meshes[geom_id];
    const uint32_t *q = &m->quads[4 * (size_t)prim_id];
    bool is_tri = q[2] == q[1];
    lc_vec3 A = vertex(m, q[3]), B, C;
    hit->mesh = geom_id;
    hit->face = prim_id;
    hit->t = t;
    if (is_tri || u + v <= 1.0f) {
        hit->triangle = 0;
        hit->u = 1.0f - u - v;
        hit->v = u;
        B = vertex(m, q[0]);
        C = vertex(m, q[1]);
    } else {
        hit->triangle = 1;
        hit->u = 1.0f - v;
        hit->v = u + v - 1.0f;
        B = vertex(m, q[1]);
        C = vertex(m, q[2]);
    }
    lc_vec3 n = lc_v3_normalize(lc_v3_cross(lc_v3_sub(B, A), lc_v3_sub(C, A)));
    if (n.x == 0.0f && n.y == 0.0f && n.z == 0.0f) /* sliver below float precision */
        n = lc_v3_normalize(embree_ng);
    hit->ng = n;
}

bool lc_accel_intersect(const lc_accel *accel, lc_vec3 origin, lc_vec3 dir, float tnear,
                        float tfar, lc_accel_hit *hit)
{
    if (!ray_ok(origin, dir) || !(tnear <= tfar) || isnan(tnear))
        return false;
    struct RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    struct RTCRayHit rh;
    rh.ray.org_x = origin.x;
    rh.ray.org_y = origin.y;
    rh.ray.org_z = origin.z;
    rh.ray.tnear = tnear;
    rh.ray.dir_x = dir.x;
    rh.ray.dir_y = dir.y;
    rh.ray.dir_z = dir.z;
    rh.ray.time = 0.0f;
    rh.ray.tfar = tfar;
    rh.ray.mask = 0xFFFFFFFFu;
    rh.ray.id = 0;
    rh.ray.flags = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(accel->scene, &ctx, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID)
        return false;
    fill_hit(accel, rh.hit.geomID, rh.hit.primID, rh.hit.u, rh.hit.v, rh.ray.tfar,
             lc_v3(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z), hit);
    return true;
}

/* Embree's RTCRayN / RTCHitN accessors are C++ only; these read the same SOA layout
 * (rtcore_ray.h: tfar is the 9th float row, primID and geomID the 6th and 7th rows). */
static float rayn_tfar(const struct RTCRayN *ray, unsigned n, unsigned i)
{
    return ((const float *)ray)[8 * n + i];
}
static unsigned hitn_prim_id(const struct RTCHitN *hit, unsigned n, unsigned i)
{
    return ((const unsigned *)hit)[5 * n + i];
}
static unsigned hitn_geom_id(const struct RTCHitN *hit, unsigned n, unsigned i)
{
    return ((const unsigned *)hit)[6 * n + i];
}

/* Context filter for shadow rays (any N): rejects candidate hits on the skip face, on
 * meshes that do not cast shadows or share no layer, and at t ≤ 0 (Embree's own test
 * would accept t == tnear == 0; BI 2.79 needs 0 < t). In a filter the ray's tfar holds
 * the candidate distance. */
static void occlusion_filter(const struct RTCFilterFunctionNArguments *args)
{
    const occlusion_context *c = (const occlusion_context *)args->context;
    const lc_accel *a = c->accel;
    unsigned n = args->N;
    for (unsigned i = 0; i < n; i++) {
        if (args->valid[i] == 0)
            continue;
        unsigned g = hitn_geom_id(args->hit, n, i);
        unsigned p = hitn_prim_id(args->hit, n, i);
        const accel_mesh *m = &a->meshes[g];
        if ((g == c->skip_mesh && p == c->skip_face) || !m->casts_shadows ||
            (m->layer_mask & c->layer_mask) == 0 || !(rayn_tfar(args->ray, n, i) > 0.0f))
            args->valid[i] = 0;
    }
}

static void init_occlusion(occlusion_context *c, const lc_accel *a, const lc_accel_skip *skip,
                           uint32_t layer_mask)
{
    rtcInitIntersectContext(&c->base);
    c->base.filter = occlusion_filter;
    c->accel = a;
    c->skip_mesh = skip ? skip->mesh : LC_ACCEL_NONE;
    c->skip_face = skip ? skip->face : LC_ACCEL_NONE;
    c->layer_mask = layer_mask;
}

/* Embree accepts t ≤ tfar; the largest float below tfar makes the far end open. */
static inline float open_tfar(float tfar)
{
    /* The far end is open: a surface exactly at tfar (the lamp itself, or a face through
     * it) must not occlude. Embree's computed hit distance carries its own rounding, and
     * that differs by kernel: an exact t = 1 comes back as 1 on the AVX-512 kernels but as
     * 0.99999994 (one ulp below) on AVX2. So the ray ends a relative 2^-20 short of tfar,
     * far above any kernel's error and far below any distance a scene can resolve.
     * Callers refuse tfar <= 0 and NaN before; +inf stays +inf. */
    return tfar * 0x1.ffffep-1f;
}

bool lc_accel_occluded(const lc_accel *accel, lc_vec3 origin, lc_vec3 dir, float tfar,
                       const lc_accel_skip *skip, uint32_t layer_mask)
{
    if (!ray_ok(origin, dir) || !(tfar > 0.0f) || layer_mask == 0)
        return false;
    occlusion_context c;
    init_occlusion(&c, accel, skip, layer_mask);
    struct RTCRay r;
    r.org_x = origin.x;
    r.org_y = origin.y;
    r.org_z = origin.z;
    r.tnear = 0.0f;
    r.dir_x = dir.x;
    r.dir_y = dir.y;
    r.dir_z = dir.z;
    r.time = 0.0f;
    r.tfar = open_tfar(tfar);
    r.mask = 0xFFFFFFFFu;
    r.id = 0;
    r.flags = 0;
    rtcOccluded1(accel->scene, &c.base, &r);
    /* Embree marks an occluded ray by setting tfar to −inf. */
    return r.tfar < 0.0f;
}

uint32_t lc_accel_occluded16(const lc_accel *accel, uint32_t count, const lc_ray_batch *rays,
                             const lc_accel_skip *skip, uint32_t layer_mask)
{
    if (count > 16)
        count = 16;
    if (layer_mask == 0 || count == 0)
        return 0;
    occlusion_context c;
    init_occlusion(&c, accel, skip, layer_mask);
    /* The batch's rows are RTCRay16's rows: copy them whole, then one straight loop (no
     * branches, so it vectorises) checks each lane and fills the constant rows. A lane
     * that fails the check is traced as a harmless ray and its bit dropped. */
    _Static_assert(sizeof rays->org_x == sizeof ((struct RTCRay16 *)0)->org_x, "row size");
    _Alignas(64) int valid[16];
    struct RTCRay16 r;
    memcpy(r.org_x, rays->org_x, sizeof r.org_x);
    memcpy(r.org_y, rays->org_y, sizeof r.org_y);
    memcpy(r.org_z, rays->org_z, sizeof r.org_z);
    memcpy(r.dir_x, rays->dir_x, sizeof r.dir_x);
    memcpy(r.dir_y, rays->dir_y, sizeof r.dir_y);
    memcpy(r.dir_z, rays->dir_z, sizeof r.dir_z);
    for (int i = 0; i < 16; i++) {
        int ok = (i < (int)count) & ray_ok(lc_ray_batch_origin(rays, (uint32_t)i),
                                           lc_ray_batch_dir(rays, (uint32_t)i)) &
                 (rays->tfar[i] > 0.0f);
        valid[i] = -ok;
    }
    for (int i = 0; i < 16; i++) {
        bool ok = valid[i] != 0;
        r.org_x[i] = ok ? r.org_x[i] : 0.0f;
        r.org_y[i] = ok ? r.org_y[i] : 0.0f;
        r.org_z[i] = ok ? r.org_z[i] : 0.0f;
        r.dir_x[i] = ok ? r.dir_x[i] : 0.0f;
        r.dir_y[i] = ok ? r.dir_y[i] : 0.0f;
        r.dir_z[i] = ok ? r.dir_z[i] : 1.0f;
        r.tfar[i] = ok ? open_tfar(rays->tfar[i]) : 0.0f;
        r.tnear[i] = 0.0f;
        r.time[i] = 0.0f;
        r.mask[i] = 0xFFFFFFFFu;
        r.id[i] = (unsigned)i;
        r.flags[i] = 0;
    }
    uint32_t traced = 0;
    for (int i = 0; i < 16; i++)
        traced |= (uint32_t)(valid[i] & 1) << i;
    if (!traced)
        return 0;
    /* The rays of a soft shadow share an origin and aim at one lamp; the coherent hint
     * roughly doubled packet throughput in a micro-benchmark (Embree 3.13, AVX-512). */
    c.base.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    rtcOccluded16(valid, accel->scene, &c.base, &r);
    uint32_t mask = 0;
    for (uint32_t i = 0; i < 16; i++)
        mask |= (uint32_t)(r.tfar[i] < 0.0f) << i;
    return mask & traced;
}

uint32_t lc_accel_intersect16(const lc_accel *accel, uint32_t count, const lc_vec3 *origins,
                              const lc_vec3 *dirs, float tnear, float tfar, lc_accel_hit *hits)
{
    if (count > 16)
        count = 16;
    if (count == 0 || isnan(tnear) || !(tnear <= tfar))
        return 0;
    struct RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    _Alignas(64) int valid[16];
    struct RTCRayHit16 rh;
    uint32_t traced = 0;
    for (uint32_t i = 0; i < 16; i++) {
        bool ok = i < count && ray_ok(origins[i], dirs[i]);
        valid[i] = ok ? -1 : 0;
        lc_vec3 o = ok ? origins[i] : lc_v3(0, 0, 0), d = ok ? dirs[i] : lc_v3(0, 0, 1);
        rh.ray.org_x[i] = o.x;
        rh.ray.org_y[i] = o.y;
        rh.ray.org_z[i] = o.z;
        rh.ray.dir_x[i] = d.x;
        rh.ray.dir_y[i] = d.y;
        rh.ray.dir_z[i] = d.z;
        rh.ray.tnear[i] = tnear;
        rh.ray.tfar[i] = ok ? tfar : -INFINITY;
        rh.ray.time[i] = 0.0f;
        rh.ray.mask[i] = 0xFFFFFFFFu;
        rh.ray.id[i] = i;
        rh.ray.flags[i] = 0;
        rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
        rh.hit.primID[i] = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
        traced |= ok ? 1u << i : 0u;
    }
    if (!traced)
        return 0;
    rtcIntersect16(valid, accel->scene, &ctx, &rh);
    uint32_t mask = 0;
    for (uint32_t i = 0; i < 16; i++) {
        if (!(traced >> i & 1u) || rh.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID)
            continue;
        fill_hit(accel, rh.hit.geomID[i], rh.hit.primID[i], rh.hit.u[i], rh.hit.v[i],
                 rh.ray.tfar[i], lc_v3(rh.hit.Ng_x[i], rh.hit.Ng_y[i], rh.hit.Ng_z[i]), &hits[i]);
        mask |= 1u << i;
    }
    return mask;
}
