# SPDX-License-Identifier: MIT
import common
common.frame(filt='TENT', osa=8)
common.floor_sphere_box()
