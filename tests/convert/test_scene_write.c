/* The scene writer's round trip (lc_scene_write, lc_scene_write_memory): random values set
 * with --set on every plain key of every section (the key tables of src/scene/keys.c), a
 * random falloff curve and a random inline mesh, arrive in the loaded scene with the exact
 * bits of the float they were written from, survive write → load with the same bits, and a
 * second write gives the same text (YAML and JSON alike). Floats are drawn from random bit
 * patterns (denormals, huge and tiny values), range ends, -0 and uniform values. Plus the
 * writer's file handling: a missing folder is LC_ERROR_IO and leaves nothing. */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "check.h"
#include "lucerna/scene.h"
#include "scene/keys.h"
#include "scene/scene.h"

static uint64_t rng_state = 0x9E3779B97F4A7C15ull;

static uint32_t next_u32(void)
{
    rng_state ^= rng_state << 13;
    rng_state ^= rng_state >> 7;
    rng_state ^= rng_state << 17;
    return (uint32_t)(rng_state >> 16);
}

static bool in_range(float f, lc_range r)
{
    double v = f;
    return isfinite(f) && v >= r.lo && v <= r.hi && !(r.lo_open && v == r.lo) &&
           !(r.hi_open && v == r.hi);
}

/* A random float the key accepts. */
static float random_float(lc_range r)
{
    for (int tries = 0; tries < 64; tries++) {
        uint32_t mode = next_u32() % 8, bits = next_u32();
        float f;
        if (mode < 3) { /* any bit pattern: denormals, 1e-38, 3e38 … */
            memcpy(&f, &bits, sizeof f);
            if (r.lo >= 0)
                f = fabsf(f);
        } else if (mode == 3) {
            f = -0.0f;
        } else if (mode == 4) {
            f = (float)(isfinite(r.lo) ? r.lo : -FLT_MAX);
        } else if (mode == 5) {
            f = (float)(isfinite(r.hi) ? r.hi : FLT_MAX);
        } else if (mode == 6) {
            f = 1.40129846e-45f; /* the smallest denormal */
        } else {
            double lo = isfinite(r.lo) ? r.lo : -1e6, hi = isfinite(r.hi) ? r.hi : 1e6;
            f = (float)(lo + (hi - lo) * ((double)bits / 4294967296.0));
        }
        if (in_range(f, r))
            return f;
    }
    return (float)(isfinite(r.lo) && isfinite(r.hi) ? (r.lo + r.hi) / 2 : 1.0);
}

enum { MAX_SETS = 200, SET_TEXT = 8192 };

typedef struct expected {
    const lc_scene_key *field;
    int section; /* index into the section bases */
    unsigned char bytes[12];
} expected;

typedef struct trial {
    char text[MAX_SETS][SET_TEXT];
    const char *sets[MAX_SETS];
    int count;
    expected want[MAX_SETS];
    int want_count;
} trial;

/* The sections a --set prefix reaches, and where their struct is in a loaded scene. */
typedef struct section {
    const char *prefix;
    const lc_scene_key *fields;
    unsigned mask;
} section;

static const section sections[] = {
    {"render.", lc_keys_render, ~0u},
    {"world.", lc_keys_world, ~0u},
    {"camera.", lc_keys_camera, ~0u},
    {"materials.M.", lc_keys_material, ~0u},
    {"objects.Box.", lc_keys_object, 1u << LC_OBJECT_MESH},
    {"objects.Lamp.", lc_keys_object, 1u << LC_OBJECT_LAMP},
    {"objects.Lamp.lamp.", lc_keys_lamp, ~0u},
};
enum { SECTION_COUNT = sizeof sections / sizeof sections[0] };

static const void *section_base(const lc_scene *s, int i)
{
    switch (i) {
    case 0: return &s->render;
    case 1: return &s->world;
    case 2: return &s->camera;
    case 3: return &s->materials[0];
    case 4: return &s->objects[0];
    case 5: return &s->objects[1];
    default: return &s->objects[1].lamp;
    }
}

