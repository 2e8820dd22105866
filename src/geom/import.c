/* SPDX-License-Identifier: MIT */
#include "geom/import.h"

#include <assimp/cimport.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <dlfcn.h>
#include <errno.h>
#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/diag.h"

/* Row-major 3×4 affine transform, the layout of aiMatrix4x4 (a1..a4 is the first row). */
typedef struct affine { double m[3][4]; } affine;

static affine affine_from_ai(const struct aiMatrix4x4 *a)
{
    affine r = {{{a->a1, a->a2, a->a3, a->a4},
                 {a->b1, a->b2, a->b3, a->b4},
                 {a->c1, a->c2, a->c3, a->c4}}};
    return r;
}

static affine affine_mul(const affine *p, const affine *q)
{
    affine r;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 4; j++) {
            double s = j == 3 ? p->m[i][3] : 0.0;
            for (int k = 0; k < 3; k++)
                s += p->m[i][k] * q->m[k][j];
            r.m[i][j] = s;
        }
    return r;
}

static bool ends_with(const char *s, const char *suffix)
{
    size_t n = strlen(s), k = strlen(suffix);
    if (k > n)
        return false;
    for (size_t i = 0; i < k; i++) {
        char c = s[n - k + i];
        if (c >= 'A' && c <= 'Z')
            c = (char)(c - 'A' + 'a');
        if (c != suffix[i])
            return false;
    }
    return true;
}

/* Blender's importers convert Y-up files with axis_conversion(forward −Z, up Y):
 * (x, y, z) → (x, −z, y). */
static const affine y_up_to_z_up = {{{1, 0, 0, 0}, {0, 0, -1, 0}, {0, 1, 0, 0}}};
static const affine identity_affine = {{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}}};

static affine axis_conversion(const char *path, const struct aiScene *scene)
{
    if (ends_with(path, ".obj") || ends_with(path, ".gltf") || ends_with(path, ".glb"))
        return y_up_to_z_up;
    if (ends_with(path, ".fbx") && scene->mMetaData) {
        int32_t up = 1, sign = 1;
        for (unsigned i = 0; i < scene->mMetaData->mNumProperties; i++) {
            const struct aiMetadataEntry *e = &scene->mMetaData->mValues[i];
            const char *key = scene->mMetaData->mKeys[i].data;
            if (e->mType == AI_INT32 && e->mData) {
                if (strcmp(key, "UpAxis") == 0)
                    up = *(const int32_t *)e->mData;
                else if (strcmp(key, "UpAxisSign") == 0)
                    sign = *(const int32_t *)e->mData;
            }
        }
        if (up == 1 && sign > 0)
            return y_up_to_z_up;
    }
    return identity_affine;
}

typedef struct builder {
    lc_mesh mesh;
    size_t vcap, fcap;
    uint32_t *remap;  /* per aiMesh vertex: welded output index */
    uint32_t *table;  /* open-addressing hash over output vertices of the current instance */
    size_t table_cap;
    const char *path; /* the file, for errors */
} builder;

static bool grow(void **p, size_t *cap, size_t need, size_t elem)
{
    if (need <= *cap)
        return true;
    size_t c = *cap ? *cap : 256;
    while (c < need)
        c *= 2;
    void *q = realloc(*p, c * elem);
    if (!q)
        return false;
    *p = q;
    *cap = c;
    return true;
}

static uint64_t hash_pos(const float *p)
{
    uint64_t h = 1469598103934665603ull;
    for (int k = 0; k < 3; k++) {
        float v = p[k] == 0.0f ? 0.0f : p[k]; /* −0 and +0 weld */
        uint32_t bits;
        memcpy(&bits, &v, sizeof bits);
        h = (h ^ bits) * 1099511628211ull;
        h ^= h >> 29;
    }
    return h;
}

