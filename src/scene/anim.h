/* SPDX-License-Identifier: MIT */
/* The loader's side of frames and animation (anim.c): the frame keys of `render` and the
 * `animation` section, parsed into channels that point at the scene's values. */
#ifndef LC_SCENE_ANIM_H
#define LC_SCENE_ANIM_H

#include "scene/fcurve.h"
#include "scene/scene.h"
#include "scene/values.h"

enum { LC_FRAME_MAX = 1048574 }; /* Blender's MAXFRAME */

/* Blender's defaults: frame_start 1, frame_end 250, frame_step 1, frame_current 1. */
void lc_frame_defaults(lc_render_settings *r);

/* The `animation` section (NULL: none) of a scene whose other sections are parsed; sets
 * s->anim and evaluates it at frame_current. */
bool lc_parse_animation(lc_load_ctx *c, const lc_yaml_node *seq, lc_scene *s);
void lc_anim_free(lc_anim *anim);
/* Moves the warnings of `anim` (may be NULL) to the end of the scene's list; false on out of
 * memory (nothing moved). */
bool lc_anim_take_warnings(lc_anim *anim, char ***list, int *count);

#endif
