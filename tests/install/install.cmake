# SPDX-License-Identifier: MIT
# The Python module against the built library, and the whole install (test_install.sh).
add_test(NAME python COMMAND ${Python3_EXECUTABLE} -m unittest discover -s ${PROJECT_SOURCE_DIR}/python/tests -v)
set_tests_properties(python PROPERTIES LABELS install TIMEOUT 600
  ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}/python;LUCERNA_LIBRARY=$<TARGET_FILE:lucerna_shared>;LC_CLI=$<TARGET_FILE:lucerna_cli>;LC_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
add_test(NAME install COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/install/test_install.sh
  ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${CMAKE_INSTALL_PREFIX} ${CMAKE_INSTALL_LIBDIR}
  ${Python3_EXECUTABLE})
set_tests_properties(install PROPERTIES LABELS install TIMEOUT 900 RUN_SERIAL TRUE)