static size_t field_size(const lc_scene_key *f)
{
    switch (f->kind) {
    case LC_KEY_FLOAT3: return 3 * sizeof(float);
    case LC_KEY_BOOL: return sizeof(bool);
    default: return 4;
    }
}

static void add_set(trial *t, const char *fmt, const char *a, const char *b)
{
    snprintf(t->text[t->count], SET_TEXT, fmt, a, b);
    t->sets[t->count] = t->text[t->count];
    t->count++;
}

/* One random value for a plain field, as --set text, remembered as bytes. */
static void random_field(trial *t, int si, const lc_scene_key *f)
{
    char value[256];
    expected *e = &t->want[t->want_count];
    e->field = f;
    e->section = si;
    memset(e->bytes, 0, sizeof e->bytes);
    switch (f->kind) {
    case LC_KEY_FLOAT: {
        float v = random_float(f->range);
        snprintf(value, sizeof value, "%.17g", (double)v);
        memcpy(e->bytes, &v, sizeof v);
        break;
    }
    case LC_KEY_FLOAT3: {
        float v[3];
        for (int i = 0; i < 3; i++) {
            v[i] = random_float(f->range);
            if (!strcmp(f->name, "scale") && v[i] == 0.0f)
                v[i] = 1.0f; /* no component 0 */
        }
        snprintf(value, sizeof value, "[%.17g, %.17g, %.17g]", (double)v[0], (double)v[1], (double)v[2]);
        memcpy(e->bytes, v, sizeof v);
        break;
    }
    case LC_KEY_INT: {
        long long hi = f->hi > f->lo + 4000 ? f->lo + 4000 : f->hi; /* frames stay < 2^28 px */
        int v = (int)(f->lo + (long long)(next_u32() % (uint32_t)(hi - f->lo + 1)));
        if (!strcmp(f->name, "antialiasing_samples"))
            v = (int[]){5, 8, 11, 16}[next_u32() % 4];
        snprintf(value, sizeof value, "%d", v);
        memcpy(e->bytes, &v, sizeof v);
        break;
    }
    case LC_KEY_UINT32: {
        uint32_t v = next_u32();
        snprintf(value, sizeof value, "%u", v);
        memcpy(e->bytes, &v, sizeof v);
        break;
    }
    case LC_KEY_BOOL: {
        bool v = next_u32() & 1;
        snprintf(value, sizeof value, "%s", v ? "true" : "false");
        memcpy(e->bytes, &v, sizeof v);
        break;
    }
    case LC_KEY_ENUM: {
        int n = 0;
        while (f->names[n])
            n++;
        int i = (int)(next_u32() % (uint32_t)n);
        int v = f->values ? f->values[i] : i;
        snprintf(value, sizeof value, "%s", f->names[i]);
        memcpy(e->bytes, &v, sizeof v);
        break;
    }
    case LC_KEY_LAYERS: {
        uint32_t mask = next_u32() & 0xFFFFFu;
        if (!mask)
            mask = 1u << 7;
        size_t o = snprintf(value, sizeof value, "[");
        for (int i = 0; i < 20; i++)
            if (mask & (1u << i))
                o += (size_t)snprintf(value + o, sizeof value - o, "%s%d", o > 1 ? ", " : "", i);
        snprintf(value + o, sizeof value - o, "]");
        memcpy(e->bytes, &mask, sizeof mask);
        break;
    }
    case LC_KEY_OTHER:
        return;
    }
    char key[128];
    snprintf(key, sizeof key, "%s%s", sections[si].prefix, f->name);
    add_set(t, "%s=%s", key, value);
    t->want_count++;
}

static const char base_scene[] =
    "format: lucerna/1\n"
    "compat: 2.79\n"
    "materials:\n"
    "  - {name: M}\n"
    "objects:\n"
    "  - name: Box\n"
    "    type: MESH\n"
    "    material: M\n"
    "    mesh: {vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0]], faces: [[0, 1, 2]]}\n"
    "  - {name: Lamp, type: LAMP}\n";

