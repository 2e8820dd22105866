/* SPDX-License-Identifier: MIT */
/* Pathological scenes end to end, through the loader and the renderer: each gives a clear
 * error (status, words, file:line:column) or a correct image (every pixel finite, and the
 * expected result checked against a number worked out here). The loader's own robustness
 * (random bytes, mutations, long keys) is tests/loader/test_loader_pathological.c.
 *
 * Most scenes are base_scene: an orthographic camera 8 BU wide looking straight down at the
 * z = 0 plane, 32 × 24 pixels, no OSA (one sample at each pixel centre), a black sky, a
 * Lambert material without specular and one point lamp. The world point under pixel (x, y) is
 * ((x + 0.5 − 16) / 4, (12 − (y + 0.5)) / 4, 0), and a lamp at L lights it with
 * ref · E · lampcol · matcol · (L_z / r) · vis(r), r = |L − p|. */
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "check.h"
#include "text_check.h"
#include "lucerna/render.h"
#include "lucerna/scene.h"

enum { W = 32, H = 24 };

static const char base_scene[] =
    "format: lucerna/1\n"
    "render: {resolution_x: 32, resolution_y: 24, use_antialiasing: false, color_management: NONE}\n"
    "world: {horizon_color: [0, 0, 0]}\n"
    "camera: {type: ORTHO, ortho_scale: 8, location: [0, 0, 10], rotation_euler: [0, 0, 0]}\n"
    "materials:\n"
    "  - {name: m, diffuse_color: [1, 0.5, 0.25], diffuse_intensity: 0.8, specular_intensity: 0}\n"
    "objects:\n"
    "  - {name: Plane, type: MESH, material: m, mesh: {primitive: PLANE, radius: 10}}\n"
    "  - {name: Lamp, type: LAMP, location: [0.5, -0.3, 2],\n"
    "     lamp: {energy: 1.5, color: [1, 0.8, 0.6], distance: 3, falloff_type: CONSTANT}}\n";

static const double MATCOL[3] = {1, 0.5, 0.25}, LAMPCOL[3] = {1, 0.8, 0.6};
static const double REF = 0.8, ENERGY = 1.5;
static const double LAMP[3] = {0.5, -0.3, 2};

static char tmpdir[64];
static const char *scene_name = "patho.yaml"; /* the file errors cite */

/* 1-based line and column of the first `needle` in text. */
static void position_of(const char *text, const char *needle, int *line, int *col)
{
    const char *at = strstr(text, needle);
    *line = 1;
    *col = 1;
    for (const char *p = text; at && p < at; p++) {
        if (*p == '\n') {
            ++*line;
            *col = 1;
        } else {
            ++*col;
        }
    }
}


/* base_scene with the first `from` replaced by `to`. */
static char *edit(const char *text, const char *from, const char *to)
{
    const char *at = strstr(text, from);
    if (!at)
        return NULL;
    size_t pre = (size_t)(at - text), fl = strlen(from), tl = strlen(to);
    char *out = malloc(strlen(text) - fl + tl + 1);
    if (!out)
        return NULL;
    memcpy(out, text, pre);
    memcpy(out + pre, to, tl);
    strcpy(out + pre + tl, at + fl);
    return out;
}

/* Loads and renders; returns the image, or NULL with *status and diag filled. */
static lc_image *render_text(const char *text, const char *name, const char *const *sets, int n,
                             lc_status *status, lc_diag *diag)
{
    lc_scene *scene = NULL;
    lc_diag_init(diag);
    *status = lc_scene_load_string(text, name, sets, n, &scene, diag);
    if (*status != LC_OK)
        return NULL;
    lc_render_options opt;
    lc_render_options_init(&opt);
    opt.threads = 2;
    lc_image *img = NULL;
    *status = lc_render(scene, &opt, &img, NULL, diag);
    lc_scene_destroy(scene);
    return img;
}

/* Renders and requires success; prints the diagnostic otherwise. */
static lc_image *render_ok(const char *label, const char *text, const char *const *sets, int n)
{
    lc_status st;
    lc_diag d;
    char buf[2048];
    lc_image *img = render_text(text, scene_name, sets, n, &st, &d);
    if (!img) {
        fprintf(stderr, "%s: %s\n", label, lc_diag_format(&d, buf, sizeof buf));
        CHECK(img != NULL);
    }
    return img;
}

static float px(const lc_image *img, int x, int y, int c)
{
    return lc_render_image_pixels(img)[4 * ((size_t)y * W + x) + c];
}

