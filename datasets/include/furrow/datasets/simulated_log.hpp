// Writing a simulated field as a furrow log (ARCHITECTURE.md "Files"), shared by `furrow
// simulate` and `furrow demo`: left/NNNNNN.png, right/NNNNNN.png, times.txt, calib.yaml,
// groundtruth.txt (TUM, T_w_c of the left camera), world.yaml (every parameter; its sim: section
// regenerates the images bit for bit) and map.png. Every file is written atomically.
#pragma once

#include <functional>
#include <string>

#include "furrow/sim/simulator.hpp"

namespace furrow::datasets {

/// Renders every frame (frame i + 1 renders while frame i is encoded and handed to `on_frame`),
/// writes the log into `out`. Without `force`, a folder that already holds images is refused
/// (EnvironmentError). `on_frame` (may be empty) sees each frame in order, e.g. to process it
/// at once; `progress(done)` is called after each frame.
void WriteSimulatedLog(const sim::Simulator& simulator, const std::string& out, bool force,
                       const std::function<void(const sim::SimFrame&)>& on_frame,
                       const std::function<void(std::size_t)>& progress);

/// world.yaml's text: Simulator::Parameters() grouped into sections.
std::string WorldYaml(const sim::Simulator& simulator);

}  // namespace furrow::datasets
