/* SPDX-License-Identifier: MIT */
/* The shadow-ray limit: Lucerna's own shadow rays for one frame, traced through raw Embree with
 * no shading, no sampling and no estimator — what the hardware and Embree can do on exactly
 * those rays.
 *
 *   embree_limit record SCENE RAYS [--set K=V]...     render once (1 thread) and dump every
 *                                                     shadow-ray batch to the file RAYS
 *   embree_limit trace SCENE RAYS [--set K=V]... [--threads N] [--mode 1|16] [--label L]
 *                                                     build the same geometry in a fresh Embree
 *                                                     scene and trace the dumped rays
 *   embree_limit pov-mesh SCENE OUT.inc [--set K=V]... the scene's triangles as POV-Ray mesh2
 *
 * The geometry comes from Lucerna's render state (world-space BI faces, as quads, the same scene
 * flags and build quality as src/accel), so hits are the same; the skip face and layer mask of
 * each batch go through the same kind of context filter, so the result bits must match the
 * recorded ones (counted as "mismatches"). --mode 16 traces each recorded batch as one
 * rtcOccluded16 packet (Lucerna's batching); --mode 1 traces every ray alone with rtcOccluded1.
 * `trace` prints one JSON line; only the trace loop is timed. */
#include <embree3/rtcore.h>
#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>

#include "core/diag.h"
#include "render/prepare.h"

enum { MAX_SETS = 64, CHUNK = 1024 };

static const char MAGIC[8] = {'L', 'C', 'R', 'A', 'Y', 'S', '1', '\0'};

/* One recorded batch, followed by count × (origin, dir, tfar) = 7 floats per ray. */
typedef struct batch_header {
    uint32_t count, skip_mesh, skip_face, layer_mask, occluded;
} batch_header;

typedef struct recorder {
    FILE *f;
    pthread_mutex_t lock;
    uint64_t batches, rays;
    int failed;
} recorder;

static void record_hook(void *ctx, uint32_t count, const lc_ray_batch *b,
                        const lc_accel_skip *skip, uint32_t layer_mask, uint32_t occluded)
{
    recorder *r = ctx;
    batch_header h = {count, skip->mesh, skip->face, layer_mask, occluded};
    float buf[16 * 7];
    for (uint32_t i = 0; i < count; i++) {
        float *p = &buf[7 * i];
        p[0] = b->org_x[i], p[1] = b->org_y[i], p[2] = b->org_z[i];
        p[3] = b->dir_x[i], p[4] = b->dir_y[i], p[5] = b->dir_z[i];
        p[6] = b->tfar[i];
    }
    pthread_mutex_lock(&r->lock);
    if (fwrite(&h, sizeof h, 1, r->f) != 1 || fwrite(buf, 7 * sizeof(float), count, r->f) != count)
        r->failed = 1;
    r->batches++;
    r->rays += count;
    pthread_mutex_unlock(&r->lock);
}

