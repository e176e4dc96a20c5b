%YAML:1.0
poses:
  kinect_b:
    translation: {x: 1.0, y: 2.0, z: 3.0}
    rotation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