static lc_status add_instance(builder *b, const struct aiMesh *am, const affine *t,
                              lc_diag *diag)
{
    if (am->mNumVertices == 0 || am->mNumFaces == 0 || !am->mVertices)
        return LC_OK;
    uint32_t base = b->mesh.vertex_count;
    if ((uint64_t)base + am->mNumVertices > UINT32_MAX / 3)
        return lc_diag_set(diag, LC_ERROR_INVALID, NULL, 0, 0, NULL, "mesh file too large");
    if (!grow((void **)&b->mesh.positions, &b->vcap,
              ((size_t)base + am->mNumVertices) * 3, sizeof(float)))
        return lc_diag_set(diag, LC_ERROR_NOMEM, NULL, 0, 0, NULL, "out of memory");
    free(b->remap);
    free(b->table);
    b->table_cap = 1;
    while (b->table_cap < 2 * (size_t)am->mNumVertices)
        b->table_cap *= 2;
    b->remap = malloc(sizeof(uint32_t) * am->mNumVertices);
    b->table = malloc(sizeof(uint32_t) * b->table_cap);
    if (!b->remap || !b->table)
        return lc_diag_set(diag, LC_ERROR_NOMEM, NULL, 0, 0, NULL, "out of memory");
    memset(b->table, 0xff, sizeof(uint32_t) * b->table_cap);
    for (unsigned i = 0; i < am->mNumVertices; i++) {
        const struct aiVector3D *v = &am->mVertices[i];
        if (!isfinite(v->x) || !isfinite(v->y) || !isfinite(v->z))
            return lc_diag_set(diag, LC_ERROR_INVALID, NULL, 0, 0, NULL,
                               "mesh file \"%s\": mesh \"%s\" vertex %u has a non-finite "
                               "coordinate", b->path, am->mName.data, i);
        float p[3];
        for (int r = 0; r < 3; r++) {
            double w = t->m[r][0] * v->x + t->m[r][1] * v->y + t->m[r][2] * v->z + t->m[r][3];
            p[r] = (float)w;
            if (!isfinite(p[r]))
                return lc_diag_set(diag, LC_ERROR_INVALID, NULL, 0, 0, NULL,
                                   "mesh file \"%s\": mesh \"%s\" vertex %u is not finite "
                                   "after its node transform", b->path, am->mName.data, i);
        }
        size_t mask = b->table_cap - 1, h = (size_t)hash_pos(p) & mask;
        for (;;) {
            uint32_t o = b->table[h];
            if (o == UINT32_MAX) {
                uint32_t idx = b->mesh.vertex_count++;
                memcpy(b->mesh.positions + 3 * (size_t)idx, p, sizeof p);
                b->table[h] = idx;
                b->remap[i] = idx;
                break;
            }
            const float *q = b->mesh.positions + 3 * (size_t)o;
            if (q[0] == p[0] && q[1] == p[1] && q[2] == p[2]) {
                b->remap[i] = o;
                break;
            }
            h = (h + 1) & mask;
        }
    }
    for (unsigned f = 0; f < am->mNumFaces; f++) {
        const struct aiFace *face = &am->mFaces[f];
        unsigned n = face->mNumIndices;
        if (n < 3)
            continue; /* points and lines */
        for (unsigned c = 0; c < n; c++)
            if (face->mIndices[c] >= am->mNumVertices)
                return lc_diag_set(diag, LC_ERROR_INVALID, NULL, 0, 0, NULL,
                                   "mesh file \"%s\": mesh \"%s\" face %u has a vertex "
                                   "index out of range", b->path, am->mName.data, f);
        size_t add = n <= 4 ? 1 : n - 2;
        if ((uint64_t)b->mesh.face_count + add > UINT32_MAX / 4)
            return lc_diag_set(diag, LC_ERROR_INVALID, NULL, 0, 0, NULL,
                               "mesh file too large");
        if (!grow((void **)&b->mesh.faces, &b->fcap, ((size_t)b->mesh.face_count + add) * 4,
                  sizeof(uint32_t)))
            return lc_diag_set(diag, LC_ERROR_NOMEM, NULL, 0, 0, NULL, "out of memory");
        const unsigned *ix = face->mIndices;
        uint32_t *dst = b->mesh.faces + 4 * (size_t)b->mesh.face_count;
        if (n <= 4) {
            dst[0] = b->remap[ix[0]];
            dst[1] = b->remap[ix[1]];
            dst[2] = b->remap[ix[2]];
            dst[3] = b->remap[ix[n == 4 ? 3 : 2]];
        } else {
            for (unsigned k = 1; k + 1 < n; k++, dst += 4) {
                dst[0] = b->remap[ix[0]];
                dst[1] = b->remap[ix[k]];
                dst[2] = dst[3] = b->remap[ix[k + 1]];
            }
        }
        b->mesh.face_count += (uint32_t)add;
    }
    return LC_OK;
}

