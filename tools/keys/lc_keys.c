/* SPDX-License-Identifier: MIT */
/* Prints every --set key of a scene from the loader's field tables (src/scene/fields.h), one
 * a line: the key (@O and @M stand for an object and a material name), a tab, and for enum
 * keys their names separated by spaces. scripts/gen-completion.py builds the bash
 * completion from it; not installed. */
#include <stdio.h>
#include <string.h>

#include "scene/fields.h"

static void names(const char *const *n)
{
    for (int i = 0; n && n[i]; i++)
        printf("%s%s", i ? " " : "", n[i]);
}

static void table(const char *prefix, const lc_field *fields, const char *const *skip)
{
    for (const lc_field *f = fields; f->name; f++) {
        bool skipped = false;
        for (int i = 0; skip && skip[i]; i++)
            skipped = skipped || !strcmp(skip[i], f->name);
        if (skipped)
            continue;
        printf("%s%s\t", prefix, f->name);
        if (f->kind == LC_FIELD_ENUM)
            names(f->names);
        printf("\n");
    }
}

int main(void)
{
    static const char *const sections[] = {"render", "world", "camera", "materials", "objects", NULL};
    static const char *const own[] = {"type", "primitive", NULL};
    static const char *const compat[] = {"2.49", "2.79", NULL};
    for (const lc_field *f = lc_top_fields; f->name; f++) {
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
    table("render.", lc_render_fields, NULL);
    table("world.", lc_world_fields, NULL);
    table("camera.", lc_camera_fields, NULL);
    table("materials.@M.", lc_material_fields, NULL);
    table("objects.@O.", lc_object_fields, own);
    printf("objects.@O.type\t");
    names(lc_object_type_names);
    printf("\nobjects.@O.mesh.primitive\t");
    names(lc_primitive_names);
    printf("\n");
    table("objects.@O.mesh.", lc_primitive_fields, own);
    for (int i = 0; lc_any_mesh_keys[i]; i++)
        if (strcmp(lc_any_mesh_keys[i], "primitive") && strcmp(lc_any_mesh_keys[i], "vertices"))
            printf("objects.@O.mesh.%s\t\n", lc_any_mesh_keys[i]);
    table("objects.@O.lamp.", lc_lamp_fields, NULL);
    for (const lc_field *f = lc_curve_fields; f->name; f++) {
        printf("objects.@O.lamp.falloff_curve.%s\t", f->name);
        if (!strcmp(f->name, "extend"))
            names(lc_extend_names);
        printf("\n");
    }
    return 0;
}
