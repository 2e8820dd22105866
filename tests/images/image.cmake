# SPDX-License-Identifier: MIT
lc_test(image images/test_image.c images lc_io)
