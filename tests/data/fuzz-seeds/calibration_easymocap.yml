%YAML:1.0
---
names:
  - "cam1"
  - "cam2"
K_cam1: !!opencv-matrix
  rows: 3
  cols: 3
  dt: d
  data: [ 1000., 0., 640., 0., 1000., 360., 0., 0., 1. ]
dist_cam1: !!opencv-matrix
  rows: 1
  cols: 5
  dt: d
  data: [ 0.01, -0.02, 0., 0., 0. ]
H_cam1: 720
W_cam1: 1280
R_cam1: !!opencv-matrix
  rows: 3
  cols: 1
  dt: d
  data: [ 0.1, 0.2, 0.3 ]
T_cam1: !!opencv-matrix
  rows: 3
  cols: 1
  dt: d
  data: [ 0.5, 0.1, 3.0 ]
K_cam2: !!opencv-matrix
  rows: 3
  cols: 3
  dt: d
  data: [ 900., 0., 640., 0., 900., 360., 0., 0., 1. ]
dist_cam2: !!opencv-matrix
  rows: 1
  cols: 5
  dt: d
  data: [ 0., 0., 0., 0., 0. ]
Rot_cam2: !!opencv-matrix
  rows: 3
  cols: 3
  dt: d
  data: [ 1., 0., 0., 0., 1., 0., 0., 0., 1. ]
T_cam2: !!opencv-matrix
  rows: 3
  cols: 1
  dt: d
  data: [ -0.5, 0.1, 3.0 ]
