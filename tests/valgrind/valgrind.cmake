# SPDX-License-Identifier: MIT
# A small render of examples/receding-spheres.yaml under valgrind memcheck (tests/valgrind/run.sh).
# The renderer it checks is a second build of lucerna with -march=x86-64-v3 (AVX2, no AVX-512:
# valgrind cannot execute AVX-512), made by this ExternalProject in <build>/valgrind-x86-64-v3.
# The sanitizer and fuzz builds do not register it: their binaries cannot run under valgrind, and
# the plain build already runs it. LC_VALGRIND_INNER marks the inner build, which adds nothing.
if(NOT LC_VALGRIND_INNER AND NOT LC_SANITIZE AND NOT LC_FUZZ)
  include(ExternalProject)
  set(lc_vg_dir ${CMAKE_BINARY_DIR}/valgrind-x86-64-v3)
  if(CMAKE_GENERATOR MATCHES "Make")
    set(lc_vg_build $(MAKE) lucerna_cli) # joins the outer make's job server (-j)
  else()
    set(lc_vg_build ${CMAKE_COMMAND} --build <BINARY_DIR> --target lucerna_cli)
  endif()
  ExternalProject_Add(lucerna_valgrind_build
    SOURCE_DIR ${PROJECT_SOURCE_DIR}
    BINARY_DIR ${lc_vg_dir}
    CMAKE_ARGS -DCMAKE_BUILD_TYPE=RelWithDebInfo
               -DCMAKE_C_COMPILER=${CMAKE_C_COMPILER}
               -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
               -DCMAKE_C_FLAGS=-march=x86-64-v3
               -DCMAKE_CXX_FLAGS=-march=x86-64-v3
               -DLC_WERROR=${LC_WERROR}
               -DLC_VALGRIND_INNER=ON
    BUILD_COMMAND ${lc_vg_build}
    BUILD_ALWAYS ON
    INSTALL_COMMAND ""
    STEP_TARGETS build)
  add_test(NAME valgrind
    COMMAND sh ${CMAKE_CURRENT_LIST_DIR}/run.sh ${lc_vg_dir}/lucerna
            ${PROJECT_SOURCE_DIR}/examples/receding-spheres.yaml ${CMAKE_CURRENT_BINARY_DIR}/valgrind-out)
  # RUN_SERIAL: memcheck keeps a core busy for half a minute, enough to push the timing checks
  # of other tests (the cli test's "interrupt stops within a second") over their limits.
  set_tests_properties(valgrind PROPERTIES LABELS valgrind TIMEOUT 600 SKIP_RETURN_CODE 77
                       RUN_SERIAL TRUE)
endif()
