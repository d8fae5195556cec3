// furrow_frontend_bench: timing per frontend stage at 1024x544 with 2000 features.
// Stages: ORB extraction of one image; both images sequential and in parallel (two threads);
// stereo matching; OpenCV's cv::ORB (ORB::create(2000), detectAndCompute) on the same image.
// Targets, one core: extraction under 15 ms per image (the whole frame, with tracking, 40 ms).
// Single-thread stages are timed in thread CPU time, so the figures hold on a machine shared
// with other work; the sequential/parallel pair is timed in wall and process CPU time (the
// parallel wall time only means something on an otherwise idle machine with two free cores).
// OpenCV runs single-threaded (cv::setNumThreads(1)).
// Each stage is a function taking the frame and a StageTimer: add further stages (tracking) the
// same way and call them from main.
// Usage: furrow_frontend_bench [LEFT RIGHT] [--reps N]
//   default pair: ../shared/data/stereo/kitti_pair/{left,right}.png, resized to 1024x544.
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "furrow/core/stereo_camera.hpp"
#include "furrow/core/stopwatch.hpp"
#include "furrow/frontend/features.hpp"

namespace {

using namespace furrow;
using namespace furrow::frontend;

const cv::Size kSize(1024, 544);

double ThreadCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

double ProcessCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

struct Frame {
  cv::Mat left, right;  ///< 8-bit gray, kSize
  StereoCamera camera;
};

/// The pair resized to 1024x544 (rows stay aligned), with the KITTI 00 camera scaled likewise.
Frame LoadFrame(const std::string& left, const std::string& right) {
  Frame f;
  const cv::Mat l = cv::imread(left, cv::IMREAD_GRAYSCALE);
  const cv::Mat r = cv::imread(right, cv::IMREAD_GRAYSCALE);
  if (l.empty() || r.empty()) throw std::runtime_error("cannot read " + left + " / " + right);
  cv::resize(l, f.left, kSize, 0.0, 0.0, cv::INTER_AREA);
  cv::resize(r, f.right, kSize, 0.0, 0.0, cv::INTER_AREA);
  const double sx = static_cast<double>(kSize.width) / l.cols;
  f.camera.fx = 718.856 * sx;
  f.camera.fy = 718.856 * static_cast<double>(kSize.height) / l.rows;
  f.camera.cx = kSize.width / 2.0;
  f.camera.cy = kSize.height / 2.0;
  f.camera.baseline_m = 0.573;
  f.camera.width = kSize.width;
  f.camera.height = kSize.height;
  return f;
}

void TimeExtraction(const Frame& f, int reps, StageTimer& timer, std::size_t& features) {
  for (int i = 0; i < reps; ++i) {
    const double t0 = ThreadCpuMs();
    const FeatureSet s = ExtractOrb(i % 2 == 0 ? f.left : f.right, OrbConfig{});
    timer.Add("extract one image (cpu)", ThreadCpuMs() - t0);
    features = s.keypoints.size();
  }
}

/// Both images, sequential and parallel: wall time (what a frame waits) and process CPU time
/// (the work on all threads; on a loaded machine wall time also counts other processes).
void TimeStereoExtraction(const Frame& f, int reps, StageTimer& timer) {
  for (int i = 0; i < reps; ++i) {
    for (const bool parallel : {false, true}) {
      const Stopwatch wall;
      const double cpu0 = ProcessCpuMs();
      const StereoFeatureSets s = ExtractOrbStereo(f.left, f.right, OrbConfig{}, parallel);
      const std::string name = parallel ? "extract pair parallel" : "extract pair sequential";
      timer.Add(name + " (wall)", wall.ElapsedMs());
      timer.Add(name + " (cpu)", ProcessCpuMs() - cpu0);
    }
  }
}

void TimeMatching(const Frame& f, int reps, StageTimer& timer, std::size_t& matches) {
  const StereoFeatureSets s = ExtractOrbStereo(f.left, f.right, OrbConfig{});
  for (int i = 0; i < reps; ++i) {
    const double t0 = ThreadCpuMs();
    const StereoFeatures m = MatchStereo(s.left, s.right, f.left, f.right, f.camera, {});
    timer.Add("stereo matching (cpu)", ThreadCpuMs() - t0);
    matches = m.size();
  }
}

void TimeOpenCvOrb(const Frame& f, int reps, StageTimer& timer) {
  const cv::Ptr<cv::ORB> orb = cv::ORB::create(2000);
  std::vector<cv::KeyPoint> keys;
  cv::Mat descriptors;
  for (int i = 0; i < reps; ++i) {
    const double t0 = ThreadCpuMs();
    orb->detectAndCompute(i % 2 == 0 ? f.left : f.right, cv::noArray(), keys, descriptors);
    timer.Add("cv::ORB one image (cpu)", ThreadCpuMs() - t0);
  }
}

void PrintTargets(const StageTimer& timer) {
  for (const StageStats& s : timer.Stats()) {
    if (s.stage == "extract one image (cpu)") {
      std::printf("extraction per image: median %.2f ms, p95 %.2f ms (target < 15 ms): %s\n",
                  s.ms.median, s.ms.p95, s.ms.p95 < 15.0 ? "met" : "NOT met");
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string left = "../shared/data/stereo/kitti_pair/left.png";
  std::string right = "../shared/data/stereo/kitti_pair/right.png";
  int reps = 50;
  std::vector<std::string> paths;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--reps" && i + 1 < argc) {
      reps = std::stoi(argv[++i]);
    } else {
      paths.push_back(a);
    }
  }
  if (paths.size() == 2) std::tie(left, right) = std::pair(paths[0], paths[1]);
  try {
    cv::setNumThreads(1);
    const Frame frame = LoadFrame(left, right);
    std::printf("furrow_frontend_bench: %s + %s at %dx%d, %d repetitions\n", left.c_str(),
                right.c_str(), kSize.width, kSize.height, reps);
    StageTimer timer;
    std::size_t features = 0, matches = 0;
    TimeExtraction(frame, reps, timer, features);
    TimeStereoExtraction(frame, reps, timer);
    TimeMatching(frame, reps, timer, matches);
    TimeOpenCvOrb(frame, reps, timer);
    std::printf("%zu features per image, %zu stereo matches\n%s", features, matches,
                timer.Table().c_str());
    PrintTargets(timer);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "furrow_frontend_bench: %s\n", e.what());
    return 2;
  }
  return 0;
}
