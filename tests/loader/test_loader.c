/* SPDX-License-Identifier: MIT */
/* The scene loader against scene-format.md §1–§7: values, defaults per compat, one
 * diagnostic per bad scene (line, column and words worked out by hand from the text),
 * --set grafting and lc_lamp_apply_sets. */
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "lucerna/scene.h"
#include "scene/scene.h"

#define HDR "format: lucerna/1\n"

static lc_scene *load(const char *text, const char *const *sets, int n, lc_diag *d)
{
    lc_scene *s = NULL;
    lc_diag_init(d);
    lc_status st = lc_scene_load_string(text, "bad.yaml", sets, n, &s, d);
    if (st != LC_OK) {
        CHECK(s == NULL);
        CHECK(d->status == st);
    }
    return s;
}

static const char full_scene[] =
    "# every key given\n"
    "format: lucerna/1\n"
    "compat: 2.79\n"
    "render:\n"
    "  resolution_x: 641\n"
    "  resolution_y: 480\n"
    "  resolution_percentage: 50\n"
    "  use_antialiasing: false\n"
    "  antialiasing_samples: 16\n"
    "  pixel_filter_type: BOX\n"
    "  filter_size: 1.5\n"
    "  use_shadows: false\n"
    "  use_raytrace: false\n"
    "  layers: [0, 3, 19]\n"
    "  color_management: NONE\n"
    "  dither_intensity: 1\n"
    "  seed: 42\n"
    "  threads: 3\n"
    "world:\n"
    "  horizon_color: [0.1, 0.2, 0.3]\n"
    "  zenith_color: [1, 1, 1]\n"
    "  use_sky_blend: true\n"
    "  ambient_color: [0.5, 0.25, 0]\n"
    "camera:\n"
    "  type: ORTHO\n"
    "  lens: 50\n"
    "  sensor_width: 36\n"
    "  sensor_height: 24\n"
    "  sensor_fit: VERTICAL\n"
    "  ortho_scale: 10\n"
    "  shift_x: 0.25\n"
    "  shift_y: -0.5\n"
    "  clip_start: 0.5\n"
    "  clip_end: 200\n"
    "  location: [0, -10, 5]\n"
    "  look_at: [0, 0, 0]\n"
    "materials:\n"
    "  - name: Red\n"
    "    diffuse_color: [1, 0, 0]\n"
    "    diffuse_intensity: 0.9\n"
    "    diffuse_shader: OREN_NAYAR\n"
    "    roughness: 1.5\n"
    "    diffuse_toon_size: 0.7\n"
    "    diffuse_toon_smooth: 0.2\n"
    "    darkness: 1.2\n"
    "    diffuse_fresnel: 2\n"
    "    diffuse_fresnel_factor: 3\n"
    "    specular_color: [0, 1, 0]\n"
    "    specular_intensity: 1.25\n"
    "    specular_hardness: 100\n"
    "    specular_shader: WARDISO\n"
    "    specular_ior: 2\n"
    "    specular_toon_size: 0.75\n"
    "    specular_toon_smooth: 0.3\n"
    "    specular_slope: 0.2\n"
    "    ambient: 0.25\n"
    "    emit: 0.5\n"
    "    use_shadeless: true\n"
    "    use_shadows: false\n"
    "    use_cast_shadows: false\n"
    "    use_ray_shadow_bias: false\n"
    "    use_full_oversampling: true\n"
    "  - name: Blue\n"
    "objects:\n"
    "  - name: Floor\n"
    "    type: MESH\n"
    "    material: Blue\n"
    "    scale: [2, 2, 1]\n"
    "    mesh: {primitive: PLANE, radius: 5}\n"
    "  - name: Ball\n"
    "    type: MESH\n"
    "    use_smooth: true\n"
    "    location: [0, 0, 1]\n"
    "    rotation_euler: [0.1, 0.2, 0.3]\n"
    "    layers: [1, 2]\n"
    "    mesh: {primitive: UV_SPHERE, segments: 8, ring_count: 4}\n"
    "  - name: Quad\n"
    "    type: MESH\n"
    "    material: Red\n"
    "    mesh:\n"
    "      vertices: [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0.5]]\n"
    "      faces: [[0, 1, 2], [0, 1, 2, 3]]\n"
    "  - name: Lamp\n"
    "    type: LAMP\n"
    "    location: [4, 1, 6]\n"
    "    lamp:\n"
    "      type: POINT\n"
    "      color: [1, 0.5, 0.25]\n"
    "      energy: 2\n"
    "      distance: 30\n"
    "      falloff_type: CUSTOM_CURVE\n"
    "      linear_attenuation: 0.5\n"
    "      quadratic_attenuation: 0.25\n"
    "      constant_coefficient: 2\n"
    "      linear_coefficient: 3\n"
    "      quadratic_coefficient: 4\n"
    "      falloff_curve:\n"
    "        points: [[0, 1], [0.5, 0.25], [1, 0]]\n"
    "        handle_types: [VECTOR, AUTO_CLAMPED, AUTO]\n"
    "        extend: HORIZONTAL\n"
    "        use_clip: false\n"
    "      use_sphere: true\n"
    "      use_negative: true\n"
    "      use_own_layer: true\n"
    "      use_diffuse: false\n"
    "      use_specular: false\n"
    "      shadow_method: RAY_SHADOW\n"
    "      shadow_ray_sample_method: CONSTANT_QMC\n"
    "      shadow_ray_samples: 4\n"
    "      shadow_soft_size: 0.5\n"
    "      shadow_adaptive_threshold: 0.01\n"
    "      use_only_shadow: true\n"
    "      use_shadow_layer: true\n"
    "      shadow_color: [0.1, 0.2, 0.3]\n"
    "  - {name: Plain lamp, type: LAMP, look_at: [1, 0, 0], layers: [4]}\n";

