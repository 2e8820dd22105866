# SPDX-License-Identifier: MIT
# lucerna panel's server (docs/panel.md): its own static library over the scene loader and
# the renderer; the page's files are embedded at build time, never served from disk.
pkg_check_modules(MHD REQUIRED IMPORTED_TARGET libmicrohttpd)
pkg_check_modules(FYAML REQUIRED IMPORTED_TARGET libfyaml)
set(WEB_FILES index.html app.css app.js curve.js fields.js views.js)
set(WEB_DEPS)
foreach(f ${WEB_FILES})
  list(APPEND WEB_DEPS ${CMAKE_CURRENT_SOURCE_DIR}/web/${f})
endforeach()
string(REPLACE ";" "," WEB_LIST "${WEB_FILES}")
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/assets.c
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/assets.c -DFILES=${WEB_LIST}
          -DBASE=${CMAKE_CURRENT_SOURCE_DIR}/web -P ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  DEPENDS ${WEB_DEPS} ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  COMMENT "Embedding the panel's page" VERBATIM)
lc_module(panel SOURCES panel.c edits.c json.c ${CMAKE_CURRENT_BINARY_DIR}/assets.c
          DEPS lc_render lc_scene lc_io lc_core PkgConfig::MHD PkgConfig::FYAML Threads::Threads)
