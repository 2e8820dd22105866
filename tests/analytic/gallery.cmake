# SPDX-License-Identifier: MIT
lc_test(gallery analytic/test_gallery.c analytic lc_render)
