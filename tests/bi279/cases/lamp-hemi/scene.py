# SPDX-License-Identifier: MIT
# A hemi lamp: 0.5·N·L + 0.5 and its own specular, never a shadow (bi-lamp-types.md §4).
import bpy, math, common
common.frame(aa=False)
common.floor_sphere_box()
l = common.typed_lamp('HEMI', rotation=(0.5, -0.3, 0.2))
l.energy = 0.7
