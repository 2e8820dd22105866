/* SPDX-License-Identifier: MIT */
/* Shadow culling changes no pixel. Every scene here is rendered with --shadow-culling off
 * (every shadow ray traced: the reference), on, and verify (proofs checked against the traced
 * rays; the render fails on any disagreement), and the images must be equal bit for bit:
 * the example scenes, the receding spheres (Constant and Adaptive QMC, OSA off and 8, 1 and 2
 * threads, a region), scenes built to attack the proof (points on a shadow edge, a sliver in
 * the shaft, an occluder touching the lamp disc, coplanar and back-facing faces, points on
 * their own mesh's silhouette, huge and tiny scales, non-uniform scale, layers, cast-shadow
 * off), and seeded random scenes. The counts must add up: traced + culled + unused calls
 * with culling = the calls without it, and in scenes where the answer is known by hand
 * (nothing between the floor and the lamp; the lamp under the floor) every call is culled. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "lucerna/render.h"
#include "lucerna/scene.h"
#include "render_check.h"

static char source_dir[4096];
static long scenes_checked, points_checked, calls_culled;

typedef struct result {
    lc_image *img;
    lc_render_stats st;
} result;

static bool render_mode(const char *label, const lc_scene *scene, lc_shadow_culling mode, int threads,
                        const int *region, result *out)
{
    lc_render_options opt;
    lc_render_options_init(&opt);
    opt.threads = threads;
    opt.shadow_culling = mode;
    if (region) {
        opt.use_region = true;
        memcpy(opt.region, region, sizeof opt.region);
    }
    lc_diag diag;
    lc_diag_init(&diag);
    lc_render_stats_init(&out->st);
    out->img = NULL;
    if (lc_render(scene, &opt, &out->img, &out->st, &diag) != LC_OK) {
        char buf[2048];
        fprintf(stderr, "%s (mode %d): %s\n", label, (int)mode, lc_diag_format(&diag, buf, sizeof buf));
        CHECK(0);
        return false;
    }
    return true;
}

static bool same_bits(const lc_image *a, const lc_image *b)
{
    int w = lc_render_image_width(a), h = lc_render_image_height(a);
    return w == lc_render_image_width(b) && h == lc_render_image_height(b) &&
           memcmp(lc_render_image_pixels(a), lc_render_image_pixels(b), (size_t)w * h * 4 * sizeof(float)) == 0;
}

/* Renders off / on / verify and compares; returns the on-render's stats in *on_stats (may be
 * NULL). */
static void check_scene(const char *label, const lc_scene *scene, int threads, const int *region,
                        lc_render_stats *on_stats)
{
    result off, on, ver;
    if (!render_mode(label, scene, LC_SHADOW_CULLING_OFF, threads, region, &off))
        return;
    bool ok_on = render_mode(label, scene, LC_SHADOW_CULLING_ON, threads, region, &on);
    bool ok_ver = render_mode(label, scene, LC_SHADOW_CULLING_VERIFY, threads, region, &ver);
    if (ok_on) {
        bool same = same_bits(off.img, on.img);
        if (!same)
            fprintf(stderr, "%s: culling on changed the image\n", label);
        CHECK(same);
        CHECK(off.st.shadow_calls_culled_lit == 0 && off.st.shadow_calls_unused == 0);
        CHECK(on.st.shadow_calls + on.st.shadow_calls_culled_lit + on.st.shadow_calls_culled_occluded +
                  on.st.shadow_calls_unused == off.st.shadow_calls);
        CHECK(on.st.shading_points == off.st.shading_points);
        CHECK(on.st.shadow_rays <= off.st.shadow_rays);
        points_checked += (long)on.st.shading_points;
        calls_culled += (long)on.st.shadow_calls_culled_lit;
        if (on_stats)
            *on_stats = on.st;
        else
            lc_render_stats_free(&on.st);
        lc_render_image_destroy(on.img);
    }
    if (ok_ver) {
        CHECK(same_bits(off.img, ver.img));
        /* verify traces every call the proofs did not leave out as unused */
        CHECK(ver.st.shadow_calls + ver.st.shadow_calls_unused == off.st.shadow_calls);
        lc_render_stats_free(&ver.st);
        lc_render_image_destroy(ver.img);
    }
    lc_render_stats_free(&off.st);
    lc_render_image_destroy(off.img);
    scenes_checked++;
}

