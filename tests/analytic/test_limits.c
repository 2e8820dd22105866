/* SPDX-License-Identifier: MIT */
/* Resource limits: a scene whose meshes cannot fit in memory is refused before anything is
 * built, with an error that names the object (a quick failure, not an out-of-memory crash). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "lucerna/render.h"
#include "lucerna/scene.h"

int main(void)
{
    /* 3000 grids of 4096 × 4096 vertices: about 10 PB by the renderer's estimate, more than
     * any machine has; each object alone is within the loader's per-mesh limit. */
    size_t cap = 1 << 20, len = 0;
    char *text = malloc(cap);
    len += (size_t)snprintf(text + len, cap - len,
                            "format: lucerna/1\nrender: {resolution_x: 4, resolution_y: 4}\nobjects:\n");
    for (int i = 0; i < 3000; i++)
        len += (size_t)snprintf(text + len, cap - len,
                                "  - {name: G%d, type: MESH, mesh: {primitive: GRID, x_subdivisions: 4096, "
                                "y_subdivisions: 4096}}\n", i);
    lc_scene *scene = NULL;
    lc_diag diag;
    lc_diag_init(&diag);
    CHECK(lc_scene_load_string(text, "huge.yaml", NULL, 0, &scene, &diag) == LC_OK);
    lc_image *image = NULL;
    lc_render_stats stats;
    lc_render_stats_init(&stats);
    lc_diag_init(&diag);
    CHECK(lc_render(scene, NULL, &image, &stats, &diag) == LC_ERROR_NOMEM);
    CHECK(image == NULL);
    char buf[2048];
    lc_diag_format(&diag, buf, sizeof buf);
    CHECK_STR_CONTAINS(buf, "huge.yaml:");
    CHECK_STR_CONTAINS(buf, ".mesh: the meshes up to object \"G");
    CHECK_STR_CONTAINS(buf, "GiB of memory are available");
    CHECK(strncmp(diag.path, "objects[", 8) == 0);
    CHECK(diag.line >= 4);
    lc_scene_destroy(scene);
    free(text);
    return lc_check_finish();
}