static void test_full_scene(void)
{
    lc_diag d;
    lc_scene *s = load(full_scene, NULL, 0, &d);
    CHECK(s != NULL);
    if (!s) {
        char buf[2048];
        fprintf(stderr, "%s\n", lc_diag_format(&d, buf, sizeof buf));
        return;
    }
    CHECK(s->compat == LC_COMPAT_279);
    CHECK(lc_scene_compat(s) == LC_COMPAT_279);
    const lc_render_settings *r = &s->render;
    CHECK(r->resolution_x == 641 && r->resolution_y == 480 && r->resolution_percentage == 50);
    CHECK(r->width == 320 && r->height == 240); /* floor(641 / 2) */
    int w, h;
    lc_scene_output_size(s, &w, &h);
    CHECK(w == 320 && h == 240);
    CHECK(!r->use_antialiasing && r->antialiasing_samples == 16);
    CHECK(r->pixel_filter_type == LC_PIXEL_FILTER_BOX);
    CHECK_NEAR(r->filter_size, 1.5, 0);
    CHECK(!r->use_shadows && !r->use_raytrace);
    CHECK(r->layers == ((1u << 0) | (1u << 3) | (1u << 19)));
    CHECK(r->color_management == LC_COLOR_MANAGEMENT_NONE);
    CHECK_NEAR(r->dither_intensity, 1, 0);
    CHECK(r->seed == 42 && r->threads == 3 && lc_scene_threads(s) == 3);

    CHECK_NEAR(s->world.horizon_color[0], 0.1, 1e-7);
    CHECK_NEAR(s->world.horizon_color[2], 0.3, 1e-7);
    CHECK_NEAR(s->world.zenith_color[1], 1, 0);
    CHECK(s->world.use_sky_blend);
    CHECK_NEAR(s->world.ambient_color[1], 0.25, 0);

    const lc_scene_camera *c = &s->camera;
    CHECK(c->type == LC_CAMERA_ORTHO);
    CHECK_NEAR(c->lens, 50, 0);
    CHECK_NEAR(c->sensor_width, 36, 0);
    CHECK_NEAR(c->sensor_height, 24, 0);
    CHECK(c->sensor_fit == LC_SENSOR_FIT_VERTICAL);
    CHECK_NEAR(c->ortho_scale, 10, 0);
    CHECK_NEAR(c->shift_x, 0.25, 0);
    CHECK_NEAR(c->shift_y, -0.5, 0);
    CHECK_NEAR(c->clip_start, 0.5, 0);
    CHECK_NEAR(c->clip_end, 200, 0);
    CHECK_NEAR(c->location[1], -10, 0);
    CHECK(c->has_look_at);
    CHECK_NEAR(c->look_at[0], 0, 0);

    CHECK(s->material_count == 2);
    CHECK(!strcmp(s->material_names[0], "Red") && !strcmp(s->material_names[1], "Blue"));
    const lc_material *m = &s->materials[0];
    CHECK_NEAR(m->diffuse_color[0], 1, 0);
    CHECK_NEAR(m->diffuse_color[1], 0, 0);
    CHECK_NEAR(m->diffuse_intensity, 0.9, 1e-7);
    CHECK(m->diffuse_shader == LC_DIFFUSE_OREN_NAYAR);
    CHECK_NEAR(m->roughness, 1.5, 0);
    CHECK_NEAR(m->diffuse_toon_size, 0.7, 1e-7);
    CHECK_NEAR(m->diffuse_toon_smooth, 0.2, 1e-7);
    CHECK_NEAR(m->darkness, 1.2, 1e-7);
    CHECK_NEAR(m->diffuse_fresnel, 2, 0);
    CHECK_NEAR(m->diffuse_fresnel_factor, 3, 0);
    CHECK_NEAR(m->specular_color[1], 1, 0);
    CHECK_NEAR(m->specular_intensity, 1.25, 0);
    CHECK(m->specular_hardness == 100);
    CHECK(m->specular_shader == LC_SPECULAR_WARDISO);
    CHECK_NEAR(m->specular_ior, 2, 0);
    CHECK_NEAR(m->specular_toon_size, 0.75, 0);
    CHECK_NEAR(m->specular_toon_smooth, 0.3, 1e-7);
    CHECK_NEAR(m->specular_slope, 0.2, 1e-7);
    CHECK_NEAR(m->ambient, 0.25, 0);
    CHECK_NEAR(m->emit, 0.5, 0);
    CHECK(m->use_shadeless && !m->use_shadows && !m->use_cast_shadows);
    CHECK(!m->use_ray_shadow_bias && m->use_full_oversampling);
    /* Blue is a default 2.79 material. */
    CHECK_NEAR(s->materials[1].ambient, 1.0, 0);
    CHECK(s->materials[1].specular_hardness == 50);

    CHECK(s->object_count == 5 && lc_scene_object_count(s) == 5);
    const lc_object *o = &s->objects[0];
    CHECK(!strcmp(o->name, "Floor") && o->type == LC_OBJECT_MESH && o->material == 1);
    CHECK(!strcmp(lc_scene_object_name(s, 0), "Floor"));
    CHECK(lc_scene_object_name(s, 5) == NULL);
    CHECK_NEAR(o->scale[0], 2, 0);
    CHECK_NEAR(o->scale[2], 1, 0);
    CHECK(o->layers == 1u && !o->use_smooth && !o->has_look_at);
    CHECK(o->mesh.source == LC_MESH_PRIMITIVE && o->mesh.primitive.type == LC_PRIMITIVE_PLANE);
    CHECK_NEAR(o->mesh.primitive.radius, 5, 0);
    CHECK(o->mesh.line == 69 && o->mesh.column == 11);

    o = &s->objects[1];
    CHECK(o->material == -1 && o->use_smooth);
    CHECK_NEAR(o->location[2], 1, 0);
    CHECK_NEAR(o->rotation_euler[0], 0.1, 1e-7);
    CHECK_NEAR(o->rotation_euler[2], 0.3, 1e-7);
    CHECK(o->layers == ((1u << 1) | (1u << 2)));
    CHECK(o->mesh.primitive.type == LC_PRIMITIVE_UV_SPHERE);
    CHECK(o->mesh.primitive.segments == 8 && o->mesh.primitive.ring_count == 4);
    CHECK_NEAR(o->mesh.primitive.size, 1, 0); /* the operator default */

    o = &s->objects[2];
    CHECK(o->material == 0 && o->mesh.source == LC_MESH_INLINE);
    CHECK(o->mesh.vertex_count == 4 && o->mesh.face_count == 2);
    CHECK_NEAR(o->mesh.positions[3 * 3 + 2], 0.5, 0);
    CHECK(o->mesh.face_starts[0] == 0 && o->mesh.face_starts[1] == 3 && o->mesh.face_starts[2] == 7);
    CHECK(o->mesh.face_indices[6] == 3);

    o = &s->objects[3];
    CHECK(o->type == LC_OBJECT_LAMP);
    const lc_lamp *l = lc_scene_find_lamp(s, "Lamp");
    CHECK(l == &o->lamp);
    CHECK(lc_scene_find_lamp(s, "Floor") == NULL);
    CHECK(lc_scene_find_lamp(s, "Nope") == NULL);
    CHECK_NEAR(l->color[1], 0.5, 0);
    CHECK_NEAR(l->energy, 2, 0);
    CHECK_NEAR(l->distance, 30, 0);
    CHECK(l->falloff_type == LC_FALLOFF_CUSTOM_CURVE);
    CHECK_NEAR(l->linear_attenuation, 0.5, 0);
    CHECK_NEAR(l->quadratic_attenuation, 0.25, 0);
    CHECK_NEAR(l->constant_coefficient, 2, 0);
    CHECK_NEAR(l->linear_coefficient, 3, 0);
    CHECK_NEAR(l->quadratic_coefficient, 4, 0);
    CHECK(l->falloff_curve.count == 3);
    CHECK_NEAR(l->falloff_curve.points[1].x, 0.5, 0);
    CHECK_NEAR(l->falloff_curve.points[1].y, 0.25, 0);
    CHECK(l->falloff_curve.points[0].handle == LC_HANDLE_VECTOR);
    CHECK(l->falloff_curve.points[1].handle == LC_HANDLE_AUTO_CLAMPED);
    CHECK(l->falloff_curve.points[2].handle == LC_HANDLE_AUTO);
    CHECK(l->falloff_curve.extend == LC_EXTEND_HORIZONTAL && !l->falloff_curve.use_clip);
    /* The table was built: its span is [min(0, x0), max(1, xn)] = [0, 1]. */
    CHECK_NEAR(l->falloff_curve.table_min, 0, 0);
    CHECK_NEAR(l->falloff_curve.table_max, 1, 0);
    CHECK(l->use_sphere && l->use_negative && l->use_own_layer);
    CHECK(!l->use_diffuse && !l->use_specular);
    CHECK(l->shadow_method == LC_SHADOW_RAY);
    CHECK(l->shadow_ray_sample_method == LC_SHADOW_CONSTANT_QMC);
    CHECK(l->shadow_ray_samples == 4);
    CHECK_NEAR(l->shadow_soft_size, 0.5, 0);
    CHECK_NEAR(l->shadow_adaptive_threshold, 0.01, 1e-9);
    CHECK(l->use_only_shadow && l->use_shadow_layer);
    CHECK_NEAR(l->shadow_color[2], 0.3, 1e-7);

    o = &s->objects[4];
    CHECK(!strcmp(o->name, "Plain lamp") && o->has_look_at && o->layers == (1u << 4));
    l = lc_scene_find_lamp(s, "Plain lamp");
    CHECK(l && l->distance == 25.0f && l->falloff_type == LC_FALLOFF_INVERSE_SQUARE);
    lc_scene_destroy(s);
}