static void check_text(const char *label, const char *text, const char *const *sets, int n, int threads,
                       lc_render_stats *on_stats)
{
    lc_scene *scene = lc_check_load(label, label, text, sets, n);
    if (!scene)
        return;
    check_scene(label, scene, threads, NULL, on_stats);
    lc_scene_destroy(scene);
}

static lc_scene *load_example(const char *name, const char *const *sets, int n)
{
    char path[4200];
    snprintf(path, sizeof path, "%s/examples/%s", source_dir, name);
    lc_scene *scene = NULL;
    lc_diag diag;
    lc_diag_init(&diag);
    if (lc_scene_load(path, sets, n, &scene, &diag) != LC_OK) {
        char buf[2048];
        fprintf(stderr, "%s: %s\n", name, lc_diag_format(&diag, buf, sizeof buf));
        CHECK(0);
        return NULL;
    }
    return scene;
}

/* The examples with soft shadows on their ray-shadow lamp, small, both samplers, OSA off and
 * on. */
static void examples(void)
{
    static const struct { const char *file, *lamp; } ex[] = {
        {"receding-spheres.yaml", "Lamp"}, {"soft-shadows.yaml", "Lamp"},
        {"lamp-options.yaml", "Lamp"}, {"only-shadow.yaml", "Shadow"}};
    for (size_t e = 0; e < sizeof ex / sizeof ex[0]; e++)
        for (int method = 0; method < 2; method++)
            for (int osa = 0; osa < 2; osa++) {
                char s0[128], s1[128], s2[128], s3[128];
                snprintf(s0, sizeof s0, "objects.%s.lamp.shadow_method=RAY_SHADOW", ex[e].lamp);
                snprintf(s1, sizeof s1, "objects.%s.lamp.shadow_ray_samples=%d", ex[e].lamp, method ? 8 : 6);
                snprintf(s2, sizeof s2, "objects.%s.lamp.shadow_ray_sample_method=%s", ex[e].lamp,
                         method ? "ADAPTIVE_QMC" : "CONSTANT_QMC");
                snprintf(s3, sizeof s3, "objects.%s.lamp.shadow_soft_size=%s", ex[e].lamp,
                         e == 3 ? "1.5" : "1.0");
                const char *sets[] = {s0, s1, s2, s3, "render.resolution_x=96", "render.resolution_y=54",
                                      "render.resolution_percentage=100",
                                      osa ? "render.use_antialiasing=true" : "render.use_antialiasing=false"};
                lc_scene *scene = load_example(ex[e].file, sets, 8);
                if (!scene)
                    continue;
                char label[256];
                snprintf(label, sizeof label, "%s %s osa%d", ex[e].file, method ? "a8" : "c6", osa ? 8 : 0);
                check_scene(label, scene, 2, NULL, NULL);
                lc_scene_destroy(scene);
            }
}

/* The benchmark frame's scene at 16 × 16 samples, smaller, across threads and a region. */
static void receding_spheres(void)
{
    for (int method = 0; method < 2; method++)
        for (int osa = 0; osa < 2; osa++) {
            const char *sets[] = {"objects.Lamp.lamp.shadow_ray_samples=16",
                                  method ? "objects.Lamp.lamp.shadow_ray_sample_method=ADAPTIVE_QMC"
                                         : "objects.Lamp.lamp.shadow_ray_sample_method=CONSTANT_QMC",
                                  "render.resolution_x=96", "render.resolution_y=54",
                                  osa ? "render.antialiasing_samples=8" : "render.use_antialiasing=false"};
            lc_scene *scene = load_example("receding-spheres.yaml", sets, 5);
            if (!scene)
                continue;
            char label[128];
            snprintf(label, sizeof label, "receding spheres %s osa%d", method ? "a16" : "c16", osa ? 8 : 0);
            lc_render_stats st;
            memset(&st, 0, sizeof st);
            check_scene(label, scene, 1, NULL, &st);
            /* most points see the whole disc (docs/performance.md: about 95 %) */
            CHECK(st.shadow_calls_culled_lit * 10 > st.shading_points * 8);
            lc_render_stats_free(&st);
            if (method == osa) { /* c16 osa0 and a16 osa8: 2 threads, and a region */
                check_scene(label, scene, 2, NULL, NULL);
                const int region[4] = {37, 11, 81, 40};
                check_scene(label, scene, 2, region, NULL);
            }
            lc_scene_destroy(scene);
        }
}

