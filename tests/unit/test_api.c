/* SPDX-License-Identifier: MIT */
/* The embedding API (lucerna/api.h) through the shared library: format detection, lc_scene_open,
 * typed getters, changes validated by the loader, lc_render_into against lc_render, progress
 * and cancellation. Expected values are the scene's own numbers and BI's closed forms
 * (Inverse Square: D / (D + r²)). */
#include <signal.h>
#include <stdlib.h>

#include "check.h"
#include "lucerna/lucerna.h"

static const char scene_text[] =
    "format: lucerna/1\n"
    "render: {resolution_x: 40, resolution_y: 30, use_antialiasing: false}\n"
    "camera: {location: [0, -6, 3], look_at: [0, 0, 0]}\n"
    "materials:\n"
    "  - {name: Red, diffuse_color: [0.8, 0.1, 0.1]}\n"
    "objects:\n"
    "  - {name: Floor, type: MESH, material: Red, mesh: {primitive: PLANE, radius: 5}}\n"
    "  - {name: Lamp, type: LAMP, location: [1, -1, 3], lamp: {distance: 20}}\n";

static int progress_calls, progress_last_done, progress_total;
static void on_progress(void *ctx, int done, int total)
{
    (void)ctx;
    progress_calls++;
    progress_last_done = done;
    progress_total = total;
}

