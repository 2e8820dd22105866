/* SPDX-License-Identifier: MIT */
/* The .blend reader (docs/blend.md): every fixture in tests/blend/data loads with the object,
 * lamp, material and triangle counts written here; field-by-field variants of
 * BlenderDefault_269 (made with blendpatch.h) arrive with the value and meaning of the same
 * scene written in YAML; every bad-input case fails with its documented error. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <zlib.h>
#include <zstd.h>

#include "blendpatch.h"
#include "check.h"
#include "lucerna/render.h"
#include "lucerna/scene.h"
#include "scene/scene.h"

static const char *dir;

static uint8_t *read_all(const char *name, size_t *size)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/tests/blend/data/%s", dir, name);
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    uint8_t *b = malloc((size_t)n + 1);
    if (b && fread(b, 1, (size_t)n, f) != (size_t)n) {
        free(b);
        b = NULL;
    }
    fclose(f);
    *size = (size_t)n;
    return b;
}

/* The fixture decompressed, for patching. */
static uint8_t *raw(const char *name, size_t *size)
{
    size_t n;
    uint8_t *b = read_all(name, &n), *out = NULL;
    lc_blend_compression comp;
    lc_diag d;
    lc_diag_init(&d);
    if (b && lc_blend_decompress(b, n, LC_BLEND_MAX_SIZE, name, &out, size, &comp, &d) != LC_OK)
        out = NULL;
    free(b);
    return out;
}

static lc_scene *load_mem(const uint8_t *b, size_t n, const char *set, lc_diag *d)
{
    lc_scene *s = NULL;
    lc_diag_init(d);
    const char *sets[1] = {set};
    lc_scene_load_memory(b, n, "t.blend", sets, set ? 1 : 0, &s, d);
    return s;
}

static char msg[2048];
static const char *fmt(const lc_diag *d)
{
    return lc_diag_format(d, msg, sizeof msg);
}

/* 1. Fixtures and their counts ---------------------------------------------------------- */

typedef struct fixture {
    const char *file;
    int objects, lamps, materials;
    uint64_t triangles;
    int warnings;
} fixture;

/* Objects = mesh objects (split by material slot and smooth flag) + lamps. Counts from the
 * files' contents: the default cube is 12 triangles, Suzanne 500 faces = 968 triangles. */
static const fixture fixtures[] = {
    {"4Cubes4Mats_248.blend", 5, 1, 4, 48, 4},
    {"AreaLight_269.blend", 4, 3, 1, 12, 1},
    {"BlenderDefault_248.blend", 2, 1, 1, 12, 1},
    {"BlenderDefault_250.blend", 2, 1, 1, 12, 1},
    {"BlenderDefault_250_Compressed.blend", 2, 1, 1, 12, 1},
    {"BlenderDefault_262.blend", 2, 1, 1, 12, 1},
    {"BlenderDefault_269.blend", 2, 1, 1, 12, 1},
    {"BlenderDefault_271.blend", 2, 1, 1, 12, 1},
    {"BlenderDefault_276.blend", 2, 1, 1, 12, 1},
    {"BlenderMaterial_269.blend", 2, 1, 1, 12, 4},
    {"CubeHierarchy_248.blend", 12, 1, 1, 122, 1},
    {"HUMAN.blend", 2, 1, 1, 267, 3},
    {"MirroredCube_252.blend", 3, 1, 2, 24, 3},
    {"NoisyTexturedCube_VoronoiGlob_248.blend", 2, 1, 1, 3072, 1},
    {"SmoothVsSolidCube_248.blend", 3, 1, 1, 24, 1},
    {"SuzanneSubdiv_252.blend", 2, 1, 0, 968, 1},
    {"Suzanne_248.blend", 2, 1, 0, 3872, 0},
    {"TexturedCube_ImageGlob_248.blend", 2, 1, 1, 12, 1},
    {"TexturedPlane_ImageUvPacked_248.blend", 2, 1, 1, 2, 1},
    {"TexturedPlane_ImageUv_248.blend", 2, 1, 1, 2, 1},
    {"TorusLightsCams_250_compressed.blend", 6, 5, 0, 4608, 0},
    {"blender_269_regress1.blend", 2, 1, 1, 968, 0},
    {"box.blend", 2, 1, 1, 12, 4},
    {"plane_2_textures_2_texcoords_279.blend", 2, 1, 1, 2, 1},
    {"subdivision_test_277.blend", 3, 1, 1, 204, 2},
    {"test_279.blend", 2, 1, 1, 44, 1},
    {"yxa_1.blend", 3, 1, 2, 1808, 3},
};

