# SPDX-License-Identifier: MIT
lc_test(render_more analytic/test_render_more.c analytic lc_render lc_io)
