frontend:
  stereo:
    min_depth_m: 60
