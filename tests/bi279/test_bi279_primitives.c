/* Lucerna's mesh primitives against Blender 2.79's operators: each primitives/NAME.txt
 * (written by primitives.py inside Blender, see README.md) holds the vertices and polygons
 * bpy.ops.mesh.primitive_*_add built. What BI renders from a mesh is its geometry, not its
 * numbering, so lc_primitive_build must give the same vertices (counts equal, each of
 * Blender's within 1e-5 of one of Lucerna's) and the same triangles and quads, each with the
 * same corners in the same cyclic order; a quad also from the same first corner (which fixes
 * BI's quad split v1–v3 and so the smooth-normal interpolation). An n-gon (n > 4, the cylinder's caps) must
 * be covered by n − 2 of Lucerna's triangles on its corners. The numbering itself (Blender's
 * comes out of bmesh's extrude / remove-doubles steps) is compared and printed, not asserted. */
#include <dirent.h>
#include <stdlib.h>

#include "check.h"
#include "geom/primitive.h"

static const struct {
    const char *name;
    lc_primitive_type type;
} types[] = {{"PLANE", LC_PRIMITIVE_PLANE},           {"CUBE", LC_PRIMITIVE_CUBE},
             {"UV_SPHERE", LC_PRIMITIVE_UV_SPHERE},   {"ICO_SPHERE", LC_PRIMITIVE_ICO_SPHERE},
             {"CYLINDER", LC_PRIMITIVE_CYLINDER},     {"GRID", LC_PRIMITIVE_GRID}};

/* "{primitive: T, key: value, ...}" → the primitive. */
static bool parse_primitive(const char *text, lc_primitive *p)
{
    const char *t = strstr(text, "primitive: ");
    if (!t) return false;
    t += strlen("primitive: ");
    size_t n = strcspn(t, ",}");
    bool found = false;
    for (size_t i = 0; i < sizeof types / sizeof types[0]; i++)
        if (strlen(types[i].name) == n && !strncmp(t, types[i].name, n)) {
            *p = lc_primitive_default(types[i].type);
            found = true;
        }
    if (!found) return false;
    static const char *const fkeys[] = {"radius", "size", "depth"};
    float *fvals[] = {&p->radius, &p->size, &p->depth};
    for (int i = 0; i < 3; i++) {
        char k[64];
        snprintf(k, sizeof k, " %s: ", fkeys[i]);
        const char *s = strstr(text, k);
        if (s) *fvals[i] = strtof(s + strlen(k), NULL);
    }
    static const char *const ikeys[] = {"segments", "ring_count", "subdivisions", "vertices",
                                        "x_subdivisions", "y_subdivisions"};
    int *ivals[] = {&p->segments, &p->ring_count, &p->subdivisions, &p->vertices,
                    &p->x_subdivisions, &p->y_subdivisions};
    for (int i = 0; i < 6; i++) {
        char k[64];
        snprintf(k, sizeof k, " %s: ", ikeys[i]);
        const char *s = strstr(text, k);
        if (s) *ivals[i] = atoi(s + strlen(k));
    }
    return true;
}


typedef struct face_pos {
    int n;        /* 3 or 4; > 4 for an n-gon */
    float p[4][3];
} face_pos;

static bool same_point(const float *a, const float *b)
{
    return fabsf(a[0] - b[0]) <= 1e-5f && fabsf(a[1] - b[1]) <= 1e-5f && fabsf(a[2] - b[2]) <= 1e-5f;
}

