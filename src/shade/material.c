/* SPDX-License-Identifier: MIT */
/* BI material defaults (scene-format.md §6, bi-lamp-model.md §8 "Default material"). */
#include "lucerna/material.h"

#include <string.h>

void lc_material_init(lc_material *material, lc_compat compat)
{
    memset(material, 0, sizeof *material);
    /* 2.49 init_material and 2.79 BKE_material_init agree except for `amb`. */
    for (int c = 0; c < 3; c++) {
        material->diffuse_color[c] = 0.8f;
        material->specular_color[c] = 1.0f;
    }
    material->diffuse_intensity = 0.8f;
    material->diffuse_shader = LC_DIFFUSE_LAMBERT;
    material->roughness = 0.5f;
    /* DNA param[0..3] = 0.5, 0.1, 0.5, 0.1: the toon size/smooth pairs; the diffuse
     * Fresnel factor and power share param[0] and param[1] in Blender. */
    material->diffuse_toon_size = 0.5f;
    material->diffuse_toon_smooth = 0.1f;
    material->darkness = 1.0f;
    material->diffuse_fresnel = 0.1f;
    material->diffuse_fresnel_factor = 0.5f;
    material->specular_intensity = 0.5f;
    material->specular_hardness = 50;
    material->specular_shader = LC_SPECULAR_COOKTORR;
    material->specular_ior = 4.0f;
    material->specular_toon_size = 0.5f;
    material->specular_toon_smooth = 0.1f;
    material->specular_slope = 0.1f;
    material->ambient = compat == LC_COMPAT_279 ? 1.0f : 0.5f;
    material->emit = 0.0f;
    material->use_shadeless = false;
    material->use_shadows = true;
    material->use_cast_shadows = true;
    material->use_ray_shadow_bias = true;
    material->use_full_oversampling = false;
}
