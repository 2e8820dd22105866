import common
import bpy
common.frame(aa=False)
floor, sphere, box = common.floor_sphere_box()
bpy.context.scene.objects.unlink(sphere)
bpy.ops.mesh.primitive_ico_sphere_add(subdivisions=3, size=0.9, location=(-0.6, 0.9, 0))
ico = bpy.context.active_object
for p in ico.data.polygons:
    p.use_smooth = True
ico.data.materials.append(bpy.data.materials['Red'])
ico['lucerna_primitive'] = '{primitive: ICO_SPHERE, subdivisions: 3, size: 0.9}'
bpy.context.scene.objects.unlink(box)
bpy.ops.mesh.primitive_cylinder_add(vertices=12, radius=0.5, depth=1.2, location=(1.2, -1.3, -0.4))
cyl = bpy.context.active_object
cyl.data.materials.append(common.material())
cyl['lucerna_primitive'] = '{primitive: CYLINDER, vertices: 12, radius: 0.5, depth: 1.2}'
