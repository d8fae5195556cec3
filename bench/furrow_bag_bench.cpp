// ROS1 bag reading benchmark: shows that furrow reads a bag streaming, with bounded memory. It
// writes a bag of N stereo pairs with the rosbag API (mono8 sensor_msgs/Image on
// /cam0/image_raw and /cam1/image_raw, rectified CameraInfo on /cam0/camera_info and
// /cam1/camera_info, 10 Hz, noise blended with a moving gradient so that chunks do not compress
// to nothing), then times ReadBagInfo, OpenDataset (the opening pass) and Frame(i) for every i,
// with the resident memory (VmRSS) and its peak (VmHWM) of each step. The peak is reset before
// each step through /proc/self/clear_refs; when that is not possible (or with --fork) the read
// phase runs in a child process and the peaks are the child's own since its start. The bag is
// just written, so it is read from the page cache: the times are furrow's, not the disk's.
//   build/bench/furrow_bag_bench [--frames N] [--width W] [--height H]
//                                [--compression lz4|bz2|none] [--dir DIR] [--fork]
// Without --dir the bag goes to a fresh folder under the system temp dir, removed at the end;
// with --dir it is DIR/furrow_bag_bench.bag and kept.
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>

#include <rosbag/bag.h>
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <memory>
#include <opencv2/core.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include <malloc.h>
#include <sys/wait.h>
#include <unistd.h>

#include "furrow/datasets/dataset.hpp"
#include "furrow/datasets/rosbag.hpp"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr char kUsage[] =
    "usage: furrow_bag_bench [--frames N] [--width W] [--height H] [--compression lz4|bz2|none] "
    "[--dir DIR] [--fork]";
constexpr std::int64_t kStartNs = 1700000000LL * 1000000000LL;  // first stamp
constexpr std::int64_t kPeriodNs = 100000000LL;                 // 10 Hz
constexpr int kDisparity = 16;                                  // right = left shifted, pixels
constexpr double kFocal = 800.0, kBaseline = 0.2;

struct Options {
  int frames = 1500, width = 1024, height = 544;
  std::string compression = "lz4";
  std::string dir;  // empty: a fresh temp folder
  bool fork = false;
};

class ArgError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

int ParseInt(const std::string& name, const std::string& text, int lo, int hi) {
  errno = 0;
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno != 0 || v < lo || v > hi) {
    throw ArgError(name + " needs an integer in [" + std::to_string(lo) + ", " +
                   std::to_string(hi) + "], got '" + text + "'");
  }
  return static_cast<int>(v);
}

Options ParseArgs(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--fork") {
      o.fork = true;
      continue;
    }
    if (a != "--frames" && a != "--width" && a != "--height" && a != "--compression" &&
        a != "--dir") {
      throw ArgError("unknown argument '" + a + "'");
    }
    if (i + 1 >= argc) throw ArgError(a + " needs a value");
    const std::string v = argv[++i];
    if (a == "--frames") o.frames = ParseInt(a, v, 1, 1000000);
    if (a == "--width") o.width = ParseInt(a, v, 2 * kDisparity, 8192);
    if (a == "--height") o.height = ParseInt(a, v, 16, 8192);
    if (a == "--dir") {
      if (v.empty()) throw ArgError("--dir needs a non-empty path");
      o.dir = v;
    }
    if (a == "--compression") {
      if (v != "lz4" && v != "bz2" && v != "none") {
        throw ArgError("--compression must be lz4, bz2 or none, got '" + v + "'");
      }
      o.compression = v;
    }
  }
  return o;
}

// ---- memory (Linux /proc) ----

/// "VmRSS:" (current) or "VmHWM:" (peak since start or the last reset) of this process, MiB.
double MemoryMiB(const char* field) {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == field) {
      double kib = 0.0;
      status >> kib;
      return kib / 1024.0;
    }
  }
  return std::nan("");
}

/// Resets VmHWM to the current VmRSS; false when /proc/self/clear_refs refuses or it had no
/// effect.
bool ResetPeak() {
  {
    std::ofstream clear("/proc/self/clear_refs");
    if (!clear) return false;
    clear << "5";
    clear.flush();
    if (!clear) return false;
  }
  return MemoryMiB("VmHWM:") <= MemoryMiB("VmRSS:") + 0.5;
}

