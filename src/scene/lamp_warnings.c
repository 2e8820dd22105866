/* SPDX-License-Identifier: MIT */
/* What a scene asks for that Lucerna does not render, one line per lamp (lucerna render and
 * info print them). */
#include <stdio.h>
#include <string.h>

#include "lamp/shadow.h"
#include "lucerna/scene.h"
#include "scene/scene.h"

static size_t lc_append(char *buf, size_t size, size_t o, const char *text)
{
    int n = snprintf(buf + (o < size ? o : size), o < size ? size - o : 0, "%s", text);
    return o + (n > 0 ? (size_t)n : 0);
}

int lc_scene_warnings(const lc_scene *scene, char *buf, size_t size)
{
    int count = 0;
    size_t o = 0;
    if (buf && size)
        buf[0] = '\0';
    uint32_t osa = scene->render.use_antialiasing ? (uint32_t)scene->render.antialiasing_samples : 0;
    for (int i = 0; i < scene->object_count; i++) {
        const lc_object *obj = &scene->objects[i];
        if (obj->type != LC_OBJECT_LAMP)
            continue;
        const lc_lamp *l = &obj->lamp;
        char what[640] = "";
        size_t w = 0;
        if (l->type == LC_LAMP_SPOT && l->shadow_method == LC_SHADOW_BUFFER)
            w = lc_append(what, sizeof what, w, "; BUFFER_SHADOW is not rendered (ray shadows only): the spot casts no shadow");
        if (l->type == LC_LAMP_SPOT && l->use_halo)
            w = lc_append(what, sizeof what, w, "; the spot halo (use_halo) is not rendered");
        if (l->type == LC_LAMP_AREA && (l->shadow_soft_size == 0.0f ||
                                        (l->shape == LC_AREA_RECTANGLE && l->size_y == 0.0f)))
            w = lc_append(what, sizeof what, w, "; size 0 makes BI's form factor 0·inf (NaN): Lucerna gives no diffuse light");
        if (l->type == LC_LAMP_AREA && l->shadow_method == LC_SHADOW_RAY &&
            l->shadow_ray_sample_method == LC_SHADOW_CONSTANT_JITTERED &&
            lc_shadow_jitter_can_be_undefined((uint32_t)lc_lamp_total_samples(l), osa))
            w = lc_append(what, sizeof what, w, "; Constant Jittered with fewer samples than OSA: "
                                                "where BI traces no ray (0/0, NaN) Lucerna counts the point as lit");
        if (w == 0)
            continue;
        char line[800];
        snprintf(line, sizeof line, "lamp \"%s\": %s\n", obj->name, what + 2);
        if (buf)
            o = lc_append(buf, size, o, line);
        count++;
    }
    return count;
}
