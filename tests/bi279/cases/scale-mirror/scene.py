import common
common.frame(aa=False)
floor, sphere, box = common.floor_sphere_box()
sphere.scale = (-1.2, 1.0, 0.8)
