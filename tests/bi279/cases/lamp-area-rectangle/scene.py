# SPDX-License-Identifier: MIT
# A rectangular area lamp with gamma, 1 sample, hard shadow (bi-lamp-types.md §5).
import bpy, math, common
common.frame(aa=False)
common.floor_sphere_box()
l = common.typed_lamp('AREA', location=(-0.5, -1.0, 3.0), rotation=(0.3, -0.2, 0.5))
l.shape = 'RECTANGLE'
l.size = 2.5
l.size_y = 0.6
l.gamma = 0.8
l.distance = 2.0
l.shadow_method = 'RAY_SHADOW'
l.shadow_ray_sample_method = 'CONSTANT_JITTERED'
l.shadow_ray_samples_x = 1
l.shadow_ray_samples_y = 1