static bool all_finite(const lc_image *img)
{
    size_t n = 4 * (size_t)lc_render_image_width(img) * (size_t)lc_render_image_height(img);
    const float *p = lc_render_image_pixels(img);
    for (size_t i = 0; i < n; i++)
        if (!isfinite(p[i]))
            return false;
    return true;
}

static double max_rgb(const lc_image *img)
{
    double m = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++)
            for (int c = 0; c < 3; c++)
                m = fmax(m, fabs(px(img, x, y, c)));
    return m;
}

static bool same_pixels(const lc_image *a, const lc_image *b)
{
    return a && b && lc_render_image_width(a) == lc_render_image_width(b) &&
           lc_render_image_height(a) == lc_render_image_height(b) &&
           !memcmp(lc_render_image_pixels(a), lc_render_image_pixels(b),
                   4 * sizeof(float) * (size_t)lc_render_image_width(a) *
                       (size_t)lc_render_image_height(a));
}

/* The closed form of base_scene's lamp at (x, y), channel c, with distance factor vis. */
static double lit(int x, int y, int c, const double lamp[3], double vis)
{
    double p[3] = {(x + 0.5 - W / 2.0) / 4.0, (H / 2.0 - (y + 0.5)) / 4.0, 0};
    double d[3] = {lamp[0] - p[0], lamp[1] - p[1], lamp[2] - p[2]};
    double r = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    double nl = d[2] / r;
    return nl > 0 ? REF * ENERGY * LAMPCOL[c] * MATCOL[c] * nl * vis : 0;
}

/* Largest |pixel − closed form| of base_scene's lamp with a constant distance factor vis. */
static double closed_form_error(const lc_image *img, const double lamp[3], double vis)
{
    double worst = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++)
            for (int c = 0; c < 3; c++)
                worst = fmax(worst, fabs(px(img, x, y, c) - lit(x, y, c, lamp, vis)));
    return worst;
}

/* The load or render must fail with `want`, at file:line:col, with `words` in the message. */
static void expect_error(const char *label, const char *text, const char *const *sets, int n,
                         lc_status want, const char *file, int line, int col, const char *words)
{
    lc_status st;
    lc_diag d;
    char buf[2048];
    lc_image *img = render_text(text, scene_name, sets, n, &st, &d);
    CHECK(img == NULL);
    lc_render_image_destroy(img);
    lc_diag_format(&d, buf, sizeof buf);
    if (st != want || strcmp(d.file, file) || d.line != line || d.column != col ||
        !strstr(buf, words))
        fprintf(stderr, "%s: got status %d, %s\n", label, (int)st, buf);
    CHECK(st == want);
    CHECK(!strcmp(d.file, file));
    CHECK(d.line == line);
    CHECK(d.column == col);
    CHECK_STR_CONTAINS(buf, words);
    CHECK(strlen(d.message) < LC_DIAG_MESSAGE_MAX);
}

/* `count` × open, then mid, then `count` × close. */
static char *nested(const char *head, const char *open, const char *mid, const char *close,
                    size_t count, const char *tail)
{
    size_t hl = strlen(head), ol = strlen(open), ml = strlen(mid), cl = strlen(close);
    char *text = malloc(hl + count * (ol + cl) + ml + strlen(tail) + 1);
    if (!text)
        return NULL;
    char *o = text;
    memcpy(o, head, hl), o += hl;
    for (size_t i = 0; i < count; i++)
        memcpy(o, open, ol), o += ol;
    memcpy(o, mid, ml), o += ml;
    for (size_t i = 0; i < count; i++)
        memcpy(o, close, cl), o += cl;
    strcpy(o, tail);
    return text;
}

static bool write_file(const char *path, const char *data, size_t size)
{
    FILE *f = fopen(path, "wb");
    if (!f)
        return false;
    bool ok = fwrite(data, 1, size, f) == size;
    return fclose(f) == 0 && ok;
}

static char *read_small_file(const char *path)
{
    static char buf[8192];
    FILE *f = fopen(path, "rb");
    size_t n = f ? fread(buf, 1, sizeof buf - 1, f) : 0;
    if (f)
        fclose(f);
    buf[n] = '\0';
    return buf;
}

/* Runs `lucerna render SCENE -o OUT` and returns its exit status (-1 when it did not exit);
 * stderr goes to tmpdir/err.txt. */
