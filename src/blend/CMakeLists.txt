# SPDX-License-Identifier: MIT
# The .blend reader (docs/blend.md): zlib for gzip-compressed files (2.4x–2.9x), libzstd for
# zstd-compressed ones (3.0+). It builds scene/tree.h documents, so it links lc_scene's tree
# (a static-library cycle CMake resolves by repeating the pair at link time).
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(ZLIB REQUIRED IMPORTED_TARGET zlib)
file(GLOB SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
lc_module(blend SOURCES ${SRC} DEPS lc_core PkgConfig::ZSTD PkgConfig::ZLIB)
