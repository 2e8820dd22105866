# SPDX-License-Identifier: MIT
# The command line end to end (tests/cli/test_cli.sh); CMAKE_CURRENT_SOURCE_DIR is tests/.
add_test(NAME cli COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cli.sh)
set_tests_properties(cli PROPERTIES LABELS cli TIMEOUT 600
  ENVIRONMENT "LC_SOURCE_DIR=${PROJECT_SOURCE_DIR};LC_CLI=$<TARGET_FILE:lucerna_cli>")