static void test_json(void)
{
    lc_diag d;
    lc_scene *s = load("{\"format\": \"lucerna/1\", \"compat\": \"2.49\",\n"
                       " \"render\": {\"resolution_x\": 100, \"resolution_y\": 50},\n"
                       " \"objects\": [{\"name\": \"L\", \"type\": \"LAMP\",\n"
                       "   \"lamp\": {\"distance\": 5, \"falloff_type\": \"CONSTANT\"}}]}\n",
                       NULL, 0, &d);
    CHECK(s != NULL);
    if (!s)
        return;
    CHECK(s->compat == LC_COMPAT_249);
    CHECK(s->render.width == 100 && s->render.height == 50);
    const lc_lamp *l = lc_scene_find_lamp(s, "L");
    CHECK(l && l->distance == 5.0f && l->falloff_type == LC_FALLOFF_CONSTANT);
    lc_scene_destroy(s);
}

static void test_empty_sections(void)
{
    lc_diag d;
    lc_scene *s = load(HDR "render:\n  # nothing yet\nworld:\ncamera: ~\nmaterials:\nobjects:\n", NULL, 0, &d);
    CHECK(s != NULL && s->object_count == 0 && s->material_count == 0 && s->render.width == 800);
    lc_scene_destroy(s);
    s = load(HDR "objects:\n  - {name: L, type: LAMP, lamp: ~}\n", NULL, 0, &d);
    CHECK(s != NULL && lc_scene_find_lamp(s, "L") && lc_scene_find_lamp(s, "L")->distance == 20.0f);
    lc_scene_destroy(s);
    s = load(HDR "objects:\n  - {name: L, type: LAMP, lamp: 3}\n", NULL, 0, &d);
    CHECK(s == NULL && d.line == 3 && d.column == 33);
    CHECK_STR_CONTAINS(d.message, "expected a mapping; got 3");
}

