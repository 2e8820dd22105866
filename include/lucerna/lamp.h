/* SPDX-License-Identifier: MIT */
/* Lucerna — the Blender Internal point lamp model.
 *
 * Pure functions over plain value structs: no allocation, no global state, safe to call
 * from any number of threads on distinct or shared const data. The formulas and the
 * citations behind them are in docs/lamp-model.md. */
#ifndef LUCERNA_LAMP_H
#define LUCERNA_LAMP_H

#include <stdbool.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Everything this header declares is the library's exported API (-fvisibility=hidden
 * hides the rest; tests/abi/lucerna.symbols lists what is exported). */
#if defined(__GNUC__)
#pragma GCC visibility push(default)
#endif

/* Which Blender release's defaults and quirks to reproduce. */
typedef enum lc_compat {
    LC_COMPAT_249 = 0, /* Blender 2.46–2.49 (the default) */
    LC_COMPAT_279 = 1  /* Blender 2.79 */
} lc_compat;

/* Values are Blender's DNA `falloff_type`. */
typedef enum lc_falloff {
    LC_FALLOFF_CONSTANT = 0,
    LC_FALLOFF_INVERSE_LINEAR = 1,
    LC_FALLOFF_INVERSE_SQUARE = 2,
    LC_FALLOFF_CUSTOM_CURVE = 3,
    LC_FALLOFF_LINEAR_QUADRATIC_WEIGHTED = 4,
    LC_FALLOFF_INVERSE_COEFFICIENTS = 5 /* compat 2.79 only */
} lc_falloff;

typedef enum lc_handle {
    LC_HANDLE_AUTO = 0,
    LC_HANDLE_VECTOR = 1,
    LC_HANDLE_AUTO_CLAMPED = 2 /* compat 2.79 only */
} lc_handle;

typedef enum lc_extend {
    LC_EXTEND_EXTRAPOLATED = 0, /* CUMA_EXTEND_EXTRAPOLATE, the lamp default */
    LC_EXTEND_HORIZONTAL = 1
} lc_extend;

enum { LC_CURVE_MAX_POINTS = 256, LC_CURVE_TABLE_SIZE = 257 /* CM_TABLE + 1 */ };

typedef struct lc_curve_point {
    float x, y;
    lc_handle handle;
} lc_curve_point;

/* Blender's CurveMapping with one curve. Fill `points`, `count`, `extend`, `use_clip`,
 * then call lc_curve_update() before evaluating; the fields after the comment are derived. */
typedef struct lc_curve {
    int count;                               /* 2 … LC_CURVE_MAX_POINTS, x ascending */
    lc_curve_point points[LC_CURVE_MAX_POINTS];
    lc_extend extend;
    bool use_clip;                           /* CUMA_DO_CLIP: clamp to [0, 1] (2.79 only) */
    /* derived by lc_curve_update */
    float table_min, table_max;              /* x span of the table */
    float table[LC_CURVE_TABLE_SIZE];        /* y at x = min + i·(max − min)/256 */
    float ext_in[2], ext_out[2];             /* unit extrapolation directions */
} lc_curve;

typedef enum lc_shadow_method { LC_SHADOW_NONE = 0, LC_SHADOW_RAY = 1 } lc_shadow_method;

/* Point lamps only offer the two QMC methods (BI forces CONSTANT to HALTON). */
typedef enum lc_shadow_sampling {
    LC_SHADOW_ADAPTIVE_QMC = 1, /* Halton, LA_SAMP_HALTON */
    LC_SHADOW_CONSTANT_QMC = 2  /* Hammersley, LA_SAMP_HAMMERSLEY */
} lc_shadow_sampling;

typedef enum lc_lamp_type { LC_LAMP_POINT = 0 } lc_lamp_type;

/* A lamp as a scene describes it (scene-format.md §7). */
typedef struct lc_lamp {
    lc_lamp_type type;
    float color[3];
    float energy;
    float distance;                        /* "Dist", D */
    lc_falloff falloff_type;
    float linear_attenuation;              /* Lin/Quad "Linear", att1 */
    float quadratic_attenuation;           /* Lin/Quad "Quad", att2 */
    float constant_coefficient, linear_coefficient, quadratic_coefficient;
    lc_curve falloff_curve;                /* x = r / distance */
    bool use_sphere;
    bool use_negative;
    bool use_own_layer;                    /* "Layer" / This Layer Only */
    bool use_diffuse;                      /* false = No Diffuse */
    bool use_specular;                     /* false = No Specular */
    lc_shadow_method shadow_method;
    lc_shadow_sampling shadow_ray_sample_method;
    int shadow_ray_samples;                /* 1 … 16; samples² rays */
    float shadow_soft_size;                /* disc diameter */
    float shadow_adaptive_threshold;
    bool use_only_shadow;
    bool use_shadow_layer;
    float shadow_color[3];
} lc_lamp;

/* The default curve of a new lamp: points (0, 1) and (1, 0), AUTO handles, extrapolated,
 * clipped; the table is built. */
void lc_curve_init_default(lc_curve *curve);

/* Rebuilds the derived table of `curve` (Blender's curvemap_make_table). `compat` decides
 * how AUTO_CLAMPED handles are read (2.49 has none: they act as AUTO). Returns false, with
 * the table left as a constant 0, if the points are not usable (count < 2 or > max). */
bool lc_curve_update(lc_curve *curve, lc_compat compat);

/* Evaluates the curve at x (curvemapping_evaluateF). In compat 2.79 with use_clip the
 * result is clamped to [0, 1]; in 2.49 it never is. */
float lc_curve_evaluate(const lc_curve *curve, lc_compat compat, float x);

/* A new point lamp of that release (2.49 add_lamp, 2.79 BKE_lamp_init); curve built. */
void lc_lamp_init(lc_lamp *lamp, lc_compat compat);

/* The distance factor `visifac` of lamp_get_visibility at distance r ≥ 0 from the lamp:
 * the falloff, then the Sphere clip, then the ≤ 0.001 cut-off to 0. The curve must have
 * been built (lc_curve_update). */
float lc_lamp_visibility(const lc_lamp *lamp, lc_compat compat, float r);

/* The lamp's signed energy: energy, negated with use_negative (lar->energy). */
float lc_lamp_signed_energy(const lc_lamp *lamp);

/* The lamp colour as BI's shading uses it: signed energy × colour (lar->r, g, b). */
void lc_lamp_shading_color(const lc_lamp *lamp, float out_rgb[3]);

#if defined(__GNUC__)
#pragma GCC visibility pop
#endif

#ifdef __cplusplus
}
#endif
#endif
