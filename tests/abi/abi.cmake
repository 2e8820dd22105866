# SPDX-License-Identifier: MIT
# The exported symbols of liblucerna.so against the committed list; every source file carries
# the SPDX licence line.
add_test(NAME abi_symbols COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/abi/test_symbols.sh
  $<TARGET_FILE:lucerna_shared> ${CMAKE_CURRENT_SOURCE_DIR}/abi/lucerna.symbols)
set_tests_properties(abi_symbols PROPERTIES LABELS install TIMEOUT 60)
add_test(NAME license COMMAND sh ${PROJECT_SOURCE_DIR}/scripts/spdx.sh --check)
set_tests_properties(license PROPERTIES LABELS install TIMEOUT 60)