static int run_cli(const char *scene, const char *out)
{
    const char *cli = getenv("LC_CLI");
    char cmd[1024];
    snprintf(cmd, sizeof cmd, "'%s' render '%s' -o '%s' 2> '%s/err.txt'", cli, scene, out,
             tmpdir);
    int st = system(cmd);
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

/* The CLI exits 2 (a scene problem), prints `words` and writes no image. */
static void expect_cli_error(const char *label, const char *scene, const char *words)
{
    if (!getenv("LC_CLI")) {
        printf("%s: LC_CLI is not set; the command-line check did not run\n", label);
        return;
    }
    char out[128], err[128];
    snprintf(out, sizeof out, "%s/out.png", tmpdir);
    snprintf(err, sizeof err, "%s/err.txt", tmpdir);
    remove(out);
    int st = run_cli(scene, out);
    if (st != 2)
        fprintf(stderr, "%s: lucerna exited %d\n", label, st);
    CHECK(st == 2);
    CHECK_STR_CONTAINS(read_small_file(err), words);
    CHECK(access(out, F_OK) != 0);
}

static void test_nesting(void)
{
    /* The root mapping is level 1, so the 64th "[" after "world: " (column 7 + 64) opens
     * level 65, one more than the limit. */
    char *t = nested("format: lucerna/1\nworld: ", "[", "", "]", 10000, "\n");
    expect_error("10000 [", t, NULL, 0, LC_ERROR_INVALID, "patho.yaml", 2, 71,
                 "expected at most 64 levels of nesting");
    char path[128];
    snprintf(path, sizeof path, "%s/deep.yaml", tmpdir);
    CHECK(t && write_file(path, t, strlen(t)));
    char words[256];
    snprintf(words, sizeof words, "%s:2:71: error: expected at most 64 levels of nesting", path);
    expect_cli_error("deep.yaml", path, words);
    free(t);
    /* 63 levels under the root are within the limit: the error is the type of `world`. */
    t = nested("format: lucerna/1\nworld: ", "[", "", "]", 63, "\n");
    lc_status st;
    lc_diag d;
    lc_image *img = render_text(t, "patho.yaml", NULL, 0, &st, &d);
    CHECK(!img && st == LC_ERROR_INVALID && d.line == 2 && d.column == 8);
    CHECK(!strstr(d.message, "nesting") && !strcmp(d.path, "world"));
    free(t);
    /* {a: {a: …}}: each level is 4 characters, the 64th "{" is at 8 + 63 · 4. */
    t = nested("format: lucerna/1\nworld: ", "{a: ", "1", "}", 10000, "\n");
    expect_error("10000 {a:", t, NULL, 0, LC_ERROR_INVALID, "patho.yaml", 2, 260,
                 "at most 64 levels");
    free(t);
    /* Block style: key k<i> on line i + 2 at indent i; k64 (line 66, column 65) is level 65. */
    size_t cap = 10000 * 10000 / 2 + 10000 * 16 + 64, o = 0;
    t = malloc(cap);
    if (t) {
        o += (size_t)snprintf(t, cap, "format: lucerna/1\n");
        for (int i = 0; i < 10000; i++)
            o += (size_t)snprintf(t + o, cap - o, "%*sk%d:\n", i, "", i);
        expect_error("10000 block levels", t, NULL, 0, LC_ERROR_INVALID, "patho.yaml", 66, 65,
                     "at most 64 levels");
        free(t);
    }
    /* In a --set VALUE the value is its own document: its 65th "[" (column 65) is too deep. */
    char *v = lc_check_repeat("world.horizon_color=", "[", 10000, "");
    const char *sets[] = {v};
    expect_error("--set 10000 [", base_scene, sets, 1, LC_ERROR_INVALID, "--set", 1, 65,
                 "at most 64 levels");
    free(v);
}

static void test_big_strings(void)
{
    enum { TEN_MB = 10 * 1024 * 1024 };
    lc_image *ref = render_ok("base", base_scene, NULL, 0);
    CHECK(ref && all_finite(ref));
    /* A 10 MB material name, used by the plane: the image does not change. */
    char *name = lc_check_repeat("\"", "x", TEN_MB, "\"");
    char *a = name ? edit(base_scene, "{name: m,", "{name: @,") : NULL;
    char *b = a ? edit(a, "material: m,", "material: @,") : NULL;
    char *c1 = b ? edit(b, "@", name) : NULL;
    char *c2 = c1 ? edit(c1, "@", name) : NULL;
    lc_image *img = c2 ? render_ok("10 MB name", c2, NULL, 0) : NULL;
    CHECK(same_pixels(img, ref));
    lc_render_image_destroy(img);
    free(a), free(b), free(c1), free(c2), free(name);
    /* A 10 MB enum value: the message quotes its start only. */
    char *t = lc_check_repeat("format: lucerna/1\ncamera: {type: ", "P", TEN_MB, "}\n");
    expect_error("10 MB enum", t, NULL, 0, LC_ERROR_INVALID, "patho.yaml", 2, 16,
                 "camera.type: expected one of PERSP, ORTHO; got \"PPPPPPPP");
    free(t);
    /* The same through --set, and as a key. */
    char *v = lc_check_repeat("camera.type=", "P", TEN_MB, "");
    const char *sets[] = {v};
    expect_error("--set 10 MB enum", base_scene, sets, 1, LC_ERROR_INVALID, "--set", 1, 1,
                 "expected one of PERSP, ORTHO");
    free(v);
    t = lc_check_repeat("format: lucerna/1\ncamera: {", "k", TEN_MB, ": 1}\n");
    expect_error("10 MB key", t, NULL, 0, LC_ERROR_INVALID, "patho.yaml", 2, 10, "unknown key");
    free(t);
    lc_render_image_destroy(ref);
}

static void test_million_elements(void)
{
    lc_image *ref = render_ok("base", base_scene, NULL, 0);
    /* render.layers with a million entries (all layer 0) is the default [0]. */
    char *list = lc_check_repeat("render: {layers: [", "0, ", 999999, "0], ");
    char *t = list ? edit(base_scene, "render: {", list) : NULL;
    lc_image *img = t ? render_ok("1e6 layers", t, NULL, 0) : NULL;
    CHECK(same_pixels(img, ref));
    lc_render_image_destroy(img);
    free(t), free(list);
    /* A million numbers where a colour belongs. */
    t = lc_check_repeat("format: lucerna/1\nworld: {horizon_color: [", "1, ", 999999, "1]}\n");
    expect_error("1e6 colour", t, NULL, 0, LC_ERROR_INVALID, "patho.yaml", 2, 24,
                 "world.horizon_color: expected a list of 3 numbers >= 0; got a list of "
                 "1000000 items");
    free(t);
    lc_render_image_destroy(ref);
}

/* base_scene with `from` replaced by `to` must fail at the first `at` of the edited text. */
static void expect_edit_error(const char *label, const char *from, const char *to,
                              const char *at, const char *words)
{
    char *t = edit(base_scene, from, to);
    int line, col;
    CHECK(t != NULL);
    if (!t)
        return;
    position_of(t, at, &line, &col);
    expect_error(label, t, NULL, 0, LC_ERROR_INVALID, "patho.yaml", line, col, words);
    free(t);
}

static void test_huge_and_tiny_numbers(void)
{
    /* Beyond float range: a range error, never inf. */
    expect_edit_error("distance 1e308", "distance: 3", "distance: 1e308", "1e308",
                      "objects[1].lamp.distance: expected a finite number > 0; got 1e308");
    expect_edit_error("location 1e308", "location: [0.5, -0.3, 2]", "location: [0.5, -1e308, 2]",
                      "-1e308", "objects[1].location[1]: expected a finite number; got -1e308");
    expect_edit_error("energy 1e39", "energy: 1.5", "energy: 1e39", "1e39",
                      "expected a finite number >= 0; got 1e39");
    expect_edit_error("distance 1e309", "distance: 3", "distance: 1e309", "1e309",
                      "expected a finite number > 0; got 1e309");
    /* 1e-46 is > 0 as written but 0 as a float: rejected like 0. */
    expect_edit_error("distance 1e-46", "distance: 3", "distance: 1e-46", "1e-46",
                      "expected a number > 0; got 1e-46 (0 as a float)");
    /* A float denormal is a number > 0: Dist 1e-40 is accepted, and with Inverse Linear,
     * D / (D + r) < 1e-39 is under the 0.001 cut-off everywhere; Constant ignores Dist. */
    const char *il[] = {"objects.Lamp.lamp.distance=1e-40",
                        "objects.Lamp.lamp.falloff_type=INVERSE_LINEAR"};
    lc_image *img = render_ok("distance 1e-40", base_scene, il, 2);
    CHECK(img && all_finite(img) && max_rgb(img) == 0);
    lc_render_image_destroy(img);
    img = render_ok("distance 1e-40 constant", base_scene, il, 1);
    CHECK(img && all_finite(img));
    if (img)
        CHECK_NEAR(closed_form_error(img, LAMP, 1), 0, 1e-6);
    lc_render_image_destroy(img);
    /* Energy 1e-40: every pixel is the closed form scaled by 1e-40 / 1.5, in denormals. */
    const char *e[] = {"objects.Lamp.lamp.energy=1e-40"};
    img = render_ok("energy 1e-40", base_scene, e, 1);
    CHECK(img && all_finite(img));
    if (img) {
        CHECK(max_rgb(img) > 0 && max_rgb(img) < 1e-39);
        CHECK_NEAR(closed_form_error(img, LAMP, 1e-40 / ENERGY), 0, 1e-43);
    }
    lc_render_image_destroy(img);
    /* A lamp 1e-40 off the axis lights like one on it. */
    const char *loc[] = {"objects.Lamp.location=[1e-40, -0.3, 2]"};
    img = render_ok("location 1e-40", base_scene, loc, 1);
    const double on_axis[3] = {0, -0.3, 2};
    CHECK(img && all_finite(img));
    if (img)
        CHECK_NEAR(closed_form_error(img, on_axis, 1), 0, 1e-6);
    lc_render_image_destroy(img);
}

static const char plane_mesh[] = "mesh: {primitive: PLANE, radius: 10}";

static void test_empty_meshes(void)
{
    /* An empty inline mesh renders nothing: with it as the only geometry the frame is sky. */
    const char *empty[] = {"{vertices: [], faces: []}", "{vertices: [[0, 0, 0]], faces: []}"};
    for (int i = 0; i < 2; i++) {
        char mesh[128];
        snprintf(mesh, sizeof mesh, "mesh: %s", empty[i]);
        char *t = edit(base_scene, plane_mesh, mesh);
        lc_image *img = t ? render_ok(empty[i], t, NULL, 0) : NULL;
        CHECK(img && all_finite(img) && max_rgb(img) == 0);
        lc_render_image_destroy(img);
        free(t);
    }
    /* Beside the plane it changes nothing. */
    lc_image *ref = render_ok("base", base_scene, NULL, 0);
    char *t = malloc(sizeof base_scene + 128);
    if (t) {
        snprintf(t, sizeof base_scene + 128, "%s%s", base_scene,
                 "  - {name: Empty, type: MESH, mesh: {vertices: [], faces: []}}\n");
        lc_image *img = render_ok("empty + plane", t, NULL, 0);
        CHECK(same_pixels(img, ref));
        lc_render_image_destroy(img);
        free(t);
    }
    lc_render_image_destroy(ref);
}

/* Pixels of base_scene's lamp on the square [-3, 3]² (0 outside it). */
static double square_error(const lc_image *img)
{
    double worst = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            double u = (x + 0.5 - W / 2.0) / 4.0, v = (H / 2.0 - (y + 0.5)) / 4.0;
            bool in = fabs(u) < 3 && fabs(v) < 3;
            for (int c = 0; c < 3; c++)
                worst = fmax(worst, fabs(px(img, x, y, c) - (in ? lit(x, y, c, LAMP, 1) : 0)));
        }
    return worst;
}