static void random_trial(trial *t)
{
    t->count = t->want_count = 0;
    for (int si = 0; si < SECTION_COUNT; si++)
        for (const lc_scene_key *f = sections[si].fields; f->name; f++) {
            if (!(f->mask & sections[si].mask) || f->kind == LC_KEY_OTHER || next_u32() % 3)
                continue;
            /* clip_start < clip_end and a frame of at most 2^28 pixels are checked on the
             * whole: keep those keys within bounds that always hold. */
            if (!strcmp(f->name, "clip_start") || !strcmp(f->name, "clip_end"))
                continue;
            random_field(t, si, f);
        }
    /* The clip range: start in (0, 1), end in (1, 1e30]. */
    char a[64], b[64];
    snprintf(a, sizeof a, "%.17g", (double)random_float((lc_range){0, 1, true, true}));
    snprintf(b, sizeof b, "%.17g", (double)random_float((lc_range){1, 1e30, true, false}));
    add_set(t, "camera.clip_start=%s%s", a, "");
    add_set(t, "camera.clip_end=%s%s", b, "");
    /* A random curve: 2 … 8 points, x ascending, any handles. */
    int n = 2 + (int)(next_u32() % 7);
    char *c = t->text[t->count];
    size_t o = (size_t)snprintf(c, SET_TEXT, "objects.Lamp.lamp.falloff_curve={points: [");
    float x = -1.0f;
    for (int i = 0; i < n; i++) {
        x = nextafterf(x, INFINITY) + (float)(next_u32() % 1000) / 1000.0f; /* up, also past 2 */
        float y = random_float((lc_range){-10, 10, false, false});
        o += (size_t)snprintf(c + o, SET_TEXT - o, "%s[%.17g, %.17g]", i ? ", " : "", (double)x, (double)y);
    }
    o += (size_t)snprintf(c + o, SET_TEXT - o, "], handle_types: [");
    for (int i = 0; i < n; i++)
        o += (size_t)snprintf(c + o, SET_TEXT - o, "%s%s", i ? ", " : "", lc_handle_names[next_u32() % 3]);
    o += (size_t)snprintf(c + o, SET_TEXT - o, "], extend: %s, use_clip: %s}",
                          lc_extend_names[next_u32() % 2], next_u32() & 1 ? "true" : "false");
    t->sets[t->count] = c;
    t->count++;
    /* A random inline mesh: any finite coordinates. */
    c = t->text[t->count];
    int nv = 3 + (int)(next_u32() % 6);
    o = (size_t)snprintf(c, SET_TEXT, "objects.Box.mesh={vertices: [");
    for (int i = 0; i < nv; i++) {
        float v[3];
        for (int k = 0; k < 3; k++)
            v[k] = random_float(LC_RANGE_ANY);
        o += (size_t)snprintf(c + o, SET_TEXT - o, "%s[%.17g, %.17g, %.17g]", i ? ", " : "",
                              (double)v[0], (double)v[1], (double)v[2]);
    }
    o += (size_t)snprintf(c + o, SET_TEXT - o, "], faces: [[0, 1, 2], [%d, 0, 1, 2]]}", nv - 1);
    t->sets[t->count] = c;
    t->count++;
}

