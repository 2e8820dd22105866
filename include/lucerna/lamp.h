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

/* BUFFER_SHADOW (LA_SHAD_BUF) is accepted for spots and rendered without the buffer: Lucerna
 * has ray shadows only (a warning says so). */
typedef enum lc_shadow_method {
    LC_SHADOW_NONE = 0,
    LC_SHADOW_RAY = 1,
    LC_SHADOW_BUFFER = 2
} lc_shadow_method;

/* Point, spot and sun lamps only offer the two QMC methods (BI forces CONSTANT to HALTON);
 * area lamps also have Constant Jittered. */
typedef enum lc_shadow_sampling {
    LC_SHADOW_CONSTANT_JITTERED = 0, /* LA_SAMP_CONSTANT, area lamps only */
    LC_SHADOW_ADAPTIVE_QMC = 1, /* Halton, LA_SAMP_HALTON */
    LC_SHADOW_CONSTANT_QMC = 2  /* Hammersley, LA_SAMP_HAMMERSLEY */
} lc_shadow_sampling;

/* Values are Blender's DNA `type` (LA_LOCAL, LA_SUN, LA_SPOT, LA_HEMI, LA_AREA). */
typedef enum lc_lamp_type {
    LC_LAMP_POINT = 0,
    LC_LAMP_SUN = 1,
    LC_LAMP_SPOT = 2,
    LC_LAMP_HEMI = 3,
    LC_LAMP_AREA = 4
} lc_lamp_type;

/* DNA area_shape; CUBE and BOX are unreachable from BI's UI and RNA. */
typedef enum lc_area_shape { LC_AREA_SQUARE = 0, LC_AREA_RECTANGLE = 1 } lc_area_shape;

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
    int shadow_ray_samples;                /* 1 … 16; samples² rays (area: shadow_ray_samples_x) */
    float shadow_soft_size;                /* point: disc diameter; spot, sun: square side;
                                            * area: `size` (the same DNA field, area_size) */
    float shadow_adaptive_threshold;
    bool use_only_shadow;
    bool use_shadow_layer;
    float shadow_color[3];
    /* SPOT (scene-format.md §7.2) */
    float spot_size;                       /* full cone angle, radians, 1° … 180° */
    float spot_blend;                      /* 0 … 1, a fraction of the cosine range */
    bool use_square;
    bool use_halo;                         /* accepted, not rendered (warning) */
    float halo_intensity;
    int halo_step;
    /* AREA (scene-format.md §7.4) */
    lc_area_shape shape;
    float size_y;                          /* area_sizey, RECTANGLE only */
    float gamma;                           /* k: E is raised to this power */
    int shadow_ray_samples_y;              /* ray_sampy, RECTANGLE only */
    bool use_umbra, use_dither, use_jitter; /* Constant Jittered only (ray_samp_type 2, 4, 8) */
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

/* Editing, as Blender's curve widget (docs/panel.md). `selected` has one flag per point
 * (LC_CURVE_MAX_POINTS entries of room) and moves with the points. */

/* Inserts (x, y) with an AUTO handle before the first point of larger x (at the end if
 * none), selects it alone (if selected is not NULL) and returns its index; -1 if the curve
 * is full or x, y are not finite. The table is not rebuilt (call lc_curve_changed). */
int lc_curve_insert(lc_curve *curve, bool *selected, float x, float y);

/* Removes the selected points except the first and the last (a curve keeps ≥ 2 points);
 * returns how many went. The table is not rebuilt. */
int lc_curve_remove_selected(lc_curve *curve, bool *selected);

/* Adds (dx, dy) to every selected point; with snap, each is then rounded to the 1/8 grid. */
void lc_curve_move_selected(lc_curve *curve, const bool *selected, float dx, float dy, bool snap);

/* curvemapping_changed: with use_clip, clamps the selected points into [0, 1]² as a group;
 * sorts by x (stably); with remove_doubles and more than 2 points, removes the first point
 * of the first adjacent pair closer than 0.01 (the second if the pair starts the curve);
 * rebuilds the table (the result of lc_curve_update). */
bool lc_curve_changed(lc_curve *curve, bool *selected, bool remove_doubles, lc_compat compat);

/* Reset Curve: 2.79 gives the lamp default (0, 1) → (1, 0), 2.49 a rising (0, 0) → (1, 1);
 * extend and use_clip are kept; table rebuilt. */
void lc_curve_reset(lc_curve *curve, lc_compat compat);

/* A new point lamp of that release (2.49 add_lamp, 2.79 BKE_lamp_init); curve built. */
void lc_lamp_init(lc_lamp *lamp, lc_compat compat);

/* The lamp type's name as the scene format spells it ("POINT", "SUN", …). */
const char *lc_lamp_type_name(lc_lamp_type type);

/* The cone factor of a spot lamp (lamp_get_visibility), given c: the cosine of the angle
 * between the lamp→point direction and the spot axis (a square spot: the cosine of the larger
 * per-axis angle, lc_lamp_spot_square_cosine). 0 when c <= cos(spot_size/2) (strict), else
 * c, times the smoothstep 3u² − 2u³ of u = (c − spotsi)/spotbl in the blend zone. The ≤ 0.001
 * cut-off is not applied here (it applies to the product with the falloff). */
float lc_lamp_spot_cone(const lc_lamp *lamp, lc_compat compat, float c);

/* A spot's visifac at distance r on a line whose cosine to the axis is c (for a square spot
 * the cosine of the larger per-axis angle): lc_lamp_visibility(r) × lc_lamp_spot_cone(c), then
 * the ≤ 0.001 cut-off (lamp_get_visibility). */
float lc_lamp_spot_visibility(const lc_lamp *lamp, lc_compat compat, float r, float c);

/* spotsi = cos(spot_size/2) (with use_halo the angle is clamped to 170° first) and
 * spotbl = (1 − spotsi)·spot_blend, as add_render_lamp computes them per compat. */
void lc_lamp_spot_constants(const lc_lamp *lamp, lc_compat compat, float *spotsi, float *spotbl);

/* A square spot's c from the lamp→point direction in lamp-local axes (q, the spot axis is
 * −Z): 0 unless q.z < 0, else 1/sqrt(1 + x²), x = max(|q.x/q.z|, |q.y/q.z|). */
float lc_lamp_spot_square_cosine(float qx, float qy, float qz);

/* The sample count S of an area lamp (ray_totsamp): samples² (SQUARE) or
 * samples · samples_y (RECTANGLE); samples² for the other types. */
int lc_lamp_total_samples(const lc_lamp *lamp);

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
