format: lucerna/1
---
format: lucerna/1