/* A floor, a lamp and what the caller puts between; camera above looking down. */
static void attack(const char *label, const char *objects, const char *lamp_extra, const char *const *sets, int n)
{
    char text[8192];
    snprintf(text, sizeof text,
             "format: lucerna/1\n"
             "render: {resolution_x: 80, resolution_y: 60, resolution_percentage: 100, antialiasing_samples: 8}\n"
             "camera: {location: [0.5, -6, 7], look_at: [0.3, 0, 0]}\n"
             "materials:\n"
             "  - {name: m, diffuse_color: [0.8, 0.8, 0.8], specular_intensity: 0.5}\n"
             "  - {name: nocast, diffuse_color: [0.2, 0.8, 0.2], use_cast_shadows: false}\n"
             "objects:\n"
             "%s"
             "  - name: Lamp\n"
             "    type: LAMP\n"
             "    location: [0, 0, 4]\n"
             "    lamp: {shadow_method: RAY_SHADOW, shadow_ray_samples: 8, shadow_soft_size: 1.0%s}\n",
             objects, lamp_extra);
    for (int osa = 0; osa < 2; osa++) {
        const char *s[16];
        int k = 0;
        for (int i = 0; i < n && k < 14; i++)
            s[k++] = sets[i];
        s[k++] = osa ? "render.use_antialiasing=true" : "render.use_antialiasing=false";
        char l[256];
        snprintf(l, sizeof l, "%s osa%d", label, osa ? 8 : 0);
        check_text(l, text, s, k, 2, NULL);
    }
}

#define FLOOR "  - {name: Floor, type: MESH, material: m, mesh: {primitive: PLANE, radius: 5}}\n"
#define GRIDFLOOR "  - {name: Floor, type: MESH, material: m, mesh: {primitive: GRID, x_subdivisions: 17, y_subdivisions: 13, radius: 5}}\n"