static void run(const char *dir, const char *file)
{
    char path[4400];
    snprintf(path, sizeof path, "%s/%s", dir, file);
    FILE *f = fopen(path, "r");
    CHECK(f != NULL);
    if (!f) return;
    static char line[65536];
    lc_primitive prim;
    if (!fgets(line, sizeof line, f) || !parse_primitive(line, &prim)) {
        fprintf(stderr, "%s: no primitive line\n", file);
        CHECK(0);
        fclose(f);
        return;
    }
    lc_mesh m;
    memset(&m, 0, sizeof m);
    lc_diag diag;
    lc_diag_init(&diag);
    CHECK(lc_primitive_build(&prim, &m, &diag) == LC_OK);
    float *bv = malloc(sizeof(float) * 3 * 65536);
    uint32_t *bf = malloc(sizeof(uint32_t) * 65536 * 8);
    uint32_t *bfn = malloc(sizeof(uint32_t) * 65536);
    CHECK(bv && bf && bfn);
    uint32_t nv = 0, npoly = 0, nfaces = 0, nbf = 0;
    while (bv && bf && bfn && fgets(line, sizeof line, f)) {
        if (line[0] == 'v' && nv < 65536) {
            if (sscanf(line, "v %f %f %f", &bv[3 * nv], &bv[3 * nv + 1], &bv[3 * nv + 2]) == 3) nv++;
        } else if (line[0] == 'f' && npoly < 65536) {
            int n = 0, off = 1, used;
            unsigned v;
            bfn[npoly] = (uint32_t)nbf;
            while (nbf < 65536 * 8 && sscanf(line + off, " %u%n", &v, &used) == 1) {
                bf[nbf++] = v;
                off += used;
                n++;
            }
            nfaces += n > 4 ? (uint32_t)(n - 2) : 1;
            npoly++;
        }
    }
    fclose(f);
    uint32_t far_vertices = 0, bad_faces = 0, same_index = 0;
    for (uint32_t i = 0; i < nv; i++) {
        bool found = false;
        for (uint32_t j = 0; j < m.vertex_count && !found; j++)
            found = same_point(bv + 3 * i, m.positions + 3 * (size_t)j);
        far_vertices += !found;
        if (i < m.vertex_count && same_point(bv + 3 * i, m.positions + 3 * (size_t)i)) same_index++;
    }
    unsigned char *used_face = calloc(m.face_count + 1, 1);
    for (uint32_t k = 0; k < npoly && used_face; k++) {
        uint32_t b0 = bfn[k], b1 = k + 1 < npoly ? bfn[k + 1] : nbf;
        int n = (int)(b1 - b0);
        const uint32_t *idx = bf + b0;
        if (n <= 4) {
            /* a face of Lucerna's with the same corners from the same first corner */
            bool found = false;
            for (uint32_t g = 0; g < m.face_count && !found; g++) {
                if (used_face[g]) continue;
                const uint32_t *lv = m.faces + 4 * (size_t)g;
                int ln = lv[3] != lv[2] ? 4 : 3;
                if (ln != n) continue;
                /* a triangle may start at any corner: BI renders it the same (its tessellation,
                 * test_index_face, even rotates some), a quad's first corner fixes its split */
                for (int rot = 0; rot < (n == 3 ? 3 : 1) && !found; rot++) {
                    bool all = true;
                    for (int c = 0; c < n && all; c++)
                        all = idx[c] < nv && same_point(bv + 3 * idx[c],
                                                        m.positions + 3 * (size_t)lv[(c + rot) % n]);
                    if (all) used_face[g] = 1, found = true;
                }
            }
            if (!found) {
                if (bad_faces == 0)
                    fprintf(stderr, "%s: Blender's polygon %u (%u %u %u %u) has no equal face\n",
                            file, k, idx[0], idx[1], idx[2], n > 3 ? idx[3] : idx[2]);
                bad_faces++;
            }
        } else {
            /* n − 2 unused triangles whose corners are all corners of the polygon */
            int got = 0;
            for (uint32_t g = 0; g < m.face_count && got < n - 2; g++) {
                if (used_face[g]) continue;
                const uint32_t *lv = m.faces + 4 * (size_t)g;
                if (lv[3] != lv[2]) continue;
                int in = 0;
                for (int c = 0; c < 3; c++)
                    for (int q = 0; q < n; q++)
                        if (idx[q] < nv && same_point(bv + 3 * idx[q], m.positions + 3 * (size_t)lv[c])) {
                            in++;
                            break;
                        }
                if (in == 3) used_face[g] = 1, got++;
            }
            if (got != n - 2) bad_faces++;
        }
    }
    printf("%-22s vertices %u/%u (%u far, %u at Blender's index) faces %u/%u, %u differ\n", file,
           m.vertex_count, nv, far_vertices, same_index, m.face_count, nfaces, bad_faces);
    CHECK(m.vertex_count == nv);
    CHECK(m.face_count == nfaces);
    CHECK(far_vertices == 0);
    CHECK(bad_faces == 0);
    free(used_face);
    free(bv);
    free(bf);
    free(bfn);
    lc_mesh_free(&m);
}

static int by_name(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

int main(void)
{
    const char *src = getenv("LC_SOURCE_DIR");
    char dir[4096];
    snprintf(dir, sizeof dir, "%s/tests/bi279/primitives", src ? src : "..");
    DIR *d = opendir(dir);
    CHECK(d != NULL);
    if (!d) return lc_check_finish();
    char *names[256];
    int count = 0;
    struct dirent *e;
    while ((e = readdir(d)) && count < 256) {
        size_t n = strlen(e->d_name);
        if (n > 4 && !strcmp(e->d_name + n - 4, ".txt")) names[count++] = strdup(e->d_name);
    }
    closedir(d);
    CHECK(count > 0);
    qsort(names, (size_t)count, sizeof names[0], by_name);
    for (int i = 0; i < count; i++) {
        run(dir, names[i]);
        free(names[i]);
    }
    return lc_check_finish();
}
