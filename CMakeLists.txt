# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.20)
project(lucerna VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_C_VISIBILITY_PRESET hidden)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The layers also go into the shared liblucerna.so (cmake/install.cmake).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_definitions(_POSIX_C_SOURCE=200809L)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
# The default build (`make`) optimises as the benchmark's Release build does: at -O2 GCC 12
# vectorises only loops that need no remainder, and the shadow batches have one.
string(REPLACE "-O2" "-O3" CMAKE_C_FLAGS_RELWITHDEBINFO "${CMAKE_C_FLAGS_RELWITHDEBINFO}")

option(LC_WERROR "Treat warnings as errors" OFF)
# Link-time optimisation in optimised builds: the hot shadow loop calls across layers
# (lamp → qmc → accel), which only LTO can inline.
option(LC_LTO "Link-time optimisation for optimised builds" ON)
if(LC_LTO AND NOT CMAKE_BUILD_TYPE STREQUAL "Debug")
  include(CheckIPOSupported)
  check_ipo_supported(RESULT LC_IPO_OK OUTPUT LC_IPO_MSG LANGUAGES C)
  if(LC_IPO_OK)
    set(CMAKE_INTERPROCEDURAL_OPTIMIZATION ON)
    # The layers' objects carry real code beside the LTO bytecode, so that the installed
    # liblucerna.a links without LTO too (cmake/install.cmake strips the bytecode from it).
    if(CMAKE_C_COMPILER_ID STREQUAL "GNU")
      set(LC_FAT_LTO -ffat-lto-objects)
    endif()
  endif()
endif()
# No code reads errno after a libm call or the floating-point exception flags. Without these
# GCC keeps a branch to the libm sqrtf (for errno) in every loop that takes a square root,
# and will not if-convert a floating-point compare (it might raise "invalid"): such loops do
# not vectorise. Neither flag changes a computed value (unlike -ffast-math).
add_compile_options($<$<COMPILE_LANGUAGE:C>:-fno-math-errno> $<$<COMPILE_LANGUAGE:C>:-fno-trapping-math>)
option(LC_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)

set(LC_WARNINGS -Wall -Wextra -Wshadow $<$<COMPILE_LANGUAGE:C>:-Wstrict-prototypes> $<$<COMPILE_LANGUAGE:C>:-Wmissing-prototypes>
    -Wno-unused-parameter -Wvla)
if(LC_WERROR)
  list(APPEND LC_WARNINGS -Werror)
endif()
if(LC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
# cairo draws `lucerna falloff --plot` (SVG and PNG); the command opens it when it plots.
pkg_check_modules(CAIRO REQUIRED cairo)

# The SONAME of the shared library `lib` matching `pattern` in the list `libs`, for dlopen:
# assimp and cairo are opened when needed, not linked (docs/performance.md: start-up).
function(lc_soname out pattern libs)
  foreach(lib ${libs})
    if(lib MATCHES "${pattern}")
      execute_process(COMMAND ${CMAKE_OBJDUMP} -p ${lib} OUTPUT_VARIABLE dump ERROR_QUIET)
      string(REGEX MATCH "SONAME +([^\n ]+)" m "${dump}")
      if(CMAKE_MATCH_1)
        set(${out} ${CMAKE_MATCH_1} PARENT_SCOPE)
        return()
      endif()
    endif()
  endforeach()
  message(FATAL_ERROR "cannot read the SONAME of ${pattern} in ${libs}")
endfunction()
lc_soname(LC_CAIRO_SONAME "cairo" "${CAIRO_LINK_LIBRARIES}")

# One static library per layer (src/<module>/CMakeLists.txt); dependencies point downward
# only, so lucerna_lamp (core + qmc + lamp) links against libc and libm alone.
function(lc_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS" ${ARGN})
  if(NOT M_SOURCES) # a layer not written yet
    add_library(lc_${name} INTERFACE)
    target_include_directories(lc_${name} INTERFACE ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(lc_${name} INTERFACE ${M_DEPS} m)
    return()
  endif()
  add_library(lc_${name} STATIC ${M_SOURCES})
  target_include_directories(lc_${name} PUBLIC ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/src)
  target_compile_options(lc_${name} PRIVATE ${LC_WARNINGS} ${LC_FAT_LTO})
  target_link_libraries(lc_${name} PUBLIC ${M_DEPS} m)
endfunction()

set(LC_MODULES core qmc lamp shade geom accel blend scene io render)
set(LC_PRESENT_MODULES)
foreach(m ${LC_MODULES})
  if(EXISTS ${PROJECT_SOURCE_DIR}/src/${m}/CMakeLists.txt)
    add_subdirectory(src/${m})
    list(APPEND LC_PRESENT_MODULES lc_${m})
  endif()
endforeach()

# `lucerna panel`'s web server: a library of its own, linked by the CLI only.
add_subdirectory(src/panel)

# The model alone, for embedding: core + qmc + lamp.
add_library(lucerna_lamp INTERFACE)
target_link_libraries(lucerna_lamp INTERFACE lc_lamp lc_qmc lc_core)

# The whole library.
add_library(lucerna INTERFACE)
target_link_libraries(lucerna INTERFACE ${LC_PRESENT_MODULES} Threads::Threads m)

file(GLOB LC_CLI_SRC CONFIGURE_DEPENDS tools/lucerna/*.c)
add_executable(lucerna_cli ${LC_CLI_SRC})
set_target_properties(lucerna_cli PROPERTIES OUTPUT_NAME lucerna)
target_compile_options(lucerna_cli PRIVATE ${LC_WARNINGS})
target_compile_definitions(lucerna_cli PRIVATE LC_VERSION="${PROJECT_VERSION}")
target_link_libraries(lucerna_cli PRIVATE lucerna lc_panel ${CMAKE_DL_LIBS})
# cairo's headers only: cairo_dl.c opens the library when a plot is drawn.
target_include_directories(lucerna_cli SYSTEM PRIVATE ${CAIRO_INCLUDE_DIRS})
target_compile_definitions(lucerna_cli PRIVATE LC_CAIRO_SONAME="${LC_CAIRO_SONAME}")

# liblucerna.so / liblucerna.a, headers, pkg-config and CMake packages, man pages, completion.
include(cmake/install.cmake)

enable_testing()
add_subdirectory(tests)

option(LC_BENCH "Build the benchmark's raw-Embree limit (bench/, make bench)" OFF)
if(LC_BENCH)
  add_subdirectory(bench)
endif()