static void test_degenerate_faces(void)
{
    /* The square [-3, 3]² and, sharing its vertices, faces with repeated indices, collinear
     * corners (vertex 4 lies on edge 0–1, vertex 5 1e-20 from it) and a fanned pentagon of
     * repeats: none has area, none may be hit or bend a smooth normal. */
    static const char good[] =
        "mesh: {vertices: [[-3, -3, 0], [3, -3, 0], [3, 3, 0], [-3, 3, 0]], faces: [[0, 1, 2, 3]]}";
    static const char bad[] =
        "mesh: {vertices: [[-3, -3, 0], [3, -3, 0], [3, 3, 0], [-3, 3, 0], [0, -3, 0],"
        " [1e-20, -3, 0]], faces: [[0, 1, 2, 3], [0, 0, 1], [1, 1, 1], [0, 1, 0, 1], [0, 4, 1],"
        " [2, 2, 3, 3], [0, 1, 2, 0, 1], [4, 5, 0], [0, 1, 1, 0]]}";
    for (int smooth = 0; smooth < 2; smooth++) {
        const char *s[] = {smooth ? "objects.Plane.use_smooth=true" : "objects.Plane.use_smooth=false"};
        char *tg = edit(base_scene, plane_mesh, good), *tb = edit(base_scene, plane_mesh, bad);
        lc_image *ig = tg ? render_ok("square", tg, s, 1) : NULL;
        lc_image *ib = tb ? render_ok("degenerate", tb, s, 1) : NULL;
        CHECK(ib && all_finite(ib));
        CHECK(same_pixels(ig, ib));
        if (ib)
            CHECK_NEAR(square_error(ib), 0, 1e-6);
        lc_render_image_destroy(ig);
        lc_render_image_destroy(ib);
        free(tg), free(tb);
    }
    /* A zero-area sliver between the lamp and the plane casts no ray shadow. */
    static const char sliver[] =
        "  - {name: Sliver, type: MESH, mesh: {vertices: [[-2, -0.3, 1], [0, -0.3, 1],"
        " [2, -0.3, 1], [0.5, 0, 1]], faces: [[0, 1, 2], [0, 2, 1, 0], [3, 3, 3]]}}\n";
    char *t = malloc(sizeof base_scene + sizeof sliver);
    if (t) {
        snprintf(t, sizeof base_scene + sizeof sliver, "%s%s", base_scene, sliver);
        const char *s[] = {"objects.Lamp.lamp.shadow_method=RAY_SHADOW"};
        lc_image *img = render_ok("sliver", t, s, 1);
        CHECK(img && all_finite(img));
        if (img)
            CHECK_NEAR(closed_form_error(img, LAMP, 1), 0, 1e-6);
        lc_render_image_destroy(img);
        free(t);
    }
}

