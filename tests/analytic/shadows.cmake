# SPDX-License-Identifier: MIT
lc_test(shadows analytic/test_shadows.c analytic lc_render)