static void test_defaults(void)
{
    lc_diag d;
    static const char *const texts[2] = {HDR, HDR "compat: \"2.79\"\n"};
    for (int k = 0; k < 2; k++) {
        char text[512];
        snprintf(text, sizeof text, "%sobjects:\n  - {name: Lamp, type: LAMP}\n"
                 "  - {name: M, type: MESH, mesh: {primitive: CUBE}}\n", texts[k]);
        lc_scene *s = load(text, NULL, 0, &d);
        CHECK(s != NULL);
        if (!s)
            continue;
        bool new = k == 1;
        CHECK(s->compat == (new ? LC_COMPAT_279 : LC_COMPAT_249));
        const lc_render_settings *r = &s->render;
        CHECK(r->resolution_x == (new ? 1920 : 800) && r->resolution_y == (new ? 1080 : 600));
        CHECK(r->resolution_percentage == (new ? 50 : 100));
        CHECK(r->width == (new ? 960 : 800) && r->height == (new ? 540 : 600));
        CHECK(r->pixel_filter_type == (new ? LC_PIXEL_FILTER_MITCHELL : LC_PIXEL_FILTER_GAUSSIAN));
        CHECK(r->color_management == (new ? LC_COLOR_MANAGEMENT_SRGB : LC_COLOR_MANAGEMENT_NONE));
        CHECK(r->use_antialiasing && r->antialiasing_samples == 8);
        CHECK_NEAR(r->filter_size, 1.0, 0);
        CHECK(r->use_shadows && r->use_raytrace && r->layers == 1u);
        CHECK(r->dither_intensity == 0.0f && r->seed == 0 && r->threads == 0);
        CHECK_NEAR(s->world.horizon_color[0], new ? 0.0509 : 0.0566, 1e-7);
        CHECK_NEAR(s->world.horizon_color[1], new ? 0.0509 : 0.2208, 1e-7);
        CHECK_NEAR(s->world.horizon_color[2], new ? 0.0509 : 0.4, 1e-7);
        CHECK_NEAR(s->world.zenith_color[0], new ? 0.01 : 0.1, 1e-7);
        CHECK(!s->world.use_sky_blend && s->world.ambient_color[0] == 0.0f);
        const lc_scene_camera *c = &s->camera;
        CHECK(c->type == LC_CAMERA_PERSP && c->lens == 35.0f);
        CHECK(c->sensor_width == 32.0f && c->sensor_height == 18.0f);
        CHECK(c->sensor_fit == LC_SENSOR_FIT_AUTO && c->ortho_scale == 6.0f);
        CHECK(c->shift_x == 0.0f && c->clip_start == 0.1f && c->clip_end == 100.0f);
        CHECK_NEAR(c->location[0], 7.4811, 1e-6);
        CHECK_NEAR(c->location[1], -6.5076, 1e-6);
        CHECK_NEAR(c->location[2], 5.3437, 1e-6);
        CHECK_NEAR(c->rotation_euler[0], 1.1093, 1e-6);
        CHECK_NEAR(c->rotation_euler[1], 0.0108, 1e-6);
        CHECK_NEAR(c->rotation_euler[2], 0.8149, 1e-6);
        CHECK(!c->has_look_at);
        const lc_lamp *l = lc_scene_find_lamp(s, "Lamp");
        CHECK(l != NULL);
        if (l) {
            CHECK_NEAR(l->distance, new ? 25 : 20, 0);
            CHECK(l->falloff_type == (new ? LC_FALLOFF_INVERSE_SQUARE : LC_FALLOFF_INVERSE_LINEAR));
            CHECK_NEAR(l->shadow_soft_size, new ? 0.1 : 1.0, 1e-7);
            CHECK(l->energy == 1.0f && l->shadow_method == LC_SHADOW_NONE);
            CHECK(l->falloff_curve.count == 2);
        }
        CHECK_NEAR(s->default_material.ambient, new ? 1.0 : 0.5, 0);
        const lc_object *o = &s->objects[1];
        CHECK(o->material == -1 && o->mesh.primitive.type == LC_PRIMITIVE_CUBE);
        CHECK_NEAR(o->mesh.primitive.radius, 1, 0);
        CHECK(o->scale[0] == 1.0f && o->scale[1] == 1.0f && o->scale[2] == 1.0f);
        CHECK(o->location[0] == 0.0f && o->layers == 1u);
        lc_scene_destroy(s);
    }
}

typedef struct bad_case {
    const char *text;
    int line, column;
    const char *path;
    const char *words[2];
} bad_case;

