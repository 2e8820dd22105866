/* SPDX-License-Identifier: MIT */
/* BI's lamp loop for point lamps (matches `shade_lamp_loop` / `shade_one_light`,
 * bi-lamp-model.md §2–§3). Single precision, as BI computed. */
#include "shade/shade.h"

#include <string.h>

#include "lamp/area.h"
#include "shade/shaders.h"

void lc_shade_lamp_prepare(lc_shade_lamp *lamp, const lc_lamp *source, lc_vec3 position,
                           uint32_t layers)
{
    memset(lamp, 0, sizeof *lamp);
    lamp->position = position;
    lamp->lamp = source;
    lc_lamp_shading_color(source, lamp->color);
    lamp->layers = layers;
    lc_mat4 m = lc_mat4_identity();
    m.m[3][0] = position.x, m.m[3][1] = position.y, m.m[3][2] = position.z;
    lc_shade_lamp_orient(lamp, &m);
}

void lc_shade_lamp_orient(lc_shade_lamp *lamp, const lc_mat4 *w)
{
    const float (*m)[4] = w->m;
    lamp->axis_x = lc_v3(m[0][0], m[0][1], m[0][2]);
    lamp->axis_y = lc_v3(m[1][0], m[1][1], m[1][2]);
    lc_vec3 z = lc_v3(m[2][0], m[2][1], m[2][2]);
    lamp->axis = lc_v3_neg(lc_v3_normalize(z));
    /* imat = M⁻¹ (adjugate / determinant), then each column normalised (add_render_lamp's
     * spot branch). a[r][c] = M's row r, column c. */
    float a[3][3];
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++)
            a[r][c] = m[c][r];
    float inv[3][3];
    inv[0][0] = a[1][1] * a[2][2] - a[1][2] * a[2][1];
    inv[0][1] = a[0][2] * a[2][1] - a[0][1] * a[2][2];
    inv[0][2] = a[0][1] * a[1][2] - a[0][2] * a[1][1];
    inv[1][0] = a[1][2] * a[2][0] - a[1][0] * a[2][2];
    inv[1][1] = a[0][0] * a[2][2] - a[0][2] * a[2][0];
    inv[1][2] = a[0][2] * a[1][0] - a[0][0] * a[1][2];
    inv[2][0] = a[1][0] * a[2][1] - a[1][1] * a[2][0];
    inv[2][1] = a[0][1] * a[2][0] - a[0][0] * a[2][1];
    inv[2][2] = a[0][0] * a[1][1] - a[0][1] * a[1][0];
    float det = a[0][0] * inv[0][0] + a[0][1] * inv[1][0] + a[0][2] * inv[2][0];
    for (int c = 0; c < 3; c++) {
        float len = 0.0f;
        for (int r = 0; r < 3; r++) {
            inv[r][c] = det != 0.0f ? inv[r][c] / det : 0.0f;
            len += inv[r][c] * inv[r][c];
        }
        len = sqrtf(len);
        for (int r = 0; r < 3; r++)
            lamp->imat[r][c] = len > 0.0f ? inv[r][c] / len : 0.0f;
    }
}

float lc_shade_lamp_visibility(const lc_shade_lamp *sl, lc_compat compat, lc_vec3 p,
                               lc_vec3 *to_lamp)
{
    const lc_lamp *lamp = sl->lamp;
    if (lamp->type == LC_LAMP_SUN || lamp->type == LC_LAMP_HEMI) {
        *to_lamp = lc_v3_neg(sl->axis);
        return 1.0f; /* no falloff, no Sphere, no cut-off */
    }
    lc_vec3 d = lc_v3_sub(sl->position, p);
    *to_lamp = lc_v3_normalize(d);
    if (lamp->type == LC_LAMP_AREA)
        return 1.0f; /* the distance behaviour is all in the form factor */
    if (lamp->type != LC_LAMP_SPOT)
        return lc_lamp_visibility(lamp, compat, lc_v3_length(d));
    lc_vec3 lv = lc_v3_neg(*to_lamp); /* lamp → point */
    float c;
    if (lamp->use_square) {
        if (lc_v3_dot(lv, sl->axis) > 0.0f) {
            const float (*im)[3] = sl->imat;
            float qx = im[0][0] * lv.x + im[0][1] * lv.y + im[0][2] * lv.z;
            float qy = im[1][0] * lv.x + im[1][1] * lv.y + im[1][2] * lv.z;
            float qz = im[2][0] * lv.x + im[2][1] * lv.y + im[2][2] * lv.z;
            c = lc_lamp_spot_square_cosine(qx, qy, qz);
        } else {
            c = 0.0f;
        }
    } else {
        c = lc_v3_dot(lv, sl->axis);
    }
    return lc_lamp_spot_visibility(lamp, compat, lc_v3_length(d), c);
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

    lc_vec3 n = in->normal, v = in->to_eye, l;
    float visifac = lc_shade_lamp_visibility(sl, in->compat, in->position, &l);
    if (visifac == 0.0f) /* includes the ≤ 0.001 cut-off and the spot cone: no light, no shadow ray */
        return;

    float inp = lc_v3_dot(n, l);
    const lc_lamp_type type = lamp->type;
    if (type == LC_LAMP_HEMI) {
        /* Hemi (bi-lamp-types.md §4.2): its own diffuse 0.5·N·L + 0.5 whatever the shader, no
         * terminator fix, never a shadow; its own specular, ungated by N·L. */
        float is = lamp->use_diffuse ? 0.5f * inp + 0.5f : 0.0f;
        float i = is > 0.0f ? is * mat->diffuse_intensity : is;
        if (lamp->use_diffuse && i > 0.0f) {
            for (int c = 0; c < 3; c++) {
                out->shad[c] += i * lacol[c] * matcol[c];
                out->diff[c] += i * lacol[c] * matcol[c];
            }
        }
        if (mat->specular_intensity != 0.0f && lamp->use_specular && !lamp->use_only_shadow) {
            lc_vec3 h = lc_v3_normalize(lc_v3_add(l, v));
            float t = 0.5f * lc_v3_dot(n, h) + 0.5f;
            float sp = mat->specular_intensity * lc_shade_spec(t, mat->specular_hardness);
            for (int c = 0; c < 3; c++)
                out->spec[c] += sp * lacol[c] * speccol[c];
        }
        return;
    }
    bool ray_shadow = has_ray_shadow(in, lamp);
    bool receives = in->use_shadows && mat->use_shadows;

    /* Terminator correction: on smooth faces with ray shadows, n·l is remapped from
     * [t, 1] to [0, 1] through phongcorr = (inp − t)/(inp·(1 − t)), t = ob->smoothresh.
     * (The `sbias` case is absent: our materials have sbias = 0.) Area lamps skip it. */
    float phongcorr = 1.0f;
    if (type != LC_LAMP_AREA && receives && mat->use_ray_shadow_bias && ray_shadow && in->smooth) {
        float t = in->smooth_threshold;
        phongcorr = inp > t ? (inp - t) / (inp * (1.0f - t)) : 0.0f;
    }

    /* Area lamps: inp becomes the form factor E, but only with diffuse on (the No Diffuse
     * trap: the specular is then scaled by the plain N·L to the centre). */
    if (type == LC_LAMP_AREA && lamp->use_diffuse)
        inp = sl->area ? lc_area_energy(sl->area, in->position, n) : 0.0f;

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
        float sf = spec_on ? spec_value : specular_shader(mat, n, l, v);
        if (type == LC_LAMP_AREA)
            sf *= inp; /* "area lamp correction": E, or N·L with No Diffuse */
        float t = shadfac * mat->specular_intensity * visifac * sf;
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