static double now(clockid_t c)
{
    struct timespec ts;
    clock_gettime(c, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static long peak_rss_bytes(void)
{
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    return ru.ru_maxrss * 1024L;
}

static lc_scene *load_scene(const char *path, const char *const *sets, int nsets)
{
    lc_scene *scene = NULL;
    lc_diag diag;
    memset(&diag, 0, sizeof diag);
    if (lc_scene_load(path, sets, nsets, &scene, &diag) != LC_OK) {
        fprintf(stderr, "embree_limit: %s: %s\n", path, diag.message);
        return NULL;
    }
    return scene;
}

/* The scene and its render state (meshes, accelerator), or NULL with the error printed. */
static lc_scene *load_state(const char *scene_path, const char *const *sets, int nsets,
                            lc_render_state *state)
{
    lc_scene *scene = load_scene(scene_path, sets, nsets);
    if (!scene)
        return NULL;
    lc_diag diag;
    memset(&diag, 0, sizeof diag);
    if (lc_render_state_build(state, scene, &diag) != LC_OK) {
        fprintf(stderr, "embree_limit: %s\n", diag.message);
        lc_scene_destroy(scene);
        return NULL;
    }
    return scene;
}

static int cmd_record(const char *scene_path, const char *rays_path, const char *const *sets, int nsets)
{
    lc_scene *scene = load_scene(scene_path, sets, nsets);
    if (!scene)
        return 2;
    recorder r;
    memset(&r, 0, sizeof r);
    r.f = fopen(rays_path, "wb");
    if (!r.f) {
        perror(rays_path);
        return 1;
    }
    setvbuf(r.f, NULL, _IOFBF, 1 << 22);
    fwrite(MAGIC, 1, sizeof MAGIC, r.f);
    pthread_mutex_init(&r.lock, NULL);
    lc_render_options opt;
    lc_render_options_init(&opt);
    opt.threads = 1; /* one thread: the file keeps a render thread's ray order */
    lc_image *img = NULL;
    lc_diag diag;
    memset(&diag, 0, sizeof diag);
    lc_status st = lc_render_internal(scene, &opt, record_hook, &r, &img, NULL, &diag);
    if (fclose(r.f) != 0)
        r.failed = 1;
    lc_render_image_destroy(img);
    lc_scene_destroy(scene);
    if (st != LC_OK || r.failed) {
        fprintf(stderr, "embree_limit: record failed: %s\n", st != LC_OK ? diag.message : "write error");
        return 1;
    }
    printf("{\"recorded_batches\": %llu, \"recorded_rays\": %llu}\n",
           (unsigned long long)r.batches, (unsigned long long)r.rays);
    return 0;
}

/* --- trace --- */

typedef struct limit_mesh {
    uint32_t layer_mask;
    int casts_shadows;
} limit_mesh;

typedef struct limit_ctx {
    struct RTCIntersectContext base; /* first: the filter casts back from it */
    const limit_mesh *meshes;
    uint32_t skip_mesh, skip_face, layer_mask;
} limit_ctx;

/* The same rejection as src/accel's occlusion filter: the skip face, non-casting meshes,
 * layers, and t ≤ 0. SOA rows of RTCRayN / RTCHitN as in rtcore_ray.h. */
static void limit_filter(const struct RTCFilterFunctionNArguments *args)
{
    const limit_ctx *c = (const limit_ctx *)args->context;
    unsigned n = args->N;
    for (unsigned i = 0; i < n; i++) {
        if (args->valid[i] == 0)
            continue;
        unsigned p = ((const unsigned *)args->hit)[5 * n + i];
        unsigned g = ((const unsigned *)args->hit)[6 * n + i];
        float t = ((const float *)args->ray)[8 * n + i];
        const limit_mesh *m = &c->meshes[g];
        if ((g == c->skip_mesh && p == c->skip_face) || !m->casts_shadows ||
            (m->layer_mask & c->layer_mask) == 0 || !(t > 0.0f))
            args->valid[i] = 0;
    }
}

typedef struct trace_job {
    RTCScene scene;
    const limit_mesh *meshes;
    const unsigned char *data;    /* the batches */
    const uint64_t *offsets;      /* byte offset of each batch */
    uint64_t batch_count;
    int mode;
    atomic_ullong next;
    atomic_ullong mismatches, occluded;
} trace_job;

static void init_ctx(limit_ctx *c, const trace_job *j, const batch_header *h)
{
    rtcInitIntersectContext(&c->base);
    c->base.filter = limit_filter;
    c->meshes = j->meshes;
    c->skip_mesh = h->skip_mesh;
    c->skip_face = h->skip_face;
    c->layer_mask = h->layer_mask;
}

static void *trace_worker(void *arg)
{
    trace_job *j = arg;
    uint64_t mism = 0, occ = 0;
    for (;;) {
        uint64_t b0 = atomic_fetch_add(&j->next, CHUNK);
        if (b0 >= j->batch_count)
            break;
        uint64_t b1 = b0 + CHUNK < j->batch_count ? b0 + CHUNK : j->batch_count;
        for (uint64_t b = b0; b < b1; b++) {
            batch_header h;
            memcpy(&h, j->data + j->offsets[b], sizeof h);
            const float *rays = (const float *)(j->data + j->offsets[b] + sizeof h);
            limit_ctx c;
            init_ctx(&c, j, &h);
            uint32_t mask = 0;
            if (j->mode == 1) {
                for (uint32_t i = 0; i < h.count; i++) {
                    const float *p = &rays[7 * i];
                    struct RTCRay r = {p[0], p[1], p[2], 0.0f, p[3], p[4], p[5], 0.0f,
                                       nextafterf(p[6], 0.0f), 0xFFFFFFFFu, i, 0};
                    rtcOccluded1(j->scene, &c.base, &r);
                    mask |= r.tfar < 0.0f ? 1u << i : 0u;
                }
            } else {
                _Alignas(64) int valid[16];
                struct RTCRay16 r;
                for (uint32_t i = 0; i < 16; i++) {
                    const float *p = &rays[7 * (i < h.count ? i : 0)];
                    valid[i] = i < h.count ? -1 : 0;
                    r.org_x[i] = p[0], r.org_y[i] = p[1], r.org_z[i] = p[2];
                    r.dir_x[i] = p[3], r.dir_y[i] = p[4], r.dir_z[i] = p[5];
                    r.tnear[i] = 0.0f;
                    r.tfar[i] = nextafterf(p[6], 0.0f);
                    r.time[i] = 0.0f;
                    r.mask[i] = 0xFFFFFFFFu;
                    r.id[i] = i;
                    r.flags[i] = 0;
                }
                c.base.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
                rtcOccluded16(valid, j->scene, &c.base, &r);
                for (uint32_t i = 0; i < h.count; i++)
                    mask |= r.tfar[i] < 0.0f ? 1u << i : 0u;
            }
            uint32_t want = h.occluded & (h.count >= 32 ? 0xFFFFFFFFu : (1u << h.count) - 1u);
            mism += (uint64_t)__builtin_popcount(mask ^ want);
            occ += (uint64_t)__builtin_popcount(mask);
        }
    }
    atomic_fetch_add(&j->mismatches, mism);
    atomic_fetch_add(&j->occluded, occ);
    return NULL;
}

static unsigned char *read_file(const char *path, size_t *size)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    unsigned char *buf = n > 0 ? malloc((size_t)n) : NULL;
    if (buf && fread(buf, 1, (size_t)n, f) != (size_t)n) {
        free(buf);
        buf = NULL;
    }
    fclose(f);
    *size = buf ? (size_t)n : 0;
    return buf;
}

static int cmd_trace(const char *scene_path, const char *rays_path, const char *const *sets, int nsets,
                     int threads, int mode, const char *label)
{
    size_t size;
    unsigned char *data = read_file(rays_path, &size);
    if (!data || size < sizeof MAGIC || memcmp(data, MAGIC, sizeof MAGIC) != 0) {
        fprintf(stderr, "embree_limit: %s: not a ray file\n", rays_path);
        return 1;
    }
    uint64_t cap = 1 << 20, count = 0, rays = 0;
    uint64_t *offsets = malloc(cap * sizeof *offsets);
    for (size_t at = sizeof MAGIC; at + sizeof(batch_header) <= size;) {
        batch_header h;
        memcpy(&h, data + at, sizeof h);
        if (h.count == 0 || h.count > 16 || at + sizeof h + 28u * h.count > size) {
            fprintf(stderr, "embree_limit: %s: corrupt at byte %zu\n", rays_path, at);
            return 1;
        }
        if (count == cap)
            offsets = realloc(offsets, (cap *= 2) * sizeof *offsets);
        offsets[count++] = at;
        rays += h.count;
        at += sizeof h + 28u * h.count;
    }

    lc_render_state state;
    lc_scene *scene = load_state(scene_path, sets, nsets, &state);
    if (!scene)
        return 2;
    /* The render state holds Lucerna's own accelerator too; only the raw scene below is used. */
    RTCDevice dev = rtcNewDevice(NULL);
    RTCScene rs = rtcNewScene(dev);
    rtcSetSceneFlags(rs, RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
    rtcSetSceneBuildQuality(rs, RTC_BUILD_QUALITY_HIGH);
    limit_mesh *meshes = calloc((size_t)state.mesh_count + 1, sizeof *meshes);
    for (int i = 0; i < state.mesh_count; i++) {
        const lc_mesh *m = &state.meshes[i].mesh;
        meshes[i].layer_mask = state.meshes[i].object->layers;
        meshes[i].casts_shadows = state.meshes[i].material->use_cast_shadows;
        if (m->face_count == 0)
            continue;
        RTCGeometry g = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_QUAD);
        float *pos = rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                             3 * sizeof(float), m->vertex_count);
        uint32_t *q = rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT4,
                                              4 * sizeof(uint32_t), m->face_count);
        memcpy(pos, m->positions, 3 * sizeof(float) * m->vertex_count);
        /* BI (v1, v2, v3, v4) as Embree (v2, v3, v4, v1): the same diagonal as src/accel */
        for (uint32_t f = 0; f < m->face_count; f++) {
            const uint32_t *bi = &m->faces[4 * (size_t)f];
            uint32_t *o = &q[4 * (size_t)f];
            o[0] = bi[1], o[1] = bi[2], o[2] = bi[3], o[3] = bi[0];
        }
        rtcCommitGeometry(g);
        rtcAttachGeometryByID(rs, g, (unsigned)i);
        rtcReleaseGeometry(g);
    }
    rtcCommitScene(rs);
    if (rtcGetDeviceError(dev) != RTC_ERROR_NONE) {
        fprintf(stderr, "embree_limit: Embree failed to build the scene\n");
        return 1;
    }

    trace_job job;
    memset(&job, 0, sizeof job);
    job.scene = rs;
    job.meshes = meshes;
    job.data = data;
    job.offsets = offsets;
    job.batch_count = count;
    job.mode = mode;
    if (threads < 1)
        threads = 1;
    pthread_t tids[64];
    if (threads > 64)
        threads = 64;
    double w0 = now(CLOCK_MONOTONIC), c0 = now(CLOCK_PROCESS_CPUTIME_ID);
    for (int i = 1; i < threads; i++)
        pthread_create(&tids[i], NULL, trace_worker, &job);
    trace_worker(&job);
    for (int i = 1; i < threads; i++)
        pthread_join(tids[i], NULL);
    double wall = now(CLOCK_MONOTONIC) - w0, cpu = now(CLOCK_PROCESS_CPUTIME_ID) - c0;

    printf("{\"case\": \"%s\", \"tool\": \"embree_limit\", \"mode\": \"rtcOccluded%d\", "
           "\"threads\": %d, \"rays\": %llu, \"batches\": %llu, \"occluded\": %llu, "
           "\"mismatches\": %llu, \"wall\": %.6f, \"cpu\": %.6f, \"rays_per_s\": %.0f, "
           "\"peak_rss_bytes\": %ld}\n",
           label, mode, threads, (unsigned long long)rays, (unsigned long long)count,
           (unsigned long long)atomic_load(&job.occluded),
           (unsigned long long)atomic_load(&job.mismatches), wall, cpu,
           wall > 0 ? (double)rays / wall : 0.0, peak_rss_bytes());
    rtcReleaseScene(rs);
    rtcReleaseDevice(dev);
    free(meshes);
    lc_render_state_free(&state);
    lc_scene_destroy(scene);
    free(offsets);
    free(data);
    return atomic_load(&job.mismatches) == 0 ? 0 : 3;
}

