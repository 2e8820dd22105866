# SPDX-License-Identifier: MIT
lc_test(lamp_types analytic/test_lamp_types.c analytic lc_render)
