/* SPDX-License-Identifier: MIT */
/* The panel's view of the lamp keys (lamp_schema.h). Labels, order, ranges and steps are
 * Blender's: 2.49 buttons_shading.c (lamp_panel_lamp, lamp_panel_spot), 2.79
 * properties_data_lamp.py and rna_lamp.c, as summarised in the lamp-panel research notes
 * §2. Hard ranges are the validator's (lamp_keys.c). */
#include "scene/lamp_schema.h"

#include <float.h>
#include <math.h>
#include <string.h>

#define OFF(f) offsetof(lc_lamp, f)
#define INF HUGE_VAL
#define RAY "shadow_method=RAY_SHADOW"


#define P LC_WIDGET_NUMBER
#define S LC_WIDGET_SLIDER
#define T LC_WIDGET_TOGGLE
#define M LC_WIDGET_MENU
#define R LC_WIDGET_ROW
#define C LC_WIDGET_COLOR
#define K LC_WIDGET_CURVE

static const lc_lamp_ui_field fields[] = {
    {"type", LC_UI_ENUM, OFF(type), 0, 0, false, 0, "The lamp type",
     {{"Lamp", "Preview", 0, R, false, 0, 0, 0, 0, NULL},
      {"Type", "Lamp", 0, R, false, 0, 0, 0, 0, NULL}}},
    {"color", LC_UI_COLOR, OFF(color), 0, INF, false, 0, "The lamp colour (linear RGB)",
     {{"Color", "Lamp", 9, C, false, 0, 1, 0.01, 3, NULL},
      {"Color", "Lamp", 1, C, false, 0, 1, 0.1, 3, NULL}}},
    {"energy", LC_UI_FLOAT, OFF(energy), 0, INF, false, 0, "The intensity of the light",
     {{"Energy", "Lamp", 8, S, false, 0, 10, 0.01, 3, NULL},
      {"Energy", "Lamp", 2, P, false, 0, 10, 0.01, 3, NULL}}},
    {"distance", LC_UI_FLOAT, OFF(distance), 0, INF, true, 0,
     "Where the light falls to half (Inverse Linear); the curve's x = 1; the Sphere's radius",
     {{"Dist", "Lamp", 1, P, false, 0.01, 5000, 1.0, 2, NULL},
      {"Distance", "Lamp", 4, P, false, 0.01, 1000, 0.1, 3, NULL}}},
    {"falloff_type", LC_UI_ENUM, OFF(falloff_type), 0, 0, false, 0, "How the light falls off with distance",
     {{"Falloff", "Lamp", 2, M, false, 0, 0, 0, 0, NULL},
      {"Falloff", "Lamp", 3, M, false, 0, 0, 0, 0, NULL}}},
    {"linear_attenuation", LC_UI_FLOAT, OFF(linear_attenuation), 0, 1, false, 0, "Lin/Quad Weighted: the linear part",
     {{"Linear", "Lamp", 10, S, false, 0, 1, 0.1, 3, "falloff_type=LINEAR_QUADRATIC_WEIGHTED"},
      {"Linear", "Lamp", 5, S, false, 0, 1, 0.1, 3, "falloff_type=LINEAR_QUADRATIC_WEIGHTED"}}},
    {"quadratic_attenuation", LC_UI_FLOAT, OFF(quadratic_attenuation), 0, 1, false, 0, "Lin/Quad Weighted: the quadratic part",
     {{"Quad", "Lamp", 11, S, false, 0, 1, 0.1, 3, "falloff_type=LINEAR_QUADRATIC_WEIGHTED"},
      {"Quadratic", "Lamp", 6, S, false, 0, 1, 0.1, 3, "falloff_type=LINEAR_QUADRATIC_WEIGHTED"}}},
    {"constant_coefficient", LC_UI_FLOAT, OFF(constant_coefficient), 0, INF, false, 0, "Inverse Coefficients: constant",
     {{NULL, NULL, 0, P, false, 0, 0, 0, 0, NULL},
      {"Constant", "Lamp", 7, P, false, 0, 10000, 0.1, 3, "falloff_type=INVERSE_COEFFICIENTS"}}},
    {"linear_coefficient", LC_UI_FLOAT, OFF(linear_coefficient), 0, INF, false, 0, "Inverse Coefficients: linear",
     {{NULL, NULL, 0, P, false, 0, 0, 0, 0, NULL},
      {"Linear", "Lamp", 8, P, false, 0, 10000, 0.1, 3, "falloff_type=INVERSE_COEFFICIENTS"}}},
    {"quadratic_coefficient", LC_UI_FLOAT, OFF(quadratic_coefficient), 0, INF, false, 0, "Inverse Coefficients: quadratic",
     {{NULL, NULL, 0, P, false, 0, 0, 0, 0, NULL},
      {"Quadratic", "Lamp", 9, P, false, 0, 10000, 0.1, 3, "falloff_type=INVERSE_COEFFICIENTS"}}},
    {"falloff_curve", LC_UI_CURVE, OFF(falloff_curve), 0, 0, false, 0, "Custom Curve: the falloff at x = r / Dist",
     {{"Falloff Curve", "Falloff Curve", 0, K, false, 0, 0, 0, 0, "falloff_type=CUSTOM_CURVE"},
      {"Falloff Curve", "Falloff Curve", 0, K, false, 0, 0, 0, 0, "falloff_type=CUSTOM_CURVE"}}},
    {"use_sphere", LC_UI_BOOL, OFF(use_sphere), 0, 1, false, 0, "Light stops at Dist, fading out towards it",
     {{"Sphere", "Lamp", 3, T, false, 0, 1, 1, 0, NULL},
      {"Sphere", "Lamp", 10, T, false, 0, 1, 1, 0, NULL}}},
    {"use_negative", LC_UI_BOOL, OFF(use_negative), 0, 1, false, 0, "The lamp casts negative light",
     {{"Negative", "Lamp", 5, T, false, 0, 1, 1, 0, NULL},
      {"Negative", "Lamp", 11, T, false, 0, 1, 1, 0, NULL}}},
    {"use_own_layer", LC_UI_BOOL, OFF(use_own_layer), 0, 1, false, 0, "Lights only the objects on the lamp's layers",
     {{"Layer", "Lamp", 4, T, false, 0, 1, 1, 0, NULL},
      {"This Layer Only", "Lamp", 12, T, false, 0, 1, 1, 0, NULL}}},
    {"use_diffuse", LC_UI_BOOL, OFF(use_diffuse), 0, 1, false, 0, "The lamp adds diffuse light",
     {{"No Diffuse", "Lamp", 6, T, true, 0, 1, 1, 0, NULL},
      {"Diffuse", "Lamp", 14, T, false, 0, 1, 1, 0, NULL}}},
    {"use_specular", LC_UI_BOOL, OFF(use_specular), 0, 1, false, 0, "The lamp adds specular highlights",
     {{"No Specular", "Lamp", 7, T, true, 0, 1, 1, 0, NULL},
      {"Specular", "Lamp", 13, T, false, 0, 1, 1, 0, NULL}}},
    {"shadow_method", LC_UI_ENUM, OFF(shadow_method), 0, 0, false, 0, "Ray-traced shadows",
     {{"Ray Shadow", "Shadow", 1, T, false, 0, 0, 0, 0, NULL},
      {"Shadow", "Shadow", 1, R, false, 0, 0, 0, 0, NULL}}},
    {"shadow_ray_sample_method", LC_UI_ENUM, OFF(shadow_ray_sample_method), 0, 0, false, 1, "How soft shadows are sampled",
     {{"Sampling", "Shadow", 5, M, false, 0, 0, 0, 0, RAY},
      {"Sampling", "Shadow", 7, R, false, 0, 0, 0, 0, RAY}}},
    {"shadow_ray_samples", LC_UI_INT, OFF(shadow_ray_samples), 1, 16, false, 0, "Samples² shadow rays a shading point",
     {{"Samples", "Shadow", 7, P, false, 1, 16, 1, 0, RAY},
      {"Samples", "Shadow", 5, P, false, 1, 16, 1, 0, RAY}}},
    {"shadow_soft_size", LC_UI_FLOAT, OFF(shadow_soft_size), 0, 100, false, 0, "The diameter of the lamp's disc: softer shadows",
     {{"Soft Size", "Shadow", 6, P, false, 0.01, 100, 0.1, 2, RAY},
      {"Soft Size", "Shadow", 6, P, false, 0, 100, 0.1, 3, RAY}}},
    {"shadow_adaptive_threshold", LC_UI_FLOAT, OFF(shadow_adaptive_threshold), 0, 1, false, 0,
     "Adaptive QMC stops early when the shadow is this certain",
     {{"Threshold", "Shadow", 8, P, false, 0, 1, 0.01, 3, RAY ";shadow_ray_sample_method=ADAPTIVE_QMC"},
      {"Threshold", "Shadow", 8, P, false, 0, 1, 0.01, 3, RAY ";shadow_ray_sample_method=ADAPTIVE_QMC"}}},
    {"use_only_shadow", LC_UI_BOOL, OFF(use_only_shadow), 0, 1, false, 0, "The lamp casts shadow only, no light",
     {{"Only Shadow", "Shadow", 2, T, false, 0, 1, 1, 0, NULL},
      {"Only Shadow", "Shadow", 4, T, false, 0, 1, 1, 0, RAY}}},
    {"use_shadow_layer", LC_UI_BOOL, OFF(use_shadow_layer), 0, 1, false, 0, "Only objects on the lamp's layers cast its shadows",
     {{"Layer", "Shadow", 3, T, false, 0, 1, 1, 0, NULL},
      {"This Layer Only", "Shadow", 3, T, false, 0, 1, 1, 0, RAY}}},
    {"shadow_color", LC_UI_COLOR, OFF(shadow_color), 0, INF, false, 0, "The colour of the shadow",
     {{"Shadow Color", "Shadow", 4, C, false, 0, 1, 0.01, 3, RAY},
      {"Shadow Color", "Shadow", 2, C, false, 0, 1, 0.1, 3, RAY}}},
    /* Spot: 2.49 "Shadow and Spot" panel (lamp_panel_spot), 2.79 "Spot Shape" panel. The size
     * is radians in both (the key's unit); Blender shows degrees (2.49 SpotSi 1 … 180). */
    /* hard max: the largest float the validator takes (it refuses (float)3.1415927 > its bound) */
    {"spot_size", LC_UI_FLOAT, OFF(spot_size), 0.017453292, 3.1415925, false, 0, "Spot Size: the angle of the cone (radians)",
     {{"SpotSi", "Shadow", 20, S, false, 0.017453292, 3.1415925, 0.0174533, 3, NULL},
      {"Size", "Spot Shape", 1, P, false, 0.017453292, 3.1415925, 0.0174533, 3, NULL}}},
    {"spot_blend", LC_UI_FLOAT, OFF(spot_blend), 0, 1, false, 0, "Spot Blend: the softness of the cone's edge",
     {{"SpotBl", "Shadow", 21, S, false, 0, 1, 0.01, 3, NULL},
      {"Blend", "Spot Shape", 2, S, false, 0, 1, 0.1, 3, NULL}}},
    {"use_square", LC_UI_BOOL, OFF(use_square), 0, 1, false, 0, "A square spot (a pyramid, not a cone)",
     {{"Square", "Shadow", 24, T, false, 0, 1, 1, 0, NULL},
      {"Square", "Spot Shape", 3, T, false, 0, 1, 1, 0, NULL}}},
    {"use_halo", LC_UI_BOOL, OFF(use_halo), 0, 1, false, 0, "The spot's volumetric halo (not rendered yet)",
     {{"Halo", "Shadow", 25, T, false, 0, 1, 1, 0, NULL},
      {"Halo", "Spot Shape", 4, T, false, 0, 1, 1, 0, NULL}}},
    {"halo_intensity", LC_UI_FLOAT, OFF(halo_intensity), 0, INF, false, 0, "Halo Intensity: the brightness of the halo",
     {{"HaloInt", "Shadow", 22, S, false, 0, 5, 0.01, 3, NULL},
      {"Intensity", "Spot Shape", 5, P, false, 0, 5, 0.1, 3, NULL}}},
    {"halo_step", LC_UI_INT, OFF(halo_step), 0, 12, false, 0, "Halo Step: the volumetric halo's sampling (0: off)",
     {{"Halo step", "Shadow", 23, P, false, 0, 12, 1, 0, "shadow_method=BUFFER_SHADOW"},
      {"Step", "Spot Shape", 6, P, false, 0, 12, 1, 0, "shadow_method=BUFFER_SHADOW"}}},
    /* Area: 2.49 "Shadow and Spot" panel, 2.79 "Area Shape" and Shadow panels (rna_def_area_lamp). */
    {"shape", LC_UI_ENUM, OFF(shape), 0, 0, false, 0, "The area lamp's shape",
     {{"Shape", "Shadow", 30, M, false, 0, 0, 0, 0, NULL},
      {"Shape", "Area Shape", 1, R, false, 0, 0, 0, 0, NULL}}},
    {"size", LC_UI_FLOAT, OFF(shadow_soft_size), 0, 100, false, 0, "The area lamp's size (X for a rectangle)",
     {{"Size", "Shadow", 31, P, false, 0.01, 100, 0.1, 2, NULL},
      {"Size", "Area Shape", 2, P, false, 0, 100, 0.1, 3, NULL}}},
    {"size_y", LC_UI_FLOAT, OFF(size_y), 0, 100, false, 0, "The rectangle's size in Y",
     {{"SizeY", "Shadow", 32, P, false, 0.01, 100, 0.1, 2, "shape=RECTANGLE"},
      {"Size Y", "Area Shape", 3, P, false, 0, 100, 0.1, 3, "shape=RECTANGLE"}}},
    {"gamma", LC_UI_FLOAT, OFF(gamma), 0, INF, true, 0, "Gamma: the light's energy E is raised to this power",
     {{"Gamma", "Shadow", 35, P, false, 0.001, 2, 0.01, 3, NULL},
      {"Gamma", "Lamp", 15, P, false, 0.001, 2, 0.1, 3, NULL}}},
    {"shadow_ray_samples_x", LC_UI_INT, OFF(shadow_ray_samples), 1, 16, false, 0,
     "Samples² (X × Y for a rectangle) of the area: shadow rays and the form factor",
     {{"Samples", "Shadow", 33, P, false, 1, 16, 1, 0, NULL},
      {"Samples", "Shadow", 5, P, false, 1, 16, 1, 0, NULL}}},
    {"shadow_ray_samples_y", LC_UI_INT, OFF(shadow_ray_samples_y), 1, 16, false, 0, "The rectangle's samples in Y",
     {{"SamplesY", "Shadow", 34, P, false, 1, 16, 1, 0, "shape=RECTANGLE"},
      {"Samples Y", "Shadow", 6, P, false, 1, 16, 1, 0, "shape=RECTANGLE"}}},
    {"use_umbra", LC_UI_BOOL, OFF(use_umbra), 0, 1, false, 0, "Constant Jittered: emphasise the full shadow",
     {{"Umbra", "Shadow", 36, T, false, 0, 1, 1, 0, RAY ";shadow_ray_sample_method=CONSTANT_JITTERED"},
      {"Umbra", "Shadow", 9, T, false, 0, 1, 1, 0, RAY ";shadow_ray_sample_method=CONSTANT_JITTERED"}}},
    {"use_dither", LC_UI_BOOL, OFF(use_dither), 0, 1, false, 0, "Constant Jittered: dither the samples",
     {{"Dither", "Shadow", 37, T, false, 0, 1, 1, 0, RAY ";shadow_ray_sample_method=CONSTANT_JITTERED"},
      {"Dither", "Shadow", 10, T, false, 0, 1, 1, 0, RAY ";shadow_ray_sample_method=CONSTANT_JITTERED"}}},
    {"use_jitter", LC_UI_BOOL, OFF(use_jitter), 0, 1, false, 0, "Constant Jittered: add noise to the samples",
     {{"Noise", "Shadow", 38, T, false, 0, 1, 1, 0, RAY ";shadow_ray_sample_method=CONSTANT_JITTERED"},
      {"Jitter", "Shadow", 11, T, false, 0, 1, 1, 0, RAY ";shadow_ray_sample_method=CONSTANT_JITTERED"}}},
};

const lc_lamp_ui_field *lc_lamp_ui_fields(int *count)
{
    *count = (int)(sizeof fields / sizeof fields[0]);
    return fields;
}

const lc_lamp_ui_field *lc_lamp_ui_find(const char *key)
{
    for (size_t i = 0; i < sizeof fields / sizeof fields[0]; i++)
        if (!strcmp(fields[i].key, key))
            return &fields[i];
    return NULL;
}