static lc_status walk(builder *b, const struct aiScene *scene, const struct aiNode *node,
                      const affine *parent, int depth, lc_diag *diag)
{
    if (depth > 1000)
        return lc_diag_set(diag, LC_ERROR_INVALID, NULL, 0, 0, NULL,
                           "mesh file node hierarchy is too deep");
    affine local = affine_from_ai(&node->mTransformation);
    affine t = affine_mul(parent, &local);
    for (unsigned i = 0; i < node->mNumMeshes; i++) {
        unsigned mi = node->mMeshes[i];
        if (mi >= scene->mNumMeshes)
            continue;
        lc_status st = add_instance(b, scene->mMeshes[mi], &t, diag);
        if (st != LC_OK)
            return st;
    }
    for (unsigned i = 0; i < node->mNumChildren; i++) {
        lc_status st = walk(b, scene, node->mChildren[i], &t, depth + 1, diag);
        if (st != LC_OK)
            return st;
    }
    return LC_OK;
}

/* Checks, before assimp 5.2 reads a file, what its readers get wrong (found by fuzz_mesh;
 * tests/fuzz/regressions/mesh/), in the first LC_MESH_HEADER_MAX bytes of any file whose
 * content or name says PLY or OFF: whatever its name, assimp falls back to the reader its
 * content suggests when the one its extension picks fails.
 *   - PLY: a header without an end_header line makes the reader run past its buffer or loop
 *     forever; the format requires that line.
 *   - PLY: the reader allocates what the header declares before reading it, so no element
 *     count may exceed the file's size in bytes; every element of a real file takes at
 *     least one byte.
 *   - OFF: not read at all (see below). */
enum { LC_MESH_HEADER_MAX = 1 << 16 };

static bool starts_with_nocase(const char *s, size_t n, const char *word)
{
    size_t k = strlen(word);
    if (n < k)
        return false;
    for (size_t i = 0; i < k; i++) {
        char c = s[i];
        if (c >= 'A' && c <= 'Z')
            c = (char)(c - 'A' + 'a');
        if (c != word[i])
            return false;
    }
    return true;
}

/* The first unsigned integer at or after *p (skipping blanks, line breaks and # comments);
 * false if something else comes first. */
static bool next_count(const char **p, const char *end, unsigned long long *out)
{
    const char *s = *p;
    for (;;) {
        while (s < end && (*s == ' ' || *s == '\t' || *s == '\r' || *s == '\n'))
            s++;
        if (s < end && *s == '#') {
            while (s < end && *s != '\n')
                s++;
            continue;
        }
        break;
    }
    if (s == end || *s < '0' || *s > '9')
        return false;
    unsigned long long v = 0;
    while (s < end && *s >= '0' && *s <= '9') {
        unsigned d = (unsigned)(*s++ - '0');
        v = v > (ULLONG_MAX - d) / 10 ? ULLONG_MAX : v * 10 + d;
    }
    *p = s;
    *out = v;
    return true;
}

static lc_status too_many(const char *path, const char *format, unsigned long long count,
                          long size, lc_diag *diag)
{
    return lc_diag_set(diag, LC_ERROR_INVALID, NULL, 0, 0, NULL,
                       "cannot import mesh file \"%s\": its %s header declares %llu elements, "
                       "more than its %ld bytes can hold", path, format, count, size);
}

