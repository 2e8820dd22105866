# SPDX-License-Identifier: MIT
lc_test(lamp unit/test_lamp.c unit lc_lamp)
