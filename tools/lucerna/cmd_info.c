/* SPDX-License-Identifier: MIT */
/* lucerna info: a summary of a scene — objects, triangles, lamps and their settings. */
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "args.h"
#include "cli.h"
#include "lucerna/render.h"
#include "lucerna/scene.h"

static const char info_help[] =
    "usage: lucerna info SCENE [--set KEY=VALUE]... [--scene NAME]\n"
    "\n"
    "Loads and validates SCENE, builds its meshes, and prints the output size, every object\n"
    "with its triangle count, every lamp with its settings, and warnings. For a .blend file\n"
    "also the Blender version, the camera, the materials and what the reader skipped;\n"
    "--scene NAME picks one of its scenes (default: the file's current one).\n";

enum { MAX_SETS = 256 };

static const char *const falloff_names[] = {"CONSTANT", "INVERSE_LINEAR", "INVERSE_SQUARE",
                                            "CUSTOM_CURVE", "LINEAR_QUADRATIC_WEIGHTED",
                                            "INVERSE_COEFFICIENTS"};

static void print_lamp(const lc_lamp *l)
{
    printf("    type %s", lc_lamp_type_name(l->type));
    if (l->type == LC_LAMP_SPOT)
        printf("  spot_size %g (%g deg)  spot_blend %g%s", l->spot_size, l->spot_size * 57.29577951308232,
               l->spot_blend, l->use_square ? "  square" : "");
    if (l->type == LC_LAMP_AREA)
        printf("  %s %g x %g  gamma %g  %d form-factor samples", l->shape == LC_AREA_RECTANGLE ? "rectangle" : "square",
               l->shadow_soft_size, l->shape == LC_AREA_RECTANGLE ? l->size_y : l->shadow_soft_size, l->gamma,
               lc_lamp_total_samples(l));
    printf("\n    color %g %g %g  energy %g%s  distance %g  falloff %s", l->color[0], l->color[1],
           l->color[2], l->energy, l->use_negative ? " (negative)" : "", l->distance,
           falloff_names[l->falloff_type]);
    if (l->falloff_type == LC_FALLOFF_LINEAR_QUADRATIC_WEIGHTED)
        printf(" (linear %g, quad %g)", l->linear_attenuation, l->quadratic_attenuation);
    if (l->falloff_type == LC_FALLOFF_INVERSE_COEFFICIENTS)
        printf(" (%g, %g, %g)", l->constant_coefficient, l->linear_coefficient, l->quadratic_coefficient);
    if (l->falloff_type == LC_FALLOFF_CUSTOM_CURVE)
        printf(" (%d points)", l->falloff_curve.count);
    printf("%s%s%s%s\n", l->use_sphere ? "  sphere" : "", l->use_diffuse ? "" : "  no-diffuse",
           l->use_specular ? "" : "  no-specular", l->use_own_layer ? "  this-layer-only" : "");
    if (l->shadow_method == LC_SHADOW_RAY && l->type != LC_LAMP_HEMI)
        printf("    ray shadow: %s, %d samples (%d rays), soft size %g, threshold %g%s%s\n",
               l->shadow_ray_sample_method == LC_SHADOW_CONSTANT_QMC ? "constant QMC"
               : l->shadow_ray_sample_method == LC_SHADOW_CONSTANT_JITTERED && l->type == LC_LAMP_AREA
                   ? "constant jittered" : "adaptive QMC",
               l->shadow_ray_samples, lc_lamp_total_samples(l),
               l->shadow_soft_size, l->shadow_adaptive_threshold,
               l->use_only_shadow ? ", only shadow" : "", l->use_shadow_layer ? ", shadow layer" : "");
    else
        printf("    no shadow\n");
}

int lc_cli_info(int argc, char **argv)
{
    const char *scene_path = NULL, *blend_scene = NULL;
    const char *sets[MAX_SETS];
    int set_count = 0;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
            fputs(info_help, stdout);
            return 0;
        }
        if (!strcmp(argv[i], "--set")) {
            if (i + 1 >= argc)
                return lc_cli_usage_error("info", "--set needs a value");
            if (set_count == MAX_SETS)
                return lc_cli_usage_error("info", "at most %d --set options", MAX_SETS);
            sets[set_count++] = argv[++i];
        } else if (!strcmp(argv[i], "--scene")) {
            if (i + 1 >= argc)
                return lc_cli_usage_error("info", "--scene needs a value");
            blend_scene = argv[++i];
        } else if (argv[i][0] == '-' && argv[i][1] != '\0') {
            return lc_cli_usage_error("info", "unknown option \"%s\"", argv[i]);
        } else if (!scene_path) {
            scene_path = argv[i];
        } else {
            return lc_cli_usage_error("info", "unexpected argument \"%s\"", argv[i]);
        }
    }
    if (!scene_path)
        return lc_cli_usage_error("info", "missing SCENE");

    lc_diag diag;
    lc_diag_init(&diag);
    char buf[2048];
    lc_scene *scene = NULL;
    if (lc_scene_load_named(scene_path, blend_scene, sets, set_count, &scene, &diag) != LC_OK) {
        fprintf(stderr, "%s\n", lc_diag_format(&diag, buf, sizeof buf));
        return 2;
    }
    int n = lc_scene_object_count(scene);
    uint64_t *tris = calloc((size_t)(n ? n : 1), sizeof *tris);
    if (!tris) {
        lc_scene_destroy(scene);
        return lc_cli_usage_error("info", "out of memory");
    }
    if (lc_render_triangle_counts(scene, tris, &diag) != LC_OK) {
        fprintf(stderr, "%s\n", lc_diag_format(&diag, buf, sizeof buf));
        free(tris);
        lc_scene_destroy(scene);
        return 2;
    }
    int w, h;
    lc_scene_output_size(scene, &w, &h);
    printf("scene %s\n  compat %s, output %d x %d\n", scene_path,
           lc_scene_compat(scene) == LC_COMPAT_279 ? "2.79" : "2.49", w, h);
    if (lc_scene_source(scene))
        printf("  %s\n", lc_scene_source(scene));
    lc_cli_info_blend(scene);
    uint64_t total = 0;
    int lamps = 0;
    printf("objects (%d):\n", n);
    for (int i = 0; i < n; i++) {
        const char *name = lc_scene_object_name(scene, i);
        const lc_lamp *lamp = lc_scene_find_lamp(scene, name);
        if (lamp) {
            lamps++;
            printf("  lamp %s\n", name);
            print_lamp(lamp);
        } else {
            printf("  mesh %s: %" PRIu64 " triangles\n", name, tris[i]);
            total += tris[i];
        }
    }
    printf("triangles: %" PRIu64 "\n", total);
    char warn[8192];
    if (lc_scene_warnings(scene, warn, sizeof warn) > 0)
        for (char *line = strtok(warn, "\n"); line; line = strtok(NULL, "\n"))
            printf("warning: %s\n", line);
    if (lamps == 0)
        printf("warning: the scene has no lamp: only ambient light and emission will show\n");
    if (total == 0)
        printf("warning: the scene has no geometry: the image will be the sky\n");
    for (int i = 0; i < lc_scene_warning_count(scene); i++)
        printf("warning: %s\n", lc_scene_warning(scene, i));
    free(tris);
    lc_scene_destroy(scene);
    return 0;
}
