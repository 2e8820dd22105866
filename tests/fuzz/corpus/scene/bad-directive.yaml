%YAML 1.2
---
format: lucerna/1
