%YAML:1.0
---
cameras:
  - name: "cam1"
    image_width: 640
    image_height: [480
