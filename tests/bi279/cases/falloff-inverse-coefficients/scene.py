import common
common.frame(aa=False)
floor, sphere, box = common.floor_sphere_box()
l = common.lamp()
l.falloff_type = 'INVERSE_COEFFICIENTS'
l.constant_coefficient = 0.5
l.linear_coefficient = 0.1
l.quadratic_coefficient = 0.02