static void check_counts(const char *label, lc_scene *s, const fixture *f)
{
    CHECK(s != NULL);
    if (!s) {
        fprintf(stderr, "%s did not load\n", label);
        return;
    }
    int n = lc_scene_object_count(s), lamps = 0;
    uint64_t *tris = calloc((size_t)n + 1, sizeof *tris), total = 0;
    lc_diag d;
    lc_diag_init(&d);
    CHECK(lc_render_triangle_counts(s, tris, &d) == LC_OK);
    for (int i = 0; i < n; i++) {
        if (lc_scene_find_lamp(s, lc_scene_object_name(s, i)))
            lamps++;
        total += tris[i];
    }
    free(tris);
    if (n != f->objects || lamps != f->lamps || total != f->triangles ||
        lc_scene_warning_count(s) != f->warnings)
        fprintf(stderr, "%s: %d objects, %d lamps, %llu triangles, %d warnings\n", label, n,
                lamps, (unsigned long long)total, lc_scene_warning_count(s));
    CHECK(n == f->objects);
    CHECK(lamps == f->lamps);
    CHECK(total == f->triangles);
    CHECK(lc_scene_warning_count(s) == f->warnings);
    CHECK(lc_scene_source(s) != NULL);
}

static void test_fixtures(void)
{
    for (size_t i = 0; i < sizeof fixtures / sizeof *fixtures; i++) {
        char path[1024];
        snprintf(path, sizeof path, "%s/tests/blend/data/%s", dir, fixtures[i].file);
        lc_scene *s = NULL;
        lc_diag d;
        lc_diag_init(&d);
        lc_scene_load(path, NULL, 0, &s, &d);
        if (!s)
            fprintf(stderr, "%s\n", fmt(&d));
        check_counts(fixtures[i].file, s, &fixtures[i]);
        lc_scene_destroy(s);
    }
    /* AreaLight_269: Foo a 1 x 1 square area, Bar a 0.5 x 2 rectangle of energy 100, Baz a
     * point (the values the file's Lamp blocks hold, read with blendpatch_get). */
    {
        char p[1024];
        snprintf(p, sizeof p, "%s/tests/blend/data/AreaLight_269.blend", dir);
        lc_scene *a = NULL;
        lc_diag e;
        lc_diag_init(&e);
        CHECK(lc_scene_load(p, NULL, 0, &a, &e) == LC_OK && a);
        const lc_lamp *foo = a ? lc_scene_find_lamp(a, "Foo") : NULL;
        const lc_lamp *bar = a ? lc_scene_find_lamp(a, "Bar") : NULL;
        const lc_lamp *baz = a ? lc_scene_find_lamp(a, "Baz") : NULL;
        CHECK(foo && bar && baz);
        if (foo && bar && baz) {
            CHECK(foo->type == LC_LAMP_AREA && foo->shape == LC_AREA_SQUARE);
            CHECK_NEAR(foo->shadow_soft_size, 1, 0);
            CHECK(bar->type == LC_LAMP_AREA && bar->shape == LC_AREA_RECTANGLE);
            CHECK_NEAR(bar->shadow_soft_size, 0.5, 0);
            CHECK_NEAR(bar->size_y, 2, 0);
            CHECK_NEAR(bar->energy, 100, 0);
            CHECK(baz->type == LC_LAMP_POINT);
            /* the file's buffer-shadow bit is inert for area and point lamps */
            CHECK(foo->shadow_method == LC_SHADOW_NONE && bar->shadow_method == LC_SHADOW_NONE);
        }
        lc_scene_destroy(a);
    }
    /* The same file as zstd (3.0+'s container) gives the same scene. */
    size_t n;
    uint8_t *b = raw("BlenderDefault_269.blend", &n);
    size_t cap = ZSTD_compressBound(n);
    uint8_t *z = malloc(cap);
    size_t zn = ZSTD_compress(z, cap, b, n, 3);
    CHECK(!ZSTD_isError(zn));
    lc_diag d;
    lc_scene *s = load_mem(z, zn, NULL, &d);
    check_counts("BlenderDefault_269 as zstd", s, &fixtures[6]);
    CHECK_STR_CONTAINS(s ? lc_scene_source(s) : NULL, "zstd");
    lc_scene_destroy(s);
    free(z);
    free(b);
    /* Big-endian, 32-bit: the lamp and camera values arrive unswapped. */
    char path[1024];
    snprintf(path, sizeof path, "%s/tests/blend/data/yxa_1.blend", dir);
    lc_scene_load(path, NULL, 0, &s, &d);
    CHECK(s && lc_scene_find_lamp(s, "Lamp"));
    if (s) {
        const lc_lamp *l = lc_scene_find_lamp(s, "Lamp");
        CHECK_NEAR(l->distance, 30, 1e-4);
        CHECK_NEAR(l->energy, 1, 0);
        CHECK_STR_CONTAINS(lc_scene_source(s), "32-bit big-endian");
    }
    lc_scene_destroy(s);
}