/* POV-Ray's copy of the geometry: every render mesh as a mesh2 of BI triangles in world
 * space, Blender (x, y, z) as POV (x, z, y) (Z-up right-handed to Y-up left-handed, so the
 * picture is not mirrored), with vertex normals on smooth meshes and a texture from the
 * material's diffuse and specular values. */
static int cmd_pov_mesh(const char *scene_path, const char *out_path, const char *const *sets,
                        int nsets)
{
    lc_render_state state;
    lc_scene *scene = load_state(scene_path, sets, nsets, &state);
    if (!scene)
        return 2;
    FILE *f = fopen(out_path, "w");
    if (!f) {
        perror(out_path);
        return 1;
    }
    uint64_t tris = 0;
    for (int i = 0; i < state.mesh_count; i++) {
        const lc_mesh *m = &state.meshes[i].mesh;
        const lc_material *mat = state.meshes[i].material;
        if (m->face_count == 0)
            continue;
        uint32_t nt = 0;
        for (uint32_t fc = 0; fc < m->face_count; fc++)
            nt += lc_mesh_face_is_quad(m, fc) ? 2u : 1u;
        fprintf(f, "mesh2 {\n vertex_vectors { %u", m->vertex_count);
        for (uint32_t v = 0; v < m->vertex_count; v++)
            fprintf(f, ",\n<%.7g,%.7g,%.7g>", m->positions[3 * v], m->positions[3 * v + 2],
                    m->positions[3 * v + 1]);
        fprintf(f, " }\n");
        if (m->smooth && m->normals) {
            fprintf(f, " normal_vectors { %u", m->vertex_count);
            for (uint32_t v = 0; v < m->vertex_count; v++)
                fprintf(f, ",\n<%.7g,%.7g,%.7g>", m->normals[3 * v], m->normals[3 * v + 2],
                        m->normals[3 * v + 1]);
            fprintf(f, " }\n");
        }
        fprintf(f, " face_indices { %u", nt);
        for (uint32_t fc = 0; fc < m->face_count; fc++) {
            const uint32_t *q = &m->faces[4 * (size_t)fc];
            fprintf(f, ",\n<%u,%u,%u>", q[0], q[1], q[2]);
            if (lc_mesh_face_is_quad(m, fc))
                fprintf(f, ",\n<%u,%u,%u>", q[0], q[2], q[3]);
        }
        fprintf(f, " }\n texture { pigment { rgb <%g,%g,%g> } finish { ambient 0 diffuse %g "
                   "specular %g roughness %g } }\n}\n",
                mat->diffuse_color[0], mat->diffuse_color[1], mat->diffuse_color[2],
                mat->diffuse_intensity, mat->specular_intensity,
                1.0 / (double)(mat->specular_hardness > 0 ? mat->specular_hardness : 1));
        tris += nt;
    }
    int bad = fclose(f) != 0;
    printf("{\"pov_triangles\": %llu}\n", (unsigned long long)tris);
    lc_render_state_free(&state);
    lc_scene_destroy(scene);
    return bad;
}

