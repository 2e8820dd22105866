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
