// FurrowConfig: every module's config struct, one YAML section each. A module adds its section
// here, declares its fields beside its struct, and lists its Section in config/src/tables.cpp.
#pragma once

#include "furrow/backend/config.hpp"
#include "furrow/datasets/config.hpp"
#include "furrow/frontend/config.hpp"
#include "furrow/loop/config.hpp"
#include "furrow/slam/config.hpp"

namespace furrow::config {

struct FurrowConfig {
  datasets::DatasetConfig dataset;    ///< section `dataset`
  frontend::FrontendConfig frontend;  ///< section `frontend` (orb, stereo, tracking, keyframe)
  loop::LoopConfig loop;              ///< section `loop` (mode, retrieval, geometry); the
                                      ///< pyramid scale and RANSAC seed are set by the pipeline
  backend::BackendConfig backend;     ///< section `backend`
  slam::PipelineConfig pipeline;      ///< section `pipeline` (furrow run)
};

}  // namespace furrow::config
