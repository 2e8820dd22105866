format: lucerna/1
