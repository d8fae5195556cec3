# furrow_slam: the system. The pipeline (frontend -> keyframes -> loop detector -> pose graph,
# one frame at a time), its loop gating, the leave-one-out ledger, and the keyframe sources of
# `furrow loops`. No I/O: frames in, trajectories and decisions out.
furrow_library(furrow_slam
  SOURCES src/config_fields.cpp src/pipeline.cpp src/loop_check.cpp src/loop_consistency.cpp src/loop_acceptance.cpp
          src/ledger.cpp
          src/loop_keyframes.cpp
  PUBLIC_DEPS furrow_core furrow_frontend furrow_vocab furrow_loop furrow_backend furrow_eval)
