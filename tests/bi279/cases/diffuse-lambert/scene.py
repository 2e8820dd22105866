import common
common.frame(aa=False)
floor, sphere, box = common.floor_sphere_box()
l = common.lamp()
for m in (common.material(), sphere.active_material):
    m.diffuse_shader = 'LAMBERT'
    m.roughness = 0.9
    m.darkness = 1.4
    m.diffuse_fresnel = 1.2 if m.diffuse_shader == "FRESNEL" else m.diffuse_fresnel
    m.diffuse_fresnel_factor = 0.7 if m.diffuse_shader == "FRESNEL" else m.diffuse_fresnel_factor
