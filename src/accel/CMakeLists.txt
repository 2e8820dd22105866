# SPDX-License-Identifier: MIT
# The only module that includes Embree headers.
find_package(embree 3 REQUIRED)
file(GLOB SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
lc_module(accel SOURCES ${SRC} DEPS lc_geom lc_core embree)
