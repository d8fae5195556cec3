image_width: 70000
image_height: 70000
camera_name: multisense_s21
left_camera_matrix:
  rows: 3
  cols: 3
  data: [50.2, 0, 32.0, 0, 50.2, 16.9, 0, 0, 1]
left_distortion_model: plumb_bob
left_distortion_coefficients:
  rows: 1
  cols: 5
  data: [0.1, 0, 0, 0, 0]
left_rectification_matrix:
  rows: 3
  cols: 3
  data: [1, 0, 0, 0, 1, 0, 0, 0, 1]
left_projection_matrix:
  rows: 3
  cols: 4
  data: [50.2, 0, 32.0, 0, 0, 50.2, 16.9, 0, 0, 0, 1, 0]
right_camera_matrix:
  rows: 3
  cols: 3
  data: [50.2, 0, 32.0, 0, 50.2, 16.9, 0, 0, 1]
right_distortion_model: plumb_bob
right_distortion_coefficients:
  rows: 1
  cols: 5
  data: [0, 0, 0, 0, 0]
right_rectification_matrix:
  rows: 3
  cols: 3
  data: [1, 0, 0, 0, 1, 0, 0, 0, 1]
right_projection_matrix:
  rows: 3
  cols: 4
  data: [50.2, 0, 32.0, -10.54, 0, 50.2, 16.9, 0, 0, 0, 1, 0]
