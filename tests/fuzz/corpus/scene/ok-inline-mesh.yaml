format: lucerna/1
compat: "2.79"
objects:
  - name: Quad
    type: MESH
    use_smooth: true
    scale: [1, -1, 2]
    mesh:
      vertices: [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.5, 1]]
      faces: [[0, 1, 2, 3], [0, 1, 4], [1, 2, 4, 3, 0]]
  - name: Lamp
    type: LAMP
    location: [0, 0, 3]
    lamp:
      falloff_type: CUSTOM_CURVE
      falloff_curve: {points: [[0, 1], [0.25, 0.8], [1, 0]], handle_types: [AUTO_CLAMPED, VECTOR, AUTO], extend: HORIZONTAL, use_clip: false}
      use_sphere: true
      shadow_method: RAY_SHADOW
      shadow_ray_sample_method: CONSTANT_QMC
      shadow_ray_samples: 4
      shadow_soft_size: 0.5
