# The manual's Only Shadow: a lamp that adds no light and only casts a shadow, used to put a
# shadow where the lighting alone would not. "Key" lights the scene from the front right and
# casts no shadow; "Shadow" (Only Shadow, ray shadows, behind and left of the cube) takes its
# energy away wherever the cube hides it, so the cube's shadow falls to the front right. Off:
#   --set objects.Shadow.lamp.energy=0
format: lucerna/1
compat: "2.49"
render:
  resolution_x: 480
  resolution_y: 270
  antialiasing_samples: 8
world:
  horizon_color: [0.05, 0.05, 0.08]
camera:
  location: [6, -9, 6]
  look_at: [0.5, 0, 0.5]
materials:
  - name: floor
    diffuse_color: [0.8, 0.8, 0.8]
    specular_intensity: 0
  - {name: cube, diffuse_color: [0.3, 0.7, 0.35], specular_intensity: 0.3}
objects:
  - {name: Floor, type: MESH, material: floor, mesh: {primitive: PLANE, radius: 12}}
  - {name: Cube, type: MESH, material: cube, location: [0, 0, 0.8], rotation_euler: [0, 0, 0.4], mesh: {primitive: CUBE, radius: 0.8}}
  - name: Key
    type: LAMP
    location: [4, -5, 6]
    lamp: {energy: 1.0, distance: 20, falloff_type: INVERSE_LINEAR, shadow_method: NOSHADOW}
  - name: Shadow
    type: LAMP
    location: [-3, 4, 5]
    lamp:
      energy: 0.6
      distance: 20
      falloff_type: INVERSE_LINEAR
      shadow_method: RAY_SHADOW
      shadow_soft_size: 1.5
      shadow_ray_samples: 6
      use_only_shadow: true
