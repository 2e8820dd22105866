# SPDX-License-Identifier: MIT
find_package(PkgConfig REQUIRED)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
pkg_check_modules(OPENEXR REQUIRED IMPORTED_TARGET OpenEXR)
file(GLOB SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
lc_module(io SOURCES ${SRC} DEPS lc_core PkgConfig::PNG PkgConfig::OPENEXR)
