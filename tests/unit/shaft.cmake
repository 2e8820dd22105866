lc_test(shaft unit/test_shaft.c unit lc_accel)
