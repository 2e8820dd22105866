format: lucerna/1
render: {resolution_x: [1, 2