#define OBJ(body) HDR "objects:\n  - name: Lamp\n    type: LAMP\n    lamp:\n" body
static const bad_case bad_cases[] = {
    {"format: lucerna/2\n", 1, 9, "format", {"expected \"lucerna/1\"", "got \"lucerna/2\""}},
    {"render: {resolution_x: 10}\n", 1, 1, "format", {"missing required key `format`", ""}},
    {HDR "rendr: {}\n", 2, 1, "rendr", {"unknown key `rendr`", "did you mean `render`?"}},
    {HDR "compat: \"2.5\"\n", 2, 9, "compat", {"\"2.49\" or \"2.79\"", "got \"2.5\""}},
    {HDR "compat: 2.8\n", 2, 9, "compat", {"\"2.49\" or \"2.79\"", "got 2.8"}},
    {HDR "render:\n  resolution_x: 0\n", 3, 17, "render.resolution_x", {"1..65536", "got 0"}},
    {HDR "render:\n  resolution_y: 10.5\n", 3, 17, "render.resolution_y", {"integer", "got 10.5"}},
    {HDR "render:\n  resolution_x: 65536\n  resolution_y: 65536\n", 3, 17, "render.resolution_x",
     {"2^28 pixels", "65536 x 65536"}},
    {HDR "render: {antialiasing_samples: 7}\n", 2, 32, "render.antialiasing_samples",
     {"one of 5, 8, 11, 16", "got 7"}},
    {HDR "render: {pixel_filter_type: GAUSS}\n", 2, 29, "render.pixel_filter_type",
     {"one of BOX, TENT, QUADRATIC, CUBIC, CATMULLROM, GAUSSIAN, MITCHELL", "got \"GAUSS\""}},
    {HDR "render: {filter_size: 2}\n", 2, 23, "render.filter_size", {"0.5..1.5", "got 2"}},
    {HDR "render:\n  layers: [0, 20]\n", 3, 15, "render.layers[1]", {"0..19", "got 20"}},
    {HDR "render:\n  use_shadows: yes\n", 3, 16, "render.use_shadows", {"true or false", "got \"yes\""}},
    {HDR "render:\n  dither_intensity: .nan\n", 3, 21, "render.dither_intensity", {"finite", ".nan"}},
    {HDR "world:\n  horizon_color: [1, 2]\n", 3, 18, "world.horizon_color",
     {"list of 3 numbers", "got a list of 2 items"}},
    {HDR "world:\n  zenith_color: [1, -1, 0]\n", 3, 21, "world.zenith_color[1]", {">= 0", "got -1"}},
    {HDR "camera:\n  lens: 0.5\n", 3, 9, "camera.lens", {"1..5000", "got 0.5"}},
    {HDR "camera:\n  clip_start: 1\n  clip_end: 0.5\n", 4, 13, "camera.clip_end",
     {"clip_start < clip_end", ""}},
    {HDR "camera: {type: FISHEYE}\n", 2, 16, "camera.type", {"PERSP, ORTHO", "\"FISHEYE\""}},
    {HDR "camera: {lense: 50}\n", 2, 10, "camera.lense", {"unknown key `lense`", "did you mean `lens`?"}},
    {HDR "materials:\n  - name: A\n  - name: B\n  - name: A\n", 5, 11, "materials[2].name",
     {"unique material name", "\"A\""}},
    {HDR "materials:\n  - diffuse_color: [1, 1, 1]\n", 3, 5, "materials[0].name",
     {"missing required key `name`", ""}},
    {HDR "materials:\n  - name: A\n    specular_hardness: 512\n", 4, 24,
     "materials[0].specular_hardness", {"1..511", "got 512"}},
    {HDR "materials:\n  - {name: A, specular_hardness: 50.5}\n", 3, 34,
     "materials[0].specular_hardness", {"integer", "got 50.5"}},
    {HDR "materials:\n  - name: Red\nobjects:\n  - name: M\n    type: MESH\n    material: Blue\n"
         "    mesh: {primitive: CUBE}\n",
     7, 15, "objects[0].material", {"name of a material", "got \"Blue\""}},
    {HDR "objects:\n  - name: M\n    mesh: {primitive: CUBE}\n", 3, 5, "objects[0].type",
     {"missing required key `type`", ""}},
    {HDR "objects:\n  - {name: M, type: MESH}\n", 3, 5, "objects[0].mesh",
     {"missing required key `mesh`", ""}},
    {HDR "objects:\n  - {name: M, type: CURVE}\n", 3, 21, "objects[0].type", {"one of MESH, LAMP", "\"CURVE\""}},
    {HDR "objects:\n  - {name: A, type: LAMP}\n  - {name: A, type: LAMP}\n", 4, 12, "objects[1].name",
     {"unique object name", "\"A\""}},
    {OBJ("      falloff_type: INVSQUARE\n"), 6, 21, "objects[0].lamp.falloff_type",
     {"expected one of CONSTANT, INVERSE_LINEAR, INVERSE_SQUARE, CUSTOM_CURVE, LINEAR_QUADRATIC_WEIGHTED, INVERSE_COEFFICIENTS; got \"INVSQUARE\"", ""}},
    {OBJ("      distnce: 10\n"), 6, 7, "objects[0].lamp.distnce",
     {"unknown key `distnce`; did you mean `distance`?", ""}},
    {OBJ("      distance: 0\n"), 6, 17, "objects[0].lamp.distance", {"> 0", "got 0"}},
    {OBJ("      distance: \"10\"\n"), 6, 17, "objects[0].lamp.distance", {"expected a number", "got \"10\""}},
    {OBJ("      energy: -1\n"), 6, 15, "objects[0].lamp.energy", {">= 0", "got -1"}},
    {OBJ("      color: [1, 1, .inf]\n"), 6, 21, "objects[0].lamp.color[2]", {"finite", ".inf"}},
    {OBJ("      shadow_ray_samples: 17\n"), 6, 27, "objects[0].lamp.shadow_ray_samples", {"1..16", "got 17"}},
    {OBJ("      falloff_type: INVERSE_COEFFICIENTS\n"), 6, 21, "objects[0].lamp.falloff_type",
     {"needs compat \"2.79\"", "got \"INVERSE_COEFFICIENTS\""}},
    {OBJ("      falloff_curve:\n        points: [[0, 1], [1, 0]]\n        handle_types: [AUTO, AUTO_CLAMPED]\n"),
     8, 30, "objects[0].lamp.falloff_curve.handle_types[1]", {"needs compat \"2.79\"", "AUTO_CLAMPED"}},
    {OBJ("      falloff_curve: {points: [[0, 1], [0.5, 0.5], [0.4, 0]]}\n"), 6, 53,
     "objects[0].lamp.falloff_curve.points[2][0]", {"ascending", "got 0.4"}},
    {OBJ("      falloff_curve: {points: [[0, 1], [1, 0]], handle_types: [AUTO]}\n"), 6, 63,
     "objects[0].lamp.falloff_curve.handle_types", {"2 handle types", "a list of 1 item"}},
    {OBJ("      falloff_curve: {points: [[0, 1]]}\n"), 6, 31, "objects[0].lamp.falloff_curve.points",
     {"2..256 points", "a list of 1 item"}},
    {OBJ("      type: SUN\n"), 6, 13, "objects[0].lamp.type", {"expected POINT", "got \"SUN\""}},
    {HDR "objects:\n  - {name: M, type: MESH, scale: [1, 0, 1], mesh: {primitive: CUBE}}\n", 3, 38,
     "objects[0].scale[1]", {"nonzero", "got 0"}},
    {HDR "objects:\n  - {name: M, type: MESH, mesh: {file: no_such_model.obj}}\n", 3, 40,
     "objects[0].mesh.file", {"readable mesh file", "no_such_model.obj"}},
    {HDR "objects:\n  - name: M\n    type: MESH\n    mesh:\n      vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0]]\n"
         "      faces: [[0, 1, 3]]\n",
     7, 22, "objects[0].mesh.faces[0][2]", {"0..2", "got 3"}},
    {HDR "objects:\n  - {name: M, type: MESH, mesh: {primitive: TORUS}}\n", 3, 45,
     "objects[0].mesh.primitive", {"PLANE, CUBE, UV_SPHERE", "\"TORUS\""}},
    {HDR "objects:\n  - {name: M, type: MESH, mesh: {primitive: PLANE, segments: 3}}\n", 3, 52,
     "objects[0].mesh.segments", {"unknown key `segments`", "radius"}},
    {HDR "objects:\n  - {name: M, type: MESH, mesh: {primitive: CUBE}, lamp: {}}\n", 3, 52,
     "objects[0].lamp", {"unknown key `lamp` for a MESH object", "LAMP objects"}},
    {HDR "objects:\n  - {name: L, type: LAMP, look_at: [0, 0, 0], rotation_euler: [0, 0, 0]}\n", 3, 36,
     "objects[0].look_at", {"rotation_euler or look_at", "both"}},
    {HDR "render:\n  seed: 1\n  seed: 2\n", 4, 3, "render.seed", {"each key once", "seed"}},
    {HDR "render: [1, 2\n", 3, 1, "", {"valid YAML", "flow sequence"}},
    {"- format: lucerna/1\n", 1, 1, "", {"expected a mapping", "a list of 1 item"}},
    {"", 1, 1, "", {"expected a mapping", "empty document"}},
    {HDR "render: &r {seed: 1}\nworld: *r\n", 3, 8, "", {"alias", ""}},
    {HDR "objects: {name: M}\n", 2, 10, "objects", {"list of objects", "a mapping"}},
};

