# SPDX-License-Identifier: MIT
# What `make install` installs (docs/install.md): the program, liblucerna.so.0 (only the lc_*
# functions of include/lucerna/ exported: the headers set default visibility, everything else
# is built -fvisibility=hidden), one combined liblucerna.a, the headers, lucerna.pc, the CMake
# package Lucerna (Lucerna::lucerna, Lucerna::lucerna_static), the man pages and the bash
# completion. The per-layer static libraries stay as they are for the build and the tests.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(LC_SOVERSION 0)
set(LC_LAYER_LIBS)
foreach(t ${LC_PRESENT_MODULES})
  get_target_property(type ${t} TYPE)
  if(type STREQUAL "STATIC_LIBRARY")
    list(APPEND LC_LAYER_LIBS ${t})
  endif()
endforeach()

# The shared library: every layer whole, linked against the layers' dependencies.
add_library(lucerna_shared SHARED ${PROJECT_SOURCE_DIR}/cmake/lucerna_so.c)
set(LC_LAYER_FILES)
foreach(t ${LC_LAYER_LIBS})
  list(APPEND LC_LAYER_FILES $<TARGET_FILE:${t}>)
endforeach()
# The archives whole first, then the layer targets again for their own dependencies.
target_link_libraries(lucerna_shared PRIVATE -Wl,--whole-archive ${LC_LAYER_FILES}
  -Wl,--no-whole-archive ${LC_LAYER_LIBS} Threads::Threads m)
add_dependencies(lucerna_shared ${LC_LAYER_LIBS})
target_link_options(lucerna_shared PRIVATE -Wl,--no-undefined -Wl,-z,defs)
set_target_properties(lucerna_shared PROPERTIES OUTPUT_NAME lucerna
  VERSION ${PROJECT_VERSION} SOVERSION ${LC_SOVERSION}
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_include_directories(lucerna_shared INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

# The static library: the layers' archives merged into one (fat LTO objects, LTO sections
# then removed: plain object code any C compiler links).
set(LC_STATIC_LIB ${CMAKE_BINARY_DIR}/liblucerna.a)
set(LC_MRI "CREATE ${LC_STATIC_LIB}\n")
foreach(t ${LC_LAYER_LIBS})
  string(APPEND LC_MRI "ADDLIB $<TARGET_FILE:${t}>\n")
endforeach()
string(APPEND LC_MRI "SAVE\nEND\n")
file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/liblucerna.mri CONTENT "${LC_MRI}")
if(CMAKE_C_COMPILER_AR)
  set(LC_AR ${CMAKE_C_COMPILER_AR})
else()
  set(LC_AR ${CMAKE_AR})
endif()
add_custom_command(OUTPUT ${LC_STATIC_LIB}
  COMMAND ${CMAKE_COMMAND} -E rm -f ${LC_STATIC_LIB}
  COMMAND ${LC_AR} -M < ${CMAKE_BINARY_DIR}/liblucerna.mri
  # Only the real code: LTO bytecode would tie programs to this exact GCC.
  COMMAND ${CMAKE_OBJCOPY} -R .gnu.lto_* -R .gnu.debuglto_* ${LC_STATIC_LIB}
  DEPENDS ${LC_LAYER_LIBS} ${LC_LAYER_FILES} ${CMAKE_BINARY_DIR}/liblucerna.mri
  COMMENT "Merging the layers into liblucerna.a" VERBATIM)
add_custom_target(lucerna_static ALL DEPENDS ${LC_STATIC_LIB})

# What a static link needs beyond liblucerna.a (lucerna.pc's *.private, the CMake package).
set(LC_PC_REQUIRES_PRIVATE "libfyaml libpng OpenEXR libzstd zlib")
set(LC_PC_LIBS_PRIVATE "-lembree3 -pthread -ldl -lm")
configure_file(${PROJECT_SOURCE_DIR}/cmake/lucerna.pc.in ${CMAKE_BINARY_DIR}/lucerna.pc @ONLY)

set(LC_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Lucerna)
file(RELATIVE_PATH LC_REL_PREFIX ${CMAKE_INSTALL_PREFIX}/${LC_CMAKE_DIR} ${CMAKE_INSTALL_PREFIX})
configure_file(${PROJECT_SOURCE_DIR}/cmake/LucernaConfig.cmake.in
  ${CMAKE_BINARY_DIR}/LucernaConfig.cmake @ONLY)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/LucernaConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)

