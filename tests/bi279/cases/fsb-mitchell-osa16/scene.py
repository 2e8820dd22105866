# SPDX-License-Identifier: MIT
import common
common.frame(filt='MITCHELL', osa=16)
common.floor_sphere_box()
