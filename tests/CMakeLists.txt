# SPDX-License-Identifier: MIT
# lc_test(NAME SOURCE LABEL LIBS...): one executable per test file, registered with CTest.
function(lc_test name source label)
  add_executable(test_${name} ${source})
  target_include_directories(test_${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/src)
  target_compile_options(test_${name} PRIVATE ${LC_WARNINGS})
  target_link_libraries(test_${name} PRIVATE ${ARGN})
  add_test(NAME ${name} COMMAND test_${name} WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES LABELS ${label} TIMEOUT 600
    ENVIRONMENT "LC_SOURCE_DIR=${PROJECT_SOURCE_DIR};LC_CLI=$<TARGET_FILE:lucerna_cli>")
endfunction()

# Each area registers its own tests in tests/<area>/<module>.cmake.
file(GLOB LC_TEST_LISTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cmake)
foreach(f ${LC_TEST_LISTS})
  include(${f})
endforeach()
