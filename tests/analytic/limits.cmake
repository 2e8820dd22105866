# SPDX-License-Identifier: MIT
lc_test(limits analytic/test_limits.c analytic lc_render)
