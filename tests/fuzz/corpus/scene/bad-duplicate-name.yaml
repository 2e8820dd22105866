format: lucerna/1
objects:
  - {name: m, type: LAMP}
  - {name: m, type: LAMP}
