/* SPDX-License-Identifier: MIT */
/* Fuzz target: --set overrides. The bytes, split at NUL, are the KEY=VALUE strings, applied
 * to a small valid scene (lc_scene_load_string) and to a default lamp of each compat
 * (lc_lamp_apply_sets). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz.h"
#include "lucerna/scene.h"

enum { MAX_SETS = 64 };

static const char target[] = "fuzz_set";

/* Every section, a material and both object types, so that paths into all of them exist. */
static const char base_scene[] =
    "format: lucerna/1\n"
    "compat: \"2.79\"\n"
    "render: {resolution_x: 64, resolution_y: 48, resolution_percentage: 100}\n"
    "world: {horizon_color: [0.1, 0.1, 0.1]}\n"
    "camera: {location: [7, -6, 5], look_at: [0, 0, 0]}\n"
    "materials:\n"
    "  - {name: m, diffuse_color: [0.8, 0.8, 0.8]}\n"
    "objects:\n"
    "  - {name: Cube, type: MESH, material: m, mesh: {primitive: CUBE}}\n"
    "  - {name: Tri, type: MESH, mesh: {vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0]], faces: [[0, 1, 2]]}}\n"
    "  - name: Lamp\n"
    "    type: LAMP\n"
    "    location: [4, 1, 6]\n"
    "    lamp:\n"
    "      distance: 25\n"
    "      falloff_type: CUSTOM_CURVE\n"
    "      falloff_curve: {points: [[0, 1], [0.5, 0.4], [1, 0]], handle_types: [AUTO, VECTOR, AUTO]}\n";

static void check_diag(lc_status st, const lc_diag *diag, const char *what)
{
    if (st != LC_ERROR_INVALID && st != LC_ERROR_NOMEM)
        lc_fuzz_violation(target, what);
    if (diag->status != st || !diag->message[0] || !diag->file[0])
        lc_fuzz_violation(target, "a failure left the diagnostic without status, file or message");
}

static void check_lamp(const lc_lamp *lamp, lc_compat compat)
{
    const float r[] = {0.0f, 0.5f, 1.0f, lamp->distance, 2.0f * lamp->distance, 1e6f};
    for (size_t k = 0; k < sizeof r / sizeof r[0]; k++)
        if (!isfinite(lc_lamp_visibility(lamp, compat, r[k])))
            lc_fuzz_violation(target, "a valid lamp's visibility is not finite");
}

static lc_status on_scene(const char *const *sets, int n)
{
    lc_scene *s = NULL;
    lc_diag diag;
    lc_diag_init(&diag);
    lc_status st = lc_scene_load_string(base_scene, "fuzz.yaml", sets, n, &s, &diag);
    if (st != LC_OK) {
        if (s)
            lc_fuzz_violation(target, "a failed load returned a scene");
        check_diag(st, &diag, "a --set load failed with a status other than invalid or out of memory");
        return st;
    }
    if (!s)
        lc_fuzz_violation(target, "a successful load returned no scene");
    for (int i = 0; i < lc_scene_object_count(s); i++) {
        const lc_lamp *lamp = lc_scene_find_lamp(s, lc_scene_object_name(s, i));
        if (lamp)
            check_lamp(lamp, lc_scene_compat(s));
    }
    lc_scene_destroy(s);
    return st;
}

/* On failure the lamp must be left exactly as it was. */
static void on_lamp(const char *const *sets, int n, lc_compat compat)
{
    lc_lamp *lamp = malloc(sizeof *lamp), *before = malloc(sizeof *before);
    if (!lamp || !before) {
        free(lamp);
        free(before);
        return;
    }
    lc_lamp_init(lamp, compat);
    memcpy(before, lamp, sizeof *lamp);
    lc_diag diag;
    lc_diag_init(&diag);
    lc_status st = lc_lamp_apply_sets(lamp, compat, sets, n, &diag);
    if (st != LC_OK) {
        check_diag(st, &diag, "lc_lamp_apply_sets failed with a status other than invalid or out of memory");
        if (memcmp(lamp, before, sizeof *lamp) != 0)
            lc_fuzz_violation(target, "a failed lc_lamp_apply_sets changed the lamp");
    } else {
        check_lamp(lamp, compat);
    }
    free(lamp);
    free(before);
}

int lc_fuzz_set(const uint8_t *data, size_t size)
{
    /* A NUL-terminated copy; each NUL ends one --set string (none for no bytes). */
    char *text = malloc(size + 1);
    if (!text)
        return (int)LC_ERROR_NOMEM;
    if (size)
        memcpy(text, data, size);
    text[size] = '\0';
    const char *sets[MAX_SETS];
    int n = 0;
    for (size_t i = 0; i < size && n < MAX_SETS;) {
        sets[n++] = text + i;
        i += strlen(text + i) + 1;
    }
    lc_status st = on_scene(sets, n);
    on_lamp(sets, n, LC_COMPAT_249);
    on_lamp(sets, n, LC_COMPAT_279);
    free(text);
    return (int)st;
}

#ifdef LC_FUZZ_MAIN
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    lc_fuzz_set(data, size);
    return 0;
}
#endif
