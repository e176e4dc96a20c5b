%YAML:1.0
---
cameras:
  - name: "cam1"
    image_width: 640
    image_height: 480
    camera_matrix: !!opencv-matrix
      rows: 3
      cols: 3
      dt: d
      data: [500, 0, 320, 0, 500, 240, 0, 0, 1]
    R: !!opencv-matrix
      rows: ³
      cols: 3
      dt: d
      data: [2, 0, 0, 0, 1, 0, 0, 0, 1]
    t: !!opencv-matrix
      rows: 3
      cols: 1
      dt: d
    [  data: [0, 0, 0]
