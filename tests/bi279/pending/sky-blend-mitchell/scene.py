# SPDX-License-Identifier: MIT
import common
common.frame()
import bpy
floor, sphere, box = common.floor_sphere_box()
w = bpy.context.scene.world
w.use_sky_blend = True
w.horizon_color = (0.6, 0.35, 0.2)
w.zenith_color = (0.05, 0.1, 0.5)
