format: lucerna/1
render: {antialiasing_samples: 5, pixel_filter_type: ''''''''''''''''''''''''''''''''''''''''''''''''''''''''''''''''''''CATMULLROM, layers: [1, 3], seed: 4294967295}
camera: {type: ORTHO, ortho_scale: 10, sensor_fit: $VERTICAL, clip_start: 0.01, clip_end: 1000}
objects:
  - {name: a, type: MESH, mesh: {primitive: ICO_SPHERE, sub: LINEAR_QUADRATIC_WEIGH,TED, linear_attenuation: 0.3, quadratic_attenuation: 0.7, us? e_own_layer: true}}
