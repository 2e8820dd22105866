# The manual's soft ray shadows: a point lamp whose shadow rays go to a disc of diameter
# Soft Size, Samples² rays per shading sample. A ball and a thin pole stand on a floor, so
# the penumbra widens with the distance from the caster. The figures are variants through
# --set (scripts/gallery.sh):
#   --set objects.Lamp.lamp.shadow_soft_size=2 --set objects.Lamp.lamp.shadow_ray_samples=4
#   --set objects.Lamp.lamp.shadow_ray_sample_method=CONSTANT_QMC
format: lucerna/1
compat: "2.49"
render:
  resolution_x: 480
  resolution_y: 270
  antialiasing_samples: 8
world:
  horizon_color: [0.05, 0.05, 0.08]
camera:
  location: [4.5, -9, 7]
  look_at: [0.6, 0.8, 0.4]
materials:
  - name: floor
    diffuse_color: [0.8, 0.8, 0.8]
    specular_intensity: 0
  - name: ball
    diffuse_color: [0.85, 0.35, 0.15]
    specular_hardness: 40
  - name: pole
    diffuse_color: [0.2, 0.45, 0.8]
objects:
  - {name: Floor, type: MESH, material: floor, mesh: {primitive: PLANE, radius: 12}}
  - {name: Ball, type: MESH, material: ball, use_smooth: true, location: [-0.6, 0, 1], mesh: {primitive: UV_SPHERE}}
  - {name: Pole, type: MESH, material: pole, use_smooth: true, location: [2, -1.2, 1.5], mesh: {primitive: CYLINDER, radius: 0.12, depth: 3}}
  - name: Lamp
    type: LAMP
    location: [-3, -1, 5.5]
    lamp:
      energy: 1.2
      distance: 20
      falloff_type: INVERSE_LINEAR
      shadow_method: RAY_SHADOW
      shadow_soft_size: 1.0
      shadow_ray_samples: 1
