/* SPDX-License-Identifier: MIT */
/* BI's lamp loop for point lamps (matches `shade_lamp_loop` / `shade_one_light`,
 * bi-lamp-model.md §2–§3). Single precision, as BI computed. */
#include "shade/shade.h"

#include <string.h>

#include "shade/shaders.h"

void lc_shade_lamp_prepare(lc_shade_lamp *lamp, const lc_lamp *source, lc_vec3 position,
                           uint32_t layers)
{
    lamp->position = position;
    lamp->lamp = source;
    lc_lamp_shading_color(source, lamp->color);
    lamp->layers = layers;
}

/* add_render_lamp clears LA_SHAD_RAY when scene raytracing is off. */
static bool has_ray_shadow(const lc_shade_input *in, const lc_lamp *lamp)
{
    return lamp->shadow_method == LC_SHADOW_RAY && in->use_raytrace;
}

static float diffuse_shader(const lc_material *mat, float inp, lc_vec3 n, lc_vec3 l, lc_vec3 v)
{
    switch (mat->diffuse_shader) {
    case LC_DIFFUSE_OREN_NAYAR:
        return lc_shade_diffuse_oren_nayar(inp, n, l, v, mat->roughness);
    case LC_DIFFUSE_TOON:
        return lc_shade_diffuse_toon(n, l, mat->diffuse_toon_size, mat->diffuse_toon_smooth);
    case LC_DIFFUSE_MINNAERT:
        return lc_shade_diffuse_minnaert(inp, n, v, mat->darkness);
    case LC_DIFFUSE_FRESNEL:
        return lc_shade_diffuse_fresnel(n, l, mat->diffuse_fresnel_factor, mat->diffuse_fresnel);
    case LC_DIFFUSE_LAMBERT:
        break;
    }
    return inp;
}

static float specular_shader(const lc_material *mat, lc_vec3 n, lc_vec3 l, lc_vec3 v)
{
    int har = mat->specular_hardness;
    switch (mat->specular_shader) {
    case LC_SPECULAR_PHONG:
        return lc_shade_specular_phong(n, l, v, har);
    case LC_SPECULAR_BLINN:
        return lc_shade_specular_blinn(n, l, v, mat->specular_ior, har);
    case LC_SPECULAR_TOON:
        return lc_shade_specular_toon(n, l, v, mat->specular_toon_size, mat->specular_toon_smooth);
    case LC_SPECULAR_WARDISO:
        return lc_shade_specular_wardiso(n, l, v, mat->specular_slope);
    case LC_SPECULAR_COOKTORR:
        break;
    }
    return lc_shade_specular_cooktorr(n, l, v, har);
}

