/* SPDX-License-Identifier: MIT */
/* The BI point lamp: defaults and the distance factor of lamp_get_visibility.
 * Single precision throughout, as BI computed (bi-lamp-model.md §1, §2, §6). */
#include "lucerna/lamp.h"

#include <math.h>
#include <string.h>

void lc_lamp_init(lc_lamp *lamp, lc_compat compat)
{
    memset(lamp, 0, sizeof *lamp);
    lamp->type = LC_LAMP_POINT;
    lamp->color[0] = lamp->color[1] = lamp->color[2] = 1.0f;
    lamp->energy = 1.0f;
    /* 2.49 add_lamp: dist 20, Inverse Linear, area_size 1.0;
     * 2.79 BKE_lamp_init: dist 25, Inverse Square, area_size 0.1. */
    lamp->distance = compat == LC_COMPAT_279 ? 25.0f : 20.0f;
    lamp->falloff_type = compat == LC_COMPAT_279 ? LC_FALLOFF_INVERSE_SQUARE : LC_FALLOFF_INVERSE_LINEAR;
    lamp->linear_attenuation = 0.0f;
    lamp->quadratic_attenuation = 1.0f;
    lamp->constant_coefficient = 1.0f;
    lamp->linear_coefficient = 0.0f;
    lamp->quadratic_coefficient = 0.0f;
    lc_curve_init_default(&lamp->falloff_curve);
    lamp->use_diffuse = true;
    lamp->use_specular = true;
    /* mode = LA_SHAD_BUF only: a new point lamp casts no ray shadow. */
    lamp->shadow_method = LC_SHADOW_NONE;
    lamp->shadow_ray_sample_method = LC_SHADOW_ADAPTIVE_QMC;
    lamp->shadow_ray_samples = 1;
    lamp->shadow_soft_size = compat == LC_COMPAT_279 ? 0.1f : 1.0f;
    lamp->shadow_adaptive_threshold = 0.001f;
}

float lc_lamp_signed_energy(const lc_lamp *lamp)
{
    return lamp->use_negative ? -lamp->energy : lamp->energy;
}

void lc_lamp_shading_color(const lc_lamp *lamp, float out_rgb[3])
{
    /* add_render_lamp: lar->r = energy · la->r, with energy already negated by LA_NEG. */
    float e = lc_lamp_signed_energy(lamp);
    for (int c = 0; c < 3; c++)
        out_rgb[c] = e * lamp->color[c];
}

/* The falloff switch of lamp_get_visibility, before the Sphere clip. */
static float falloff_factor(const lc_lamp *lamp, lc_compat compat, float r)
{
    const float dist = lamp->distance;
    switch (lamp->falloff_type) {
    case LC_FALLOFF_CONSTANT:
        return 1.0f;
    case LC_FALLOFF_INVERSE_LINEAR:
        return dist / (dist + r);
    case LC_FALLOFF_INVERSE_SQUARE:
        /* D / (D + r²): BI's "Inverse Square", not D² / (D² + r²) (up:90daa8f8). */
        return dist / (dist + r * r);
    case LC_FALLOFF_CUSTOM_CURVE:
        return lc_curve_evaluate(&lamp->falloff_curve, compat, r / dist);
    case LC_FALLOFF_LINEAR_QUADRATIC_WEIGHTED: {
        /* Each slider contributes only when > 0; both 0 leaves a constant 1. */
        float v = 1.0f;
        if (lamp->linear_attenuation > 0.0f)
            v = dist / (dist + lamp->linear_attenuation * r);
        if (lamp->quadratic_attenuation > 0.0f) {
            /* Dist above ~1.8e19 overflows D² to inf and inf / inf is NaN (so no light);
             * the factor's limit there is 1. */
            float distkw = dist * dist;
            if (!isinf(distkw))
                v *= distkw / (distkw + lamp->quadratic_attenuation * r * r);
        }
        return v;
    }
    case LC_FALLOFF_INVERSE_COEFFICIENTS: {
        float den = lamp->constant_coefficient + lamp->linear_coefficient * r +
                    lamp->quadratic_coefficient * r * r;
        return den > 0.0f ? 1.0f / den : 0.0f;
    }
    }
    return 0.0f;
}

float lc_lamp_visibility(const lc_lamp *lamp, lc_compat compat, float r)
{
    float visifac = falloff_factor(lamp, compat, r);
    if (lamp->use_sphere) {
        float t = lamp->distance - r;
        visifac = t <= 0.0f ? 0.0f : visifac * (t / lamp->distance);
    }
    /* A degenerate Dist (0/0 at r = 0) has no defined value in BI; give no light rather
     * than a NaN that would poison the image. */
    if (!(visifac == visifac))
        return 0.0f;
    /* up:6be47426: tiny factors are cut to 0, so the caller skips the lamp entirely. */
    if (visifac <= 0.001f)
        return 0.0f;
    return visifac;
}
