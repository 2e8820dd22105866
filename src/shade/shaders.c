/* SPDX-License-Identifier: MIT */
/* BI's shaders, reimplemented from the formulas of shadeoutput.c (2.49 = 2.79 apart from
 * float literals); bi-lamp-model.md §3. */
#include "shade/shaders.h"

#include <math.h>

#define LC_SHADE_PI 3.14159265358979323846f

/* saacos: acos clamped to its domain. */
static float safe_acos(float x)
{
    if (x <= -1.0f)
        return LC_SHADE_PI;
    if (x >= 1.0f)
        return 0.0f;
    return acosf(x);
}

/* h = normalize(l + v); zero when l = −v, as BI's normalize_v3. */
static lc_vec3 half_vector(lc_vec3 l, lc_vec3 v)
{
    return lc_v3_normalize(lc_v3_add(l, v));
}

float lc_shade_spec(float x, int hard)
{
    if (x >= 1.0f)
        return 1.0f;
    if (x <= 0.0f)
        return 0.0f;
    /* Square-and-multiply over the bits of hard; b holds x^(2^k). The base of the even
     * powers is clamped to 0.01 "to avoid FPE", so x < 0.1 gives more than x^hard. */
    float res = (hard & 1) ? x : 1.0f;
    float b = x * x;
    if (b < 0.01f)
        b = 0.01f;
    if (hard & 2)
        res *= b;
    b *= b;
    if (hard & 4)
        res *= b;
    b *= b;
    if (hard & 8)
        res *= b;
    b *= b;
    if (hard & 16)
        res *= b;
    b *= b;
    if (b < 0.001f) /* x^32 below 0.001 counts as 0 */
        b = 0.0f;
    if (hard & 32)
        res *= b;
    b *= b;
    if (hard & 64)
        res *= b;
    b *= b;
    if (hard & 128)
        res *= b;
    if (b < 0.001f) /* x^128 below 0.001 counts as 0 */
        b = 0.0f;
    if (hard & 256)
        res *= b * b;
    return res;
}

float lc_shade_diffuse_oren_nayar(float nl, lc_vec3 n, lc_vec3 l, lc_vec3 v, float roughness)
{
    /* i = nl·(A + B·max(0, cos(φl − φv))·sin α·tan(0.95 β)), α = max(θl, θv),
     * β = min(θl, θv), A = 1 − 0.5 σ²/(σ² + 0.33), B = 0.45 σ²/(σ² + 0.09). */
    float nv = lc_v3_dot(n, v);
    if (nv <= 0.0f)
        nv = 0.0f;
    float realnl = lc_v3_dot(n, l);
    if (realnl <= 0.0f || nl < 0.0f)
        return 0.0f;
    float lit_a = safe_acos(realnl);
    float view_a = safe_acos(nv);
    /* cos(φl − φv): l and v projected onto the tangent plane. */
    lc_vec3 lit_b = lc_v3_normalize(lc_v3_sub(l, lc_v3_scale(n, realnl)));
    lc_vec3 view_b = lc_v3_normalize(lc_v3_sub(v, lc_v3_scale(n, nv)));
    float t = lc_v3_dot(lit_b, view_b);
    if (t < 0.0f)
        t = 0.0f;
    float a = lit_a > view_a ? lit_a : view_a;
    float b = lit_a > view_a ? view_a : lit_a;
    float s2 = roughness * roughness;
    float big_a = 1.0f - 0.5f * (s2 / (s2 + 0.33f));
    float big_b = 0.45f * (s2 / (s2 + 0.09f));
    b *= 0.95f; /* BI keeps tan() finite */
    return nl * (big_a + big_b * t * sinf(a) * tanf(b));
}

/* The toon ramp on an angle: 1 below size, 0 from size + smooth (or smooth = 0),
 * 1 − (ang − size)/smooth between. */
static float toon_ramp(float ang, float size, float smooth)
{
    if (ang < size)
        return 1.0f;
    if (ang >= size + smooth || smooth == 0.0f)
        return 0.0f;
    return 1.0f - (ang - size) / smooth;
}

float lc_shade_diffuse_toon(lc_vec3 n, lc_vec3 l, float size, float smooth)
{
    return toon_ramp(safe_acos(lc_v3_dot(n, l)), size, smooth);
}

float lc_shade_diffuse_minnaert(float nl, lc_vec3 n, lc_vec3 v, float darkness)
{
    if (nl <= 0.0f)
        return 0.0f;
    float nv = lc_v3_dot(n, v);
    if (nv < 0.0f)
        nv = 0.0f;
    /* darkness ≤ 1: nl·max(nv·nl, 0.1)^(k − 1) ("real" Minnaert);
     * darkness > 1: nl·(1.001 − nv)^(k − 1) (the Nvidia variant). */
    if (darkness <= 1.0f) {
        float x = nv * nl;
        return nl * powf(x > 0.1f ? x : 0.1f, darkness - 1.0f);
    }
    return nl * powf(1.001f - nv, darkness - 1.0f);
}

