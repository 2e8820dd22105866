/* SPDX-License-Identifier: MIT */
/* Lucerna — BI materials (scene-format.md §6). Plain value struct. */
#ifndef LUCERNA_MATERIAL_H
#define LUCERNA_MATERIAL_H

#include <stdbool.h>

#include "lucerna/lamp.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Everything this header declares is the library's exported API (-fvisibility=hidden
 * hides the rest; tests/abi/lucerna.symbols lists what is exported). */
#if defined(__GNUC__)
#pragma GCC visibility push(default)
#endif

/* Values are Blender's DNA `diff_shader` / `spec_shader`. */
typedef enum lc_diffuse_shader {
    LC_DIFFUSE_LAMBERT = 0,
    LC_DIFFUSE_OREN_NAYAR = 1,
    LC_DIFFUSE_TOON = 2,
    LC_DIFFUSE_MINNAERT = 3,
    LC_DIFFUSE_FRESNEL = 4
} lc_diffuse_shader;

typedef enum lc_specular_shader {
    LC_SPECULAR_COOKTORR = 0,
    LC_SPECULAR_PHONG = 1,
    LC_SPECULAR_BLINN = 2,
    LC_SPECULAR_TOON = 3,
    LC_SPECULAR_WARDISO = 4
} lc_specular_shader;

typedef struct lc_material {
    float diffuse_color[3];
    float diffuse_intensity;          /* BI `ref` */
    lc_diffuse_shader diffuse_shader;
    float roughness;                  /* Oren-Nayar */
    float diffuse_toon_size, diffuse_toon_smooth;
    float darkness;                   /* Minnaert */
    float diffuse_fresnel, diffuse_fresnel_factor;
    float specular_color[3];
    float specular_intensity;         /* BI `spec` */
    int specular_hardness;            /* BI `har`, 1 … 511 */
    lc_specular_shader specular_shader;
    float specular_ior;               /* Blinn `refrac` */
    float specular_toon_size, specular_toon_smooth;
    float specular_slope;             /* WardIso `rms` */
    float ambient;                    /* BI `amb` */
    float emit;
    bool use_shadeless;
    bool use_shadows;                 /* MA_SHADOW: receives shadows */
    bool use_cast_shadows;            /* MA_CASTSHADOW */
    bool use_ray_shadow_bias;         /* MA_RAYBIAS: terminator correction */
    bool use_full_oversampling;       /* R_FULL_OSA */
} lc_material;

/* A new material of that release (2.49 init_material, 2.79 BKE_material_init). */
void lc_material_init(lc_material *material, lc_compat compat);

#if defined(__GNUC__)
#pragma GCC visibility pop
#endif

#ifdef __cplusplus
}
#endif
#endif