static void attacks(void)
{
    /* A square occluder whose edge lies where the points of one pixel column see the
     * lamp disc's edge: umbra, penumbra and lit points side by side, many exactly on it. */
    attack("shadow edge",
           GRIDFLOOR
           "  - name: Sq\n    type: MESH\n    material: m\n"
           "    mesh: {vertices: [[0, -3, 2], [3, -3, 2], [3, 3, 2], [0, 3, 2]], faces: [[0, 1, 2, 3]]}\n",
           "", NULL, 0);
    /* The hard-shadow line of the occluder's edge through the lamp centre: x = 0 on the
     * floor; the disc's edges at x = ±0.5 (the lamp at height 4, the edge at 2). */
    attack("shadow edge, Adaptive",
           FLOOR
           "  - name: Sq\n    type: MESH\n    material: m\n"
           "    mesh: {vertices: [[0.25, -3, 2], [3, -3, 2], [3, 3, 2], [0.25, 3, 2]], faces: [[0, 1, 2, 3]]}\n",
           ", shadow_ray_sample_method: ADAPTIVE_QMC", NULL, 0);
    /* A sliver: a triangle 1e-6 wide across the shafts. */
    attack("sliver",
           FLOOR
           "  - name: Sliver\n    type: MESH\n    material: m\n"
           "    mesh: {vertices: [[-3, 0.2, 1.5], [3, 0.2, 1.5], [3, 0.200001, 1.5]], faces: [[0, 1, 2]]}\n",
           "", NULL, 0);
    attack("sliver, edge-on",
           FLOOR
           "  - name: Sliver\n    type: MESH\n    material: m\n"
           "    mesh: {vertices: [[-3, 0.3, 0.5], [3, 0.3, 0.5], [0, 0.1, 3.9]], faces: [[0, 1, 2]]}\n",
           "", NULL, 0);
    /* An occluder through the lamp and one touching the disc's rim. */
    attack("occluder at the lamp",
           FLOOR
           "  - name: Plate\n    type: MESH\n    material: m\n"
           "    mesh: {vertices: [[-0.5, -0.5, 4], [0.5, -0.5, 4], [0.5, 0.5, 4], [-0.5, 0.5, 4]], faces: [[0, 1, 2, 3]]}\n"
           "  - name: Rim\n    type: MESH\n    material: m\n"
           "    mesh: {vertices: [[0.5, -1, 3.5], [2, -1, 3.5], [2, 1, 4.5], [0.5, 1, 4.5]], faces: [[0, 1, 2, 3]]}\n",
           "", NULL, 0);
    /* Coplanar: a floor grid (neighbours in the shading point's plane), a second quad lying
     * on the floor, and a vertical plane containing the lamp (rays run along it). */
    attack("coplanar",
           GRIDFLOOR
           "  - name: Decal\n    type: MESH\n    material: m\n"
           "    mesh: {vertices: [[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]], faces: [[0, 1, 2, 3]]}\n"
           "  - name: Wall\n    type: MESH\n    material: m\n"
           "    mesh: {vertices: [[0, -4, 0], [0, 4, 0], [0, 4, 5], [0, -4, 5]], faces: [[0, 1, 2, 3]]}\n",
           "", NULL, 0);
    /* Back-facing occluders (normals away from the lamp), and a mirrored (negative scale)
     * object: shadows are two-sided. */
    attack("back faces",
           FLOOR
           "  - name: Down\n    type: MESH\n    material: m\n"
           "    mesh: {vertices: [[-2, -1, 2], [-2, 0, 2], [-1, 0, 2], [-1, -1, 2]], faces: [[0, 1, 2, 3]]}\n"
           "  - {name: Mirror, type: MESH, material: m, location: [1.2, 0.5, 1.2], scale: [-0.5, 0.5, 0.5],"
           " mesh: {primitive: CUBE}}\n",
           "", NULL, 0);
    /* Points on their own mesh's silhouette and terminator: spheres lit from the side, flat
     * and smooth, coarse and fine. */
    attack("silhouette",
           FLOOR
           "  - {name: B1, type: MESH, material: m, location: [-1.5, 0, 0.8], mesh: {primitive: UV_SPHERE, segments: 8, ring_count: 6, size: 0.8}}\n"
           "  - {name: B2, type: MESH, material: m, use_smooth: true, location: [1.2, 0.5, 1], mesh: {primitive: UV_SPHERE}}\n"
           "  - {name: C, type: MESH, material: m, location: [0.2, 1.8, 0.6], rotation_euler: [0.3, 0.2, 0.7], mesh: {primitive: CUBE, radius: 0.6}}\n",
           "", NULL, 0);
    const char *side[] = {"objects.Lamp.location=[-4, 0.5, 1.2]"};
    attack("silhouette, grazing lamp",
           FLOOR
           "  - {name: B1, type: MESH, material: m, location: [-1.5, 0, 0.8], mesh: {primitive: UV_SPHERE, segments: 8, ring_count: 6, size: 0.8}}\n"
           "  - {name: B2, type: MESH, material: m, use_smooth: true, location: [1.2, 0.5, 1], mesh: {primitive: UV_SPHERE}}\n",
           "", side, 1);
    /* Non-uniform scale. */
    attack("non-uniform scale",
           FLOOR
           "  - {name: E, type: MESH, material: m, location: [0.5, 0, 1.5], rotation_euler: [0.4, 0, 0.9], scale: [2.5, 0.15, 0.6], mesh: {primitive: UV_SPHERE}}\n"
           "  - {name: T, type: MESH, material: m, location: [-1, 1, 0.5], scale: [0.05, 3, 0.5], mesh: {primitive: CUBE}}\n",
           "", NULL, 0);
    /* Layers: an occluder on another layer, with and without the lamp's shadow layer;
     * cast-shadow off. */
    const char *layer_sets[] = {"render.layers=[0, 1]"};
    attack("layers",
           FLOOR
           "  - {name: Other, type: MESH, material: m, layers: [1], location: [0.3, 0, 2], mesh: {primitive: CUBE, radius: 0.4}}\n"
           "  - {name: Same, type: MESH, material: m, location: [-1.5, -1, 1.5], mesh: {primitive: CUBE, radius: 0.3}}\n",
           ", use_shadow_layer: true", layer_sets, 1);
    attack("layers, all",
           FLOOR
           "  - {name: Other, type: MESH, material: m, layers: [1], location: [0.3, 0, 2], mesh: {primitive: CUBE, radius: 0.4}}\n",
           "", layer_sets, 1);
    attack("cast-shadow off",
           FLOOR
           "  - {name: Ghost, type: MESH, material: nocast, location: [0.3, 0, 2], mesh: {primitive: CUBE, radius: 0.5}}\n"
           "  - {name: Solid, type: MESH, material: m, location: [-1.5, 1, 1.5], mesh: {primitive: CUBE, radius: 0.3}}\n",
           "", NULL, 0);
}

