# SPDX-License-Identifier: MIT
lc_test(shadow unit/test_shadow.c unit lc_lamp lc_qmc lc_core)