double Seconds(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// ---- the bag ----

ros::Time RosTime(std::int64_t ns) {
  ros::Time t;
  t.fromNSec(static_cast<std::uint64_t>(ns));
  return t;
}

sensor_msgs::CameraInfo Info(const Options& o, bool right, std::int64_t ns) {
  const double cx = o.width / 2.0, cy = o.height / 2.0;
  sensor_msgs::CameraInfo info;
  info.header.stamp = RosTime(ns);
  info.header.frame_id = right ? "cam1" : "cam0";
  info.width = static_cast<std::uint32_t>(o.width);
  info.height = static_cast<std::uint32_t>(o.height);
  info.distortion_model = "plumb_bob";
  info.D = {0.0, 0.0, 0.0, 0.0, 0.0};
  info.K = {kFocal, 0.0, cx, 0.0, kFocal, cy, 0.0, 0.0, 1.0};
  info.R = {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
  info.P = {kFocal, 0.0, cx, right ? -kFocal * kBaseline : 0.0, 0.0, kFocal, cy, 0.0, 0.0,
            0.0,    1.0, 0.0};
  return info;
}

/// The scene of frame i, (W + disparity) x H: seeded uniform noise blended 1:1 with a gradient
/// that moves with i. Left = columns [d, d + W), right = columns [0, W).
cv::Mat Scene(const Options& o, int i) {
  cv::Mat noise(o.height, o.width + kDisparity, CV_8UC1);
  cv::RNG rng(0x9e3779b9u + static_cast<std::uint64_t>(i));
  rng.fill(noise, cv::RNG::UNIFORM, 0, 128);
  for (int y = 0; y < noise.rows; ++y) {
    std::uint8_t* row = noise.ptr<std::uint8_t>(y);
    for (int x = 0; x < noise.cols; ++x) {
      row[x] = static_cast<std::uint8_t>(row[x] + ((x + 2 * y + 3 * i) & 127));
    }
  }
  return noise;
}
cv::Mat LeftOf(const cv::Mat& scene, int w) {
  return scene(cv::Rect(kDisparity, 0, w, scene.rows)).clone();
}
cv::Mat RightOf(const cv::Mat& scene, int w) {
  return scene(cv::Rect(0, 0, w, scene.rows)).clone();
}

void FillImage(sensor_msgs::Image* msg, const cv::Mat& gray, std::int64_t ns, const char* frame) {
  msg->header.stamp = RosTime(ns);
  msg->header.frame_id = frame;
  msg->width = static_cast<std::uint32_t>(gray.cols);
  msg->height = static_cast<std::uint32_t>(gray.rows);
  msg->encoding = "mono8";
  msg->is_bigendian = 0;
  msg->step = static_cast<std::uint32_t>(gray.cols);
  msg->data.assign(gray.data, gray.data + gray.total());
}

struct WriteResult {
  double write_s = 0.0;     // rosbag::Bag::write calls and close
  double generate_s = 0.0;  // making the images
  std::uintmax_t bytes = 0;
};

WriteResult WriteBag(const std::string& path, const Options& o) {
  WriteResult r;
  rosbag::Bag bag(path, rosbag::bagmode::Write);
  if (o.compression == "lz4") bag.setCompression(rosbag::compression::LZ4);
  if (o.compression == "bz2") bag.setCompression(rosbag::compression::BZ2);
  sensor_msgs::Image left_msg, right_msg;
  for (int i = 0; i < o.frames; ++i) {
    const std::int64_t ns = kStartNs + i * kPeriodNs;
    const auto g0 = Clock::now();
    const cv::Mat scene = Scene(o, i);
    FillImage(&left_msg, LeftOf(scene, o.width), ns, "cam0");
    FillImage(&right_msg, RightOf(scene, o.width), ns, "cam1");
    const sensor_msgs::CameraInfo left_info = Info(o, false, ns), right_info = Info(o, true, ns);
    r.generate_s += Seconds(g0);
    const auto w0 = Clock::now();
    const ros::Time t = RosTime(ns);
    bag.write("/cam0/camera_info", t, left_info);
    bag.write("/cam0/image_raw", t, left_msg);
    bag.write("/cam1/camera_info", t, right_info);
    bag.write("/cam1/image_raw", t, right_msg);
    r.write_s += Seconds(w0);
  }
  const auto c0 = Clock::now();
  bag.close();
  r.write_s += Seconds(c0);
  r.bytes = fs::file_size(path);
  return r;
}

// ---- the read phase ----

struct Step {
  double time_s = 0.0;
  double rss_mib = 0.0;   // after the step
  double peak_mib = 0.0;  // VmHWM after the step
};

/// Plain data, so that a child process can send it through a pipe.
struct ReadResult {
  double rss_before_mib = 0.0;
  Step info, open, frames;
  double rss_quarter_mib[4] = {0.0, 0.0, 0.0, 0.0};  // VmRSS after 25, 50, 75, 100 % of frames
  std::uint64_t messages = 0, topics = 0, chunks = 0, frame_count = 0, pixel_bytes = 0;
  std::uint64_t warnings = 0;
  double fx = 0.0, baseline_m = 0.0;
  bool checked = false;   // first and last frame equal what was written
  bool per_step = false;  // peaks reset before each step (else: since the read phase began)
  char error[512] = {};
};

void CheckFrame(const furrow::StereoFrame& f, const Options& o, std::size_t i) {
  const cv::Mat scene = Scene(o, static_cast<int>(i));
  const double expected_t =
      static_cast<double>(kStartNs + static_cast<std::int64_t>(i) * kPeriodNs) * 1e-9;
  if (f.left.type() != CV_8UC1 || f.right.type() != CV_8UC1 ||
      cv::norm(f.left, LeftOf(scene, o.width), cv::NORM_INF) != 0.0 ||
      cv::norm(f.right, RightOf(scene, o.width), cv::NORM_INF) != 0.0 ||
      std::abs(f.t_s - expected_t) > 1e-6) {
    throw std::runtime_error("frame " + std::to_string(i) + " differs from what was written");
  }
}

void ReadPhase(const std::string& path, const Options& o, bool per_step, ReadResult* r) {
  r->per_step = per_step;
  if (!per_step) r->rss_before_mib = MemoryMiB("VmRSS:");  // the child's own, at its start
  const auto begin_step = [&] {
    if (per_step) ResetPeak();
    return Clock::now();
  };
  const auto end_step = [&](Step* s, Clock::time_point t0) {
    s->time_s = Seconds(t0);
    s->rss_mib = MemoryMiB("VmRSS:");
    s->peak_mib = MemoryMiB("VmHWM:");
  };
  auto t0 = begin_step();
  const furrow::datasets::BagInfo info = furrow::datasets::ReadBagInfo(path);
  end_step(&r->info, t0);
  r->messages = info.messages;
  r->topics = info.topics.size();
  for (const auto& c : info.chunks)
    r->chunks += c.second;

  furrow::datasets::DatasetOptions options;
  options.bag.left = "/cam0/image_raw";
  options.bag.right = "/cam1/image_raw";
  t0 = begin_step();
  const std::unique_ptr<furrow::datasets::Dataset> dataset =
      furrow::datasets::OpenDataset(path, options);
  end_step(&r->open, t0);
  r->frame_count = dataset->Size();
  r->warnings = dataset->Warnings().size();
  r->fx = dataset->Camera().fx;
  r->baseline_m = dataset->Camera().baseline_m;
  if (dataset->Kind() != "rosbag" || dataset->Size() != static_cast<std::size_t>(o.frames)) {
    throw std::runtime_error("datasets::OpenDataset gave " + std::to_string(dataset->Size()) + " " +
                             dataset->Kind() + " frames, " + std::to_string(o.frames) +
                             " were written");
  }

  furrow::StereoFrame first, last;
  const std::size_t n = dataset->Size();
  t0 = begin_step();
  for (std::size_t i = 0; i < n; ++i) {
    furrow::StereoFrame f = dataset->Frame(i);
    r->pixel_bytes += f.left.total() * f.left.elemSize() + f.right.total() * f.right.elemSize();
    if (i == 0) first = f;
    if (i + 1 == n) last = f;
    for (int q = 0; q < 4; ++q) {
      if (i + 1 == (n * static_cast<std::size_t>(q + 1) + 3) / 4) {
        r->rss_quarter_mib[q] = MemoryMiB("VmRSS:");
      }
    }
  }
  end_step(&r->frames, t0);
  CheckFrame(first, o, 0);
  CheckFrame(last, o, n - 1);
  r->checked = true;
}

/// Runs ReadPhase here (peaks reset per step) or, when that is impossible or asked for, in a
/// child process (peaks since the child began).
ReadResult MeasureRead(const std::string& path, const Options& o) {
  ReadResult r;
  malloc_trim(0);  // give the writer's freed heap back, so the baseline is the reader's
  r.rss_before_mib = MemoryMiB("VmRSS:");
  if (!o.fork && ResetPeak()) {
    ReadPhase(path, o, true, &r);
    return r;
  }
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  std::fflush(stdout);
  const pid_t child = fork();
  if (child < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (child == 0) {
    close(fds[0]);
    try {
      ReadPhase(path, o, false, &r);
    } catch (const std::exception& e) {
      std::snprintf(r.error, sizeof(r.error), "%s", e.what());
    }
    const char* p = reinterpret_cast<const char*>(&r);
    std::size_t left = sizeof(r);
    while (left > 0) {
      const ssize_t k = write(fds[1], p, left);
      if (k <= 0) _exit(3);
      p += k;
      left -= static_cast<std::size_t>(k);
    }
    _exit(0);
  }
  close(fds[1]);
  char* p = reinterpret_cast<char*>(&r);
  std::size_t got = 0;
  while (got < sizeof(r)) {
    const ssize_t k = read(fds[0], p + got, sizeof(r) - got);
    if (k <= 0) break;
    got += static_cast<std::size_t>(k);
  }
  close(fds[0]);
  int status = 0;
  waitpid(child, &status, 0);
  if (got != sizeof(r) || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error("the read-phase child process failed");
  }
  if (r.error[0] != '\0') throw std::runtime_error(r.error);
  return r;
}

// ---- output ----

void Row(const char* step, const Step& s, const std::string& rate, const std::string& note) {
  std::printf("%-30s %8.3f %16s %9.1f %9.1f  %s\n", step, s.time_s, rate.c_str(), s.rss_mib,
              s.peak_mib, note.c_str());
}

__attribute__((format(printf, 1, 2))) std::string Fmt(const char* format, ...) {
  char buf[256];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buf, sizeof(buf), format, args);
  va_end(args);
  return buf;
}

/// Removes the temp folder on every way out.
struct TempDir {
  std::string path;
  ~TempDir() {
    if (path.empty()) return;
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

int Run(const Options& o) {
  const double rss_start_mib = MemoryMiB("VmRSS:");
  TempDir temp;
  std::string dir = o.dir;
  if (dir.empty()) {
    std::string pattern = (fs::temp_directory_path() / "furrow_bag_bench-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) {
      throw std::runtime_error("cannot create a folder " + pattern + ": " + std::strerror(errno));
    }
    dir = temp.path = pattern;
  } else {
    fs::create_directories(dir);
  }
  const std::string path = (fs::path(dir) / "furrow_bag_bench.bag").string();
  const double pixel_mb = 2.0 * o.frames * o.width * o.height / 1e6;
  const double avail_mb = static_cast<double>(fs::space(dir).available) / 1e6;
  if (avail_mb < pixel_mb * 1.05 + 512.0) {
    throw std::runtime_error("not enough disk space in " + dir + ": the bag needs about " +
                             Fmt("%.0f MB, %.0f MB are available", pixel_mb * 1.05, avail_mb));
  }

  std::printf(
      "furrow_bag_bench: %d stereo pairs %dx%d mono8 (10 Hz), chunk compression %s, rectified "
      "CameraInfo "
      "(fx %.0f, baseline %.2f m)\n",
      o.frames, o.width, o.height, o.compression.c_str(), kFocal, kBaseline);
  std::printf("bag: %s%s\n", path.c_str(), temp.path.empty() ? " (kept)" : " (removed at the end)");
  std::fflush(stdout);

  const WriteResult w = WriteBag(path, o);
  const double bag_mb = static_cast<double>(w.bytes) / 1e6;
  const ReadResult r = MeasureRead(path, o);
  const double frames_mb = static_cast<double>(r.pixel_bytes) / 1e6;

  std::printf("\n%-30s %8s %16s %9s %9s  %s\n", "step", "time_s", "rate", "RSS_MiB", "peak_MiB",
              "notes");
  std::printf("%-30s %8s %16s %9.1f %9s  %s\n", "program start", "-", "", rss_start_mib, "-",
              "libraries loaded, nothing read");
  std::printf("%-30s %8.3f %16s %9s %9s  %s\n", "write bag (rosbag::Bag)", w.write_s,
              Fmt("%.0f MB/s", bag_mb / w.write_s).c_str(), "-", "-",
              Fmt("%.1f MB bag, pixels/bag %.3f", bag_mb, pixel_mb / bag_mb).c_str());
  std::printf("%-30s %8.3f %16s %9s %9s  %s\n", "  (making the images)", w.generate_s, "", "-", "-",
              "not in the write time");
  std::printf(
      "%-30s %8s %16s %9.1f %9s  %s\n", "before reading", "-", "", r.rss_before_mib, "-",
      r.per_step ? "RSS after writing, malloc_trim" : "RSS of the read-phase child at its start");
  Row("datasets::ReadBagInfo", r.info, "",
      std::to_string(r.messages) + " messages, " + std::to_string(r.topics) + " topics, " +
          std::to_string(r.chunks) + " chunks (from the index)");
  Row("datasets::OpenDataset (opening pass)", r.open, Fmt("%.0f MB/s bag", bag_mb / r.open.time_s),
      std::to_string(r.frame_count) + " frames, fx " + Fmt("%.0f", r.fx) + ", baseline " +
          Fmt("%.2f m", r.baseline_m) + ", " + std::to_string(r.warnings) + " warnings");
  Row("Frame(i), every i", r.frames,
      Fmt("%.1f frames/s", static_cast<double>(r.frame_count) / r.frames.time_s),
      Fmt("%.0f MB/s of pixels (%.1f MB)", frames_mb / r.frames.time_s, frames_mb) +
          (r.checked ? ", first and last frame exact" : ""));
  std::printf("%-30s %8s %16s %9s %9s  %s\n", "  RSS at 25/50/75/100% frames", "", "", "", "",
              (Fmt("%.1f %.1f ", r.rss_quarter_mib[0], r.rss_quarter_mib[1]) +
               Fmt("%.1f %.1f MiB", r.rss_quarter_mib[2], r.rss_quarter_mib[3]))
                  .c_str());
  const double peak = std::max({r.info.peak_mib, r.open.peak_mib, r.frames.peak_mib});
  std::printf("%-30s %8.3f %16s %9s %9.1f  %s\n", "read phase",
              r.info.time_s + r.open.time_s + r.frames.time_s, "", "", peak,
              Fmt("%.1f MiB above the RSS before reading", peak - r.rss_before_mib).c_str());
  std::printf("\nbag %.1f MB (%.2f GiB) / read-phase peak RSS %.1f MiB = %.0fx\n", bag_mb,
              static_cast<double>(w.bytes) / (1024.0 * 1024.0 * 1024.0), peak,
              static_cast<double>(w.bytes) / (peak * 1024.0 * 1024.0));
  std::printf("peaks: %s; the bag was just written, so it is read from the page cache\n",
              r.per_step ? "each step's own (VmHWM reset through /proc/self/clear_refs)"
                         : "VmHWM of a child process running the read phase, since its start");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  try {
    options = ParseArgs(argc, argv);
  } catch (const ArgError& e) {
    std::fprintf(stderr, "furrow_bag_bench: %s (%s)\n", e.what(), kUsage);
    return 2;
  }
  try {
    return Run(options);
  } catch (const std::exception& e) {
    std::fflush(stdout);
    std::fprintf(stderr, "furrow_bag_bench: error: %s\n", e.what());
    return 2;
  }
}
