// Pose-graph backend benchmark: time to the optimum and peak memory for each shared graph, on
// one core (Ceres num_threads = 1, CHOLMOD's OpenMP limited to one thread), rejection off (the
// benchmark graphs have no outliers). Each graph runs in its own child process, so that its peak
// memory is its own. Run from the project root:
//   build/bench/furrow_backend_bench [pose_graphs_dir] [repeats]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include "furrow/backend/backend.hpp"
#include "furrow/backend/g2o.hpp"
#include "furrow/core/statistics.hpp"
#include "furrow/core/stopwatch.hpp"

namespace {

struct Case {
  const char* file;
  double optimum;    // 1/2 sum of squared whitened residuals (shared/data/README.md)
  double tolerance;  // the tolerance the backend must reach
  double target_s;   // one-core time target (0: none)
};

const Case kCases[] = {
    {"sphere2500.g2o", 675.6078, 1e-3, 1.0},  {"parking-garage.g2o", 0.63419, 1e-5, 0.4},
    {"smallGrid3D.g2o", 512.6991, 1e-3, 0.0}, {"m3500_old.g2o", 73.038, 1e-2, 0.3},
    {"tinyGrid3D.g2o", 0.0, 0.0, 0.0},        {"intel.g2o", 0.0, 0.0, 0.0},
};

// Resident memory of this process from /proc/self/status, in MiB (Linux): "VmHWM:" is the peak
// since the last ResetPeakMemory(), "VmRSS:" the current value.
void ResetPeakMemory() {
  std::ofstream clear("/proc/self/clear_refs");
  clear << "5";
}

double MemoryMiB(const std::string& field) {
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

double CpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double Median(const std::vector<double>& v) {
  return furrow::Percentile(v, 50.0);
}

void Run(const std::string& dir, const Case& c, int repeats) {
  const std::string path = dir + "/" + c.file;
  if (!std::ifstream(path)) {
    std::printf("%-20s missing (%s)\n", c.file, path.c_str());
    return;
  }
  furrow::backend::BackendConfig config;
  config.num_threads = 1;
  config.reject_loops = false;
  std::vector<double> read_s, total_s, init_s, cpu_s;
  furrow::backend::Summary summary;
  double peak = 0.0;
  const double base = MemoryMiB("VmRSS:");
  std::size_t vertices = 0, edges = 0;
  for (int r = 0; r < repeats; ++r) {
    ResetPeakMemory();
    const furrow::Stopwatch reading;
    furrow::PoseGraph graph = furrow::backend::ReadG2o(path);
    read_s.push_back(reading.ElapsedS());
    const double cpu0 = CpuSeconds();
    summary = furrow::backend::Optimize(graph, config);
    cpu_s.push_back(CpuSeconds() - cpu0);
    total_s.push_back(summary.time_s);
    init_s.push_back(summary.init_time_s);
    peak = std::max(peak, MemoryMiB("VmHWM:"));
    vertices = graph.nodes.size();
    edges = graph.edges.size();
  }
  const double t = Median(total_s);
  std::printf("%-20s %5zu %5zu %7.3f %7.3f %7.3f %7.3f %4d %14.7f", c.file, vertices, edges,
              Median(read_s), Median(init_s), t, Median(cpu_s), summary.iterations,
              summary.final_cost);
  if (c.tolerance > 0.0) {
    const bool reached = std::abs(summary.final_cost - c.optimum) <= c.tolerance;
    std::printf(" %12.5f %-4s", c.optimum, reached ? "yes" : "NO");
  } else {
    std::printf(" %12s %-4s", "-", "-");
  }
  std::printf(" %7.1f %7.1f", peak, peak - base);
  if (c.target_s > 0.0) std::printf("  < %.1f s: %s", c.target_s, t < c.target_s ? "yes" : "NO");
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  if (std::getenv("OMP_THREAD_LIMIT") == nullptr) {
    // OpenMP reads its limits when the library loads: restart with them set.
    setenv("OMP_THREAD_LIMIT", "1", 1);
    setenv("OMP_NUM_THREADS", "1", 1);
    execv("/proc/self/exe", argv);
  }
  const std::string dir = argc > 1 ? argv[1] : "../shared/data/pose_graphs";
  const int repeats = argc > 2 ? std::max(1, std::atoi(argv[2])) : 3;
  std::printf(
      "furrow_backend_bench: %s, median of %d runs, 1 thread (OMP_THREAD_LIMIT=%s), chordal "
      "init, LM + CHOLMOD; opt_s = wall time of Optimize (init + solve), cpu_s its CPU "
      "time\n",
      dir.c_str(), repeats, std::getenv("OMP_THREAD_LIMIT"));
  std::printf("%-20s %5s %5s %7s %7s %7s %7s %4s %14s %12s %-4s %7s %7s\n", "graph", "V", "E",
              "read_s", "init_s", "opt_s", "cpu_s", "it", "final_cost", "optimum", "ok", "peakMiB",
              "+graph");
  std::fflush(stdout);
  for (const Case& c : kCases) {
    // One child process per graph, so that each peak-memory figure is that graph's own.
    const pid_t child = fork();
    if (child == 0) {
      Run(dir, c, repeats);
      std::fflush(stdout);
      _exit(0);
    }
    int status = 0;
    waitpid(child, &status, 0);
  }
  return 0;
}
