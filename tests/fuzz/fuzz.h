/* SPDX-License-Identifier: MIT */
/* Fuzz entry points, shared by the libFuzzer targets (built by tests/fuzz/run.sh with clang,
 * LC_FUZZ_MAIN defined) and by the regression replay test_fuzz_regressions.c (any compiler).
 *
 * Each takes arbitrary bytes and returns the lc_status of its main call. Bad input is never
 * a failure; a broken library contract is: the entry prints what broke and aborts, which
 * libFuzzer records as a crash and CTest as a failed test. */
#ifndef LC_TESTS_FUZZ_H
#define LC_TESTS_FUZZ_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

/* lc_scene_load_memory on the bytes as a scene file. */
int lc_fuzz_scene(const uint8_t *data, size_t size);

/* The bytes split at NUL into --set strings, applied to a small valid scene
 * (lc_scene_load_string) and to a default lamp of each compat (lc_lamp_apply_sets). */
int lc_fuzz_set(const uint8_t *data, size_t size);

/* Byte 0 picks the file type (lc_fuzz_mesh_extension: byte 0 mod 6) and smooth shading
 * (byte 0 ≥ 128); the rest is written to a temporary file, imported with
 * lc_mesh_import_file, then finalized with the identity transform. */
int lc_fuzz_mesh(const uint8_t *data, size_t size);
const char *lc_fuzz_mesh_extension(uint8_t first_byte);

/* The bytes as a .blend file: lc_fuzz_scene's contracts, then the meshes' triangle counts. */
int lc_fuzz_blend(const uint8_t *data, size_t size);

/* Reports a broken contract and aborts. */
static inline void lc_fuzz_violation(const char *target, const char *what)
{
    fprintf(stderr, "%s: contract broken: %s\n", target, what);
    fflush(stderr);
    abort();
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#endif
