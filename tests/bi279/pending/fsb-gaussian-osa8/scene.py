# SPDX-License-Identifier: MIT
import common
common.frame(filt='GAUSSIAN', osa=8)
common.floor_sphere_box()
