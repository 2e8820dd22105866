/* SPDX-License-Identifier: MIT */
/* Pathological inputs: the loader must return (an error or a scene) for anything, never
 * crash, hang or leak (run under ASan with leak detection). Deterministic: a fixed LCG. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "text_check.h"
#include "lucerna/scene.h"

static uint32_t rng_state = 12345u;

static uint32_t next_random(void)
{
    rng_state = rng_state * 1664525u + 1013904223u;
    return rng_state >> 8;
}

/* Loads and checks the diagnostic contract: either a scene, or a non-OK status with a
 * file name and a message. */
static void try_load(const void *data, size_t size, const char *const *sets, int n)
{
    lc_scene *s = NULL;
    lc_diag d;
    lc_diag_init(&d);
    lc_status st = lc_scene_load_memory(data, size, "junk.yaml", sets, n, &s, &d);
    if (st == LC_OK) {
        CHECK(s != NULL);
    } else {
        CHECK(s == NULL && d.status == st && d.file[0] && d.message[0]);
        CHECK(d.line >= 0 && d.column >= 0);
    }
    lc_scene_destroy(s);
}

#define TRY_LITERAL(lit) try_load(lit, sizeof(lit) - 1, NULL, 0)


static const char base_scene[] =
    "format: lucerna/1\n"
    "compat: 2.79\n"
    "render: {resolution_x: 64, resolution_y: 48, layers: [0, 1]}\n"
    "world: {horizon_color: [0.1, 0.2, 0.3]}\n"
    "camera: {location: [0, -5, 2], look_at: [0, 0, 0], lens: 50}\n"
    "materials:\n"
    "  - {name: Red, diffuse_color: [1, 0, 0], specular_hardness: 20}\n"
    "objects:\n"
    "  - name: Floor\n"
    "    type: MESH\n"
    "    material: Red\n"
    "    mesh: {vertices: [[0, 0, 0], [1, 0, 0], [1, 1, 0]], faces: [[0, 1, 2]]}\n"
    "  - name: Lamp\n"
    "    type: LAMP\n"
    "    lamp:\n"
    "      distance: 10\n"
    "      falloff_type: CUSTOM_CURVE\n"
    "      falloff_curve: {points: [[0, 1], [0.5, 0.3], [1, 0]], handle_types: [AUTO, AUTO_CLAMPED, VECTOR]}\n";

