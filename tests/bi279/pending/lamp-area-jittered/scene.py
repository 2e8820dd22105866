# SPDX-License-Identifier: MIT
# A square area lamp, 3 x 3 Constant Jittered samples with Umbra (bi-lamp-types.md §5.3).
import bpy, math, common
common.frame(aa=False)
common.floor_sphere_box()
l = common.typed_lamp('AREA', location=(1.0, -1.5, 3.5), rotation=(0.35, 0.2, 0.0))
l.size = 1.5
l.distance = 3.0
l.shadow_method = 'RAY_SHADOW'
l.shadow_ray_sample_method = 'CONSTANT_JITTERED'
l.shadow_ray_samples_x = 3
l.use_umbra = True