static void test_bad_scenes(void)
{
    int n = (int)(sizeof bad_cases / sizeof bad_cases[0]);
    CHECK(n >= 25);
    for (int i = 0; i < n; i++) {
        const bad_case *b = &bad_cases[i];
        lc_diag d;
        lc_scene *s = load(b->text, NULL, 0, &d);
        CHECK(s == NULL);
        lc_scene_destroy(s);
        char buf[2048], want[512];
        lc_diag_format(&d, buf, sizeof buf);
        if (d.line != b->line || d.column != b->column || strcmp(d.path, b->path) != 0)
            fprintf(stderr, "bad case %d: got \"%s\"\n", i, buf);
        CHECK(d.status == LC_ERROR_INVALID);
        CHECK(!strcmp(d.file, "bad.yaml"));
        CHECK(d.line == b->line);
        CHECK(d.column == b->column);
        CHECK(!strcmp(d.path, b->path));
        if (b->path[0])
            snprintf(want, sizeof want, "bad.yaml:%d:%d: error: %s: ", b->line, b->column, b->path);
        else
            snprintf(want, sizeof want, "bad.yaml:%d:%d: error: ", b->line, b->column);
        CHECK(strncmp(buf, want, strlen(want)) == 0);
        for (int w = 0; w < 2; w++)
            CHECK_STR_CONTAINS(d.message, b->words[w]);
    }
}

static const char set_scene[] =
    HDR
    "objects:\n"
    "  - name: Lamp\n"
    "    type: LAMP\n"
    "    lamp: {distance: 10}\n"
    "  - name: Other\n"
    "    type: LAMP\n";

