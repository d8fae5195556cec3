dataset:
  max_pair_dt_s: 0.002
  gt_max_dt_s: 0.02
frontend:
  orb:
    features: 1000
    levels: 4
    scale_factor: 1.2
  stereo:
    min_depth_m: 0.5
    max_depth_m: 40.0
    refine_on_level0: false
  tracking:
    ransac_confidence: 0.99
    min_inliers: 20
