/* SPDX-License-Identifier: MIT */
/* Render a scene file to a PNG with the Lucerna library: the README's ten lines. */
#include <stdio.h>

#include "lucerna/render.h"
#include "lucerna/scene.h"

int main(int argc, char **argv)
{
    const char *path = argc > 1 ? argv[1] : "examples/receding-spheres.yaml";
    const char *out = argc > 2 ? argv[2] : "out.png";
    const char *sets[] = {"render.resolution_percentage=25"};
    lc_scene *scene = NULL;
    lc_image *image = NULL;
    lc_diag diag;
    char msg[2048];
    lc_diag_init(&diag);
    if (lc_scene_load(path, sets, 1, &scene, &diag) != LC_OK ||
        lc_render(scene, NULL, &image, NULL, &diag) != LC_OK ||
        lc_render_write(scene, image, out, 8, 0, 0, &diag) != LC_OK) {
        fprintf(stderr, "%s\n", lc_diag_format(&diag, msg, sizeof msg));
        lc_render_image_destroy(image);
        lc_scene_destroy(scene);
        return 1;
    }
    printf("%s: %d x %d\n", out, lc_render_image_width(image), lc_render_image_height(image));
    lc_render_image_destroy(image);
    lc_scene_destroy(scene);
    return 0;
}
