/* SPDX-License-Identifier: MIT */
/* The area lamp's set-up and form factor (bi-lamp-types.md §5): the relaxed jitter table of
 * init_jitter_plane with its dither and noise copies, the sub-rectangle corners of
 * area_lamp_vectors and the Stokes form factor E of area_lamp_energy_multisample.
 *
 * Plain data; the functions are pure and thread-safe on distinct outputs. */
#ifndef LC_LAMP_AREA_H
#define LC_LAMP_AREA_H

#include <stdbool.h>
#include <stdint.h>

#include "core/rng.h"
#include "core/vec.h"
#include "lucerna/lamp.h"

enum { LC_AREA_MAX_SAMPLES = 16 * 16 };

/* One area lamp ready for shading, in render space. */
typedef struct lc_area {
    int samples;               /* S = ray_totsamp */
    float size_x, size_y;      /* area_size, area_sizey (SQUARE: both area_size) */
    lc_vec3 center;            /* lar->co */
    lc_vec3 axis_x, axis_y;    /* M·(1,0,0), M·(0,1,0): the lamp's local axes with its scale */
    lc_vec3 axis;              /* vec: the direction the light travels (local −Z), unit */
    lc_vec3 corner[4];         /* the sub-rectangle around the centre (size / sqrt(S)) */
    float areasize;            /* dist² / (4·hx·hy), unscaled half sizes */
    float gamma;               /* k */
    /* table[0] is the relaxed table, table[1 … 3] the dither copies shifted by
     * (½x, 0), (½x, ½y), (0, ½y); entries in lamp-local units, (x, y) pairs. */
    float table[4][LC_AREA_MAX_SAMPLES][2];
} lc_area;

/* Builds everything for `lamp` (type AREA) placed by world_from_lamp (its 3×3 part is M,
 * with scale). samples are clamped to 1 … 16 per axis. */
void lc_area_init(lc_area *area, const lc_lamp *lamp, const lc_mat4 *world_from_lamp);

/* init_jitter_plane's table 0 for S points over size_x × size_y (S = 1: the single point
 * (0, 0)), written to out[S][2]. */
void lc_area_jitter_table(int samples, float size_x, float size_y, float (*out)[2]);

/* The form factor E of the lamp at point p with unit normal n facing the viewer (BI's vn is
 * −n): 0 behind the lamp plane; else pow((Σ_s stokes(corners + M·J[s]) / S)·areasize, k),
 * the Stokes sums in double. */
float lc_area_energy(const lc_area *area, lc_vec3 p, lc_vec3 n);

/* One Stokes contour sum (without 1/2π) of the quadrilateral c[0 … 3] seen from p with BI
 * normal vn: Σ_k acos(u_k·u_k+1)·(vn·normalize(u_k × u_k+1)), u_k = normalize(p − c_k);
 * negative sums give 0. */
double lc_area_stokes(const lc_vec3 c[4], lc_vec3 p, lc_vec3 vn);

/* The table a Constant Jittered shadow call uses at source pixel (px, py):
 * use_jitter ("Noise"): table 0 shifted by (u·size_x, v·size_y) with one wrap, u, v from the
 * hash of (key: seed, pixel, lamp) — BI's per-thread, per-pixel rebuild; use_dither:
 * table[(px & 1) + 2·(py & 1)]; else table 0. Returns a pointer into area or into scratch. */
const float (*lc_area_shadow_table(const lc_area *area, const lc_lamp *lamp, int px, int py,
                                   const lc_rng_key *key, float (*scratch)[2]))[2];

#endif
