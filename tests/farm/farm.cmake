# SPDX-License-Identifier: MIT
# Frames, tiles, merge and animation through the command line (tests/farm/test_frames.sh).
add_test(NAME frames COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/farm/test_frames.sh)
set_tests_properties(frames PROPERTIES LABELS cli TIMEOUT 600
  ENVIRONMENT "LC_SOURCE_DIR=${PROJECT_SOURCE_DIR};LC_CLI=$<TARGET_FILE:lucerna_cli>")
# The farm on a real one-node Slurm started by the test itself (needs root, slurm-wlm, munge).
add_test(NAME slurm COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/farm/test_slurm.sh)
set_tests_properties(slurm PROPERTIES LABELS farm TIMEOUT 600 RUN_SERIAL TRUE
  ENVIRONMENT "LC_SOURCE_DIR=${PROJECT_SOURCE_DIR};LC_CLI=$<TARGET_FILE:lucerna_cli>")
