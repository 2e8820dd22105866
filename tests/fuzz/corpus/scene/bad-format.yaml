format: lucerna/2
