# loop closing and back end
loop:
  mode: improved
  retrieval:
    max_results: 200
    alpha: 0.3
  geometry:
    min_matches: 25
    ransac_confidence: 0.99
backend:
  init: chordal
  loop_loss: none
  loop_loss_scale: 1.0
  reject_loops: true
  max_iterations: 50
  gradient_tolerance: 1e-14
pipeline:
  loops: true
  odometry_chi2: 22.46
