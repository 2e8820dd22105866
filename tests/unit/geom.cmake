# SPDX-License-Identifier: MIT
lc_test(geom_transform unit/test_geom_transform.c unit lc_geom)
lc_test(geom_primitive unit/test_geom_primitive.c unit lc_geom)
lc_test(geom_mesh unit/test_geom_mesh.c unit lc_geom)
lc_test(geom_import unit/test_geom_import.c unit lc_geom)
