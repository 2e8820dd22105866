# SPDX-License-Identifier: MIT
# The Python module against the built library, and the whole install (test_install.sh).
set(LC_PY_ENV "PYTHONPATH=${PROJECT_SOURCE_DIR}/python;LUCERNA_LIBRARY=$<TARGET_FILE:lucerna_shared>;LC_CLI=$<TARGET_FILE:lucerna_cli>;LC_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
if(LC_SANITIZE)
  # python3 itself is not instrumented: the sanitizer runtimes must be loaded before the
  # library; CPython's own allocations are not this project's leaks.
  execute_process(COMMAND ${CMAKE_C_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE LC_ASAN_RT OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_C_COMPILER} -print-file-name=libubsan.so OUTPUT_VARIABLE LC_UBSAN_RT OUTPUT_STRIP_TRAILING_WHITESPACE)
  list(APPEND LC_PY_ENV "LD_PRELOAD=${LC_ASAN_RT}:${LC_UBSAN_RT}" "ASAN_OPTIONS=detect_leaks=0")
endif()
add_test(NAME python COMMAND ${Python3_EXECUTABLE} -m unittest discover -s ${PROJECT_SOURCE_DIR}/python/tests -v)
set_tests_properties(python PROPERTIES LABELS install TIMEOUT 600
  ENVIRONMENT "${LC_PY_ENV}")
# The install test builds programs without -fsanitize against the installed library, so it runs
# in the normal build only (an ASan build's library needs the ASan runtime loaded first).
if(LC_SANITIZE)
  return()
endif()
add_test(NAME install COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/install/test_install.sh
  ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${CMAKE_INSTALL_PREFIX} ${CMAKE_INSTALL_LIBDIR}
  ${Python3_EXECUTABLE})
set_tests_properties(install PROPERTIES LABELS install TIMEOUT 900 RUN_SERIAL TRUE)
