# SPDX-License-Identifier: MIT
find_package(PkgConfig REQUIRED)
pkg_check_modules(FYAML REQUIRED IMPORTED_TARGET libfyaml)
file(GLOB SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
# lc_geom for the primitive defaults, lc_shade for lc_material_init, lc_io for the writer's
# temporary file, lc_blend for .blend files.
lc_module(scene SOURCES ${SRC} DEPS lc_blend lc_geom lc_shade lc_lamp lc_io lc_core PkgConfig::FYAML)
# lc_blend builds tree.h documents: the two static libraries refer to each other.
target_link_libraries(lc_blend PUBLIC lc_scene)
