/* SPDX-License-Identifier: MIT */
/* lucerna info: the camera and materials lines (printed for every scene, most useful for a
 * .blend, whose camera and materials come from the file). */
#include <stdio.h>

#include "cli.h"
#include "scene/scene.h"

void lc_cli_info_blend(const lc_scene *s)
{
    const lc_scene_camera *c = &s->camera;
    printf("camera: %s, lens %g mm, sensor %g x %g mm, clip %g…%g, at (%g, %g, %g)\n",
           c->type == LC_CAMERA_ORTHO ? "orthographic" : "perspective", c->lens, c->sensor_width,
           c->sensor_height, c->clip_start, c->clip_end, c->location[0], c->location[1],
           c->location[2]);
    printf("materials (%d):\n", s->material_count);
    for (int i = 0; i < s->material_count; i++) {
        const lc_material *m = &s->materials[i];
        printf("  %s: diffuse %g %g %g × %g, specular %g hardness %d\n", s->material_names[i],
               m->diffuse_color[0], m->diffuse_color[1], m->diffuse_color[2],
               m->diffuse_intensity, m->specular_intensity, m->specular_hardness);
    }
}