static void test_sets(void)
{
    lc_diag d;
    /* Override an existing value of a list item named by its name; create missing keys
     * with their parent mappings; a later --set wins. */
    const char *sets1[] = {"objects.Lamp.lamp.distance=100", "objects.Other.lamp.falloff_type=CONSTANT",
                           "render.resolution_x=320", "camera.look_at=[1, 2, 3]",
                           "render.resolution_x=321", "compat=2.79"};
    lc_scene *s = load(set_scene, sets1, 6, &d);
    CHECK(s != NULL);
    if (s) {
        CHECK(lc_scene_find_lamp(s, "Lamp")->distance == 100.0f);
        const lc_lamp *o = lc_scene_find_lamp(s, "Other");
        CHECK(o->falloff_type == LC_FALLOFF_CONSTANT);
        CHECK(o->distance == 25.0f); /* the 2.79 default: compat came from --set */
        CHECK(s->render.resolution_x == 321 && s->render.resolution_y == 1080);
        CHECK(s->camera.has_look_at && s->camera.look_at[2] == 3.0f);
        lc_scene_destroy(s);
    }
    /* A flow mapping value replaces the curve; a list item by index. */
    const char *sets2[] = {"objects.Lamp.lamp={falloff_type: CUSTOM_CURVE, falloff_curve: {points: [[0, 0.5], [2, 0]]}}",
                           "objects.1.location=[1, 1, 1]"};
    s = load(set_scene, sets2, 2, &d);
    CHECK(s != NULL);
    if (s) {
        const lc_lamp *l = lc_scene_find_lamp(s, "Lamp");
        CHECK(l->falloff_type == LC_FALLOFF_CUSTOM_CURVE && l->distance == 20.0f);
        CHECK(l->falloff_curve.count == 2 && l->falloff_curve.points[1].x == 2.0f);
        CHECK(s->objects[1].location[0] == 1.0f);
        lc_scene_destroy(s);
    }
    /* A bad value cites --set:N with the column inside VALUE. */
    const char *sets3[] = {"render.resolution_x=320", "objects.Lamp.lamp.color=[1, -2, 0]"};
    s = load(set_scene, sets3, 2, &d);
    CHECK(s == NULL);
    CHECK(!strcmp(d.file, "--set") && d.line == 2 && d.column == 5);
    CHECK(!strcmp(d.path, "objects[0].lamp.color[1]"));
    CHECK_STR_CONTAINS(d.message, "got -2");
    char buf[2048];
    CHECK_STR_CONTAINS(lc_diag_format(&d, buf, sizeof buf), "--set:2:5: error: objects[0].lamp.color[1]: expected");
    const char *sets4[] = {"objects.Lamp.lamp.falloff_type=INVSQUARE"};
    s = load(set_scene, sets4, 1, &d);
    CHECK(s == NULL && !strcmp(d.file, "--set") && d.line == 1 && d.column == 1);
    CHECK_STR_CONTAINS(d.message, "got \"INVSQUARE\"");
    /* A created key with a typo is reported as unknown, at its --set. */
    const char *sets5[] = {"render.resolution_x=320", "render.resolutoin_y=10"};
    s = load(set_scene, sets5, 2, &d);
    CHECK(s == NULL && !strcmp(d.file, "--set") && d.line == 2);
    CHECK(!strcmp(d.path, "render.resolutoin_y"));
    CHECK_STR_CONTAINS(d.message, "did you mean `resolution_y`?");
    /* A missing list item is an error, as is naming one in a missing list. */
    const char *sets6[] = {"objects.Lampe.lamp.distance=1"};
    s = load(set_scene, sets6, 1, &d);
    CHECK(s == NULL && !strcmp(d.file, "--set") && d.line == 1 && !strcmp(d.path, "objects.Lampe"));
    CHECK_STR_CONTAINS(d.message, "\"Lampe\"");
    const char *sets7[] = {"materials.Red.emit=1"};
    s = load(set_scene, sets7, 1, &d);
    CHECK(s == NULL && !strcmp(d.file, "--set") && d.line == 1 && !strcmp(d.path, "materials.Red"));
    /* Syntax errors in VALUE and in the option itself. */
    const char *sets8[] = {"render.layers=[0, 1"};
    s = load(set_scene, sets8, 1, &d);
    CHECK(s == NULL && !strcmp(d.file, "--set") && d.line == 1);
    CHECK_STR_CONTAINS(d.message, "valid YAML");
    const char *sets9[] = {"render.seed"};
    s = load(set_scene, sets9, 1, &d);
    CHECK(s == NULL && !strcmp(d.file, "--set") && d.line == 1);
    CHECK_STR_CONTAINS(d.message, "KEY=VALUE");
    const char *sets10[] = {"render.seed.x=1"};
    s = load(HDR "render: {seed: 3}\n", sets10, 1, &d);
    CHECK(s == NULL && !strcmp(d.file, "--set") && d.line == 1);
    /* An empty value is a null. */
    const char *sets11[] = {"render.seed="};
    s = load(set_scene, sets11, 1, &d);
    CHECK(s == NULL && !strcmp(d.file, "--set") && d.line == 1);
    CHECK_STR_CONTAINS(d.message, "got null");
    /* --set onto an empty file can supply everything. */
    const char *sets12[] = {"format=lucerna/1", "render.resolution_percentage=10"};
    s = load("", sets12, 2, &d);
    CHECK(s != NULL && s->render.width == 80 && s->render.height == 60);
    lc_scene_destroy(s);
}

