# SPDX-License-Identifier: MIT
import common
common.frame(filt='QUADRATIC', osa=8)
common.floor_sphere_box()
