# Reference tests against BI 2.79's own renders (tests/bi279/README.md).
lc_test(bi279 bi279/test_bi279.c bi279 lucerna)
lc_test(bi279_primitives bi279/test_bi279_primitives.c bi279 lc_geom)
