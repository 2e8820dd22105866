import common
common.frame(aa=False)
floor, sphere, box = common.floor_sphere_box()
l = common.lamp()
for m in (common.material(), sphere.active_material):
    m.diffuse_shader = 'MINNAERT'
    m.darkness = 0.6
    m.specular_shader = 'WARDISO'
    m.specular_slope = 0.08