static void test_bad_mesh_files(void)
{
    static const struct {
        const char *file, *content, *words;
    } cases[] = {
        {"nan.obj", "v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n", "vertex 2 has a non-finite coordinate"},
        {"inf.obj", "v 0 0 0\nv inf 0 0\nv 1 1 0\nf 1 2 3\n", "vertex 1 has a non-finite coordinate"},
        {"over.obj", "v 0 0 0\nv 1 0 0\nv 1 1e39 0\nf 1 2 3\n", "vertex 2 has a non-finite coordinate"},
        {"points.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\n", "it contains no faces"},
        {"empty.obj", "", "cannot import mesh file"},
    };
    char scene_path[128];
    snprintf(scene_path, sizeof scene_path, "%s/scene.yaml", tmpdir);
    scene_name = scene_path;
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        char path[128], mesh[64], words[512];
        snprintf(path, sizeof path, "%s/%s", tmpdir, cases[i].file);
        CHECK(write_file(path, cases[i].content, strlen(cases[i].content)));
        snprintf(mesh, sizeof mesh, "mesh: {file: %s}", cases[i].file);
        char *t = edit(base_scene, plane_mesh, mesh);
        int line, col;
        position_of(t, "{file", &line, &col);
        /* The message names the file as the scene resolves it (its folder + the name). */
        snprintf(words, sizeof words, "objects[0].mesh: %s \"%s\"",
                 i < 3 ? "mesh file" : "cannot import mesh file", path);
        expect_error(cases[i].file, t, NULL, 0, LC_ERROR_INVALID, scene_path, line, col, words);
        expect_error(cases[i].file, t, NULL, 0, LC_ERROR_INVALID, scene_path, line, col,
                     cases[i].words);
        if (i == 0) {
            CHECK(t && write_file(scene_path, t, strlen(t)));
            snprintf(words, sizeof words, "%s:%d:%d: error: objects[0].mesh: mesh file \"%s\"",
                     scene_path, line, col, path);
            expect_cli_error("nan.obj", scene_path, words);
        }
        free(t);
    }
    scene_name = "patho.yaml";
}