int main(void)
{
    lc_diag d;
    lc_diag_init(&d);
    CHECK(!strcmp(lc_version(), "0.1.0"));
    CHECK(lc_sizeof("lc_lamp") == sizeof(lc_lamp) && lc_sizeof("lc_render_stats") == sizeof(lc_render_stats));
    CHECK(lc_sizeof("lc_scene_object_info") == sizeof(lc_scene_object_info) && lc_sizeof("lc_nothing") == 0);
    CHECK(lc_scene_detect_format("BLENDER-v279", 12) == LC_SCENE_FORMAT_BLEND);
    CHECK(lc_scene_detect_format("  \n{\"format\": 1}", 16) == LC_SCENE_FORMAT_JSON);
    CHECK(lc_scene_detect_format("format: lucerna/1", 17) == LC_SCENE_FORMAT_YAML);
    CHECK(lc_scene_detect_format("", 0) == LC_SCENE_FORMAT_UNKNOWN);

    lc_scene *s = NULL;
    /* A .blend goes to the .blend reader: a truncated one is its error, naming the file. */
    CHECK(lc_scene_open_memory("BLENDER-v279REND", 16, "x.blend", NULL, 0, &s, &d) == LC_ERROR_INVALID);
    CHECK(s == NULL);
    CHECK(!strcmp(d.file, "x.blend"));
    lc_diag_init(&d);
    /* A real one opens with its objects: the default cube of 2.48 (tests/blend/data). */
    const char *src = getenv("LC_SOURCE_DIR");
    char blend_path[1024];
    snprintf(blend_path, sizeof blend_path, "%s/tests/blend/data/BlenderDefault_248.blend", src ? src : "..");
    CHECK(lc_scene_open(blend_path, NULL, 0, &s, &d) == LC_OK);
    CHECK(s && lc_scene_find_object(s, "Cube") >= 0 && lc_scene_find_object(s, "Lamp") >= 0);
    lc_scene_destroy(s);
    s = NULL;
    lc_diag_init(&d);
    CHECK(lc_scene_open_memory("{\"format\": \"lucerna/1\"}", 23, "j.json", NULL, 0, &s, &d) == LC_OK);
    lc_scene_destroy(s);

    const char *sets[] = {"objects.Lamp.lamp.energy=2"};
    CHECK(lc_scene_open_memory(scene_text, sizeof scene_text - 1, "api.yaml", sets, 1, &s, &d) == LC_OK);
    if (!s)
        return lc_check_finish();

    /* objects */
    CHECK(lc_scene_find_object(s, "Lamp") == 1);
    CHECK(lc_scene_find_object(s, "Nope") == -1);
    lc_scene_object_info o;
    CHECK(lc_scene_get_object(s, 1, &o, &d) == LC_OK);
    CHECK(!strcmp(o.name, "Lamp") && o.type == LC_SCENE_OBJECT_LAMP);
    CHECK(o.location[0] == 1.0f && o.location[1] == -1.0f && o.location[2] == 3.0f);
    CHECK(lc_scene_get_object(s, 0, &o, &d) == LC_OK);
    CHECK(o.type == LC_SCENE_OBJECT_MESH && o.material == 0);
    CHECK(lc_scene_get_object(s, 2, &o, &d) == LC_ERROR_INVALID);

    /* lamps: the file's distance, the load's set, then typed changes */
    lc_lamp lamp;
    CHECK(lc_scene_get_lamp(s, "Lamp", &lamp, &d) == LC_OK);
    CHECK(lamp.distance == 20.0f && lamp.energy == 2.0f);
    CHECK(lc_scene_get_lamp(s, "Floor", &lamp, &d) == LC_ERROR_INVALID);
    CHECK(lc_scene_set_string(s, "objects.Lamp.lamp.falloff_type", "INVERSE_SQUARE", &d) == LC_OK);
    CHECK(lc_scene_set_float(s, "objects.Lamp.lamp.distance", 10.0, &d) == LC_OK);
    CHECK(lc_scene_get_lamp(s, "Lamp", &lamp, &d) == LC_OK);
    CHECK(lamp.falloff_type == LC_FALLOFF_INVERSE_SQUARE && lamp.distance == 10.0f);
    CHECK(lamp.energy == 2.0f); /* the load's own set still applies */
    /* D / (D + r²) at r = 10, D = 10: 10 / 110 */
    CHECK_NEAR(lc_lamp_visibility(&lamp, lc_scene_compat(s), 10.0f), 10.0 / 110.0, 1e-7);
    /* a bad change: the loader's message, the scene unchanged */
    lc_diag_init(&d);
    CHECK(lc_scene_set_float(s, "objects.Lamp.lamp.distance", -1.0, &d) == LC_ERROR_INVALID);
    CHECK(!strcmp(d.file, "--set") && d.line == 4);
    CHECK_STR_CONTAINS(d.path, "distance");
    CHECK(lc_scene_set_int(s, "objects.Lamp.lamp.shadow_ray_samples", 17, &d) == LC_ERROR_INVALID);
    CHECK(lc_scene_set_string(s, "objects.Lamp.lamp.falloff_type", "SQUARE", &d) == LC_ERROR_INVALID);
    CHECK(lc_scene_set_float(s, "objects.Lamp.lamp.energy", 0.0 / 0.0, &d) == LC_ERROR_INVALID);
    CHECK(lc_scene_get_lamp(s, "Lamp", &lamp, &d) == LC_OK);
    CHECK(lamp.distance == 10.0f);
    CHECK(lc_scene_set_bool(s, "objects.Lamp.lamp.use_sphere", true, &d) == LC_OK);
    CHECK(lc_scene_get_lamp(s, "Lamp", &lamp, &d) == LC_OK);
    CHECK(lamp.use_sphere && lc_lamp_visibility(&lamp, lc_scene_compat(s), 10.5f) == 0.0f);

    /* materials */
    CHECK(lc_scene_material_count(s) == 1 && !strcmp(lc_scene_material_name(s, 0), "Red"));
    lc_material m;
    CHECK(lc_scene_get_material(s, "Red", &m, &d) == LC_OK);
    CHECK(m.diffuse_color[0] == 0.8f && m.diffuse_color[1] == 0.1f);
    const float blue[3] = {0.1f, 0.2f, 0.9f};
    CHECK(lc_scene_set_floats(s, "materials.Red.diffuse_color", blue, 3, &d) == LC_OK);
    CHECK(lc_scene_get_material(s, "Red", &m, &d) == LC_OK);
    CHECK(m.diffuse_color[0] == 0.1f && m.diffuse_color[1] == 0.2f && m.diffuse_color[2] == 0.9f);
    CHECK(lc_scene_get_material(s, "Green", &m, &d) == LC_ERROR_INVALID);
    CHECK(lc_scene_get_material(s, NULL, &m, &d) == LC_OK);

    /* objects and render settings */
    const float loc[3] = {0.5f, -0.5f, 2.5f};
    CHECK(lc_scene_set_floats(s, "objects.Lamp.location", loc, 3, &d) == LC_OK);
    CHECK(lc_scene_get_object(s, 1, &o, &d) == LC_OK && o.location[2] == 2.5f);
    lc_scene_render_info r;
    lc_scene_get_render(s, &r);
    CHECK(r.resolution_x == 40 && r.width == 40 && r.height == 30 && !r.use_antialiasing);
    CHECK(lc_scene_set_int(s, "render.resolution_percentage", 50, &d) == LC_OK);
    lc_scene_get_render(s, &r);
    CHECK(r.width == 20 && r.height == 15);

    /* rendering into a buffer: the same bits as lc_render, progress reported */
    lc_render_options opt;
    lc_render_options_init(&opt);
    opt.progress = on_progress;
    lc_image *img = NULL;
    CHECK(lc_render(s, &opt, &img, NULL, &d) == LC_OK);
    int calls_one = progress_calls;
    CHECK(calls_one >= 1 && progress_last_done == progress_total);
    float *buf = calloc(20 * 15 * 4 + 8, sizeof *buf);
    int w = 0, h = 0;
    lc_render_stats st;
    lc_render_stats_init(&st);
    CHECK(lc_render_into(s, &opt, buf, 20 * 15 * 4 - 1, 0, &w, &h, NULL, &d) == LC_ERROR_INVALID);
    CHECK(lc_render_into(s, &opt, buf, 20 * 15 * 4, 0, &w, &h, &st, &d) == LC_OK);
    CHECK(w == 20 && h == 15);
    CHECK(st.camera_rays == 20 * 15 && st.lamp_count == 1);
    CHECK(progress_calls == 2 * calls_one);
    if (img)
        CHECK(!memcmp(buf, lc_render_image_pixels(img), 20 * 15 * 4 * sizeof *buf));
    float lit = 0;
    for (int i = 0; i < 20 * 15; i++)
        lit += buf[4 * i];
    CHECK(lit > 0);
    lc_render_stats_free(&st);
    /* a region into a strided buffer */
    opt.use_region = true;
    opt.region[0] = 2; opt.region[1] = 3; opt.region[2] = 6; opt.region[3] = 5;
    float strided[2 * 40];
    memset(strided, 0, sizeof strided);
    CHECK(lc_render_into(s, &opt, strided, 2 * 40, 40, &w, &h, NULL, &d) == LC_OK);
    CHECK(w == 4 && h == 2);
    if (img)
        for (int y = 0; y < 2; y++)
            CHECK(!memcmp(strided + 40 * y, lc_render_image_pixels(img) + 4 * (20 * (3 + y) + 2),
                          16 * sizeof(float)));
    /* cancelled before it starts */
    static volatile sig_atomic_t cancel = 1;
    opt.use_region = false;
    opt.cancel = &cancel;
    CHECK(lc_render_into(s, &opt, buf, 20 * 15 * 4, 0, NULL, NULL, NULL, &d) == LC_ERROR_INTERRUPTED);

    free(buf);
    lc_render_image_destroy(img);
    lc_scene_destroy(s);
    return lc_check_finish();
}
