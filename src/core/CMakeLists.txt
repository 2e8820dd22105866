# SPDX-License-Identifier: MIT
file(GLOB SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
lc_module(core SOURCES ${SRC})
