# SPDX-License-Identifier: MIT
lc_test(accel unit/test_accel.c unit lc_accel Threads::Threads)
