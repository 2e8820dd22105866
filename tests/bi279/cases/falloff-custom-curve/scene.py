import common
common.frame(aa=False)
floor, sphere, box = common.floor_sphere_box()
l = common.lamp()
l.falloff_type = 'CUSTOM_CURVE'
l.distance = 12
c = l.falloff_curve.curves[0]
c.points.new(0.4, 0.7)
c.points[1].handle_type = 'AUTO'
l.falloff_curve.update()
