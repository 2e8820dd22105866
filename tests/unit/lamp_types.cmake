# SPDX-License-Identifier: MIT
lc_test(lamp_types_model unit/test_lamp_types.c unit lc_lamp)
