// The detector on the simulator's field at scale 0.5 (512 x 272): keyframes chosen from the
// ground truth every 0.5 m or 10 degrees (the paper's VPR protocol), ORB + stereo matching of
// the frontend, the shipped vocabulary. A detection is correct when the two cameras are within
// 2 m and T_m_q is within 1 m of the truth. Prints the three modes side by side and
// asserts the hard targets: no wrong loop, a median translation error below 5 cm, and no more
// wrong loops than the faithful mode.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>

#include "furrow/core/stopwatch.hpp"
#include "furrow/frontend/features.hpp"
#include "furrow/loop/detector.hpp"
#include "furrow/sim/simulator.hpp"
#include "furrow/vocab/io.hpp"

namespace furrow::loop {
namespace {

struct SimKeyframe {
  std::int64_t id = 0;
  double t_s = 0.0;
  Pose T_w_c;
  frontend::StereoFeatures features;
};

std::vector<SimKeyframe> RenderKeyframes(const sim::Simulator& simulator) {
  std::vector<SimKeyframe> out;
  const Trajectory& truth = simulator.GroundTruth();
  const frontend::FrontendConfig frontend;
  Pose last;
  for (std::size_t i = 0; i < simulator.size(); ++i) {
    const Pose& T_w_c = truth[i].pose;
    const Pose motion = last.Inverse() * T_w_c;
    if (!out.empty() && motion.translation().norm() < 0.5 &&
        motion.AngleRad() < 10.0 * M_PI / 180.0) {
      continue;
    }
    const sim::SimFrame frame = simulator.Render(i);
    const frontend::StereoFeatureSets sets = frontend::ExtractOrbStereo(
        frame.stereo.left, frame.stereo.right, frontend.orb, /*parallel=*/false);
    SimKeyframe kf;
    kf.id = static_cast<std::int64_t>(out.size());
    kf.t_s = frame.stereo.t_s;
    kf.T_w_c = T_w_c;
    kf.features = frontend::MatchStereo(sets.left, sets.right, frame.stereo.left,
                                        frame.stereo.right, simulator.Camera(), frontend.stereo);
    out.push_back(std::move(kf));
    last = T_w_c;
  }
  return out;
}

struct ModeFigures {
  int detections = 0, correct = 0, wrong = 0;
  std::vector<double> translation_error_m, distance_error_m;
  std::vector<double> retrieval_ms, geometry_ms;
};

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double P95(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(0.95 * static_cast<double>(v.size())))];
}

double Max(const std::vector<double>& v) {
  return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
}

ModeFigures RunMode(const std::vector<SimKeyframe>& keyframes, const StereoCamera& camera,
                    const LoopConfig& config) {
  const char* dir = std::getenv("FURROW_SOURCE_DIR");
  static const vocab::Vocabulary voc =
      vocab::ReadVocabulary(std::string(dir != nullptr ? dir : ".") + "/vocab/furrow_default.fvoc");
  Detector detector(voc, camera, config);
  ModeFigures f;
  for (const SimKeyframe& kf : keyframes) {
    const LoopResult r = detector.Process(kf.id, kf.t_s, kf.features);
    f.retrieval_ms.push_back(r.times.bow_ms + r.times.query_ms + r.times.retrieval_ms);
    if (r.times.geometry_ms > 0.0) f.geometry_ms.push_back(r.times.geometry_ms);
    if (r.status != LoopStatus::kLoopDetected) continue;
    ++f.detections;
    const Pose T_m_q_gt =
        keyframes[static_cast<std::size_t>(r.match_id)].T_w_c.Inverse() * kf.T_w_c;
    const double distance = T_m_q_gt.translation().norm();
    double error = 0.0;
    if (r.has_pose) {
      error = (r.T_m_q.translation() - T_m_q_gt.translation()).norm();
      f.translation_error_m.push_back(error);
      f.distance_error_m.push_back(std::abs(r.T_m_q.translation().norm() - distance));
    }
    const bool correct = distance < 2.0 && error < 1.0;
    f.correct += correct ? 1 : 0;
    f.wrong += correct ? 0 : 1;
  }
  return f;
}

void Print(const char* name, const ModeFigures& f) {
  std::cout << "[ loop field ] " << name << ": " << f.detections << " detections, " << f.correct
            << " correct, " << f.wrong << " wrong; ";
  if (f.translation_error_m.empty()) {
    std::cout << "no relative pose";
  } else {
    std::cout << "translation error median " << 100.0 * Median(f.translation_error_m) << " cm, max "
              << 100.0 * Max(f.translation_error_m) << " cm, distance error median "
              << 100.0 * Median(f.distance_error_m) << " cm";
  }
  std::cout << "; retrieval " << Median(f.retrieval_ms) << " / " << P95(f.retrieval_ms)
            << " ms (median / p95), geometry " << Median(f.geometry_ms) << " / "
            << P95(f.geometry_ms) << " ms over " << f.geometry_ms.size() << " checks\n";
}

TEST(DetectorField, FindsCorrectLoopsOnlyAndBeatsTheFaithfulMode) {
  sim::SimConfig sim_config;
  sim_config.scenario = sim::Scenario::kField;
  sim_config.scale = 0.5;
  sim_config.threads = 1;        // one core per test: ctest -j runs the tests side by side
  sim_config.duration_s = 80.0;  // two headland revisits; the full 180 s takes minutes
  const sim::Simulator simulator(sim_config);
  const Stopwatch rendering;
  const std::vector<SimKeyframe> keyframes = RenderKeyframes(simulator);
  const double render_s = rendering.ElapsedS();
  const sim::RevisitStats revisits = sim::CountRevisits(simulator.GroundTruth());
  std::cout << "[ loop field ] " << keyframes.size() << " keyframes of " << simulator.size()
            << " frames; " << revisits.events << " revisit stretches; rendering and features "
            << render_s << " s\n";

  LoopConfig improved;
  LoopConfig faithful;
  faithful.mode = Mode::kFaithful;
  LoopConfig mono;
  mono.mode = Mode::kMono;
  // The released code counts frames at 10 Hz; keyframes here come every 0.5 m. Scale the counts
  // by the keyframe rate so the faithful and mono modes see the same time windows.
  const double rate = static_cast<double>(keyframes.size()) / keyframes.back().t_s;
  for (LoopConfig* c : {&faithful, &mono}) {
    RetrievalConfig& r = c->retrieval;
    r.dislocal_frames = static_cast<int>(std::lround(20.0 * rate));
    r.max_intragroup_gap_frames = std::max(2, static_cast<int>(std::lround(3.0 * rate)));
    r.min_island_span_frames = std::max(1, static_cast<int>(std::lround(1.0 * rate)));
    r.max_group_gap_frames = std::max(2, static_cast<int>(std::lround(3.0 * rate)));
    r.max_query_gap_frames = std::max(1, static_cast<int>(std::lround(2.0 * rate)));
  }
  const ModeFigures a = RunMode(keyframes, simulator.Camera(), improved);
  const ModeFigures b = RunMode(keyframes, simulator.Camera(), faithful);
  const ModeFigures c = RunMode(keyframes, simulator.Camera(), mono);
  Print("improved", a);
  Print("faithful", b);
  Print("mono", c);
  EXPECT_GE(a.correct, 20);
  EXPECT_EQ(a.wrong, 0);
  EXPECT_LT(Median(a.translation_error_m), 0.05);
  EXPECT_LE(a.wrong, b.wrong);
}

}  // namespace
}  // namespace furrow::loop
