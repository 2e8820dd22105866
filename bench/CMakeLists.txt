# SPDX-License-Identifier: MIT
# The benchmark's raw-Embree limit (bench/README in docs/performance.md). Built only with
# -DLC_BENCH=ON; it reaches into the renderer's internal state, so it links the layers.
find_package(embree 3 REQUIRED)
add_executable(embree_limit embree_limit.c)
target_compile_options(embree_limit PRIVATE ${LC_WARNINGS})
target_link_libraries(embree_limit PRIVATE lucerna embree Threads::Threads m)
