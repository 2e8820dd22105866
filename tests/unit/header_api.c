/* SPDX-License-Identifier: MIT */
#include "lucerna/api.h"
#include "lucerna/api.h" /* twice: include guards */
int lc_header_api_compiles(void);
int lc_header_api_compiles(void) { return 0; }
