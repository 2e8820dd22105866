# SPDX-License-Identifier: MIT
lc_test(loader loader/test_loader.c loader lc_scene)
lc_test(loader_pathological loader/test_loader_pathological.c loader lc_scene)
