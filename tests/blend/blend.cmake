# SPDX-License-Identifier: MIT
# The .blend reader: fixtures, field-by-field lamp variants, bad input (docs/blend.md).
find_package(PkgConfig REQUIRED)
pkg_check_modules(LC_TEST_ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(LC_TEST_ZLIB REQUIRED IMPORTED_TARGET zlib)
lc_test(blend blend/test_blend.c blend lc_scene lc_blend lc_render PkgConfig::LC_TEST_ZSTD PkgConfig::LC_TEST_ZLIB)
# blendpatch IN OUT STRUCT FIELD VALUE [INDEX [NTH]]: rewrites one field by SDNA name.
add_executable(blendpatch ${CMAKE_CURRENT_LIST_DIR}/blendpatch.c)
target_include_directories(blendpatch PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(blendpatch PRIVATE lc_blend lc_scene)
# bi_compare A B: mean / max difference of two images (docs/blend.md, comparison with BI).
add_executable(bi_compare ${CMAKE_CURRENT_LIST_DIR}/bi_compare.c)
target_include_directories(bi_compare PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(bi_compare PRIVATE lc_io)
# Rendering a .blend equals rendering `lucerna convert`'s output of it, for every fixture.
add_test(NAME blend_convert COMMAND sh ${CMAKE_CURRENT_LIST_DIR}/test_convert.sh)
set_tests_properties(blend_convert PROPERTIES LABELS blend TIMEOUT 600
  ENVIRONMENT "LC_SOURCE_DIR=${PROJECT_SOURCE_DIR};LC_CLI=$<TARGET_FILE:lucerna_cli>")
