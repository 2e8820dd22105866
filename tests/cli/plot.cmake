# SPDX-License-Identifier: MIT
# lucerna falloff --plot: the plot layout and files (tests/unit/test_plot.c, which also
# builds tools/lucerna/plot.c) and the command end to end (tests/cli/test_plot.sh).
lc_test(plot unit/test_plot.c unit lucerna)
target_sources(test_plot PRIVATE ${PROJECT_SOURCE_DIR}/tools/lucerna/plot.c
  ${PROJECT_SOURCE_DIR}/tools/lucerna/cairo_dl.c)
target_include_directories(test_plot PRIVATE ${PROJECT_SOURCE_DIR}/tools/lucerna)
target_include_directories(test_plot SYSTEM PRIVATE ${CAIRO_INCLUDE_DIRS})
target_compile_definitions(test_plot PRIVATE LC_CAIRO_SONAME="${LC_CAIRO_SONAME}")
target_link_libraries(test_plot PRIVATE ${CMAKE_DL_LIBS})

add_test(NAME cli_plot COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_plot.sh)
set_tests_properties(cli_plot PROPERTIES LABELS cli TIMEOUT 600
  ENVIRONMENT "LC_SOURCE_DIR=${PROJECT_SOURCE_DIR};LC_CLI=$<TARGET_FILE:lucerna_cli>")

# Under -DLC_SANITIZE=ON: fontconfig's configuration lives until process exit.
set_property(TEST plot cli_plot APPEND PROPERTY ENVIRONMENT
  "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/cli/plot-lsan.supp")
