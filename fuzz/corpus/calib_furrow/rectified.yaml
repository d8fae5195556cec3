# The default camera of furrow's simulator (sim/), in the layout of a furrow log's calib.yaml:
# an ideal rectified pair with the principal point at the image centre, (width - 1) / 2 and
# (height - 1) / 2, and a FieldSAFE-like focal length and baseline.
camera:
  model: rectified_stereo
  width: 1024
  height: 544
  fx: 580.64
  fy: 580.64
  cx: 511.5
  cy: 271.5
  baseline_m: 0.2096