static void test_lamp_apply_sets(void)
{
    lc_lamp lamp;
    lc_diag d;
    lc_lamp_init(&lamp, LC_COMPAT_249);
    const char *a[] = {"distance=10", "falloff_type=CUSTOM_CURVE",
                       "falloff_curve={points: [[0, 1], [0.5, 0.5], [1, 0]], handle_types: [VECTOR, VECTOR, VECTOR]}",
                       "falloff_curve.extend=HORIZONTAL", "use_sphere=true"};
    lc_diag_init(&d);
    CHECK(lc_lamp_apply_sets(&lamp, LC_COMPAT_249, a, 5, &d) == LC_OK);
    CHECK(lamp.distance == 10.0f && lamp.falloff_type == LC_FALLOFF_CUSTOM_CURVE && lamp.use_sphere);
    CHECK(lamp.falloff_curve.count == 3 && lamp.falloff_curve.points[1].handle == LC_HANDLE_VECTOR);
    CHECK(lamp.falloff_curve.extend == LC_EXTEND_HORIZONTAL);
    /* VECTOR handles make the curve piecewise linear: y(0.25) = 0.75. */
    CHECK_NEAR(lc_curve_evaluate(&lamp.falloff_curve, LC_COMPAT_249, 0.25f), 0.75, 1e-3);
    CHECK(lamp.energy == 1.0f); /* untouched */

    lc_lamp before = lamp;
    const char *b[] = {"energy=3", "distance=-1"};
    lc_diag_init(&d);
    CHECK(lc_lamp_apply_sets(&lamp, LC_COMPAT_249, b, 2, &d) == LC_ERROR_INVALID);
    CHECK(!strcmp(d.file, "--set") && d.line == 2 && d.column == 1 && !strcmp(d.path, "distance"));
    CHECK_STR_CONTAINS(d.message, "> 0");
    CHECK(memcmp(&before, &lamp, sizeof lamp) == 0); /* unchanged on failure */

    const char *c[] = {"distnce=3"};
    lc_diag_init(&d);
    CHECK(lc_lamp_apply_sets(&lamp, LC_COMPAT_249, c, 1, &d) == LC_ERROR_INVALID);
    CHECK_STR_CONTAINS(d.message, "did you mean `distance`?");
    const char *e[] = {"falloff_type=INVERSE_COEFFICIENTS", "constant_coefficient=2"};
    lc_diag_init(&d);
    CHECK(lc_lamp_apply_sets(&lamp, LC_COMPAT_249, e, 2, &d) == LC_ERROR_INVALID);
    CHECK_STR_CONTAINS(d.message, "needs compat \"2.79\"");
    lc_lamp_init(&lamp, LC_COMPAT_279);
    lc_diag_init(&d);
    CHECK(lc_lamp_apply_sets(&lamp, LC_COMPAT_279, e, 2, &d) == LC_OK);
    CHECK(lamp.falloff_type == LC_FALLOFF_INVERSE_COEFFICIENTS && lamp.constant_coefficient == 2.0f);
    const char *f[] = {"falloff_curve={points: [[0, 1], [1, 0]], handle_types: [AUTO, X]}"};
    lc_diag_init(&d);
    CHECK(lc_lamp_apply_sets(&lamp, LC_COMPAT_279, f, 1, &d) == LC_ERROR_INVALID);
    CHECK(!strcmp(d.file, "--set") && d.line == 1 && d.column == 49);
    CHECK(!strcmp(d.path, "falloff_curve.handle_types[1]"));
    CHECK(lc_lamp_apply_sets(&lamp, LC_COMPAT_279, NULL, 0, NULL) == LC_OK);

    lc_compat compat = LC_COMPAT_279;
    CHECK(lc_compat_parse("2.49", &compat) == LC_OK && compat == LC_COMPAT_249);
    CHECK(lc_compat_parse("2.79", &compat) == LC_OK && compat == LC_COMPAT_279);
    CHECK(lc_compat_parse("2.790", &compat) == LC_OK && compat == LC_COMPAT_279);
    CHECK(lc_compat_parse("2.8", &compat) == LC_ERROR_INVALID && compat == LC_COMPAT_279);
    CHECK(lc_compat_parse("x", &compat) == LC_ERROR_INVALID);
}

static void test_mesh_file(void)
{
    const char *root = getenv("LC_SOURCE_DIR");
    if (!root)
        return;
    /* The file only has to open; a relative path is taken from the scene's folder. */
    char name[1024];
    snprintf(name, sizeof name, "%s/tests/loader/scene.yaml", root);
    lc_scene *s = NULL;
    lc_diag d;
    lc_diag_init(&d);
    CHECK(lc_scene_load_string(HDR "objects:\n  - {name: M, type: MESH, mesh: {file: test_loader.c}}\n",
                               name, NULL, 0, &s, &d) == LC_OK);
    if (s) {
        char want[1100];
        snprintf(want, sizeof want, "%s/tests/loader/test_loader.c", root);
        CHECK(s->objects[0].mesh.source == LC_MESH_FILE && !strcmp(s->objects[0].mesh.file, want));
        CHECK(s->objects[0].mesh.line == 3 && s->objects[0].mesh.column == 33);
        lc_scene_destroy(s);
    }
    /* A folder opens but does not read. */
    lc_diag_init(&d);
    CHECK(lc_scene_load_string(HDR "objects:\n  - {name: M, type: MESH, mesh: {file: .}}\n", name,
                               NULL, 0, &s, &d) == LC_ERROR_INVALID);
    CHECK_STR_CONTAINS(d.message, "readable mesh file");
    lc_diag_init(&d);
    CHECK(lc_scene_load("no/such/scene.yaml", NULL, 0, &s, &d) == LC_ERROR_IO && s == NULL);
    CHECK(!strcmp(d.file, "no/such/scene.yaml"));
}

int main(void)
{
    test_full_scene();
    test_json();
    test_defaults();
    test_empty_sections();
    test_bad_scenes();
    test_sets();
    test_lamp_apply_sets();
    test_mesh_file();
    return lc_check_finish();
}
