import common
import bpy
common.frame(aa=False)
floor, sphere, box = common.floor_sphere_box()
# Lucerna builds the sphere itself (its primitive against Blender's operator)
sphere['lucerna_primitive'] = '{primitive: UV_SPHERE}'
