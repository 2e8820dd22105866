# The manual's lamp buttons Negative, No Diffuse, No Specular and Layer. "Lamp" (in front, to
# the left, ray shadows) is the lamp whose buttons change; "Fill" is a dim Constant lamp high
# above that lights everything evenly, so a Negative lamp has something to take light from.
# Lamp is on layer 1 (Blender's layer 2) and so is only the blue ball; the floor and the other
# balls are on layer 0. The variants, through --set (scripts/gallery.sh):
#   --set objects.Lamp.lamp.use_negative=true     Negative: takes light away
#   --set objects.Lamp.lamp.use_diffuse=false     No Diffuse: only its highlights
#   --set objects.Lamp.lamp.use_specular=false    No Specular: no highlights from it
#   --set objects.Lamp.lamp.use_own_layer=true    Layer: lights only the blue ball
format: lucerna/1
compat: "2.49"
render:
  resolution_x: 480
  resolution_y: 270
  antialiasing_samples: 8
  layers: [0, 1]
world:
  horizon_color: [0.05, 0.05, 0.08]
camera:
  location: [0, -10, 5]
  look_at: [0, 0, 0.8]
materials:
  - name: floor
    diffuse_color: [0.8, 0.8, 0.8]
    specular_intensity: 0
  - {name: red, diffuse_color: [0.85, 0.2, 0.15], specular_hardness: 30, specular_intensity: 0.8}
  - {name: white, diffuse_color: [0.8, 0.8, 0.8], specular_hardness: 30, specular_intensity: 0.8}
  - {name: blue, diffuse_color: [0.2, 0.4, 0.9], specular_hardness: 30, specular_intensity: 0.8}
objects:
  - {name: Floor, type: MESH, material: floor, mesh: {primitive: PLANE, radius: 12}}
  - {name: Ball.Red, type: MESH, material: red, use_smooth: true, location: [-2.6, 0, 1], mesh: {primitive: UV_SPHERE}}
  - {name: Ball.White, type: MESH, material: white, use_smooth: true, location: [0, 0, 1], mesh: {primitive: UV_SPHERE}}
  - {name: Ball.Blue, type: MESH, material: blue, use_smooth: true, location: [2.6, 0, 1], layers: [0, 1], mesh: {primitive: UV_SPHERE}}
  - name: Fill
    type: LAMP
    location: [0, -2, 12]
    lamp: {energy: 0.7, falloff_type: CONSTANT}
  - name: Lamp
    type: LAMP
    location: [-3, -4, 4]
    layers: [1]
    lamp:
      energy: 0.6
      distance: 10
      falloff_type: INVERSE_LINEAR
      shadow_method: RAY_SHADOW
