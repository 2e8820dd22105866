import common
common.frame(aa=False)
floor, sphere, box = common.floor_sphere_box()
l = common.lamp()
l.falloff_type = 'INVERSE_LINEAR'
l.distance = 8.2
l.use_sphere = True
