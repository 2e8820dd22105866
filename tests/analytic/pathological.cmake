# SPDX-License-Identifier: MIT
lc_test(pathological analytic/test_pathological.c analytic lc_render)
