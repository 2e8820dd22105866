/* SPDX-License-Identifier: MIT */
/* Fuzz target: arbitrary bytes as a scene file (lc_scene_load_memory). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz.h"
#include "lucerna/scene.h"

static const char target[] = "fuzz_scene";

/* A failed load leaves *out NULL and says why in diag; a loaded scene answers every query
 * and its lamps evaluate to finite distance factors. */
static void check_failure(lc_status st, const lc_scene *s, const lc_diag *diag)
{
    if (s)
        lc_fuzz_violation(target, "a failed load returned a scene");
    if (st != LC_ERROR_INVALID && st != LC_ERROR_NOMEM)
        lc_fuzz_violation(target, "a scene from memory failed with a status other than "
                                  "invalid or out of memory");
    if (diag->status != st || !diag->message[0] || !diag->file[0])
        lc_fuzz_violation(target, "a failed load left the diagnostic without status, "
                                  "file or message");
}

/* A loaded scene writes (YAML and JSON), the text loads, and writing that scene again gives
 * the same text (lc_scene_write_memory). */
static void check_written(const lc_scene *s)
{
    for (int json = 0; json < 2; json++) {
        lc_scene_write_options o;
        lc_scene_write_options_init(&o);
        o.syntax = json ? LC_SCENE_SYNTAX_JSON : LC_SCENE_SYNTAX_YAML;
        char *text = NULL, *again = NULL;
        size_t size = 0, size2 = 0;
        lc_scene *back = NULL;
        lc_diag diag;
        lc_diag_init(&diag);
        lc_status st = lc_scene_write_memory(s, &o, &text, &size, &diag);
        if (st == LC_ERROR_NOMEM)
            return;
        if (st != LC_OK)
            lc_fuzz_violation(target, "a loaded scene does not write");
        st = lc_scene_load_memory(text, size, "fuzz.yaml", NULL, 0, &back, &diag);
        if (st == LC_OK && lc_scene_write_memory(back, &o, &again, &size2, &diag) == LC_OK &&
            (size2 != size || memcmp(text, again, size)))
            lc_fuzz_violation(target, "writing a written scene again changes the text");
        if (st != LC_OK && st != LC_ERROR_NOMEM)
            lc_fuzz_violation(target, "a written scene does not load");
        lc_scene_destroy(back);
        free(text);
        free(again);
    }
}

static void check_scene(const lc_scene *s)
{
    int w = 0, h = 0;
    lc_scene_output_size(s, &w, &h);
    if (w < 1 || h < 1 || (long long)w * h > (1LL << 28))
        lc_fuzz_violation(target, "output size out of range");
    lc_compat compat = lc_scene_compat(s);
    if (compat != LC_COMPAT_249 && compat != LC_COMPAT_279)
        lc_fuzz_violation(target, "compat out of range");
    if (lc_scene_threads(s) < 0)
        lc_fuzz_violation(target, "negative thread count");
    int n = lc_scene_object_count(s);
    for (int i = 0; i < n; i++) {
        const char *name = lc_scene_object_name(s, i);
        if (!name)
            lc_fuzz_violation(target, "an object without a name");
        const lc_lamp *lamp = lc_scene_find_lamp(s, name);
        if (!lamp)
            continue;
        const float r[] = {0.0f, 0.5f, 1.0f, lamp->distance, 2.0f * lamp->distance, 1e6f};
        for (size_t k = 0; k < sizeof r / sizeof r[0]; k++)
            if (!isfinite(lc_lamp_visibility(lamp, compat, r[k])))
                lc_fuzz_violation(target, "a valid lamp's visibility is not finite");
    }
    if (lc_scene_object_name(s, n) || lc_scene_object_name(s, -1))
        lc_fuzz_violation(target, "an object name past the end");
    check_written(s);
}

int lc_fuzz_scene(const uint8_t *data, size_t size)
{
    lc_scene *s = (lc_scene *)1; /* must be overwritten */
    lc_diag diag;
    lc_diag_init(&diag);
    lc_status st = lc_scene_load_memory(data, size, "fuzz.yaml", NULL, 0, &s, &diag);
    if (st != LC_OK)
        check_failure(st, s, &diag);
    else if (!s)
        lc_fuzz_violation(target, "a successful load returned no scene");
    else
        check_scene(s);
    lc_scene_destroy(st == LC_OK ? s : NULL);
    return (int)st;
}

/* fuzz_blend links this file for lc_fuzz_scene and has its own entry. */
#if defined(LC_FUZZ_MAIN) && !defined(LC_FUZZ_BLEND)
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    lc_fuzz_scene(data, size);
    return 0;
}
#endif
