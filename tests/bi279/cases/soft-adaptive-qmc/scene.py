# SPDX-License-Identifier: MIT
import common
common.frame(aa=False)
floor, sphere, box = common.floor_sphere_box()
l = common.lamp()
l.shadow_ray_sample_method = 'ADAPTIVE_QMC'
l.shadow_ray_samples = 4
l.shadow_soft_size = 1.5
l.shadow_adaptive_threshold = 0.01
