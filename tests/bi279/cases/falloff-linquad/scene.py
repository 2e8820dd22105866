import common
common.frame(aa=False)
floor, sphere, box = common.floor_sphere_box()
l = common.lamp()
l.falloff_type = 'LINEAR_QUADRATIC_WEIGHTED'
l.distance = 6
l.linear_attenuation = 0.4
l.quadratic_attenuation = 0.3
