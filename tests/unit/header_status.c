/* SPDX-License-Identifier: MIT */
#include "lucerna/status.h"
#include "lucerna/status.h" /* twice: include guards */
int lc_header_status_compiles(void);
int lc_header_status_compiles(void) { return 0; }