static void test_lamp_inside_cube(void)
{
    /* A closed cube of radius 1 around the lamp: with a ray shadow nothing outside it is lit
     * (its top face, all the camera sees of it, faces away from the lamp inside). A disc of
     * diameter 0.5 still lies inside the cube. */
    static const char cube[] =
        "  - {name: Box, type: MESH, material: m, location: [0.5, -0.3, 2],"
        " mesh: {primitive: CUBE, radius: 1}}\n";
    char *t = malloc(sizeof base_scene + sizeof cube);
    if (!t)
        return;
    snprintf(t, sizeof base_scene + sizeof cube, "%s%s", base_scene, cube);
    const char *hard[] = {"objects.Lamp.lamp.shadow_method=RAY_SHADOW"};
    const char *soft[] = {"objects.Lamp.lamp.shadow_method=RAY_SHADOW",
                          "objects.Lamp.lamp.shadow_ray_samples=4",
                          "objects.Lamp.lamp.shadow_soft_size=0.5"};
    lc_image *img = render_ok("cube, hard shadow", t, hard, 1);
    CHECK(img && all_finite(img) && max_rgb(img) == 0);
    lc_render_image_destroy(img);
    img = render_ok("cube, soft shadow", t, soft, 3);
    CHECK(img && all_finite(img) && max_rgb(img) == 0);
    lc_render_image_destroy(img);
    /* Without the shadow the floor around the cube's footprint has the closed form, so the
     * zeros above are the shadow's. */
    img = render_ok("cube, no shadow", t, NULL, 0);
    CHECK(img && all_finite(img));
    if (img) {
        double worst = 0, floor_max = 0;
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++) {
                double u = (x + 0.5 - W / 2.0) / 4.0, v = (H / 2.0 - (y + 0.5)) / 4.0;
                bool under = fabs(u - 0.5) < 1 && fabs(v + 0.3) < 1;
                for (int c = 0; c < 3; c++) {
                    double want = under ? 0 : lit(x, y, c, LAMP, 1);
                    worst = fmax(worst, fabs(px(img, x, y, c) - want));
                    floor_max = fmax(floor_max, want);
                }
            }
        CHECK_NEAR(worst, 0, 1e-6);
        CHECK(floor_max > 0.5);
    }
    lc_render_image_destroy(img);
    free(t);
}

