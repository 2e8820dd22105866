format: lucerna/1
camera: {lens: "Ã("}
