# SPDX-License-Identifier: MIT
lc_test(shade_shaders unit/test_shade_shaders.c unit lc_shade)
lc_test(shade_loop unit/test_shade_loop.c unit lc_shade)
