lc_test(shadow_cull analytic/test_shadow_cull.c analytic lc_render)
