/* SPDX-License-Identifier: MIT */
/* Prints every --set key of a scene from the loader's field tables (src/scene/keys.h), one
 * a line: the key (@O and @M stand for an object and a material name), a tab, and for enum
 * keys their names separated by spaces. scripts/gen-completion.py builds the bash
 * completion from it; not installed. */
#include <stdio.h>
#include <string.h>

#include "scene/keys.h"

static void names(const char *const *n)
{
    for (int i = 0; n && n[i]; i++)
        printf("%s%s", i ? " " : "", n[i]);
}

static void table(const char *prefix, const lc_scene_key *fields, const char *const *skip)
{
    for (const lc_scene_key *f = fields; f->name; f++) {
        bool skipped = false;
        for (int i = 0; skip && skip[i]; i++)
            skipped = skipped || !strcmp(skip[i], f->name);
        if (skipped)
            continue;
        printf("%s%s\t", prefix, f->name);
        if (f->kind == LC_KEY_ENUM)
            names(f->names);
        printf("\n");
    }
}

int main(void)
{
    static const char *const sections[] = {"render", "world", "camera", "materials", "objects", NULL};
    static const char *const own[] = {"type", "primitive", NULL};
    static const char *const compat[] = {"2.49", "2.79", NULL};
    for (const lc_scene_key *f = lc_keys_top; f->name; f++) {
        bool section = false;
        for (int i = 0; sections[i]; i++)
            section = section || !strcmp(sections[i], f->name);
        if (!section) {
            printf("%s\t", f->name);
            if (!strcmp(f->name, "compat"))
                names(compat);
            printf("\n");
        }
    }
    table("render.", lc_keys_render, NULL);
    table("world.", lc_keys_world, NULL);
    table("camera.", lc_keys_camera, NULL);
    table("materials.@M.", lc_keys_material, NULL);
    table("objects.@O.", lc_keys_object, own);
    printf("objects.@O.type\t");
    names(lc_object_type_names);
    printf("\nobjects.@O.mesh.primitive\t");
    names(lc_primitive_names);
    printf("\n");
    table("objects.@O.mesh.", lc_keys_primitive, own);
    for (int i = 0; lc_any_mesh_keys[i]; i++)
        if (strcmp(lc_any_mesh_keys[i], "primitive") && strcmp(lc_any_mesh_keys[i], "vertices"))
            printf("objects.@O.mesh.%s\t\n", lc_any_mesh_keys[i]);
    table("objects.@O.lamp.", lc_keys_lamp, NULL);
    for (const lc_scene_key *f = lc_keys_curve; f->name; f++) {
        printf("objects.@O.lamp.falloff_curve.%s\t", f->name);
        if (!strcmp(f->name, "extend"))
            names(lc_extend_names);
        printf("\n");
    }
    return 0;
}
