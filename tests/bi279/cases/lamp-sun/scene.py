# SPDX-License-Identifier: MIT
# A sun with a hard ray shadow: no falloff (bi-lamp-types.md §3).
import bpy, math, common
common.frame(aa=False)
common.floor_sphere_box()
l = common.typed_lamp('SUN', rotation=(0.6, 0.2, 0.4))
l.energy = 0.8
l.shadow_method = 'RAY_SHADOW'
l.shadow_ray_samples = 1
