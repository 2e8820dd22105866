/* SPDX-License-Identifier: MIT */
#include "lucerna/render.h"
#include "lucerna/render.h" /* twice: include guards */
int lc_header_render_compiles(void);
int lc_header_render_compiles(void) { return 0; }
