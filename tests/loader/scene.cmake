lc_test(loader loader/test_loader.c loader lc_scene)