# Man pages and bash completion, generated from docs/ and the loader's key tables.
# Debian's python3 (and its python3-numpy) before any other on PATH.
if(EXISTS /usr/bin/python3 AND NOT Python3_EXECUTABLE)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(LC_MAN_DIR ${CMAKE_BINARY_DIR}/man)
# lucerna(1), one lucerna-COMMAND(1) per "## `lucerna COMMAND`" section of docs/cli.md, and
# lucerna-scene(5); a new command section gets its page without a change here.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/cli.md)
file(STRINGS ${PROJECT_SOURCE_DIR}/docs/cli.md LC_CLI_SECTIONS REGEX "^## `lucerna [a-z]+`$")
set(LC_MAN_PAGES lucerna.1)
foreach(line ${LC_CLI_SECTIONS})
  string(REGEX REPLACE "^## `lucerna ([a-z]+)`$" "lucerna-\\1.1" page "${line}")
  list(APPEND LC_MAN_PAGES ${page})
endforeach()
list(APPEND LC_MAN_PAGES lucerna-scene.5)
set(LC_MAN_OUT)
foreach(p ${LC_MAN_PAGES})
  list(APPEND LC_MAN_OUT ${LC_MAN_DIR}/${p})
endforeach()
file(GLOB LC_DOC_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/*.md)
add_custom_command(OUTPUT ${LC_MAN_OUT}
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/gen-man.py
          --docs ${PROJECT_SOURCE_DIR}/docs --version ${PROJECT_VERSION} --out ${LC_MAN_DIR}
  DEPENDS ${PROJECT_SOURCE_DIR}/scripts/gen-man.py ${LC_DOC_SOURCES}
  COMMENT "Generating the man pages from docs/" VERBATIM)
# lc_keys prints the --set keys from the loader's field tables (not installed).
add_executable(lc_keys ${PROJECT_SOURCE_DIR}/tools/keys/lc_keys.c)
target_compile_options(lc_keys PRIVATE ${LC_WARNINGS})
target_link_libraries(lc_keys PRIVATE lc_scene)
add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/completion/lucerna
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/gen-completion.py
          --cli $<TARGET_FILE:lucerna_cli> --keys $<TARGET_FILE:lc_keys>
          --out ${CMAKE_BINARY_DIR}/completion/lucerna
  DEPENDS ${PROJECT_SOURCE_DIR}/scripts/gen-completion.py lucerna_cli lc_keys
  COMMENT "Generating the bash completion" VERBATIM)
add_custom_target(lucerna_docs ALL DEPENDS ${LC_MAN_OUT} ${CMAKE_BINARY_DIR}/completion/lucerna)

install(TARGETS lucerna_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS lucerna_shared EXPORT LucernaTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} NAMELINK_SKIP)
install(TARGETS lucerna_shared LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} NAMELINK_ONLY)
install(FILES ${LC_STATIC_LIB} DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/lucerna DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.h")
install(FILES ${CMAKE_BINARY_DIR}/lucerna.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
install(FILES ${CMAKE_BINARY_DIR}/LucernaConfig.cmake ${CMAKE_BINARY_DIR}/LucernaConfigVersion.cmake
  DESTINATION ${LC_CMAKE_DIR})
foreach(p ${LC_MAN_PAGES})
  string(REGEX MATCH "[0-9]$" sec ${p})
  install(FILES ${LC_MAN_DIR}/${p} DESTINATION ${CMAKE_INSTALL_MANDIR}/man${sec})
endforeach()
install(FILES ${CMAKE_BINARY_DIR}/completion/lucerna
  DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)
# The Python module (python/lucerna): pure Python over liblucerna.so.0 with ctypes.
set(LC_PYTHON_DIR "lib/python3/dist-packages" CACHE STRING
  "Where `make install` puts the Python module, relative to the prefix")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/python/lucerna DESTINATION ${LC_PYTHON_DIR}
  FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)

# `make uninstall` (the Makefile) removes what build/install_manifest.txt lists.

# lc_version() (src/scene/edit.c).
target_compile_definitions(lc_scene PRIVATE LC_VERSION="${PROJECT_VERSION}")
