# A config with a misspelt key: `furrow run --config` must refuse it (exit 2, one line).
pipeline:
  loop_chi: 30
