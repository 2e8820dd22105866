format: lucerna/1
objects:
  - {name: m, type: MESH, mesh: {vertices: [[0,0,0],[1,0,0],[0,1,0]], faces: [[0, 1, 3]]}}