/* Spot, sun and area lamps: their rectangle sources (and the area lamp's Constant Jittered
 * tables, with dither and noise) under the same attacks: points on a shadow edge (the hard
 * line x = 0 of the square's edge through the lamp centre falls on a floor grid line; the
 * rectangle's sides at x = ±0.5 give penumbra edges at x = ∓0.5), an occluder through the
 * rectangle and one touching its side x = 0.5, and the benchmark's spheres; each also at 1
 * thread and in a region. */
static const struct { const char *name, *extra; } rect_lamps[] = {
    {"spot c", ", type: SPOT, spot_size: 2.6, shadow_ray_sample_method: CONSTANT_QMC"},
    {"spot a", ", type: SPOT, spot_size: 2.6, shadow_ray_sample_method: ADAPTIVE_QMC"},
    {"sun c", ", type: SUN, shadow_ray_sample_method: CONSTANT_QMC"},
    {"sun a", ", type: SUN, shadow_ray_sample_method: ADAPTIVE_QMC"},
    {"area c", ", type: AREA, distance: 6, shadow_ray_sample_method: CONSTANT_QMC"},
    {"area a rect", ", type: AREA, distance: 6, shape: RECTANGLE, size_y: 0.6, shadow_ray_samples_y: 5,"
                    " shadow_ray_sample_method: ADAPTIVE_QMC"},
    {"area j", ", type: AREA, distance: 6, shadow_ray_sample_method: CONSTANT_JITTERED"},
    {"area j dither", ", type: AREA, distance: 6, shape: RECTANGLE, size_y: 0.6, shadow_ray_samples_y: 3,"
                      " shadow_ray_sample_method: CONSTANT_JITTERED, use_dither: true"},
    {"area j noise umbra", ", type: AREA, distance: 6, shadow_ray_sample_method: CONSTANT_JITTERED,"
                           " use_jitter: true, use_umbra: true"},
};

static void lamp_types(void)
{
    for (size_t i = 0; i < sizeof rect_lamps / sizeof rect_lamps[0]; i++) {
        char label[128];
        snprintf(label, sizeof label, "%s, shadow edge", rect_lamps[i].name);
        attack(label,
               GRIDFLOOR
               "  - name: Sq\n    type: MESH\n    material: m\n"
               "    mesh: {vertices: [[0, -3, 2], [3, -3, 2], [3, 3, 2], [0, 3, 2]], faces: [[0, 1, 2, 3]]}\n",
               rect_lamps[i].extra, NULL, 0);
        snprintf(label, sizeof label, "%s, occluder touching the rectangle", rect_lamps[i].name);
        attack(label,
               FLOOR
               "  - name: Plate\n    type: MESH\n    material: m\n"
               "    mesh: {vertices: [[-0.2, -0.2, 4], [0.2, -0.2, 4], [0.2, 0.2, 4], [-0.2, 0.2, 4]], faces: [[0, 1, 2, 3]]}\n"
               "  - name: Rim\n    type: MESH\n    material: m\n"
               "    mesh: {vertices: [[0.5, -1, 3.5], [2, -1, 3.5], [2, 1, 4.5], [0.5, 1, 4.5]], faces: [[0, 1, 2, 3]]}\n"
               "  - {name: B, type: MESH, material: m, use_smooth: true, location: [-1.5, 1, 1], mesh: {primitive: UV_SPHERE}}\n",
               rect_lamps[i].extra, NULL, 0);
        /* the benchmark's spheres with this lamp: 1 and 2 threads, OSA 8, and a region */
        char set[512];
        snprintf(set, sizeof set, "objects.Lamp.lamp={shadow_method: RAY_SHADOW, shadow_ray_samples: 6, shadow_soft_size: 1.0%s}",
                 rect_lamps[i].extra);
        const char *sets[] = {set, "render.resolution_x=64", "render.resolution_y=36", "render.antialiasing_samples=8"};
        lc_scene *scene = load_example("receding-spheres.yaml", sets, 4);
        if (!scene)
            continue;
        snprintf(label, sizeof label, "%s, receding spheres", rect_lamps[i].name);
        check_scene(label, scene, 1, NULL, NULL);
        const int region[4] = {21, 7, 55, 30};
        check_scene(label, scene, 2, region, NULL);
        lc_scene_destroy(scene);
    }
}

