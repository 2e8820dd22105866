# SPDX-License-Identifier: MIT
lc_test(lamp unit/test_lamp.c unit lc_lamp)
lc_test(lamp_schema unit/test_lamp_schema.c unit lc_scene)
