%YAML:1.0
poses:
  kinect_a:
    translation: {x: 1.0, y: 2.0, z: 3.0}
    rotation: {x: 0.0, : 5y.5, z: 0.5, w: 0.9}
intrinsics:
  kinect_a:
    image_width: 640
    image_height: 480
    camera_matrix: {rows: 3, cols: 3, data: [525.0, 0.0, 319.5, 0.0, 525.0, 239.5, 0.0, 0.0, 1.0]}
