import common
common.frame(aa=False)
floor, sphere, box = common.floor_sphere_box()
l = common.lamp()
l.falloff_type = 'INVERSE_SQUARE'
l.distance = 5
