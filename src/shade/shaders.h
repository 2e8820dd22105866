/* SPDX-License-Identifier: MIT */
/* BI's diffuse and specular shaders (shadeoutput.c), single precision.
 *
 * Vectors are unit vectors in the standard convention: n is the normal turned toward the
 * viewer, l points from the shading point to the lamp, v from the shading point to the eye.
 * BI negates all three (vn away from the viewer, lv lamp→point, view eye→point), which
 * leaves every dot product these shaders take unchanged (bi-lamp-model.md §0).
 * Pure functions; thread-safe. Tangent shading is not reproduced. */
#ifndef LC_SHADE_SHADERS_H
#define LC_SHADE_SHADERS_H

#include "core/vec.h"

/* BI's power function x^hard with its clamps (matches `spec`): 1 for x ≥ 1, 0 for x ≤ 0,
 * even powers built from max(x², 0.01), and the base zeroed below 0.001 after the x^32 and
 * x^128 steps. */
float lc_shade_spec(float x, int hard);

/* Oren-Nayar (matches `OrenNayar_Diff`); nl is the Lambert term n·l. */
float lc_shade_diffuse_oren_nayar(float nl, lc_vec3 n, lc_vec3 l, lc_vec3 v, float roughness);
/* Toon (matches `Toon_Diff`): 1 inside angle `size` of the normal, linear ramp over `smooth`. */
float lc_shade_diffuse_toon(lc_vec3 n, lc_vec3 l, float size, float smooth);
/* Minnaert (matches `Minnaert_Diff`); nl is n·l. */
float lc_shade_diffuse_minnaert(float nl, lc_vec3 n, lc_vec3 v, float darkness);
/* Fresnel (matches `Fresnel_Diff` → `fresnel_fac(lv, vn, factor, power)`). */
float lc_shade_diffuse_fresnel(lc_vec3 n, lc_vec3 l, float fresnel_factor, float fresnel);

/* Reduced Cook-Torrance (matches `CookTorr_Spec`): spec(n·h)/(0.1 + max(n·v, 0)). */
float lc_shade_specular_cooktorr(lc_vec3 n, lc_vec3 l, lc_vec3 v, int hard);
/* BI "Phong" (matches `Phong_Spec`): spec(n·h), with the half vector. */
float lc_shade_specular_phong(lc_vec3 n, lc_vec3 l, lc_vec3 v, int hard);
/* Blinn (matches `Blinn_Spec`); ior is `refrac`. */
float lc_shade_specular_blinn(lc_vec3 n, lc_vec3 l, lc_vec3 v, float ior, int hard);
/* Toon (matches `Toon_Spec`), on the angle between n and h. */
float lc_shade_specular_toon(lc_vec3 n, lc_vec3 l, lc_vec3 v, float size, float smooth);
/* Ward isotropic (matches `WardIso_Spec`); slope is `rms`. */
float lc_shade_specular_wardiso(lc_vec3 n, lc_vec3 l, lc_vec3 v, float slope);

#endif