float lc_shade_diffuse_fresnel(lc_vec3 n, lc_vec3 l, float fresnel_factor, float fresnel)
{
    /* fresnel_fac: 1 if the power is 0; else grad + (1 − grad)·(1 + |n·l|)^power, clamped
     * to [0, 1], with grad = the factor. Not gated by n·l. */
    if (fresnel == 0.0f)
        return 1.0f;
    float t1 = lc_v3_dot(n, l);
    float t2 = t1 > 0.0f ? 1.0f + t1 : 1.0f - t1;
    t2 = fresnel_factor + (1.0f - fresnel_factor) * powf(t2, fresnel);
    if (t2 < 0.0f)
        return 0.0f;
    if (t2 > 1.0f)
        return 1.0f;
    return t2;
}

float lc_shade_specular_cooktorr(lc_vec3 n, lc_vec3 l, lc_vec3 v, int hard)
{
    float nh = lc_v3_dot(n, half_vector(l, v));
    if (nh < 0.0f)
        return 0.0f;
    float nv = lc_v3_dot(n, v);
    if (nv < 0.0f)
        nv = 0.0f;
    return lc_shade_spec(nh, hard) / (0.1f + nv);
}

float lc_shade_specular_phong(lc_vec3 n, lc_vec3 l, lc_vec3 v, int hard)
{
    float nh = lc_v3_dot(n, half_vector(l, v));
    return nh > 0.0f ? lc_shade_spec(nh, hard) : 0.0f;
}

float lc_shade_specular_blinn(lc_vec3 n, lc_vec3 l, lc_vec3 v, float ior, int hard)
{
    if (ior < 1.0f || hard == 0)
        return 0.0f;
    /* Hardness → lobe width: sqrt(1/har) below 100, else 10/har (50 maps to ≈0.14). */
    float har = (float)hard;
    float width = har < 100.0f ? sqrtf(1.0f / har) : 10.0f / har;
    lc_vec3 h = half_vector(l, v);
    float nh = lc_v3_dot(n, h);
    if (nh < 0.0f)
        return 0.0f;
    float nv = lc_v3_dot(n, v);
    if (nv <= 0.01f)
        nv = 0.01f;
    float nl = lc_v3_dot(n, l);
    if (nl <= 0.01f)
        return 0.0f;
    float vh = lc_v3_dot(v, h);
    if (vh <= 0.0f)
        vh = 0.01f;
    /* Geometric term: the strict minimum of {1, 2·nh·nv/vh, 2·nh·nl/vh}; a tie gives 0. */
    float a = 1.0f, b = 2.0f * nh * nv / vh, c = 2.0f * nh * nl / vh;
    float g = 0.0f;
    if (a < b && a < c)
        g = a;
    else if (b < a && b < c)
        g = b;
    else if (c < a && c < b)
        g = c;
    /* Fresnel with p = sqrt(ior² + vh² − 1):
     * F = (p − vh)²/(p + vh)² · (1 + (vh(p + vh) − 1)²/(vh(p − vh) + 1)²). */
    float p = sqrtf(ior * ior + vh * vh - 1.0f);
    float q1 = vh * (p + vh) - 1.0f, q2 = vh * (p - vh) + 1.0f;
    float f = ((p - vh) * (p - vh)) / ((p + vh) * (p + vh)) * (1.0f + (q1 * q1) / (q2 * q2));
    float ang = safe_acos(nh);
    /* Gaussian in the half-angle: exp(−ang²/(2·width²)). */
    float i = f * g * expf(-(ang * ang) / (2.0f * width * width));
    return i < 0.0f ? 0.0f : i;
}

float lc_shade_specular_toon(lc_vec3 n, lc_vec3 l, lc_vec3 v, float size, float smooth)
{
    return toon_ramp(safe_acos(lc_v3_dot(n, half_vector(l, v))), size, smooth);
}

float lc_shade_specular_wardiso(lc_vec3 n, lc_vec3 l, lc_vec3 v, float slope)
{
    /* i = nl · exp(−tan²δ/α²)/(4π α² sqrt(nv·nl)), δ = angle(n, h), α = max(rms, 0.001);
     * non-positive cosines are replaced by 0.001. */
    float nh = lc_v3_dot(n, half_vector(l, v));
    if (nh <= 0.0f)
        nh = 0.001f;
    float nv = lc_v3_dot(n, v);
    if (nv <= 0.0f)
        nv = 0.001f;
    float nl = lc_v3_dot(n, l);
    if (nl <= 0.0f)
        nl = 0.001f;
    float tan_d = tanf(safe_acos(nh));
    float alpha = slope > 0.001f ? slope : 0.001f;
    float a2 = alpha * alpha;
    return nl * (1.0f / (4.0f * LC_SHADE_PI * a2)) * (expf(-(tan_d * tan_d) / a2) / sqrtf(nv * nl));
}
