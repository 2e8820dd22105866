# SPDX-License-Identifier: MIT
lc_test(qmc unit/test_qmc.c unit lc_qmc)
lc_test(rng unit/test_rng.c unit lc_core)
