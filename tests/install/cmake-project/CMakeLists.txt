# SPDX-License-Identifier: MIT
# A program that knows Lucerna only through find_package(Lucerna) (tests/install/test_install.sh).
cmake_minimum_required(VERSION 3.20)
project(lucerna_consumer C)
find_package(Lucerna 0.1 REQUIRED)
add_executable(app_shared ${LC_EXAMPLE})
target_link_libraries(app_shared PRIVATE Lucerna::lucerna)
add_executable(app_static ${LC_EXAMPLE})
target_link_libraries(app_static PRIVATE Lucerna::lucerna_static)