/* The same scene at coordinates scaled by s (camera, lamp, objects; the soft size too, up to
 * its limit of 100). */
static void scales(void)
{
    const double factors[] = {1e5, 1e-4, 3e3};
    for (size_t i = 0; i < sizeof factors / sizeof factors[0]; i++) {
        double s = factors[i];
        char text[4096];
        snprintf(text, sizeof text,
                 "format: lucerna/1\n"
                 "render: {resolution_x: 80, resolution_y: 60, resolution_percentage: 100, use_antialiasing: false}\n"
                 "camera: {location: [%.9g, %.9g, %.9g], look_at: [0, 0, 0], clip_start: %.9g, clip_end: %.9g}\n"
                 "objects:\n"
                 "  - {name: Floor, type: MESH, mesh: {primitive: GRID, x_subdivisions: 9, y_subdivisions: 9, radius: %.9g}}\n"
                 "  - {name: B, type: MESH, use_smooth: true, location: [%.9g, 0, %.9g], scale: [%.9g, %.9g, %.9g], mesh: {primitive: UV_SPHERE}}\n"
                 "  - name: Lamp\n    type: LAMP\n    location: [%.9g, %.9g, %.9g]\n"
                 "    lamp: {distance: %.9g, shadow_method: RAY_SHADOW, shadow_ray_samples: 8, shadow_soft_size: %.9g}\n",
                 1 * s, -6 * s, 5 * s, 0.01 * s, 100 * s, 5 * s, 0.5 * s, 1 * s, s, s, s, -1 * s, -1 * s, 4 * s,
                 25 * s, s < 100 ? s : 100.0); /* soft size at most 100 */
        char label[64];
        snprintf(label, sizeof label, "scale %g", s);
        check_text(label, text, NULL, 0, 2, NULL);
    }
}

/* Hand-known answers: a lone floor quad under the lamp (every point sees the whole disc:
 * every call culled); the lamp under the floor with no specular (n·l < 0 everywhere: every
 * shadow unused). */
static void known_counts(void)
{
    const char *text =
        "format: lucerna/1\n"
        "render: {resolution_x: 40, resolution_y: 30, resolution_percentage: 100, use_antialiasing: false}\n"
        "camera: {location: [0, -4, 6], look_at: [0, 0, 0]}\n"
        "materials: [{name: m, specular_intensity: 0}]\n"
        "objects:\n"
        "  - {name: Floor, type: MESH, material: m, mesh: {primitive: PLANE, radius: 20}}\n"
        "  - name: Lamp\n    type: LAMP\n    location: [0.5, 0.5, 3]\n"
        "    lamp: {shadow_method: RAY_SHADOW, shadow_ray_samples: 4, shadow_soft_size: 2}\n";
    lc_render_stats st;
    memset(&st, 0, sizeof st);
    check_text("lone floor", text, NULL, 0, 1, &st);
    CHECK(st.shading_points == 40 * 30);
    CHECK(st.shadow_calls_culled_lit == st.shading_points);
    CHECK(st.shadow_calls == 0 && st.shadow_rays == 0);
    lc_render_stats_free(&st);
    const char *under[] = {"objects.Lamp.location=[0.5, 0.5, -3]"};
    memset(&st, 0, sizeof st);
    check_text("lamp under the floor", text, under, 1, 1, &st);
    CHECK(st.shadow_calls_unused == st.shading_points);
    CHECK(st.shadow_calls == 0 && st.shadow_calls_culled_lit == 0);
    lc_render_stats_free(&st);
    /* The same lone floor under each rectangle lamp (pointing down, so every point is lit
     * and in the spot's cone): nothing but the floor, every call culled, no ray traced. */
    for (size_t i = 0; i < sizeof rect_lamps / sizeof rect_lamps[0]; i++) {
        char set[512], label[128];
        snprintf(set, sizeof set, "objects.Lamp.lamp={shadow_method: RAY_SHADOW, shadow_ray_samples: 4, shadow_soft_size: 2%s}",
                 rect_lamps[i].extra);
        const char *sets[] = {set};
        snprintf(label, sizeof label, "lone floor, %s", rect_lamps[i].name);
        memset(&st, 0, sizeof st);
        check_text(label, text, sets, 1, 1, &st);
        CHECK(st.shading_points == 40 * 30);
        CHECK(st.shadow_calls_culled_lit == st.shading_points);
        CHECK(st.shadow_calls == 0 && st.shadow_rays == 0);
        lc_render_stats_free(&st);
    }
}