static lc_status check_header(const char *path, FILE *fp, lc_diag *diag)
{
    char *head = malloc(LC_MESH_HEADER_MAX);
    if (!head)
        return lc_diag_set(diag, LC_ERROR_NOMEM, NULL, 0, 0, NULL, "out of memory");
    size_t n = fread(head, 1, LC_MESH_HEADER_MAX, fp);
    long size = fseek(fp, 0, SEEK_END) == 0 ? ftell(fp) : -1;
    const char *end = head + n;
    lc_status st = LC_OK;
    if (n >= 3 && !memcmp(head, "ply", 3)) {
        bool found = false;
        for (size_t i = 0; !found && i + 11 <= n && st == LC_OK; i++) {
            if (head[i] != '\n')
                continue;
            const char *line = head + i + 1;
            if ((size_t)(end - line) >= 10 && !memcmp(line, "end_header", 10)) {
                char next = line + 10 < end ? line[10] : '\n';
                found = next == '\n' || next == '\r' || next == ' ' || next == '\t';
            } else if ((size_t)(end - line) > 8 && !memcmp(line, "element ", 8)) {
                /* element NAME COUNT */
                const char *s = line + 8;
                while (s < end && *s == ' ')
                    s++;
                while (s < end && *s != ' ' && *s != '\t' && *s != '\n' && *s != '\r')
                    s++;
                unsigned long long count;
                if (s < end && (*s == ' ' || *s == '\t') && next_count(&s, end, &count) &&
                    size >= 0 && count > (unsigned long long)size)
                    st = too_many(path, "PLY", count, size, diag);
            }
        }
        if (st == LC_OK && !found)
            st = lc_diag_set(diag, LC_ERROR_INVALID, NULL, 0, 0, NULL,
                             "cannot import mesh file \"%s\": its PLY header has no "
                             "end_header line in its first %d KiB", path,
                             LC_MESH_HEADER_MAX / 1024);
    } else if (ends_with(path, ".off") || starts_with_nocase(head, n, "off") ||
               starts_with_nocase(head, n, "coff") || starts_with_nocase(head, n, "noff")) {
        /* assimp 5.2's OFF reader reads out of bounds on malformed files (a vertex line with
         * too few numbers shifts every later line; fuzz_mesh, regressions/mesh/off-*), and
         * guarding every such case would mean parsing OFF ourselves: OFF is not read. */
        st = lc_diag_set(diag, LC_ERROR_INVALID, NULL, 0, 0, NULL,
                         "cannot import mesh file \"%s\": OFF files are not supported "
                         "(convert it to OBJ or PLY)", path);
    }
    free(head);
    return st;
}

/* assimp is opened when a mesh file is imported (in the import child), not linked: with its
 * dependencies it cost every run ~5 ms of start-up on the benchmark machine, scenes without
 * mesh files included. The types come from assimp's own header. */
typedef struct assimp_api {
    __typeof__(aiImportFile) *import_file;
    __typeof__(aiGetErrorString) *get_error_string;
    __typeof__(aiReleaseImport) *release_import;
} assimp_api;

static lc_status assimp_open(assimp_api *api, const char *path, lc_diag *diag)
{
    void *lib = dlopen(LC_ASSIMP_SONAME, RTLD_NOW | RTLD_LOCAL);
    if (lib) {
        /* POSIX's way to store dlsym's object pointer into a function pointer. */
        *(void **)&api->import_file = dlsym(lib, "aiImportFile");
        *(void **)&api->get_error_string = dlsym(lib, "aiGetErrorString");
        *(void **)&api->release_import = dlsym(lib, "aiReleaseImport");
        if (api->import_file && api->get_error_string && api->release_import)
            return LC_OK;
    }
    const char *why = dlerror();
    return lc_diag_set(diag, LC_ERROR_IO, NULL, 0, 0, NULL,
                       "cannot import mesh file \"%s\": the mesh importer %s cannot be loaded (%s); "
                       "install assimp (Debian: libassimp5)", path, LC_ASSIMP_SONAME,
                       why ? why : "symbols missing");
}

