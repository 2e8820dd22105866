# Frames, tiles, merge and animation through the command line (tests/farm/test_frames.sh).
add_test(NAME frames COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/farm/test_frames.sh)
set_tests_properties(frames PROPERTIES LABELS cli TIMEOUT 600
  ENVIRONMENT "LC_SOURCE_DIR=${PROJECT_SOURCE_DIR};LC_CLI=$<TARGET_FILE:lucerna_cli>")
