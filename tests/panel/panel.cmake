# The panel's HTTP API in C (raw sockets, port 0) and its page in Chromium (node --test).
lc_test(panel_api panel/test_panel_api.c panel lc_panel lucerna)
find_program(LC_NODE node)
if(LC_NODE AND EXISTS /usr/bin/chromium AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/panel/node_modules/playwright-core)
  add_test(NAME panel_browser COMMAND ${LC_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/panel/
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/panel)
  set_tests_properties(panel_browser PROPERTIES LABELS panel TIMEOUT 300
    ENVIRONMENT "LC_CLI=$<TARGET_FILE:lucerna_cli>")
else()
  message(STATUS "panel_browser test not registered: needs node, /usr/bin/chromium and `npm ci` in tests/panel (scripts/setup.sh)")
endif()
