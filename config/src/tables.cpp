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

}  // namespace furrow::config
