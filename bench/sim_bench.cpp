// furrow_sim_bench [--frames N] [--scenario S]: stereo pairs rendered per second by furrow::sim
// at scale 0.5 and 1.0, with one thread and with two, with the ideal and the realistic camera.
// Frames are spread over the default path (field, headlands, turns). Prints wall-clock rates and,
// since a busy machine slows the wall clock, the process CPU time per pair as well.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>

#include "furrow/core/stopwatch.hpp"
#include "furrow/sim/simulator.hpp"

namespace {

double CpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

void Bench(furrow::sim::Scenario scenario, furrow::sim::SensorPreset camera, double scale,
           int threads, int frames) {
  furrow::sim::SimConfig config;
  config.sensor = furrow::sim::PresetModel(camera);
  config.scenario = scenario;
  config.scale = scale;
  config.threads = threads;
  const furrow::Stopwatch building;
  const furrow::sim::Simulator sim(config);
  const double build_s = building.ElapsedS();
  const std::size_t step = sim.size() / static_cast<std::size_t>(frames);
  const furrow::Stopwatch rendering;
  const double cpu0 = CpuSeconds();
  for (int k = 0; k < frames; ++k)
    sim.Render(static_cast<std::size_t>(k) * step);
  const double wall = rendering.ElapsedS();
  const double cpu = CpuSeconds() - cpu0;
  std::printf(
      "%-11s %-9s scale %.1f (%4dx%-3d) %d thread%s: %6.1f stereo pairs/s (%5.1f ms CPU per "
      "pair; world built in %.0f ms)\n",
      furrow::sim::ScenarioName(scenario).c_str(),
      furrow::NameOf(furrow::sim::kSensorPresetNames, camera), scale, sim.Camera().width,
      sim.Camera().height, threads, threads == 1 ? " " : "s", frames / wall, 1e3 * cpu / frames,
      1e3 * build_s);
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 24;
  std::string scenario = "field";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string arg = argv[i];
    if (arg == "--frames") frames = std::max(1, std::atoi(argv[i + 1]));
    if (arg == "--scenario") scenario = argv[i + 1];
  }
  const auto s = furrow::EnumFromName(furrow::sim::kScenarioNames, scenario);
  if (!s) {
    std::fprintf(stderr, "sim_bench: unknown scenario '%s'\n", scenario.c_str());
    return 2;
  }
  for (double scale : {0.5, 1.0}) {
    for (int threads : {1, 2}) {
      for (auto camera : {furrow::sim::SensorPreset::kIdeal, furrow::sim::SensorPreset::kRealistic})
        Bench(*s, camera, scale, threads, scale < 1.0 ? frames : frames / 2);
    }
  }
  return 0;
}
