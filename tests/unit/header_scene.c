/* SPDX-License-Identifier: MIT */
#include "lucerna/scene.h"
#include "lucerna/scene.h" /* twice: include guards */
int lc_header_scene_compiles(void);
int lc_header_scene_compiles(void) { return 0; }
