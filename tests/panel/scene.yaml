# The manual's "Render example": a row of spheres receding from a lamp. Light diminishes with
# distance (Inverse Linear, Dist 20 — Blender 2.49's default lamp).
format: lucerna/1
compat: "2.49"
render:
  resolution_x: 640
  resolution_y: 360
  resolution_percentage: 50
world:
  horizon_color: [0.05, 0.05, 0.08]
camera:
  location: [14, -13, 7]
  look_at: [5, 4, 0.5]
materials:
  - name: floor
    diffuse_color: [0.8, 0.8, 0.8]
  - name: ball
    diffuse_color: [0.9, 0.45, 0.2]
    specular_hardness: 40
objects:
  - name: Floor
    type: MESH
    material: floor
    mesh: {primitive: PLANE, radius: 30}
  - {name: Sphere.0, type: MESH, material: ball, use_smooth: true, location: [0, 0, 1], mesh: {primitive: UV_SPHERE}}
  - {name: Sphere.1, type: MESH, material: ball, use_smooth: true, location: [0, 4, 1], mesh: {primitive: UV_SPHERE}}
  - {name: Sphere.2, type: MESH, material: ball, use_smooth: true, location: [0, 8, 1], mesh: {primitive: UV_SPHERE}}
  - {name: Sphere.3, type: MESH, material: ball, use_smooth: true, location: [0, 12, 1], mesh: {primitive: UV_SPHERE}}
  - {name: Sphere.4, type: MESH, material: ball, use_smooth: true, location: [0, 16, 1], mesh: {primitive: UV_SPHERE}}
  - {name: Sphere.5, type: MESH, material: ball, use_smooth: true, location: [0, 20, 1], mesh: {primitive: UV_SPHERE}}
  - name: Lamp
    type: LAMP
    location: [3, -4, 4]
    lamp:
      energy: 1.5
      distance: 20
      falloff_type: INVERSE_LINEAR
      shadow_method: RAY_SHADOW