/* Every plain key of every section, the curve and the mesh have the same bytes. */
static bool same_scene(const lc_scene *a, const lc_scene *b)
{
    bool same = a->compat == b->compat && a->material_count == b->material_count &&
                a->object_count == b->object_count;
    for (int si = 0; same && si < SECTION_COUNT; si++)
        for (const lc_scene_key *f = sections[si].fields; f->name; f++)
            if ((f->mask & sections[si].mask) && f->kind != LC_KEY_OTHER)
                same = same && !memcmp((const char *)section_base(a, si) + f->offset,
                                       (const char *)section_base(b, si) + f->offset, field_size(f));
    const lc_curve *ca = &a->objects[1].lamp.falloff_curve, *cb = &b->objects[1].lamp.falloff_curve;
    same = same && ca->count == cb->count && ca->extend == cb->extend && ca->use_clip == cb->use_clip;
    for (int i = 0; same && i < ca->count; i++)
        same = !memcmp(&ca->points[i].x, &cb->points[i].x, sizeof(float)) &&
               !memcmp(&ca->points[i].y, &cb->points[i].y, sizeof(float)) &&
               ca->points[i].handle == cb->points[i].handle;
    same = same && !memcmp(ca->table, cb->table, sizeof ca->table);
    const lc_scene_mesh *ma = &a->objects[0].mesh, *mb = &b->objects[0].mesh;
    same = same && ma->vertex_count == mb->vertex_count && ma->face_count == mb->face_count &&
           !memcmp(ma->positions, mb->positions, 3 * sizeof(float) * ma->vertex_count) &&
           !memcmp(ma->face_starts, mb->face_starts, sizeof(uint32_t) * (ma->face_count + 1)) &&
           !memcmp(ma->face_indices, mb->face_indices, sizeof(uint32_t) * ma->face_starts[ma->face_count]);
    return same;
}

static trial the_trial;

static void test_random_round_trips(void)
{
    int failures = 0;
    for (int iter = 0; iter < 400 && failures < 5; iter++) {
        trial *t = &the_trial;
        random_trial(t);
        lc_diag d;
        lc_diag_init(&d);
        lc_scene *s = NULL;
        if (lc_scene_load_string(base_scene, "base.yaml", t->sets, t->count, &s, &d) != LC_OK) {
            char buf[2048];
            fprintf(stderr, "iteration %d: %s\n", iter, lc_diag_format(&d, buf, sizeof buf));
            CHECK(!"the random --set values load");
            failures++;
            continue;
        }
        /* Each value arrived with its bits. */
        bool arrived = true;
        for (int i = 0; i < t->want_count; i++) {
            const expected *e = &t->want[i];
            if (memcmp((const char *)section_base(s, e->section) + e->field->offset, e->bytes,
                       field_size(e->field))) {
                fprintf(stderr, "iteration %d: %s%s does not hold the value set\n", iter,
                        sections[e->section].prefix, e->field->name);
                arrived = false;
            }
        }
        CHECK(arrived);
        for (int json = 0; json < 2; json++) {
            lc_scene_write_options o;
            lc_scene_write_options_init(&o);
            o.syntax = json ? LC_SCENE_SYNTAX_JSON : LC_SCENE_SYNTAX_YAML;
            char *text = NULL, *again = NULL;
            size_t size = 0, size2 = 0;
            lc_scene *back = NULL, *back2 = NULL;
            CHECK(lc_scene_write_memory(s, &o, &text, &size, &d) == LC_OK);
            CHECK(text && strlen(text) == size);
            CHECK(lc_scene_load_memory(text, size, "written", NULL, 0, &back, &d) == LC_OK);
            bool same = back && same_scene(s, back);
            CHECK(same);
            if (back) {
                CHECK(lc_scene_write_memory(back, &o, &again, &size2, &d) == LC_OK);
                CHECK(again && size == size2 && !memcmp(text, again, size));
                CHECK(lc_scene_load_memory(again, size2, "again", NULL, 0, &back2, &d) == LC_OK);
                CHECK(back2 && same_scene(s, back2));
            }
            if (!same) {
                fprintf(stderr, "iteration %d (%s) wrote:\n%s\n", iter, json ? "JSON" : "YAML", text);
                failures++;
            }
            free(text);
            free(again);
            lc_scene_destroy(back);
            lc_scene_destroy(back2);
        }
        lc_scene_destroy(s);
    }
}

