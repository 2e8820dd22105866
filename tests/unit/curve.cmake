# SPDX-License-Identifier: MIT
lc_test(curve unit/test_curve.c unit lc_lamp)
lc_test(curve_edit unit/test_curve_edit.c unit lc_lamp)
