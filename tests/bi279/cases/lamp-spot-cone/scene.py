# SPDX-License-Identifier: MIT
# A round spot with a blend zone and a hard ray shadow (bi-lamp-types.md §2).
import bpy, math, common
common.frame(aa=False)
common.floor_sphere_box()
l = common.typed_lamp('SPOT', location=(0.5, -1.0, 4.0), rotation=(0.25, 0.1, 0.0))
l.spot_size = math.radians(70)
l.spot_blend = 0.3
l.shadow_method = 'RAY_SHADOW'
l.shadow_ray_samples = 1