static void test_files(void)
{
    lc_diag d;
    lc_diag_init(&d);
    lc_scene *s = NULL;
    CHECK(lc_scene_load_string(base_scene, "base.yaml", NULL, 0, &s, &d) == LC_OK);
    if (!s)
        return;
    char dir[] = "/tmp/lc_scene_write.XXXXXX";
    CHECK(mkdtemp(dir) != NULL);
    char path[256];
    /* A missing folder: LC_ERROR_IO naming the target, nothing written. */
    snprintf(path, sizeof path, "%s/missing/out.yaml", dir);
    lc_diag_init(&d);
    CHECK(lc_scene_write(s, path, NULL, &d) == LC_ERROR_IO);
    CHECK(d.status == LC_ERROR_IO);
    CHECK_STR_CONTAINS(d.message, "cannot write");
    /* AUTO picks JSON for .JSON, and the file holds exactly the memory text. */
    snprintf(path, sizeof path, "%s/out.JSON", dir);
    lc_diag_init(&d);
    CHECK(lc_scene_write(s, path, NULL, &d) == LC_OK);
    lc_scene_write_options o;
    lc_scene_write_options_init(&o);
    o.syntax = LC_SCENE_SYNTAX_JSON;
    char *text = NULL;
    size_t size = 0;
    CHECK(lc_scene_write_memory(s, &o, &text, &size, &d) == LC_OK);
    FILE *f = fopen(path, "rb");
    CHECK(f != NULL);
    if (f && text) {
        char *file = calloc(1, size + 2);
        size_t got = file ? fread(file, 1, size + 1, f) : 0;
        CHECK(got == size && !memcmp(file, text, size));
        CHECK(text[0] == '{');
        free(file);
    }
    if (f)
        fclose(f);
    free(text);
    /* A YAML comment: each line starts with "# ". */
    o.syntax = LC_SCENE_SYNTAX_YAML;
    o.comment = "first\nsecond";
    CHECK(lc_scene_write_memory(s, &o, &text, &size, &d) == LC_OK);
    CHECK(text && !strncmp(text, "# first\n# second\nformat: lucerna/1\n", 35));
    free(text);
    unlink(path);
    /* Mesh file paths relative to the folder the text is for: the root, the file's own
     * folder and a folder beside it. */
    char mesh[300], sub[300], scene_text[600], want[400];
    snprintf(mesh, sizeof mesh, "%s/m.obj", dir);
    snprintf(sub, sizeof sub, "%s/sub", dir);
    FILE *m = fopen(mesh, "w");
    CHECK(m != NULL);
    if (m) {
        fputs("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", m);
        fclose(m);
    }
    CHECK(mkdir(sub, 0755) == 0);
    snprintf(scene_text, sizeof scene_text,
             "format: lucerna/1\nobjects:\n  - {name: M, type: MESH, mesh: {file: \"%s\"}}\n", mesh);
    lc_scene *ms = NULL;
    CHECK(lc_scene_load_string(scene_text, "mesh.yaml", NULL, 0, &ms, &d) == LC_OK);
    const char *folders[] = {"/", dir, sub};
    for (int i = 0; ms && i < 3; i++) {
        lc_scene_write_options_init(&o);
        o.mesh_folder = folders[i];
        if (i == 0)
            snprintf(want, sizeof want, "mesh: {file: \"%s\"}", mesh + 1);
        else
            snprintf(want, sizeof want, "mesh: {file: \"%sm.obj\"}", i == 1 ? "" : "../");
        CHECK(lc_scene_write_memory(ms, &o, &text, &size, &d) == LC_OK);
        CHECK_STR_CONTAINS(text, want);
        free(text);
    }
    lc_scene_destroy(ms);
    unlink(mesh);
    rmdir(sub);
    CHECK(rmdir(dir) == 0); /* nothing else was left behind */
    lc_scene_destroy(s);
}

int main(void)
{
    test_random_round_trips();
    test_files();
    return lc_check_finish();
}