static void test_camera_inside_sphere(void)
{
    /* A perspective camera and a Constant lamp at the centre of a smooth UV sphere of radius 5:
     * the whole frame is the sphere's inside, lit head-on (N·L = 1 with the normal flipped
     * towards the viewer): every pixel is ref · E · lampcol · matcol. */
    static const char scene[] =
        "format: lucerna/1\n"
        "render: {resolution_x: 32, resolution_y: 24, use_antialiasing: false, color_management: NONE}\n"
        "world: {horizon_color: [0, 0, 0]}\n"
        "camera: {location: [0, 0, 0], rotation_euler: [1.2, 0, 0.3], lens: 20}\n"
        "materials:\n"
        "  - {name: m, diffuse_color: [1, 0.5, 0.25], diffuse_intensity: 0.8, specular_intensity: 0}\n"
        "objects:\n"
        "  - {name: Ball, type: MESH, material: m, use_smooth: true, mesh: {primitive: UV_SPHERE, size: 5}}\n"
        "  - {name: Lamp, type: LAMP, location: [0, 0, 0], lamp: {energy: 1.5, color: [1, 0.8, 0.6],\n"
        "     distance: 3, falloff_type: CONSTANT, shadow_method: RAY_SHADOW}}\n";
    lc_image *img = render_ok("inside a sphere", scene, NULL, 0);
    CHECK(img && all_finite(img));
    if (!img)
        return;
    double worst = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++)
            for (int c = 0; c < 3; c++) {
                double want = REF * ENERGY * LAMPCOL[c] * MATCOL[c];
                worst = fmax(worst, fabs(px(img, x, y, c) - want) / want);
            }
    CHECK_NEAR(worst, 0, 1e-4);
    lc_render_image_destroy(img);
}

static void test_lamp_on_surface(void)
{
    /* The lamp on the plane, exactly at the centre of pixel (16, 11): every other point sees
     * it at N·L = 0, and at r = 0 the direction is undefined. Lambert gives 0 everywhere; no
     * shader may give a NaN. */
    const char *base[] = {"objects.Lamp.location=[0.125, 0.125, 0]"};
    lc_image *img = render_ok("lamp on plane", base_scene, base, 1);
    CHECK(img && all_finite(img) && max_rgb(img) == 0);
    lc_render_image_destroy(img);
    static const char *const variants[][3] = {
        {"objects.Lamp.lamp.shadow_method=RAY_SHADOW", "objects.Lamp.lamp.shadow_ray_samples=4",
         "render.use_antialiasing=true"},
        {"materials.m.specular_intensity=0.5", "materials.m.diffuse_shader=OREN_NAYAR",
         "materials.m.specular_shader=PHONG"},
        {"materials.m.specular_intensity=0.5", "materials.m.diffuse_shader=MINNAERT",
         "materials.m.specular_shader=WARDISO"},
        {"materials.m.specular_intensity=0.5", "materials.m.diffuse_shader=FRESNEL",
         "materials.m.specular_shader=BLINN"},
        {"materials.m.specular_intensity=0.5", "materials.m.diffuse_shader=TOON",
         "materials.m.specular_shader=TOON"},
        {"materials.m.specular_intensity=0.5", "objects.Lamp.lamp.falloff_type=INVERSE_SQUARE",
         "objects.Lamp.lamp.use_sphere=true"},
    };
    for (size_t i = 0; i < sizeof variants / sizeof variants[0]; i++) {
        const char *s[4] = {base[0], variants[i][0], variants[i][1], variants[i][2]};
        img = render_ok(variants[i][1], base_scene, s, 4);
        CHECK(img && all_finite(img));
        if (i == 0)
            CHECK(img && max_rgb(img) == 0);
        lc_render_image_destroy(img);
    }
}

