/* SPDX-License-Identifier: MIT */
#include "lucerna/lucerna.h"
#include "lucerna/lucerna.h" /* twice: include guards */
int lc_header_lucerna_compiles(void);
int lc_header_lucerna_compiles(void) { return 0; }
