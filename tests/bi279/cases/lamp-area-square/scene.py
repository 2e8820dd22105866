# SPDX-License-Identifier: MIT
# A square area lamp, 1 sample: form factor of the whole square, hard shadow from its centre
# (Constant Jittered, S = 1; bi-lamp-types.md §5).
import bpy, math, common
common.frame(aa=False)
common.floor_sphere_box()
l = common.typed_lamp('AREA', location=(1.0, -1.5, 3.5), rotation=(0.35, 0.2, 0.0))
l.size = 1.5
l.distance = 3.0
l.shadow_method = 'RAY_SHADOW'
l.shadow_ray_sample_method = 'CONSTANT_JITTERED'
l.shadow_ray_samples_x = 1
