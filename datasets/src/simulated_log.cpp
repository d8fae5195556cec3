// Writing a simulated field as a furrow log (simulated_log.hpp).
#include "furrow/datasets/simulated_log.hpp"

#include <cstdio>
#include <filesystem>
#include <future>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "furrow/config/camera_files.hpp"
#include "furrow/core/atomic_file.hpp"
#include "furrow/core/errors.hpp"
#include "furrow/datasets/trajectory_io.hpp"

namespace furrow::datasets {
namespace {

namespace fs = std::filesystem;

/// Creates DIR, DIR/left and DIR/right. Without --force, refuses a folder that holds images.
void PrepareFolders(const std::string& out, bool force) {
  for (const char* sub : {"left", "right"}) {
    const fs::path dir = fs::path(out) / sub;
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec)
      throw EnvironmentError("cannot create output folder " + dir.string() + ": " + ec.message());
    for (const auto& entry : fs::directory_iterator(dir)) {
      if (entry.path().extension() != ".png") continue;
      if (!force) {
        throw EnvironmentError(dir.string() +
                               " already holds images; choose another -o or pass --force");
      }
      fs::remove(entry.path());
    }
  }
}

void WritePng(const std::string& path, const cv::Mat& image) {
  std::vector<unsigned char> bytes;
  if (!cv::imencode(".png", image, bytes, {cv::IMWRITE_PNG_COMPRESSION, 1})) {
    throw EnvironmentError("cannot encode " + path + " as PNG");
  }
  WriteFileAtomic(path, std::string(bytes.begin(), bytes.end()));
}

std::string FrameName(std::size_t i) {
  char name[32];
  std::snprintf(name, sizeof(name), "%06zu.png", i);
  return name;
}

/// The camera options that regenerate `sensor`: --camera and a --sensor KEY=VALUE for each key
/// off that preset, values as Parameters() writes them (they read back exactly).
std::string CameraOptions(const sim::Simulator& simulator) {
  const sim::SensorModel& model = simulator.config().sensor;
  const sim::SensorPreset preset = sim::NearestPreset(model);
  const sim::SensorModel base = sim::PresetModel(preset);
  std::map<std::string, std::string> written;
  for (const auto& [key, value] : simulator.Parameters())
    written[key] = value;
  std::string out = std::string(" --camera ") + NameOf(sim::kSensorPresetNames, preset);
  for (const auto& f : sim::SensorModelFields()) {
    if (f.get(model) != f.get(base))
      out += " --sensor " + f.spec.key + "=" + written.at("sim." + f.spec.key);
  }
  return out;
}

}  // namespace

std::string WorldYaml(const sim::Simulator& simulator) {
  const sim::SimConfig& c = simulator.config();
  std::ostringstream s;
  s << "# furrow simulate: every parameter of this synthetic world. The sim: section alone\n"
    << "# regenerates these images bit for bit:\n"
    << "#   furrow simulate -o DIR --scenario " << sim::ScenarioName(c.scenario) << " --seed "
    << c.seed << " --scale " << c.scale << " --duration-s " << c.duration_s
    << CameraOptions(simulator);
  if (c.blackout_duration_s > 0.0) {
    s << " --blackout-start-s " << c.blackout_start_s << " --blackout-duration-s "
      << c.blackout_duration_s;
  }
  s << "\n"
    << "# calib.yaml holds the nominal calibration; the right camera is off it by the "
       "rectification\n"
    << "# residual right_dy_px, right_roll_deg, right_focal_mismatch (sim:).\n"
    << "# The other sections are derived from it, listed for reference.\n";
  std::string section;
  for (const auto& [key, value] : simulator.Parameters()) {
    const std::size_t dot = key.find('.');
    if (key.substr(0, dot) != section) {
      section = key.substr(0, dot);
      s << section << ":\n";
    }
    s << "  " << key.substr(dot + 1) << ": " << value << "\n";
  }
  return s.str();
}

void WriteSimulatedLog(const sim::Simulator& simulator, const std::string& out_dir, bool force,
                       const std::function<void(const sim::SimFrame&)>& on_frame,
                       const std::function<void(std::size_t)>& progress) {
  PrepareFolders(out_dir, force);
  const fs::path out(out_dir);
  std::vector<double> times;
  std::future<sim::SimFrame> next;
  if (simulator.size() > 0)
    next = std::async(std::launch::async, [&] { return simulator.Render(0); });
  for (std::size_t i = 0; i < simulator.size(); ++i) {
    sim::SimFrame frame = next.get();
    if (i + 1 < simulator.size()) {
      next = std::async(std::launch::async, [&simulator, i] { return simulator.Render(i + 1); });
    }
    times.push_back(frame.stereo.t_s);
    WritePng(out / "left" / FrameName(i), frame.stereo.left);
    WritePng(out / "right" / FrameName(i), frame.stereo.right);
    if (on_frame) on_frame(frame);
    if (progress) progress(i + 1);
  }
  WriteTimes(out / "times.txt", times);
  WriteTrajectory(out / "groundtruth.txt", simulator.GroundTruth(), TrajectoryFormat::kTum);
  config::WriteRectifiedCamera(out / "calib.yaml", simulator.Camera());
  WriteFileAtomic(out / "world.yaml", WorldYaml(simulator));
  WritePng(out / "map.png", simulator.TopDownMap());
}

}  // namespace furrow::datasets
