// furrow_loop_bench: timing of the loop detector per keyframe, one core (targets:
// retrieval < 5 ms, geometric check < 10 ms).
//   - keyframes: the simulator's field (scale 0.5, first --duration-s seconds, default 60),
//     chosen every 0.5 m or 10 degrees of ground truth, frontend ORB + stereo matching;
//   - retrieval (BoW transform + query + add + normalisation + islands + temporal window) with
//     the database grown to --max-size keyframes (default 5000) by replaying the keyframes
//     later in time, the geometric check disabled (k huge); median / p95 of the last 500 queries
//     at each size;
//   - the geometric check (VerifyPair, improved mode) on every pair the detector verified in a
//     normal run over the keyframes.
// Times are thread CPU time (the machine may be shared) and the detector's own wall-clock stage
// times. Usage: furrow_loop_bench [--vocab FILE] [--duration-s S] [--max-size N]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#include "furrow/core/statistics.hpp"
#include "furrow/frontend/config.hpp"
#include "furrow/frontend/features.hpp"
#include "furrow/loop/detector.hpp"
#include "furrow/loop/geometry.hpp"
#include "furrow/sim/simulator.hpp"
#include "furrow/vocab/io.hpp"

namespace {

using namespace furrow;

double CpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

struct BenchKeyframe {
  double t_s = 0.0;
  frontend::StereoFeatures features;
};

std::vector<BenchKeyframe> RenderKeyframes(const sim::Simulator& simulator) {
  std::vector<BenchKeyframe> out;
  const frontend::FrontendConfig fe;
  Pose last;
  for (std::size_t i = 0; i < simulator.size(); ++i) {
    const Pose& T_w_c = simulator.GroundTruth()[i].pose;
    const Pose motion = last.Inverse() * T_w_c;
    if (!out.empty() && motion.translation().norm() < 0.5 && motion.AngleRad() < M_PI / 18.0) {
      continue;
    }
    const sim::SimFrame frame = simulator.Render(i);
    const frontend::StereoFeatureSets sets =
        frontend::ExtractOrbStereo(frame.stereo.left, frame.stereo.right, fe.orb, false);
    out.push_back({frame.stereo.t_s,
                   frontend::MatchStereo(sets.left, sets.right, frame.stereo.left,
                                         frame.stereo.right, simulator.Camera(), fe.stereo)});
    last = T_w_c;
  }
  return out;
}

void RetrievalTiming(const std::vector<BenchKeyframe>& keyframes, const vocab::Vocabulary& voc,
                     const StereoCamera& camera, int max_size) {
  loop::LoopConfig config;
  config.retrieval.k = 1 << 30;  // the temporal check never passes: retrieval only
  loop::Detector detector(voc, camera, config);
  const double period = keyframes.back().t_s + 30.0;
  std::vector<double> cpu, stages;
  std::printf("retrieval per keyframe (BoW + query + add + islands + temporal), last 500:\n");
  std::printf("  %8s | %9s %9s | %9s %9s\n", "database", "cpu med", "cpu p95", "wall med",
              "wall p95");
  for (int i = 0; i < max_size; ++i) {
    const BenchKeyframe& kf = keyframes[static_cast<std::size_t>(i) % keyframes.size()];
    const double lap = static_cast<double>(static_cast<std::size_t>(i) / keyframes.size());
    const double t0 = CpuMs();
    const loop::LoopResult r = detector.Process(i, kf.t_s + period * lap, kf.features);
    cpu.push_back(CpuMs() - t0);
    stages.push_back(r.times.bow_ms + r.times.query_ms + r.times.retrieval_ms);
    const int n = i + 1;
    if (n == 100 || n == 500 || n % 1000 == 0 || n == max_size) {
      const std::size_t from = cpu.size() - std::min<std::size_t>(500, cpu.size());
      const std::vector<double> c(cpu.begin() + static_cast<long>(from), cpu.end());
      const std::vector<double> s(stages.begin() + static_cast<long>(from), stages.end());
      std::printf("  %8d | %6.2f ms %6.2f ms | %6.2f ms %6.2f ms\n", n, Percentile(c, 50.0),
                  Percentile(c, 95.0), Percentile(s, 50.0), Percentile(s, 95.0));
    }
  }
}

void GeometryTiming(const std::vector<BenchKeyframe>& keyframes, const vocab::Vocabulary& voc,
                    const StereoCamera& camera) {
  const loop::LoopConfig config;
  loop::Detector detector(voc, camera, config);
  std::vector<double> wall, cpu;
  int loops = 0;
  for (std::size_t i = 0; i < keyframes.size(); ++i) {
    const loop::LoopResult r =
        detector.Process(static_cast<std::int64_t>(i), keyframes[i].t_s, keyframes[i].features);
    if (r.times.geometry_ms <= 0.0 || !r.has_match) continue;
    wall.push_back(r.times.geometry_ms);
    const double t0 = CpuMs();
    const loop::GeometryResult g =
        loop::VerifyPair(detector.Features(static_cast<vocab::EntryId>(i)),
                         detector.Features(static_cast<vocab::EntryId>(r.match_id)), camera,
                         config.geometry, config.mode, config.geometry.seed + i);
    cpu.push_back(CpuMs() - t0);
    loops += g.ok ? 1 : 0;
  }
  std::printf(
      "geometric check (improved): %zu keyframes reached it; VerifyPair passes %d of their "
      "reported matches\n",
      wall.size(), loops);
  std::printf("  detector (all entries tried) wall median %.2f ms, p95 %.2f ms\n",
              Percentile(wall, 50.0), Percentile(wall, 95.0));
  std::printf("  VerifyPair on the best pair, cpu median %.2f ms, p95 %.2f ms\n",
              Percentile(cpu, 50.0), Percentile(cpu, 95.0));
}

}  // namespace

int main(int argc, char** argv) {
  const char* src = std::getenv("FURROW_SOURCE_DIR");
  std::string vocab_path =
      std::string(src != nullptr ? src : FURROW_SOURCE_TREE) + "/vocab/furrow_default.fvoc";
  double duration_s = 60.0;
  int max_size = 5000;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--vocab") == 0) vocab_path = argv[i + 1];
    if (std::strcmp(argv[i], "--duration-s") == 0) duration_s = std::atof(argv[i + 1]);
    if (std::strcmp(argv[i], "--max-size") == 0) max_size = std::atoi(argv[i + 1]);
  }
  const vocab::Vocabulary voc = vocab::ReadVocabulary(vocab_path);
  sim::SimConfig sc;
  sc.scale = 0.5;
  sc.threads = 1;
  sc.duration_s = duration_s;
  const sim::Simulator simulator(sc);
  const std::vector<BenchKeyframe> keyframes = RenderKeyframes(simulator);
  std::size_t features = 0;
  for (const BenchKeyframe& kf : keyframes)
    features += kf.features.left.size();
  std::printf(
      "furrow_loop_bench: field scale 0.5, %.0f s, %zu keyframes, %.0f stereo features "
      "per keyframe, vocabulary %s\n",
      duration_s, keyframes.size(),
      static_cast<double>(features) / static_cast<double>(keyframes.size()), vocab_path.c_str());
  RetrievalTiming(keyframes, voc, simulator.Camera(), max_size);
  GeometryTiming(keyframes, voc, simulator.Camera());
  return 0;
}
