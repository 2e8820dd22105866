# SPDX-License-Identifier: MIT
# Replays every seed (corpus/) and every past crasher (regressions/) through the fuzz entry
# points, in the normal and the ASan build, so CI checks them without clang or libFuzzer.
lc_test(fuzz_regressions fuzz/test_fuzz_regressions.c fuzz lc_scene lc_geom lc_render)
target_sources(test_fuzz_regressions PRIVATE ${CMAKE_CURRENT_LIST_DIR}/fuzz_scene.c
               ${CMAKE_CURRENT_LIST_DIR}/fuzz_set.c ${CMAKE_CURRENT_LIST_DIR}/fuzz_mesh.c
               ${CMAKE_CURRENT_LIST_DIR}/fuzz_blend.c)
target_include_directories(test_fuzz_regressions PRIVATE ${CMAKE_CURRENT_LIST_DIR})
# assimp's own leaks on malformed files are not ours (lsan.supp says which).
set_property(TEST fuzz_regressions APPEND PROPERTY ENVIRONMENT
             "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_LIST_DIR}/lsan.supp:print_suppressions=0")

# The libFuzzer targets, configured by tests/fuzz/run.sh: clang, -DLC_FUZZ=ON and every
# library compiled with -fsanitize=fuzzer-no-link,address,undefined (CMAKE_C_FLAGS).
if(LC_FUZZ)
  if(NOT CMAKE_C_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "LC_FUZZ needs clang (libFuzzer): -DCMAKE_C_COMPILER=clang")
  endif()
  foreach(t scene set mesh blend)
    add_executable(fuzz_${t} ${CMAKE_CURRENT_LIST_DIR}/fuzz_${t}.c)
    target_include_directories(fuzz_${t} PRIVATE ${CMAKE_CURRENT_LIST_DIR})
    target_compile_definitions(fuzz_${t} PRIVATE LC_FUZZ_MAIN)
    target_compile_options(fuzz_${t} PRIVATE ${LC_WARNINGS})
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${t} PRIVATE lc_scene lc_geom lc_render)
    if(t STREQUAL "blend")
      target_sources(fuzz_${t} PRIVATE ${CMAKE_CURRENT_LIST_DIR}/fuzz_scene.c)
      target_compile_definitions(fuzz_${t} PRIVATE LC_FUZZ_BLEND)
    endif()
    set_target_properties(fuzz_${t} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  endforeach()
endif()
