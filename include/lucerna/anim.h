/* SPDX-License-Identifier: MIT */
/* Lucerna — frames and animation of a loaded scene (docs/animation.md).
 *
 * A scene's `render` section has Blender's frame range (frame_start, frame_end, frame_step,
 * frame_current; defaults 1, 250, 1, 1) and its `animation` section F-Curves for object
 * transforms and the lamp, material, camera and world values Lucerna renders. A loaded scene
 * holds its values at frame_current; lc_scene_set_frame moves it to another frame. */
#ifndef LUCERNA_ANIM_H
#define LUCERNA_ANIM_H

#include <stdbool.h>

#include "lucerna/scene.h"
#include "lucerna/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The scene's render.frame_start, frame_end, frame_step and frame_current (any may be NULL). */
void lc_scene_frame_range(const lc_scene *scene, int *start, int *end, int *step, int *current);

/* True when at least one F-Curve drives a value the renderer uses. */
bool lc_scene_is_animated(const lc_scene *scene);

/* What animation the loader ignored (unsupported data paths, drivers, F-Curve modifiers) is
 * among the scene's warnings, one line each naming the channel: lc_scene_warning_count and
 * lc_scene_warning in lucerna/scene.h. */

/* Evaluates every F-Curve at `frame` and stores the values in the scene (objects, lamps,
 * materials, camera, world). A value outside its key's range (scene-format.md) is
 * LC_ERROR_INVALID naming the channel and the frame; the scene then holds some values of the
 * new frame, so set another frame or destroy it. Not thread-safe with a render of the same
 * scene: call it between renders. */
lc_status lc_scene_set_frame(lc_scene *scene, int frame, lc_diag *diag);

#ifdef __cplusplus
}
#endif
#endif
