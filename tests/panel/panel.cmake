# SPDX-License-Identifier: MIT
# The panel's HTTP API in C (raw sockets, port 0) and its page in Chromium (node --test).
lc_test(panel_api panel/test_panel_api.c panel lc_panel lucerna)
find_program(LC_NODE node)
if(LC_NODE)
  add_test(NAME panel_browser COMMAND ${LC_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/panel/
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/panel)
  set_tests_properties(panel_browser PROPERTIES LABELS panel TIMEOUT 300
    ENVIRONMENT "LC_CLI=$<TARGET_FILE:lucerna_cli>")
else()
  message(FATAL_ERROR "the panel browser tests need node (scripts/setup.sh installs it)")
endif()
