/* SPDX-License-Identifier: MIT */
/* Fuzz target: arbitrary bytes as a .blend file (seeds: raw .blend files, dictionary: block
 * codes and SDNA section tags). The load goes through lc_scene_load_memory, which detects
 * the .blend from its bytes, so every contract of fuzz_scene.c is checked on the result; the
 * triangle counts then walk every mesh the reader made. */
#include "fuzz.h"
#include "lucerna/render.h"
#include "lucerna/scene.h"

int lc_fuzz_blend(const uint8_t *data, size_t size)
{
    int st = lc_fuzz_scene(data, size);
    if (st != LC_OK)
        return st;
    lc_scene *s = NULL;
    lc_diag diag;
    lc_diag_init(&diag);
    if (lc_scene_load_memory(data, size, "fuzz.blend", NULL, 0, &s, &diag) != LC_OK || !s)
        lc_fuzz_violation("fuzz_blend", "a scene that loaded once did not load again");
    int n = lc_scene_object_count(s);
    uint64_t *tris = calloc((size_t)n + 1, sizeof *tris);
    if (tris)
        lc_render_triangle_counts(s, tris, &diag);
    free(tris);
    for (int i = 0; i < lc_scene_warning_count(s); i++)
        if (!lc_scene_warning(s, i))
            lc_fuzz_violation("fuzz_blend", "a warning without text");
    lc_scene_destroy(s);
    return st;
}

#ifdef LC_FUZZ_MAIN
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    lc_fuzz_blend(data, size);
    return 0;
}
#endif
