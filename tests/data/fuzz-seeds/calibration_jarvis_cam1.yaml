%YAML:1.0
---
intrinsicMatrix: !!opencv-matrix
  rows: 3
  cols: 3
  dt: d
  data: [ 1000., 0., 0., 0., 1000., 0., 640., 360., 1. ]
distortionCoefficients: !!opencv-matrix
  rows: 1
  cols: 5
  dt: d
  data: [ 0.01, -0.02, 0., 0., 0. ]
R: !!opencv-matrix
  rows: 3
  cols: 3
  dt: d
  data: [ 1., 0., 0., 0., 1., 0., 0., 0., 1. ]
T: !!opencv-matrix
  rows: 3
  cols: 1
  dt: d
  data: [ 100., 20., 3000. ]
