/* SPDX-License-Identifier: MIT */
/* Helpers shared by the render tests: load a scene from text and render it, counting a
 * failure (with its diagnostic on stderr) instead of stopping. Include after check.h. */
#ifndef LC_TESTS_RENDER_CHECK_H
#define LC_TESTS_RENDER_CHECK_H

#include <stdio.h>
#include <string.h>

#include "lucerna/render.h"
#include "lucerna/scene.h"

/* The scene of `text` with the --set strings applied; NULL on failure (counted). */
static inline lc_scene *lc_check_load(const char *label, const char *name, const char *text,
                                      const char *const *sets, int n)
{
    lc_scene *scene = NULL;
    lc_diag diag;
    lc_diag_init(&diag);
    char buf[2048];
    if (lc_scene_load_string(text, name, sets, n, &scene, &diag) != LC_OK) {
        fprintf(stderr, "%s: %s\n", label, lc_diag_format(&diag, buf, sizeof buf));
        CHECK(0);
        return NULL;
    }
    return scene;
}

/* Renders with `threads` threads, the region [x0, y0, x1, y1) or (NULL) the whole frame;
 * stats may be NULL. NULL on failure (counted). */
static inline lc_image *lc_check_render(const char *label, const lc_scene *scene, int threads,
                                        const int *region, lc_render_stats *stats)
{
    lc_render_options opt;
    lc_render_options_init(&opt);
    opt.threads = threads;
    if (region) {
        opt.use_region = true;
        memcpy(opt.region, region, sizeof opt.region);
    }
    lc_image *img = NULL;
    lc_diag diag;
    lc_diag_init(&diag);
    char buf[2048];
    if (lc_render(scene, &opt, &img, stats, &diag) != LC_OK) {
        fprintf(stderr, "%s: %s\n", label, lc_diag_format(&diag, buf, sizeof buf));
        CHECK(0);
        return NULL;
    }
    return img;
}

#endif