/* The import proper, in this process. */
static lc_status import_here(const char *path, lc_mesh *out, lc_diag *diag)
{
    memset(out, 0, sizeof *out);
    FILE *fp = fopen(path, "rb");
    if (!fp)
        return lc_diag_set(diag, LC_ERROR_IO, NULL, 0, 0, NULL,
                           "cannot open mesh file \"%s\": %s", path, strerror(errno));
    lc_status pre = check_header(path, fp, diag);
    fclose(fp);
    if (pre != LC_OK)
        return pre;
    assimp_api ai;
    memset(&ai, 0, sizeof ai); /* GCC -O3 cannot see assimp_open fill it on LC_OK */
    lc_status loaded = assimp_open(&ai, path, diag);
    if (loaded != LC_OK)
        return loaded;
    /* No aiProcess_Triangulate: it would split quads, which BI keeps. */
    const struct aiScene *scene = ai.import_file(path, 0);
    if (!scene) {
        const char *why = ai.get_error_string();
        return lc_diag_set(diag, LC_ERROR_INVALID, NULL, 0, 0, NULL,
                           "cannot import mesh file \"%s\": %s", path,
                           why && why[0] ? why : "unknown format or corrupt file");
    }
    builder b;
    memset(&b, 0, sizeof b);
    b.path = path;
    lc_status st = LC_OK;
    affine axes = axis_conversion(path, scene);
    if (scene->mRootNode)
        st = walk(&b, scene, scene->mRootNode, &axes, 0, diag);
    else
        for (unsigned i = 0; i < scene->mNumMeshes && st == LC_OK; i++)
            st = add_instance(&b, scene->mMeshes[i], &axes, diag);
    ai.release_import(scene);
    free(b.remap);
    free(b.table);
    if (st == LC_OK && b.mesh.face_count == 0)
        /* assimp reads any text as an OBJ: a file without a single face is no mesh to render
         * (points and lines are dropped), more likely a wrong or damaged file. */
        st = lc_diag_set(diag, LC_ERROR_INVALID, NULL, 0, 0, NULL,
                         "cannot import mesh file \"%s\": it contains no faces", path);
    if (st != LC_OK) {
        lc_mesh_free(&b.mesh);
        return st;
    }
    /* Keep the arrays non-NULL, as lc_mesh_alloc does, so an empty mesh looks like any. */
    if (!b.mesh.positions)
        b.mesh.positions = calloc(1, sizeof(float));
    if (!b.mesh.faces)
        b.mesh.faces = calloc(1, sizeof(uint32_t));
    if (!b.mesh.positions || !b.mesh.faces) {
        lc_mesh_free(&b.mesh);
        return lc_diag_set(diag, LC_ERROR_NOMEM, NULL, 0, 0, NULL, "out of memory");
    }
    *out = b.mesh;
    return LC_OK;
}

/* assimp's readers are C++ we cannot fix, and fuzzing keeps finding inputs that make them
 * read out of bounds, corrupt the heap or loop (tests/fuzz/regressions/mesh/). So the import
 * runs in a child process: a crash or a hang there becomes an import error here, never a
 * crash of the renderer. The child sends back a result header, then the arrays, through a
 * pipe; the parent reads while the child writes, so any size goes through. */
enum { LC_IMPORT_SECONDS = 120 };

typedef struct import_result {
    int32_t status;
    uint32_t vertex_count, face_count;
    char message[LC_DIAG_MESSAGE_MAX];
} import_result;

static bool write_all(int fd, const void *data, size_t size)
{
    const char *p = data;
    while (size > 0) {
        ssize_t n = write(fd, p, size);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            return false;
        p += n, size -= (size_t)n;
    }
    return true;
}

