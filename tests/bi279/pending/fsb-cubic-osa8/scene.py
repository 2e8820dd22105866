# SPDX-License-Identifier: MIT
import common
common.frame(filt='CUBIC', osa=8)
common.floor_sphere_box()
