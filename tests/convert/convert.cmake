# lucerna convert end to end (tests/convert/test_convert.sh) and the writer's round trips
# (tests/convert/test_scene_write.c); CMAKE_CURRENT_SOURCE_DIR is tests/.
add_test(NAME convert COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/convert/test_convert.sh)
set_tests_properties(convert PROPERTIES LABELS cli TIMEOUT 600
  ENVIRONMENT "LC_SOURCE_DIR=${PROJECT_SOURCE_DIR};LC_CLI=$<TARGET_FILE:lucerna_cli>")
lc_test(scene_write convert/test_scene_write.c loader lc_scene)
