import common
common.frame(aa=False)
floor, sphere, box = common.floor_sphere_box()
l = common.lamp()
for m in (common.material(), sphere.active_material):
    m.specular_shader = 'TOON'
    m.specular_intensity = 0.8
    m.specular_hardness = 30
    m.specular_ior = 3.0
    m.specular_slope = 0.15
    m.specular_toon_size = 0.3
