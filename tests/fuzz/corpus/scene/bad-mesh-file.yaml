format: lucerna/1
objects:
  - {name: m, type: MESH, mesh: {file: no-such-file.obj}}
