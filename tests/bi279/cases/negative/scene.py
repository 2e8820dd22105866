import bpy
import common
common.frame(aa=False)
floor, sphere, box = common.floor_sphere_box()
# A second, Negative point lamp beside the startup lamp, darkening the floor near the sphere.
data = bpy.data.lamps.new('Negative', 'POINT')
data.energy = 0.6
data.distance = 3
data.falloff_type = 'INVERSE_LINEAR'
data.use_negative = True
data.shadow_method = 'NOSHADOW'
ob = bpy.data.objects.new('Negative', data)
ob.location = (-1.5, -0.5, 0.5)
bpy.context.scene.objects.link(ob)
