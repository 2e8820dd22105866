# SPDX-License-Identifier: MIT
# A square spot without blend, hard ray shadow (bi-lamp-types.md §2.2).
import bpy, math, common
common.frame(aa=False)
common.floor_sphere_box()
l = common.typed_lamp('SPOT', location=(0.0, -0.5, 4.5), rotation=(0.2, 0.0, 0.3))
l.spot_size = math.radians(55)
l.spot_blend = 0.0
l.use_square = True
l.falloff_type = 'CONSTANT'
l.shadow_method = 'RAY_SHADOW'
l.shadow_ray_samples = 1
