/* SPDX-License-Identifier: MIT */
#include "lucerna/material.h"
#include "lucerna/material.h" /* twice: include guards */
int lc_header_material_compiles(void);
int lc_header_material_compiles(void) { return 0; }