/* Seeded random scenes: boxes, spheres and slabs between a floor and a lamp. */
static uint64_t rng = 0x2545F4914F6CDD1Dull;
static double urand(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return (double)(rng >> 11) * (1.0 / 9007199254740992.0);
}

static void random_scenes(void)
{
    for (int sc = 0; sc < 24; sc++) {
        char text[16384];
        int at = snprintf(text, sizeof text,
                          "format: lucerna/1\n"
                          "render: {resolution_x: 56, resolution_y: 42, resolution_percentage: 100, use_antialiasing: %s}\n"
                          "camera: {location: [%.4f, %.4f, %.4f], look_at: [%.4f, %.4f, 0]}\n"
                          "objects:\n"
                          "  - {name: Floor, type: MESH, mesh: {primitive: %s}}\n",
                          sc % 3 == 0 ? "true" : "false", 8 * urand() - 4, -6 - 3 * urand(), 3 + 5 * urand(),
                          urand() - 0.5, urand() - 0.5, sc % 2 ? "GRID, x_subdivisions: 7, y_subdivisions: 5, radius: 6" : "PLANE, radius: 6");
        int nobj = 2 + (int)(urand() * 6);
        static const char *prims[] = {"CUBE", "UV_SPHERE", "ICO_SPHERE", "CYLINDER", "GRID", "PLANE"};
        for (int o = 0; o < nobj; o++)
            at += snprintf(text + at, sizeof text - (size_t)at,
                           "  - {name: O%d, type: MESH, use_smooth: %s, location: [%.4f, %.4f, %.4f], "
                           "rotation_euler: [%.3f, %.3f, %.3f], scale: [%.3f, %.3f, %.3f], mesh: {primitive: %s}}\n",
                           o, urand() < 0.5 ? "true" : "false", 5 * urand() - 2.5, 5 * urand() - 2.5, 0.2 + 2 * urand(),
                           3 * urand(), 3 * urand(), 3 * urand(), 0.1 + 0.6 * urand(), 0.1 + 0.6 * urand(),
                           0.05 + 0.6 * urand(), prims[(int)(urand() * 6)]);
        at += snprintf(text + at, sizeof text - (size_t)at,
                       "  - name: Lamp\n    type: LAMP\n    location: [%.4f, %.4f, %.4f]\n"
                       "    lamp: {distance: 30, shadow_method: RAY_SHADOW, shadow_ray_samples: %d, shadow_soft_size: %.3f,"
                       " shadow_ray_sample_method: %s}\n",
                       4 * urand() - 2, 4 * urand() - 2, 1.5 + 4 * urand(), 3 + (int)(urand() * 4), 0.1 + 2 * urand(),
                       urand() < 0.5 ? "CONSTANT_QMC" : "ADAPTIVE_QMC");
        char label[32];
        snprintf(label, sizeof label, "random %d", sc);
        check_text(label, text, NULL, 0, 2, NULL);
    }
}

int main(void)
{
    const char *src = getenv("LC_SOURCE_DIR");
    snprintf(source_dir, sizeof source_dir, "%s", src ? src : "../..");
    known_counts();
    attacks();
    lamp_types();
    scales();
    examples();
    receding_spheres();
    random_scenes();
    printf("%ld scenes, %ld shading points, %ld shadow calls culled, images identical with culling on, off and verify\n",
           scenes_checked, points_checked, calls_culled);
    return lc_check_finish();
}