int main(void)
{
    /* Deep nesting, in flow and block style. */
    char *deep = lc_check_repeat("format: lucerna/1\nrender: ", "[", 100000, "");
    CHECK(deep != NULL);
    if (deep) {
        try_load(deep, strlen(deep), NULL, 0);
        free(deep);
    }
    deep = lc_check_repeat("format: lucerna/1\nworld: ", "{a: ", 5000, "1");
    if (deep) {
        try_load(deep, strlen(deep), NULL, 0);
        free(deep);
    }
    char *block = malloc(200 * 210 + 64);
    if (block) {
        size_t o = (size_t)sprintf(block, "format: lucerna/1\n");
        for (int i = 0; i < 200; i++)
            o += (size_t)sprintf(block + o, "%*sk%d:\n", i, "", i);
        try_load(block, o, NULL, 0);
        free(block);
    }
    /* A huge inline mesh loads; a huge list where a vec3 belongs fails fast. */
    char *big = lc_check_repeat("format: lucerna/1\nobjects:\n  - name: M\n    type: MESH\n    mesh:\n"
                       "      faces: [[0, 1, 2]]\n      vertices: [",
                       "[0, 0, 0], ", 200000, "[1, 1, 1]]\n");
    if (big) {
        lc_scene *s = NULL;
        lc_diag d;
        lc_diag_init(&d);
        CHECK(lc_scene_load_string(big, "big.yaml", NULL, 0, &s, &d) == LC_OK);
        CHECK(lc_scene_object_count(s) == 1);
        lc_scene_destroy(s);
        free(big);
    }
    big = lc_check_repeat("format: lucerna/1\nworld: {horizon_color: [", "1, ", 300000, "1]}\n");
    if (big) {
        try_load(big, strlen(big), NULL, 0);
        free(big);
    }
    /* A long key and a long scalar: the message is truncated, not overflowed. */
    char *longkey = lc_check_repeat("format: lucerna/1\nrender: {", "x", 100000, ": 1}\n");
    if (longkey) {
        try_load(longkey, strlen(longkey), NULL, 0);
        free(longkey);
    }
    char *longval = lc_check_repeat("format: lucerna/1\ncamera: {type: \"", "\\x01\\\"", 100000, "\"}\n");
    if (longval) {
        try_load(longval, strlen(longval), NULL, 0);
        free(longval);
    }
    /* NUL bytes, invalid UTF-8, a BOM, CRLF, tabs. */
    static const char nul_scene[] = "format: lucerna/1\n\0objects: []\n";
    try_load(nul_scene, sizeof nul_scene - 1, NULL, 0);
    TRY_LITERAL("\xEF\xBB\xBF" "format: lucerna/1\r\nrender: {seed: 1}\r\n");
    TRY_LITERAL("format: lucerna/1\nrender:\n\tseed: 1\n");
    TRY_LITERAL("format: \xFF\xFE\x80\n");
    TRY_LITERAL("format: \"\\0lucerna/1\"\n");
    TRY_LITERAL("format: lucerna/1\n---\nformat: lucerna/1\n");
    TRY_LITERAL("format: lucerna/1\n? [a, b]\n: c\n");
    TRY_LITERAL("format: !!str lucerna/1\nrender: {seed: !!str 5}\n");
    TRY_LITERAL("format: lucerna/1\nobjects:\n  - {name: L, type: LAMP, lamp: &a {distance: 3}}\n"
             "  - {name: M, type: LAMP, lamp: *a}\n");

    /* Random bytes. */
    unsigned char junk[512];
    for (int iter = 0; iter < 3000; iter++) {
        size_t n = next_random() % sizeof junk;
        for (size_t i = 0; i < n; i++)
            junk[i] = (unsigned char)next_random();
        try_load(junk, n, NULL, 0);
    }
    /* Random mutations of a valid scene: flips, deletions, insertions of YAML syntax. */
    static const char syntax[] = "[]{}:,-#&*!|>'\"%@` \n\t0123456789.e+-";
    size_t base_len = sizeof base_scene - 1;
    char *buf = malloc(base_len + 64);
    for (int iter = 0; buf && iter < 6000; iter++) {
        memcpy(buf, base_scene, base_len);
        size_t len = base_len;
        int edits = 1 + (int)(next_random() % 4);
        for (int e = 0; e < edits; e++) {
            size_t at = next_random() % len;
            switch (next_random() % 3) {
            case 0:
                buf[at] = syntax[next_random() % (sizeof syntax - 1)];
                break;
            case 1:
                memmove(buf + at, buf + at + 1, len - at - 1);
                len--;
                break;
            default:
                memmove(buf + at + 1, buf + at, len - at);
                buf[at] = syntax[next_random() % (sizeof syntax - 1)];
                len++;
                break;
            }
        }
        try_load(buf, len, NULL, 0);
    }
    free(buf);
    /* Random --set options against the valid scene. */
    static const char *const keys[] = {"objects.Lamp.lamp.distance", "objects.Floor.mesh",
                                       "render", "objects", "objects.0", "objects.9.x",
                                       "camera.look_at", "materials.Red", "compat", "format",
                                       "objects.Lamp.lamp.falloff_curve.points.1", "a.b.c.d"};
    static const char *const values[] = {"", "1", "[1, 2, 3]", "{", "{a: 1}", "-1", ".nan",
                                         "[[0, 1], [1, 0]]", "2.79", "\"x\"", "~", "[", "*a",
                                         "{points: [[0, 1], [1, 0]]}", "!!str 3", "a: b\nc: d"};
    for (int iter = 0; iter < 3000; iter++) {
        char sets[3][128];
        const char *ptrs[3];
        int n = 1 + (int)(next_random() % 3);
        for (int k = 0; k < n; k++) {
            snprintf(sets[k], sizeof sets[k], "%s=%s", keys[next_random() % 12],
                     values[next_random() % 16]);
            ptrs[k] = sets[k];
        }
        try_load(base_scene, base_len, ptrs, n);
        lc_lamp lamp;
        lc_lamp_init(&lamp, LC_COMPAT_279);
        lc_diag d;
        lc_diag_init(&d);
        (void)lc_lamp_apply_sets(&lamp, LC_COMPAT_279, ptrs, n, &d);
    }
    return lc_check_finish();
}