/* 2. Lamp fields, one at a time, against YAML ------------------------------------------- */

/* The lamp's curve: its CurveMapping block (nth) and CurveMapPoint block (nth). */
static int curve_block(uint8_t *b, size_t n, bool points)
{
    uint64_t cm = lc_blendpatch_get_ptr(b, n, "Lamp", 0, "curfalloff");
    int nth = lc_blendpatch_nth_of(b, n, "CurveMapping", cm);
    if (!points || nth < 0)
        return nth;
    return lc_blendpatch_nth_of(b, n, "CurveMapPoint",
                                lc_blendpatch_get_ptr(b, n, "CurveMapping", nth, "cm.curve"));
}

/* nth = element of the lamp's CurveMapPoint block for "CurveMapPoint". */
static lc_scene *variant(const char *strct, const char *field, uint32_t index, double value,
                         int nth)
{
    size_t n;
    uint8_t *b = raw("BlenderDefault_269.blend", &n);
    uint32_t elem = 0;
    if (!strcmp(strct, "CurveMapPoint")) {
        elem = (uint32_t)nth;
        nth = curve_block(b, n, true);
    } else if (!strcmp(strct, "CurveMapping")) {
        nth = curve_block(b, n, false);
    }
    CHECK(b && nth >= 0 && lc_blendpatch_elem(b, n, strct, nth, elem, field, index, value));
    lc_diag d;
    lc_scene *s = load_mem(b, n, NULL, &d);
    if (!s)
        fprintf(stderr, "%s.%s = %g: %s\n", strct, field, value, fmt(&d));
    free(b);
    return s;
}

/* The lamp of BlenderDefault_269 written as YAML (its distance is the float 29.9999828 the
 * file holds), with `extra` ("key: value") given as a --set of that lamp key. */
static lc_scene *yaml_lamp(const char *extra)
{
    char text[2048], set[512];
    snprintf(text, sizeof text,
             "format: lucerna/1\ncompat: \"2.79\"\nobjects:\n  - name: Lamp\n    type: LAMP\n"
             "    lamp: {color: [1, 1, 1], energy: 1, distance: 29.9999828, falloff_type: INVERSE_SQUARE,\n"
             "           shadow_method: RAY_SHADOW, shadow_soft_size: 0.1}\n");
    const char *colon = strchr(extra, ':');
    if (colon)
        snprintf(set, sizeof set, "objects.Lamp.lamp.%.*s=%s", (int)(colon - extra), extra, colon + 2);
    const char *sets[1] = {set};
    lc_scene *s = NULL;
    lc_diag d;
    lc_diag_init(&d);
    lc_scene_load_string(text, "lamp.yaml", sets, colon ? 1 : 0, &s, &d);
    if (!s)
        fprintf(stderr, "%s\n", fmt(&d));
    return s;
}