static int usage(void)
{
    fprintf(stderr, "usage: embree_limit record SCENE RAYS [--set K=V]...\n"
                    "       embree_limit trace SCENE RAYS [--set K=V]... [--threads N] [--mode 1|16] [--label L]\n"
                    "       embree_limit pov-mesh SCENE OUT.inc [--set K=V]...\n");
    return 2;
}

int main(int argc, char **argv)
{
    if (argc < 4)
        return usage();
    const char *sets[MAX_SETS];
    memset(sets, 0, sizeof sets);
    int nsets = 0, threads = 1, mode = 16;
    const char *label = "";
    for (int i = 4; i < argc; i++) {
        if (!strcmp(argv[i], "--set") && i + 1 < argc && nsets < MAX_SETS)
            sets[nsets++] = argv[++i];
        else if (!strcmp(argv[i], "--threads") && i + 1 < argc)
            threads = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--mode") && i + 1 < argc)
            mode = atoi(argv[++i]) == 1 ? 1 : 16;
        else if (!strcmp(argv[i], "--label") && i + 1 < argc)
            label = argv[++i];
        else
            return usage();
    }
    if (!strcmp(argv[1], "record"))
        return cmd_record(argv[2], argv[3], sets, nsets);
    if (!strcmp(argv[1], "pov-mesh"))
        return cmd_pov_mesh(argv[2], argv[3], sets, nsets);
    if (!strcmp(argv[1], "trace"))
        return cmd_trace(argv[2], argv[3], sets, nsets, threads, mode, label);
    return usage();
}
