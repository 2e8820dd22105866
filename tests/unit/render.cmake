# SPDX-License-Identifier: MIT
# The camera and the OSA/filter tables need core only: compile their sources into the tests
# directly so that they do not depend on the rest of lc_render.
lc_test(camera unit/test_camera.c unit lc_core)
target_sources(test_camera PRIVATE ${PROJECT_SOURCE_DIR}/src/render/camera.c)
lc_test(filter unit/test_filter.c unit lc_core)
target_sources(test_filter PRIVATE ${PROJECT_SOURCE_DIR}/src/render/filter.c)