static bool read_all(int fd, void *data, size_t size)
{
    char *p = data;
    while (size > 0) {
        ssize_t n = read(fd, p, size);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            return false;
        p += n, size -= (size_t)n;
    }
    return true;
}

static void import_child(const char *path, int fd)
{
    alarm(LC_IMPORT_SECONDS); /* a reader that loops forever dies by SIGALRM */
    lc_mesh m;
    lc_diag d;
    lc_diag_init(&d);
    import_result r;
    memset(&r, 0, sizeof r);
    r.status = (int32_t)import_here(path, &m, &d);
    if (r.status == LC_OK)
        r.vertex_count = m.vertex_count, r.face_count = m.face_count;
    else
        snprintf(r.message, sizeof r.message, "%s", d.message);
    bool ok = write_all(fd, &r, sizeof r);
    if (ok && r.status == LC_OK)
        ok = write_all(fd, m.positions, (size_t)m.vertex_count * 3 * sizeof(float)) &&
             write_all(fd, m.faces, (size_t)m.face_count * 4 * sizeof(uint32_t));
    _exit(ok ? 0 : 1);
}

lc_status lc_mesh_import_file(const char *path, lc_mesh *out, lc_diag *diag)
{
    memset(out, 0, sizeof *out);
    int fds[2];
    if (pipe(fds) != 0)
        return lc_diag_set(diag, LC_ERROR_IO, NULL, 0, 0, NULL,
                           "cannot import mesh file \"%s\": pipe: %s", path, strerror(errno));
    fflush(NULL);
    pid_t pid = fork();
    if (pid < 0) {
        int err = errno;
        close(fds[0]);
        close(fds[1]);
        return lc_diag_set(diag, LC_ERROR_IO, NULL, 0, 0, NULL,
                           "cannot import mesh file \"%s\": fork: %s", path, strerror(err));
    }
    if (pid == 0) {
        close(fds[0]);
        import_child(path, fds[1]);
    }
    close(fds[1]);
    import_result r;
    bool got = read_all(fds[0], &r, sizeof r);
    lc_status st = LC_OK;
    if (got && r.status == LC_OK) {
        st = lc_mesh_alloc(out, r.vertex_count, r.face_count, diag);
        if (st == LC_OK && !(read_all(fds[0], out->positions, (size_t)r.vertex_count * 3 * sizeof(float)) &&
                             read_all(fds[0], out->faces, (size_t)r.face_count * 4 * sizeof(uint32_t))))
            got = false;
    }
    close(fds[0]);
    int wstatus = 0;
    while (waitpid(pid, &wstatus, 0) < 0 && errno == EINTR)
        ;
    if (st != LC_OK) {
        lc_mesh_free(out);
        return st;
    }
    if (!got || !WIFEXITED(wstatus) || WEXITSTATUS(wstatus) != 0) {
        lc_mesh_free(out);
        memset(out, 0, sizeof *out);
        if (WIFSIGNALED(wstatus) && WTERMSIG(wstatus) == SIGALRM)
            return lc_diag_set(diag, LC_ERROR_INVALID, NULL, 0, 0, NULL,
                               "cannot import mesh file \"%s\": the importer took more than %d s",
                               path, LC_IMPORT_SECONDS);
        return lc_diag_set(diag, LC_ERROR_INVALID, NULL, 0, 0, NULL,
                           "cannot import mesh file \"%s\": the importer failed on it (%s %d); "
                           "the file is damaged or not a mesh", path,
                           WIFSIGNALED(wstatus) ? "signal" : "exit status",
                           WIFSIGNALED(wstatus) ? WTERMSIG(wstatus) : WEXITSTATUS(wstatus));
    }
    if (r.status != LC_OK) {
        lc_mesh_free(out);
        memset(out, 0, sizeof *out);
        return lc_diag_set(diag, (lc_status)r.status, NULL, 0, 0, NULL, "%s", r.message);
    }
    return LC_OK;
}
