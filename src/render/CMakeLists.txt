# SPDX-License-Identifier: MIT
file(GLOB SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
lc_module(render SOURCES ${SRC} DEPS lc_scene lc_io lc_accel lc_geom lc_shade lc_lamp lc_qmc lc_core Threads::Threads)
