# SPDX-License-Identifier: MIT
find_package(PkgConfig REQUIRED)
pkg_check_modules(ASSIMP REQUIRED assimp)
lc_soname(LC_ASSIMP_SONAME "assimp" "${ASSIMP_LINK_LIBRARIES}")
file(GLOB SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
# assimp's headers only: import.c opens the library (dlopen) when it imports a file.
lc_module(geom SOURCES ${SRC} DEPS lc_core ${CMAKE_DL_LIBS})
target_include_directories(lc_geom SYSTEM PRIVATE ${ASSIMP_INCLUDE_DIRS})
target_compile_definitions(lc_geom PRIVATE LC_ASSIMP_SONAME="${LC_ASSIMP_SONAME}")