static void same_lamp(const char *what, lc_scene *a, lc_scene *b)
{
    const lc_lamp *x = a ? lc_scene_find_lamp(a, "Lamp") : NULL;
    const lc_lamp *y = b ? lc_scene_find_lamp(b, "Lamp") : NULL;
    CHECK(x && y);
    if (!x || !y)
        return;
    int bad = 0;
#define SAME(f) if (x->f != y->f) { bad++; fprintf(stderr, "%s: " #f " differs\n", what); }
    SAME(energy) SAME(distance) SAME(falloff_type) SAME(linear_attenuation)
    SAME(quadratic_attenuation) SAME(use_sphere) SAME(use_negative) SAME(use_own_layer)
    SAME(use_diffuse) SAME(use_specular) SAME(shadow_method) SAME(shadow_ray_sample_method)
    SAME(shadow_ray_samples) SAME(shadow_soft_size) SAME(shadow_adaptive_threshold)
    SAME(use_only_shadow) SAME(use_shadow_layer) SAME(color[0]) SAME(shadow_color[0])
    SAME(falloff_curve.count) SAME(falloff_curve.extend) SAME(falloff_curve.use_clip)
    SAME(type) SAME(spot_size) SAME(spot_blend) SAME(use_square) SAME(use_halo)
    SAME(halo_intensity) SAME(halo_step) SAME(shape) SAME(size_y) SAME(gamma)
    SAME(shadow_ray_samples_y) SAME(use_umbra) SAME(use_dither) SAME(use_jitter)
#undef SAME
    for (int i = 0; i < x->falloff_curve.count && i < y->falloff_curve.count; i++)
        if (x->falloff_curve.points[i].x != y->falloff_curve.points[i].x ||
            x->falloff_curve.points[i].y != y->falloff_curve.points[i].y ||
            x->falloff_curve.points[i].handle != y->falloff_curve.points[i].handle) {
            bad++;
            fprintf(stderr, "%s: curve point %d differs\n", what, i);
        }
    CHECK(bad == 0);
}

typedef struct lamp_case {
    const char *strct, *field;
    uint32_t index;
    double value;
    int nth;
    const char *yaml;
} lamp_case;

