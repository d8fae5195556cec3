// The field table of FurrowConfig: one Section per module. Each module declares the keys of its
// config structs once, beside them (e.g. frontend::FrontendFields() in furrow/frontend/config.hpp);
// nothing about a key is written here.
#include "tables.hpp"

namespace furrow::config {

std::vector<Field<FurrowConfig>> FurrowTable() {
  return Concat<FurrowConfig>({
      Section("dataset", &FurrowConfig::dataset, datasets::DatasetFields()),
      Section("frontend", &FurrowConfig::frontend, frontend::FrontendFields()),
      Section("loop", &FurrowConfig::loop, loop::LoopFields()),
      Section("backend", &FurrowConfig::backend, backend::BackendFields()),
      Section("pipeline", &FurrowConfig::pipeline, slam::PipelineFields()),
  });
}

std::vector<Ordering> FurrowOrderings() {
  return {
      {"frontend.stereo.min_depth_m", "frontend.stereo.max_depth_m", true},
      {"loop.geometry.min_depth_m", "loop.geometry.max_depth_m", true},
      {"frontend.orb.min_fast", "frontend.orb.ini_fast", false},
      {"frontend.tracking.search_radius_px", "frontend.tracking.wide_radius_px", false},
      {"frontend.tracking.min_pnp_inliers", "frontend.tracking.min_init_points", false},
      {"loop.geometry.min_inliers", "loop.geometry.min_matches", false},
  };
}

}  // namespace furrow::config
