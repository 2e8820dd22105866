# SPDX-License-Identifier: MIT
import common
common.frame(filt='BOX', osa=16)
common.floor_sphere_box()