/* Accumulates one lamp into out->diff, out->shad and out->spec (`shade_one_light`). */
static void shade_one_light(const lc_shade_input *in, const lc_shade_lamp *sl, int index,
                            lc_shade_light_fraction_fn light_fraction, void *ctx,
                            lc_shade_result *out)
{
    const lc_material *mat = in->material;
    const lc_lamp *lamp = sl->lamp;
    const float *matcol = mat->diffuse_color;
    const float *speccol = mat->specular_color;
    const float *lacol = sl->color;
    const float *shdw = lamp->shadow_color;

    float energy = lc_lamp_signed_energy(lamp);
    if (energy == 0.0f)
        return;
    /* Only-shadow lamps leave shadow-less materials (and shadow-less scenes) alone. */
    if (lamp->use_only_shadow && (!mat->use_shadows || !in->use_shadows))
        return;
    /* Black lamps are skipped; a negative lamp has a negative sum and is kept. */
    if (lacol[0] + lacol[1] + lacol[2] == 0.0f)
        return;

    lc_vec3 to_lamp = lc_v3_sub(sl->position, in->position);
    float visifac = lc_lamp_visibility(lamp, in->compat, lc_v3_length(to_lamp));
    if (visifac == 0.0f) /* includes the ≤ 0.001 cut-off: no light, no shadow ray */
        return;

    lc_vec3 n = in->normal, v = in->to_eye, l = lc_v3_normalize(to_lamp);
    float inp = lc_v3_dot(n, l);
    bool ray_shadow = has_ray_shadow(in, lamp);
    bool receives = in->use_shadows && mat->use_shadows;

    /* Terminator correction: on smooth faces with ray shadows, n·l is remapped from
     * [t, 1] to [0, 1] through phongcorr = (inp − t)/(inp·(1 − t)), t = ob->smoothresh.
     * (The `sbias` case is absent: our materials have sbias = 0.) */
    float phongcorr = 1.0f;
    if (receives && mat->use_ray_shadow_bias && ray_shadow && in->smooth) {
        float t = in->smooth_threshold;
        phongcorr = inp > t ? (inp - t) / (inp * (1.0f - t)) : 0.0f;
    }

    /* No Diffuse still evaluates the shadow and the specular. */
    float is = lamp->use_diffuse ? diffuse_shader(mat, inp, n, l, v) : 0.0f;
    float i = is * phongcorr;
    if (i > 0.0f)
        i *= visifac * mat->diffuse_intensity;
    float i_noshad = i;

    /* The specular shader's value, when the specular below runs at all for some shadow. */
    bool spec_on = mat->specular_intensity != 0.0f && lamp->use_specular && !lamp->use_only_shadow &&
                   phongcorr > 0.0f;
    float spec_value = spec_on ? specular_shader(mat, n, l, v) : 0.0f;

    float shadfac = 1.0f;
    /* Unused shadow: with i ≤ 0 (or NaN) i·shadfac adds no diffuse light, no shadow colour
     * (i_noshad ≤ i·shadfac) and no Only Shadow term, whatever shadfac in [0, 1]; with a zero
     * specular value the specular adds ±0. So shadfac = 1 gives the same bits. */
    bool unused = in->skip_unused_shadows && !(i > 0.0f) && spec_value == 0.0f;
    if (receives && ray_shadow && unused)
        out->shadows_unused++;
    if (receives && ray_shadow && !unused) {
        /* Computed even where i ≤ 0: the specular may still need it. */
        shadfac = light_fraction ? light_fraction(ctx, index, sl, in) : 1.0f;
        if (lamp->use_only_shadow && i > 0.0f) {
            /* Only Shadow subtracts S = i·energy·(1 − shadow), tinted by the shadow colour;
             * the lamp colour is not used. 2.79 (up:650f1d0a) skips the specular part for
             * No Specular lamps; 2.49 always subtracts it. */
            float s = i * energy * (1.0f - shadfac);
            bool sub_spec = in->compat == LC_COMPAT_249 || lamp->use_specular;
            for (int c = 0; c < 3; c++) {
                out->shad[c] -= s * matcol[c] * (1.0f - shdw[c]);
                if (sub_spec)
                    out->spec[c] -= s * speccol[c] * (1.0f - shdw[c]);
            }
            return;
        }
        i *= shadfac;
    }

    if (lamp->use_diffuse) {
        bool tinted = shdw[0] != 0.0f || shdw[1] != 0.0f || shdw[2] != 0.0f;
        for (int c = 0; c < 3; c++) {
            if (i > 0.0f)
                out->shad[c] += i * lacol[c] * matcol[c];
            /* The shadow colour lights the shadowed fraction (add_to_diffuse). */
            if (i_noshad > i && tinted)
                out->shad[c] += shdw[c] * (i_noshad - i) * lacol[c] * matcol[c];
            if (i_noshad > 0.0f)
                out->diff[c] += i_noshad * lacol[c] * matcol[c];
        }
    }

    /* Specular: no refl and no n·l gate; only phongcorr and the shader's own n·h test. */
    shadfac *= phongcorr;
    if (shadfac > 0.0f && mat->specular_intensity != 0.0f && lamp->use_specular &&
        !lamp->use_only_shadow) {
        float t = shadfac * mat->specular_intensity * visifac *
                  (spec_on ? spec_value : specular_shader(mat, n, l, v));
        for (int c = 0; c < 3; c++)
            out->spec[c] += t * lacol[c] * speccol[c];
    }
}

void lc_shade_sample(const lc_shade_input *input, const lc_shade_lamp *lamps, int count,
                     lc_shade_light_fraction_fn light_fraction, void *ctx, lc_shade_result *out)
{
    const lc_material *mat = input->material;
    const float *col = mat->diffuse_color;
    memset(out, 0, sizeof *out);

    if (mat->use_shadeless) {
        for (int c = 0; c < 3; c++)
            out->combined[c] = col[c];
        return;
    }

    bool old = input->compat == LC_COMPAT_249;
    for (int c = 0; c < 3; c++) {
        out->emit[c] = col[c] * mat->emit;
        /* 2.49 starts diff and shad at emit, so negative light can cancel it before the
         * clamp; 2.79 adds emit after the clamp. */
        if (old)
            out->diff[c] = out->shad[c] = out->emit[c];
    }

    for (int k = 0; k < count; k++) {
        const lc_shade_lamp *sl = &lamps[k];
        if (sl->lamp->use_own_layer && (sl->layers & input->object_layers) == 0)
            continue;
        if ((sl->layers & input->render_layers) == 0)
            continue;
        shade_one_light(input, sl, k, light_fraction, ctx, out);
    }

    for (int c = 0; c < 3; c++) {
        /* Negative and only-shadow light never drive shad or spec below 0. */
        if (out->spec[c] < 0.0f)
            out->spec[c] = 0.0f;
        if (out->shad[c] < 0.0f)
            out->shad[c] = 0.0f;
        out->ambient[c] = mat->ambient * input->world_ambient[c];
        out->combined[c] = out->shad[c] + out->ambient[c] + (old ? 0.0f : out->emit[c]) + out->spec[c];
    }
}