static void test_lamp_fields(void)
{
    enum { RAY = 8192 };
    static const lamp_case cases[] = {
        {"Lamp", "energy", 0, 2.5, 0, "energy: 2.5"},
        {"Lamp", "dist", 0, 7.5, 0, "distance: 7.5"},
        {"Lamp", "r", 0, 0.25, 0, "color: [0.25, 1, 1]"},
        {"Lamp", "shdwr", 0, 0.5, 0, "shadow_color: [0.5, 0, 0]"},
        {"Lamp", "falloff_type", 0, 0, 0, "falloff_type: CONSTANT"},
        {"Lamp", "falloff_type", 0, 1, 0, "falloff_type: INVERSE_LINEAR"},
        {"Lamp", "falloff_type", 0, 3, 0, "falloff_type: CUSTOM_CURVE"},
        {"Lamp", "falloff_type", 0, 4, 0, "falloff_type: LINEAR_QUADRATIC_WEIGHTED"},
        {"Lamp", "falloff_type", 0, 5, 0, "falloff_type: INVERSE_COEFFICIENTS"},
        {"Lamp", "att1", 0, 0.25, 0, "linear_attenuation: 0.25"},
        {"Lamp", "att2", 0, 0.75, 0, "quadratic_attenuation: 0.75"},
        {"Lamp", "area_size", 0, 0.4, 0, "shadow_soft_size: 0.4"},
        {"Lamp", "ray_samp", 0, 6, 0, "shadow_ray_samples: 6"},
        {"Lamp", "ray_samp_method", 0, 2, 0, "shadow_ray_sample_method: CONSTANT_QMC"},
        {"Lamp", "ray_samp_method", 0, 0, 0, "shadow_ray_sample_method: ADAPTIVE_QMC"},
        {"Lamp", "adapt_thresh", 0, 0.05, 0, "shadow_adaptive_threshold: 0.05"},
        {"Lamp", "mode", 0, RAY | 16, 0, "use_negative: true"},
        {"Lamp", "mode", 0, RAY | 32, 0, "use_only_shadow: true"},
        {"Lamp", "mode", 0, RAY | 64, 0, "use_sphere: true"},
        {"Lamp", "mode", 0, RAY | 4, 0, "use_own_layer: true"},
        {"Lamp", "mode", 0, RAY | 2048, 0, "use_diffuse: false"},
        {"Lamp", "mode", 0, RAY | 4096, 0, "use_specular: false"},
        {"Lamp", "mode", 0, RAY | 32768, 0, "use_shadow_layer: true"},
        {"Lamp", "mode", 0, 0, 0, "shadow_method: NOSHADOW"},
        {"Lamp", "mode", 0, RAY | 8, 0, ""}, /* the old Quad bit means nothing after 2.45.1 */
        {"CurveMapPoint", "y", 0, 0.5, 1, "falloff_curve: {points: [[0, 1], [1, 0.5]]}"},
        {"CurveMapPoint", "x", 0, 0.25, 0, "falloff_curve: {points: [[0.25, 1], [1, 0]]}"},
        {"CurveMapPoint", "flag", 0, 2, 0,
         "falloff_curve: {points: [[0, 1], [1, 0]], handle_types: [VECTOR, AUTO]}"},
        {"CurveMapPoint", "flag", 0, 4, 1,
         "falloff_curve: {points: [[0, 1], [1, 0]], handle_types: [AUTO, AUTO_CLAMPED]}"},
        {"CurveMapping", "cm.flag", 0, 0, 0, "falloff_curve: {extend: HORIZONTAL}"},
        {"CurveMapping", "flag", 0, 0, 0, "falloff_curve: {use_clip: false}"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof *cases; i++) {
        const lamp_case *k = &cases[i];
        char what[256];
        snprintf(what, sizeof what, "%s.%s[%u] = %g", k->strct, k->field, k->index, k->value);
        lc_scene *a = variant(k->strct, k->field, k->index, k->value, k->nth);
        lc_scene *b = yaml_lamp(k->yaml);
        same_lamp(what, a, b);
        lc_scene_destroy(a);
        lc_scene_destroy(b);
    }
    /* --set reaches a .blend's lamp through the same path as a YAML one's. */
    size_t n;
    uint8_t *raw269 = raw("BlenderDefault_269.blend", &n);
    lc_diag d;
    lc_scene *s = load_mem(raw269, n, "objects.Lamp.lamp.energy=2", &d);
    CHECK(s && lc_scene_find_lamp(s, "Lamp") && lc_scene_find_lamp(s, "Lamp")->energy == 2);
    lc_scene_destroy(s);
    /* A value the loader rejects is cited at the lamp's block. */
    CHECK(lc_blendpatch(raw269, n, "Lamp", 0, "dist", 0, 0));
    s = load_mem(raw269, n, NULL, &d);
    CHECK(!s);
    CHECK_STR_CONTAINS(fmt(&d), "t.blend: LA block #");
    CHECK_STR_CONTAINS(fmt(&d), "(lamp \"Lamp\"): error: objects[1].lamp.distance: expected a number > 0");
    free(raw269);
    /* Blender 2.45.1 versioning: an older file's Quad bit is Lin/Quad Weighted. */
    uint8_t *b248 = raw("BlenderDefault_248.blend", &n);
    memcpy(b248 + 9, "244", 3);
    CHECK(lc_blendpatch(b248, n, "Lamp", 0, "mode", 0, RAY | 8));
    s = load_mem(b248, n, NULL, &d);
    CHECK(s && lc_scene_find_lamp(s, "Lamp") &&
          lc_scene_find_lamp(s, "Lamp")->falloff_type == LC_FALLOFF_LINEAR_QUADRATIC_WEIGHTED);
    lc_scene_destroy(s);
    CHECK(lc_blendpatch(b248, n, "Lamp", 0, "mode", 0, RAY));
    s = load_mem(b248, n, NULL, &d);
    CHECK(s && lc_scene_find_lamp(s, "Lamp") &&
          lc_scene_find_lamp(s, "Lamp")->falloff_type == LC_FALLOFF_INVERSE_LINEAR);
    lc_scene_destroy(s);
    free(b248);
}

/* 2b. Lamp types: BlenderDefault_269's lamp patched to each type (up to six fields), against
 * the same lamp written in YAML. `version` != NULL rewrites the header's version first (a
 * 2.4x file reads as compat 2.49). */
typedef struct typed_case {
    const char *what, *version;
    struct { const char *field; double value; } set[6];
    const char *yaml; /* the lamp mapping's keys after type */
} typed_case;

static void test_lamp_types(void)
{
    enum { RAY = 8192 };
    static const typed_case cases[] = {
        {"sun", NULL, {{"type", 1}, {"ray_samp", 3}},
         "{type: SUN, shadow_method: RAY_SHADOW, shadow_ray_samples: 3, shadow_soft_size: 0.1}"},
        {"hemi", NULL, {{"type", 3}, {"energy", 0.5}},
         "{type: HEMI, energy: 0.5, distance: 29.9999828}"},
        /* BlenderDefault_269 is 2.69.0: saved as 2.70 its spot size is radians */
        {"spot", "270", {{"type", 2}, {"spotsize", 0.5}, {"spotblend", 0.25}, {"mode", RAY | 128}, {"shadhalostep", 4}},
         "{type: SPOT, distance: 29.9999828, falloff_type: INVERSE_SQUARE, shadow_method: RAY_SHADOW,"
         " shadow_soft_size: 0.1, spot_size: 0.5, spot_blend: 0.25, use_square: true, halo_step: 4}"},
        {"spot buffer + halo", NULL, {{"type", 2}, {"mode", 1 | 2}, {"haint", 2}},
         "{type: SPOT, distance: 29.9999828, falloff_type: INVERSE_SQUARE, shadow_method: BUFFER_SHADOW,"
         " shadow_soft_size: 0.1, spot_size: 1.30899692, use_halo: true, halo_intensity: 2}"},
        /* 2.69.4 versioning: 45 in a 2.68 file is degrees (float(pi / 4) in radians) */
        {"spot 2.68", "268", {{"type", 2}, {"spotsize", 45}},
         "{type: SPOT, distance: 29.9999828, falloff_type: INVERSE_SQUARE, shadow_method: RAY_SHADOW,"
         " shadow_soft_size: 0.1, spot_size: 0.785398163}"},
        {"area rectangle", NULL,
         {{"type", 4}, {"area_shape", 1}, {"area_size", 0.5}, {"area_sizey", 2}, {"ray_sampy", 5}, {"k", 1.5}},
         "{type: AREA, distance: 29.9999828, shadow_method: RAY_SHADOW, shape: RECTANGLE, size: 0.5,"
         " size_y: 2, shadow_ray_samples_y: 5, gamma: 1.5}"},
        {"area square jittered", NULL,
         {{"type", 4}, {"area_shape", 0}, {"ray_samp", 4}, {"ray_samp_method", 0}, {"ray_samp_type", 2 | 8}},
         "{type: AREA, distance: 29.9999828, shadow_method: RAY_SHADOW, shape: SQUARE, size: 0.1,"
         " shadow_ray_samples_x: 4, shadow_ray_sample_method: CONSTANT_JITTERED, use_umbra: true,"
         " use_jitter: true}"},
        /* 2.44.3 versioning: an older file's area lamp is Constant Jittered */
        {"area 2.44", "244", {{"type", 4}, {"area_shape", 0}, {"ray_samp_method", 1}, {"ray_samp_type", 4}},
         "{type: AREA, distance: 29.9999828, shadow_method: RAY_SHADOW, shape: SQUARE, size: 0.1,"
         " shadow_ray_sample_method: CONSTANT_JITTERED, use_dither: true}"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof *cases; i++) {
        const typed_case *k = &cases[i];
        size_t n;
        uint8_t *b = raw("BlenderDefault_269.blend", &n);
        CHECK(b != NULL);
        if (!b)
            continue;
        if (k->version)
            memcpy(b + 9, k->version, 3);
        for (int j = 0; j < 6 && k->set[j].field; j++)
            CHECK(lc_blendpatch(b, n, "Lamp", 0, k->set[j].field, 0, k->set[j].value));
        lc_diag d;
        lc_scene *a = load_mem(b, n, NULL, &d);
        if (!a)
            fprintf(stderr, "%s: %s\n", k->what, fmt(&d));
        free(b);
        char text[2048];
        snprintf(text, sizeof text,
                 "format: lucerna/1\ncompat: \"%s\"\nobjects:\n  - name: Lamp\n    type: LAMP\n"
                 "    lamp: %s\n", k->version && k->version[1] == '4' ? "2.49" : "2.79", k->yaml);
        lc_scene *y = NULL;
        lc_diag_init(&d);
        lc_scene_load_string(text, "lamp.yaml", NULL, 0, &y, &d);
        if (!y)
            fprintf(stderr, "%s (yaml): %s\n", k->what, fmt(&d));
        same_lamp(k->what, a, y);
        lc_scene_destroy(a);
        lc_scene_destroy(y);
    }
}

/* 3. Bad input -------------------------------------------------------------------------- */

static void expect_error(const char *what, const uint8_t *b, size_t n, const char *text)
{
    lc_diag d;
    lc_scene *s = load_mem(b, n, NULL, &d);
    CHECK(s == NULL);
    CHECK(d.status == LC_ERROR_INVALID);
    if (!strstr(fmt(&d), text))
        fprintf(stderr, "%s: got \"%s\"\n", what, msg);
    CHECK_STR_CONTAINS(msg, text);
    CHECK(!strncmp(msg, "t.blend", 7));
    lc_scene_destroy(s);
}

/* The old pointer of the nth block of a struct. */
static uint64_t old_of(uint8_t *b, size_t n, const char *strct, int nth)
{
    uint8_t *copy = malloc(n);
    memcpy(copy, b, n);
    lc_blend_file bf = {0};
    lc_diag d;
    lc_diag_init(&d);
    uint64_t old = 0;
    if (lc_blend_file_open(&bf, copy, n, "x", &d) == LC_OK) {
        int s = lc_blend_struct_index(&bf, strct), seen = 0;
        for (size_t i = 0; i < bf.block_count; i++)
            if (bf.blocks[i].sdna == (uint32_t)s && seen++ == nth)
                old = bf.blocks[i].old;
        lc_blend_file_free(&bf);
    }
    return old;
}

static void test_bad_input(void)
{
    size_t n;
    uint8_t *good = raw("BlenderDefault_269.blend", &n);
    uint8_t *b = malloc(n);
#define FRESH() memcpy(b, good, n)
    /* Truncated anywhere: inside a block, inside a header, right after the header. */
    FRESH();
    expect_error("truncated", b, n / 2, "truncated");
    expect_error("truncated header", b, 12 + 10, "truncated");
    expect_error("header only", b, 12, "truncated");
    /* A wrong magic after "BLENDER". */
    FRESH();
    b[7] = 'x';
    expect_error("magic", b, n, "unknown (newer) format");
    FRESH();
    b[8] = 'q';
    expect_error("byte order", b, n, "byte order");
    /* A block length past the end: the first block's len. */
    FRESH();
    lc_blendpatch_put(b + 12 + 4, 0x7ffffff0u, 4, false);
    expect_error("block length", b, n, "runs past the end of the file");
    lc_blendpatch_put(b + 12 + 4, 0x80000000u, 4, false);
    expect_error("negative length", b, n, "runs past the end of the file");
    /* SDNA out of range: the first field of the first struct names type 65535. */
    FRESH();
    uint8_t *strc = NULL;
    for (size_t i = n - 4; i > 0 && !strc; i--)
        if (!memcmp(good + i, "STRC", 4))
            strc = b + i;
    CHECK(strc != NULL);
    if (strc) {
        lc_blendpatch_put(strc + 8 + 4, 0xffff, 2, false);
        expect_error("sdna type", b, n, "refers to type 65535");
        FRESH();
        lc_blendpatch_put(strc + 4, 0x7fffffff, 4, false);
        expect_error("sdna count", b, n, "promises 2147483647 structs");
    }
    /* No catalogue (BAT's corrupt_only_magic.blend: header + ENDB). */
    uint8_t only[12 + 24];
    memcpy(only, "BLENDER-v279", 12);
    memset(only + 12, 0, 24);
    memcpy(only + 12, "ENDB", 4);
    expect_error("only magic", only, sizeof only, "no DNA1 block");
    /* A pointer to nowhere where one is required: the camera. */
    FRESH();
    CHECK(lc_blendpatch(b, n, "Scene", 0, "camera", 0, 0x1234));
    expect_error("camera", b, n, "has no camera");
    /* A cycle in the scene's object list and in a parent chain. */
    FRESH();
    CHECK(lc_blendpatch(b, n, "Base", 0, "next", 0, (double)old_of(b, n, "Base", 0)));
    expect_error("list cycle", b, n, "loops back to this block (a cycle)");
    FRESH();
    uint64_t ob1 = old_of(b, n, "Object", 1), ob2 = old_of(b, n, "Object", 2);
    CHECK(lc_blendpatch(b, n, "Object", 1, "parent", 0, (double)ob2));
    CHECK(lc_blendpatch(b, n, "Object", 2, "parent", 0, (double)ob1));
    expect_error("parent cycle", b, n, "its parent chain is a cycle");
    /* Counts that promise more than their block holds. */
    FRESH();
    CHECK(lc_blendpatch(b, n, "Mesh", 0, "totvert", 0, 1000));
    expect_error("totvert", b, n, "totvert 1000 but the MVert block holds 8");
    FRESH();
    CHECK(lc_blendpatch(b, n, "Mesh", 0, "totloop", 0, 100000));
    expect_error("totloop", b, n, "totloop 100000 but the corner block holds 24");
    FRESH();
    CHECK(lc_blendpatch_elem(b, n, "MLoop", 0, 5, "v", 0, 99));
    expect_error("vertex index", b, n, "uses vertex 99 of 8");
    FRESH();
    CHECK(lc_blendpatch(b, n, "MPoly", 0, "loopstart", 0, 22));
    expect_error("loopstart", b, n, "outside the mesh's 24 corners");
    FRESH();
    CHECK(lc_blendpatch(b, n, "CurveMapping", curve_block(b, n, false), "cm.totpoint", 0, 50));
    expect_error("curve points", b, n, "the falloff curve promises 50 points but its block holds 2");
    /* --scene with a name the file lacks. */
    char path[1024];
    snprintf(path, sizeof path, "%s/tests/blend/data/BlenderDefault_269.blend", dir);
    lc_scene *s = NULL;
    lc_diag d;
    lc_diag_init(&d);
    CHECK(lc_scene_load_named(path, "Nope", NULL, 0, &s, &d) == LC_ERROR_INVALID && !s);
    CHECK_STR_CONTAINS(fmt(&d), "no scene named \"Nope\"; the file has \"Scene\"");
    lc_diag_init(&d);
    CHECK(lc_scene_load_named(path, "Scene", NULL, 0, &s, &d) == LC_OK && s);
    lc_scene_destroy(s);
    /* A decompression bomb: 64 MiB of zeros as gzip, against a 16 MiB cap. */
    size_t big = 64u << 20;
    uint8_t *zeros = calloc(big, 1);
    uLongf zn = compressBound(big);
    uint8_t *gz = malloc(zn + 18);
    z_stream z;
    memset(&z, 0, sizeof z);
    deflateInit2(&z, 9, Z_DEFLATED, 15 + 16, 9, Z_DEFAULT_STRATEGY);
    z.next_in = zeros;
    z.avail_in = (uInt)big;
    z.next_out = gz;
    z.avail_out = (uInt)zn;
    deflate(&z, Z_FINISH);
    size_t gzn = z.total_out;
    deflateEnd(&z);
    uint8_t *out = NULL;
    size_t outn = 0;
    lc_blend_compression comp;
    lc_diag_init(&d);
    CHECK(lc_blend_decompress(gz, gzn, 16u << 20, "t.blend", &out, &outn, &comp, &d) ==
          LC_ERROR_INVALID);
    CHECK(out == NULL);
    CHECK_STR_CONTAINS(fmt(&d), "would exceed 16 MiB (a decompression bomb?)");
    /* A truncated gzip stream. */
    expect_error("gzip truncated", gz, gzn / 2, "gzip stream is truncated");
    free(gz);
    free(zeros);
    free(b);
    free(good);
#undef FRESH
}

/* A non-planar quad stays one 4-corner face with the file's corner order (the renderer
 * splits it along its first and third corners), not triangulated by the reader. */
static void test_nonplanar_quad(void)
{
    size_t n;
    uint8_t *b = raw("BlenderDefault_269.blend", &n);
    /* Lift vertex 0 of the cube by 0.5: the three quads around it become non-planar. */
    CHECK(lc_blendpatch_elem(b, n, "MVert", 0, 0, "co", 2, 1.5));
    lc_diag d;
    lc_scene *s = load_mem(b, n, NULL, &d);
    CHECK(s != NULL);
    const lc_object *cube = NULL;
    for (int i = 0; s && i < s->object_count; i++)
        if (!strcmp(s->objects[i].name, "Cube"))
            cube = &s->objects[i];
    CHECK(cube && cube->mesh.source == LC_MESH_INLINE && cube->mesh.face_count == 6);
    int quads = 0, lifted = 0;
    for (uint32_t f = 0; cube && f < cube->mesh.face_count; f++) {
        uint32_t a = cube->mesh.face_starts[f], e = cube->mesh.face_starts[f + 1];
        quads += e - a == 4;
        for (uint32_t k = a; k < e; k++)
            lifted += cube->mesh.positions[3 * cube->mesh.face_indices[k] + 2] > 1.2f;
    }
    CHECK(quads == 6);
    CHECK(lifted == 3); /* the lifted corner is in three faces */
    uint64_t tris[4] = {0};
    CHECK(s && lc_render_triangle_counts(s, tris, &d) == LC_OK);
    CHECK(s && tris[0] + tris[1] == 12);
    lc_scene_destroy(s);
    free(b);
}

int main(void)
{
    dir = getenv("LC_SOURCE_DIR");
    if (!dir)
        dir = "..";
    test_fixtures();
    test_lamp_fields();
    test_lamp_types();
    test_bad_input();
    test_nonplanar_quad();
    return lc_check_finish();
}
