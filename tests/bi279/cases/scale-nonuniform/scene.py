import common
common.frame(aa=False)
floor, sphere, box = common.floor_sphere_box()
sphere.scale = (1.5, 1.0, 0.7)
sphere.rotation_euler = (0.3, 0.0, 0.5)
box.scale = (0.8, 0.4, 0.6)
box.rotation_euler = (0.0, 0.0, 0.4)
for p in box.data.polygons:
    p.use_smooth = True
