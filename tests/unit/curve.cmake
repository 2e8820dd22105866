# SPDX-License-Identifier: MIT
lc_test(curve unit/test_curve.c unit lc_lamp)
