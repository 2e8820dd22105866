# The manual's "Various Distance settings", "Quad enabled" and "Sphere" figures, and its
# falloff types: a lamp close to a group of planes that stretches to 40 BU, shadows off.
# Panel k (0..9) has radius 1.25 and its centre at x = -2.5 (k even) or 2.5 (k odd),
# y = 4(k + 1), z = 1.25; each is turned to face the lamp at (0, 0, 2.5), so N·L = 1 at its
# centre, which is sqrt(7.8125 + y²) BU from the lamp: 4.9 for the nearest, 40.1 for the
# farthest. The yellow bulb is a shadeless sphere marking the lamp (shadows are off, so it
# casts nothing). The figures are variants of this one file, through --set, e.g.
#   --set objects.Lamp.lamp.distance=10                                Dist 10 (Inverse Linear)
#   --set objects.Lamp.lamp.falloff_type=LINEAR_QUADRATIC_WEIGHTED     Quad 1, Linear 0
#   --set objects.Lamp.lamp.use_sphere=true                            the clipping sphere
# scripts/gallery.sh renders them all into docs/gallery/ (docs/gallery.md);
# tests/analytic/test_gallery.c checks what the manual says about them.
format: lucerna/1
compat: "2.49"
render:
  resolution_x: 480
  resolution_y: 270
  antialiasing_samples: 8
world:
  horizon_color: [0.02, 0.02, 0.03]
camera:
  location: [3, -12, 12]
  look_at: [0, 15, 0]
materials:
  - name: panel
    diffuse_color: [0.8, 0.8, 0.8]
    specular_intensity: 0
  - name: bulb
    diffuse_color: [1.0, 0.85, 0.4]
    use_shadeless: true
  - name: floor
    diffuse_color: [0.55, 0.55, 0.6]
    specular_intensity: 0
objects:
  - {name: Floor, type: MESH, material: floor, location: [0, 20, 0], mesh: {primitive: PLANE, radius: 40}}
  - {name: Panel.0, type: MESH, material: panel, location: [-2.5, 4, 1.25], look_at: [0, 0, 2.5], mesh: {primitive: PLANE, radius: 1.25}}
  - {name: Panel.1, type: MESH, material: panel, location: [2.5, 8, 1.25], look_at: [0, 0, 2.5], mesh: {primitive: PLANE, radius: 1.25}}
  - {name: Panel.2, type: MESH, material: panel, location: [-2.5, 12, 1.25], look_at: [0, 0, 2.5], mesh: {primitive: PLANE, radius: 1.25}}
  - {name: Panel.3, type: MESH, material: panel, location: [2.5, 16, 1.25], look_at: [0, 0, 2.5], mesh: {primitive: PLANE, radius: 1.25}}
  - {name: Panel.4, type: MESH, material: panel, location: [-2.5, 20, 1.25], look_at: [0, 0, 2.5], mesh: {primitive: PLANE, radius: 1.25}}
  - {name: Panel.5, type: MESH, material: panel, location: [2.5, 24, 1.25], look_at: [0, 0, 2.5], mesh: {primitive: PLANE, radius: 1.25}}
  - {name: Panel.6, type: MESH, material: panel, location: [-2.5, 28, 1.25], look_at: [0, 0, 2.5], mesh: {primitive: PLANE, radius: 1.25}}
  - {name: Panel.7, type: MESH, material: panel, location: [2.5, 32, 1.25], look_at: [0, 0, 2.5], mesh: {primitive: PLANE, radius: 1.25}}
  - {name: Panel.8, type: MESH, material: panel, location: [-2.5, 36, 1.25], look_at: [0, 0, 2.5], mesh: {primitive: PLANE, radius: 1.25}}
  - {name: Panel.9, type: MESH, material: panel, location: [2.5, 40, 1.25], look_at: [0, 0, 2.5], mesh: {primitive: PLANE, radius: 1.25}}
  - {name: Bulb, type: MESH, material: bulb, location: [0, 0, 2.5], mesh: {primitive: UV_SPHERE, size: 0.2}}
  - name: Lamp
    type: LAMP
    location: [0, 0, 2.5]
    lamp:
      energy: 1.0
      distance: 20
      falloff_type: INVERSE_LINEAR
      shadow_method: NOSHADOW
