# SPDX-License-Identifier: MIT
import common
common.frame(filt='MITCHELL', osa=8)
common.floor_sphere_box()
