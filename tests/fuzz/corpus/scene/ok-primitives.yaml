format: lucerna/1
render: {antialiasing_samples: 5, pixel_filter_type: CATMULLROM, layers: [1, 3], seed: 4294967295}
camera: {type: ORTHO, ortho_scale: 10, sensor_fit: VERTICAL, clip_start: 0.01, clip_end: 1000}
objects:
  - {name: a, type: MESH, mesh: {primitive: ICO_SPHERE, subdivisions: 2}}
  - {name: b, type: MESH, mesh: {primitive: CYLINDER, vertices: 8, depth: 3}}
  - {name: c, type: MESH, layers: [2], mesh: {primitive: UV_SPHERE, segments: 6, ring_count: 4}}
  - {name: d, type: LAMP, rotation_euler: [0, 1, 0], lamp: {falloff_type: LINEAR_QUADRATIC_WEIGHTED, linear_attenuation: 0.3, quadratic_attenuation: 0.7, use_own_layer: true}}
