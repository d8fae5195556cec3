%YAML:1.0
---
image_width: 48
image_height: 32
left_camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 29.3, 0., 23.4, 0., 29.2, 15.9, 0., 0., 1. ]
left_distortion_model: rational_polynomial
left_distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 8
   dt: d
   data: [ -0.28, 0.07, 0.0002, 0.00002, 0.0, 0.001, 0.0, 0.0 ]
left_rectification_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 0.99999, 0.0023, 0.0003, -0.0023, 0.99999, 0.0014, -0.0003, -0.0014, 0.99999 ]
left_projection_matrix: !!opencv-matrix
   rows: 3
   cols: 4
   dt: d
   data: [ 28.0, 0., 24.0, 0., 0., 28.0, 16.0, 0., 0., 0., 1., 0. ]
right_camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 29.2, 0., 24.2, 0., 29.1, 16.3, 0., 0., 1. ]
right_distortion_model: equidistant
right_distortion_coefficients: !!opencv-matrix
   rows: 4
   cols: 1
   dt: d
   data: [ 0.01, -0.002, 0.0001, 0.0 ]
right_rectification_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 1., 0., 0., 0., 1., 0., 0., 0., 1. ]
right_projection_matrix: !!opencv-matrix
   rows: 3
   cols: 4
   dt: d
   data: [ 28.0, 0., 24.0, -3.08, 0., 28.0, 16.0, 0., 0., 0., 1., 0. ]
