/* SPDX-License-Identifier: MIT */
#include "lucerna/lamp.h"
#include "lucerna/lamp.h" /* twice: include guards */
int lc_header_lamp_compiles(void);
int lc_header_lamp_compiles(void) { return 0; }
