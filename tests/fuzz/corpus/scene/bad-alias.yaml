format: lucerna/1
world: &w {horizon_color: [0, 0, 0]}
camera: *w
