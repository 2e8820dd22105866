# SPDX-License-Identifier: MIT
# Public headers compile alone, as C11 and as C++.
file(GLOB LC_HEADER_TUS ${CMAKE_CURRENT_SOURCE_DIR}/unit/header_*.c)
lc_test(headers unit/test_headers.c unit lc_render)
target_sources(test_headers PRIVATE ${LC_HEADER_TUS} unit/test_headers_cpp.cpp)
set_source_files_properties(unit/test_headers_cpp.cpp PROPERTIES COMPILE_OPTIONS "-Wall;-Wextra;-pedantic")
