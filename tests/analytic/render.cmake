# SPDX-License-Identifier: MIT
lc_test(render_closed analytic/test_render_closed.c analytic lc_render)