static void test_extreme_distance(void)
{
    static const char *const falloffs[] = {"INVERSE_LINEAR", "INVERSE_SQUARE", "CUSTOM_CURVE",
                                           "LINEAR_QUADRATIC_WEIGHTED", "CONSTANT"};
    for (int i = 0; i < 5; i++) {
        char f[96];
        snprintf(f, sizeof f, "objects.Lamp.lamp.falloff_type=%s", falloffs[i]);
        /* Dist 1e-30: every falloff but Constant is below the 0.001 cut-off at r ≥ 2, and the
         * Sphere clip (r ≥ D) removes the rest. */
        const char *tiny[] = {"objects.Lamp.lamp.distance=1e-30", f,
                              "objects.Lamp.lamp.use_sphere=true"};
        for (int sphere = 0; sphere < 2; sphere++) {
            lc_image *img = render_ok(f, base_scene, tiny, 2 + sphere);
            CHECK(img && all_finite(img));
            if (img && (i < 4 || sphere))
                CHECK(max_rgb(img) == 0);
            else if (img)
                CHECK_NEAR(closed_form_error(img, LAMP, 1), 0, 1e-6);
            lc_render_image_destroy(img);
        }
        /* Dist 1e30: D / (D + r), D / (D + r²), 1 − r/D, the Lin/Quad factors and the Sphere
         * factor (D − r) / D are all 1 in float: every pixel is the Constant closed form. */
        const char *huge[] = {"objects.Lamp.lamp.distance=1e30", f,
                              "objects.Lamp.lamp.linear_attenuation=1",
                              "objects.Lamp.lamp.use_sphere=true"};
        for (int sphere = 0; sphere < 2; sphere++) {
            lc_image *img = render_ok(f, base_scene, huge, 3 + sphere);
            CHECK(img && all_finite(img));
            if (img)
                CHECK_NEAR(closed_form_error(img, LAMP, 1), 0, 1e-6);
            lc_render_image_destroy(img);
        }
    }
}

static void test_far_coordinates(void)
{
    /* Embree takes coordinates within ±1.844e18: a camera beyond that renders (its rays are
     * not traced, and the plane is past clip_end anyway) instead of aborting. */
    static const char *const far[] = {"camera.location=[0, 0, 3e38]", "camera.ortho_scale=3e38",
                                      "objects.Lamp.location=[3e38, 3e38, 3e38]"};
    for (int i = 0; i < 3; i++) {
        const char *s[] = {far[i], "objects.Lamp.lamp.shadow_method=RAY_SHADOW"};
        lc_image *img = render_ok(far[i], base_scene, s, 2);
        CHECK(img && all_finite(img));
        if (img && i < 2)
            CHECK(max_rgb(img) == 0);
        lc_render_image_destroy(img);
    }
    /* A mesh vertex beyond it is an error at the mesh (Embree would drop the face silently). */
    char *t = edit(base_scene, "radius: 10", "radius: 3e38");
    int line, col;
    position_of(t, "{primitive", &line, &col);
    expect_error("radius 3e38", t, NULL, 0, LC_ERROR_INVALID, "patho.yaml", line, col,
                 "objects[0].mesh: vertex 0 is at (-3e+38, -3e+38, 0) in world space; expected "
                 "every coordinate within -1.844e18..1.844e18");
    free(t);
    /* Within the range a huge plane is the small one. */
    const char *big[] = {"objects.Plane.mesh.radius=1e18"};
    lc_image *img = render_ok("radius 1e18", base_scene, big, 1);
    CHECK(img && all_finite(img));
    if (img)
        CHECK_NEAR(closed_form_error(img, LAMP, 1), 0, 1e-6);
    lc_render_image_destroy(img);
}

int main(void)
{
    snprintf(tmpdir, sizeof tmpdir, "/tmp/lc-patho-XXXXXX");
    if (!mkdtemp(tmpdir)) {
        perror("mkdtemp");
        return 1;
    }
    test_nesting();
    test_big_strings();
    test_million_elements();
    test_huge_and_tiny_numbers();
    test_empty_meshes();
    test_degenerate_faces();
    test_bad_mesh_files();
    test_lamp_inside_cube();
    test_camera_inside_sphere();
    test_lamp_on_surface();
    test_extreme_distance();
    test_far_coordinates();
    char cmd[128];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmpdir);
    if (system(cmd) != 0)
        fprintf(stderr, "could not remove %s\n", tmpdir);
    return lc_check_finish();
}
