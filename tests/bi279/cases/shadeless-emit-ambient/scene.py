import common
common.frame(aa=False)
floor, sphere, box = common.floor_sphere_box()
l = common.lamp()
import bpy
bpy.context.scene.world.ambient_color = (0.2, 0.3, 0.1)
sphere.active_material.emit = 0.3
sphere.active_material.ambient = 0.6
common.material().use_shadeless = False
box.active_material = common.material().copy()
box.active_material.use_shadeless = True
