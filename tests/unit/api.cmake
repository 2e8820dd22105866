# SPDX-License-Identifier: MIT
# The README's library example builds and renders the example scene (at 25 %: 160 x 90).
add_executable(api_example ${PROJECT_SOURCE_DIR}/examples/api/render_scene.c)
target_compile_options(api_example PRIVATE ${LC_WARNINGS})
target_link_libraries(api_example PRIVATE lucerna)
add_test(NAME api_example
  COMMAND api_example examples/receding-spheres.yaml ${CMAKE_BINARY_DIR}/out-api-example.png
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(api_example PROPERTIES LABELS unit TIMEOUT 600
  PASS_REGULAR_EXPRESSION "out-api-example.png: 160 x 90")
# The embedding API (lucerna/api.h), linked against the shared library as a program would be.
lc_test(api unit/test_api.c unit lucerna_shared)
