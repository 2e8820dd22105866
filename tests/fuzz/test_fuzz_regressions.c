/* SPDX-License-Identifier: MIT */
/* Replays the fuzz seeds (tests/fuzz/corpus/KIND/) and past crashers
 * (tests/fuzz/regressions/KIND/) through the fuzz entry points. The entries abort on a
 * broken contract and the ASan build catches memory errors; here the seeds named ok-* must
 * also load (import) and those named bad-* must fail. */
#include <dirent.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "fuzz.h"
#include "lucerna/scene.h"
#include "lucerna/status.h"

typedef int (*entry_fn)(const uint8_t *data, size_t size);

static const struct kind {
    const char *name;
    entry_fn entry;
    int min_seeds;
} kinds[] = {{"scene", lc_fuzz_scene, 8}, {"set", lc_fuzz_set, 6}, {"mesh", lc_fuzz_mesh, 8},
               {"blend", lc_fuzz_blend, 4}};

static int compare_names(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

static unsigned char *read_all(const char *path, size_t *size)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    size_t cap = 4096, n = 0;
    unsigned char *buf = malloc(cap);
    while (buf) {
        n += fread(buf + n, 1, cap - n, f);
        if (n < cap)
            break;
        unsigned char *bigger = realloc(buf, cap * 2);
        if (!bigger) {
            free(buf);
            buf = NULL;
            break;
        }
        buf = bigger;
        cap *= 2;
    }
    bool bad = ferror(f) != 0;
    fclose(f);
    if (bad) {
        free(buf);
        return NULL;
    }
    *size = n;
    return buf;
}

/* Runs every file of `folder` (sorted, dot files and README skipped) through the entry;
 * returns how many ran, or -1 if the folder is missing. */
static int replay(const char *folder, const struct kind *k, bool seeds)
{
    DIR *d = opendir(folder);
    if (!d)
        return -1;
    char **names = NULL;
    size_t count = 0, cap = 0;
    struct dirent *e;
    while ((e = readdir(d))) {
        if (e->d_name[0] == '.' || !strcmp(e->d_name, "README.md"))
            continue;
        if (count == cap) {
            cap = cap ? 2 * cap : 64;
            char **bigger = realloc(names, cap * sizeof *names);
            if (!bigger)
                break;
            names = bigger;
        }
        size_t len = strlen(e->d_name) + 1;
        if (!(names[count] = malloc(len)))
            break;
        memcpy(names[count++], e->d_name, len);
    }
    closedir(d);
    if (count)
        qsort(names, count, sizeof *names, compare_names);
    int ran = 0;
    for (size_t i = 0; i < count; i++) {
        char path[1024];
        snprintf(path, sizeof path, "%s/%s", folder, names[i]);
        size_t size = 0;
        unsigned char *data = read_all(path, &size);
        CHECK(data != NULL);
        if (data) {
            int st = k->entry(data, size);
            ran++;
            if (seeds && !strncmp(names[i], "ok-", 3) && st != LC_OK)
                fprintf(stderr, "%s: expected to load; got status %d\n", path, st);
            if (seeds && !strncmp(names[i], "ok-", 3))
                CHECK(st == LC_OK);
            if (seeds && !strncmp(names[i], "bad-", 4) && st == LC_OK)
                fprintf(stderr, "%s: expected to fail; it loaded\n", path);
            if (seeds && !strncmp(names[i], "bad-", 4))
                CHECK(st != LC_OK);
        }
        free(data);
        free(names[i]);
    }
    free(names);
    return ran;
}

/* The loader decodes quoted scalars itself (libfyaml 0.7.12 garbles some and leaks:
 * regressions/scene/leak-*). Expected names worked out by hand from YAML 1.2 §7.3. */
static void check_quoted(const char *scalar, const char *expected)
{
    char text[512];
    snprintf(text, sizeof text, "format: lucerna/1\nobjects:\n  - type: LAMP\n    name: %s\n",
             scalar);
    lc_scene *s = NULL;
    lc_diag diag;
    lc_diag_init(&diag);
    CHECK(lc_scene_load_string(text, "quoted.yaml", NULL, 0, &s, &diag) == LC_OK);
    const char *name = s ? lc_scene_object_name(s, 0) : NULL;
    CHECK(name && !strcmp(name, expected));
    if (name && strcmp(name, expected))
        fprintf(stderr, "%s read as [%s], expected [%s]\n", scalar, name, expected);
    lc_scene_destroy(s);
}

int main(void)
{
    check_quoted("'it''s'", "it's");
    check_quoted("'x''''a'", "x''a");
    check_quoted("''''''", "''");
    check_quoted("'a b\n     c''d\n\n     ''e'", "a b c'd\n'e");
    check_quoted("'\n     ''\n     '''", " ' '");
    check_quoted("'  lead\n     trail  '", "  lead trail  ");
    check_quoted("'a\r\n     b'", "a b");
    check_quoted("\"a\\u00e9\\x41\\N\\t\\\"\"", "a\xC3\xA9" "A\xC2\x85\t\"");
    check_quoted("\"\\\\\\\n     \\\\\\\\\\\\ \\\\ \\\\\\\\\\\n     \"", "\\\\\\\\ \\ \\\\");
    check_quoted("\"a \\\n\n     b\"", "a \nb");
    check_quoted("\"fold  \n     me\"", "fold me");
    const char *src = getenv("LC_SOURCE_DIR");
    if (!src || !src[0])
        src = "..";
    for (size_t i = 0; i < sizeof kinds / sizeof kinds[0]; i++) {
        char folder[512];
        snprintf(folder, sizeof folder, "%s/tests/fuzz/corpus/%s", src, kinds[i].name);
        int seeds = replay(folder, &kinds[i], true);
        if (seeds < kinds[i].min_seeds)
            fprintf(stderr, "%s: %d seeds, expected at least %d\n", folder, seeds,
                    kinds[i].min_seeds);
        CHECK(seeds >= kinds[i].min_seeds);
        snprintf(folder, sizeof folder, "%s/tests/fuzz/regressions/%s", src, kinds[i].name);
        int crashers = replay(folder, &kinds[i], false);
        printf("%s: %d seeds, %d regressions replayed\n", kinds[i].name, seeds,
               crashers < 0 ? 0 : crashers);
    }
    return lc_check_finish();
}
