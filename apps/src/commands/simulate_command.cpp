// `furrow simulate -o DIR`: renders a synthetic field with furrow::sim and writes it as a furrow
// log (ARCHITECTURE.md "Files"): left/NNNNNN.png, right/NNNNNN.png, times.txt, calib.yaml,
// groundtruth.txt (TUM, T_w_c of the left camera), plus world.yaml (every parameter; the sim:
// section regenerates the images bit for bit) and map.png (the field from above, with the path).
// The camera model starts from --camera's preset (realistic by default); --noise,
// --exposure-jitter and then each --sensor KEY=VALUE, in order, override its keys.
// Every file is written atomically. Bad arguments throw InputError, an unwritable folder
// EnvironmentError; main prints the message and exits 2.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>
#include <variant>
#include <vector>

#include "commands/commands.hpp"
#include "furrow/core/errors.hpp"
#include "furrow/core/progress.hpp"
#include "furrow/core/staged_output.hpp"
#include "furrow/core/stopwatch.hpp"
#include "furrow/datasets/simulated_log.hpp"
#include "furrow/sim/simulator.hpp"

namespace furrow::apps::cli {
namespace {

struct SimulateArgs {
  std::string out;
  std::string scenario = sim::ScenarioName(sim::SimConfig{}.scenario);
  std::string camera = sim::kSensorPresetNames[0].name;
  std::optional<double> noise, exposure_jitter;
  std::vector<std::string> sensor;  ///< KEY=VALUE, in order
  sim::SimConfig config;
  bool force = false;
};

/// The option a SimConfig field comes from, for error messages in the user's terms.
std::string OptionOf(const std::string& key) {
  static const std::map<std::string, std::string> options = {
      {"scale", "--scale"},
      {"duration_s", "--duration-s"},
      {"noise_sigma", "--noise (--sensor noise_sigma)"},
      {"exposure_jitter", "--exposure-jitter (--sensor exposure_jitter)"},
      {"blackout_start_s", "--blackout-start-s"},
      {"blackout_duration_s", "--blackout-duration-s"}};
  const auto it = options.find(key);
  if (it != options.end()) return it->second;
  for (const auto& f : sim::SensorModelFields()) {
    if (f.spec.key == key) return "--sensor " + key;
  }
  return key;
}

std::string SensorKeys() {
  std::string keys;
  for (const auto& f : sim::SensorModelFields())
    keys += (keys.empty() ? "" : ", ") + f.spec.key;
  return keys;
}

/// Applies one --sensor KEY=VALUE; the range is checked with the rest of the config.
void SetSensorKey(const std::string& assignment, sim::SensorModel* model) {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string::npos) {
    throw InputError("--sensor", "", "expected KEY=VALUE, got '" + assignment + "'");
  }
  const std::string key = assignment.substr(0, eq), text = assignment.substr(eq + 1);
  for (const auto& f : sim::SensorModelFields()) {
    if (f.spec.key != key) continue;
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !std::isfinite(value)) {
      throw InputError("--sensor " + key, "", "'" + text + "' is not a number");
    }
    f.set(*model, value);
    return;
  }
  throw InputError("--sensor", "", "unknown key '" + key + "' (keys: " + SensorKeys() + ")");
}

sim::SimConfig CheckedConfig(const SimulateArgs& args) {
  sim::SimConfig c = args.config;
  c.scenario = ParseName("--scenario", "scenario", sim::kScenarioNames, args.scenario);
  c.sensor =
      sim::PresetModel(ParseName("--camera", "camera", sim::kSensorPresetNames, args.camera));
  if (args.noise) c.sensor.noise_sigma = *args.noise;
  if (args.exposure_jitter) c.sensor.exposure_jitter = *args.exposure_jitter;
  for (const std::string& assignment : args.sensor)
    SetSensorKey(assignment, &c.sensor);
  try {
    sim::Validate(c);
  } catch (const InputError& e) {
    throw InputError(OptionOf(e.location()), "", e.reason());
  }
  return c;
}

int Run(const SimulateArgs& args) {
  const sim::SimConfig config = CheckedConfig(args);
  const sim::Simulator simulator(config);
  const Stopwatch watch;
  {
    ProgressLine progress("simulate: frame", "stereo pairs");
    const InterruptGuard interrupts;
    std::size_t progress_done = 0;
    try {
      datasets::WriteSimulatedLog(simulator, args.out, args.force, {}, [&](std::size_t done) {
        progress_done = done;
        InterruptGuard::ThrowIfInterrupted();
        progress.Update(done, simulator.size());
      });
    } catch (const Interrupted& e) {
      // The log is incomplete: later commands refuse it (no times.txt yet), and this says why.
      throw Interrupted(e.signal(), "the log in " + args.out + " is incomplete (" +
                                        std::to_string(progress_done) + " of " +
                                        std::to_string(simulator.size()) + " pairs written)");
    }
  }
  const double seconds = std::max(1e-9, watch.ElapsedS());
  const sim::RevisitStats revisits = sim::CountRevisits(simulator.GroundTruth());
  std::printf(
      "simulate: %zu stereo pairs %dx%d (%s, seed %llu) in %s, %.1f pairs/s; %d revisits "
      "(%d same direction, %d opposite)\n",
      simulator.size(), simulator.Camera().width, simulator.Camera().height, args.scenario.c_str(),
      static_cast<unsigned long long>(config.seed), args.out.c_str(),
      static_cast<double>(simulator.size()) / seconds, revisits.events, revisits.same_direction,
      revisits.opposite_direction);
  return 0;
}

}  // namespace

Runner AddSimulateCommand(CLI::App& app) {
  auto args = std::make_shared<SimulateArgs>();
  CLI::App* sub = app.add_subcommand(
      "simulate", "Render a synthetic stereo field with exact ground truth, as a furrow log");
  sub->add_option("-o,--output", args->out, "Output folder (created)")->required();
  sub->add_option("--scenario", args->scenario, Alternatives(sim::kScenarioNames))
      ->capture_default_str();
  sub->add_option("--seed", args->config.seed, "Seed of the world, path and sensor noise")
      ->capture_default_str();
  sub->add_option("--scale", args->config.scale, "Image scale: 1 = 1024x544, 0.5 = 512x272")
      ->capture_default_str();
  sub->add_option("--duration-s", args->config.duration_s, "Length of the run, seconds")
      ->capture_default_str();
  sub->add_option("--camera", args->camera,
                  "Camera model preset: " + Alternatives(sim::kSensorPresetNames))
      ->capture_default_str();
  sub->add_option(
      "--sensor", args->sensor,
      "Override a camera model key, KEY=VALUE (repeatable; keys: " + SensorKeys() + ")");
  sub->add_option_function<double>(
      "--noise", [args](double v) { args->noise = v; },
      "Read noise sigma, gray levels (= --sensor noise_sigma=...)");
  sub->add_option_function<double>(
      "--exposure-jitter", [args](double v) { args->exposure_jitter = v; },
      "Std. dev. of the per-frame log exposure gain (= --sensor exposure_jitter=...)");
  sub->add_option("--blackout-start-s", args->config.blackout_start_s,
                  "Black frames (a covered lens) from this time, seconds")
      ->capture_default_str();
  sub->add_option("--blackout-duration-s", args->config.blackout_duration_s,
                  "... for this long, seconds (0: none)")
      ->capture_default_str();
  sub->add_flag("--force", args->force, "Overwrite the images of a log already in the folder");
  return [args]() { return Run(*args); };
}

}  // namespace furrow::apps::cli
