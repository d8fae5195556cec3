// `furrow run LOG -o DIR`: the whole pipeline (furrow/slam/pipeline.hpp) over a log, the files of
// ARCHITECTURE.md "Files" in DIR, and with ground truth both trajectories' errors and the
// per-loop ledger. --max-ate, --max-drift-pct and --min-loops make the exit code 3 when missed.
// `furrow demo [-o DIR]`: simulates the default field (cached by its parameters), then runs.
// Everything that can be checked before processing is (config, vocabulary, dataset); outputs
// are written only at the end, each atomically, so bad input leaves DIR without partial files.
#include <sys/resource.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "commands/commands.hpp"
#include "furrow/backend/g2o.hpp"
#include "furrow/config/config.hpp"
#include "furrow/core/atomic_file.hpp"
#include "furrow/core/errors.hpp"
#include "furrow/core/progress.hpp"
#include "furrow/core/staged_output.hpp"
#include "furrow/core/stopwatch.hpp"
#include "furrow/datasets/dataset.hpp"
#include "furrow/datasets/simulated_log.hpp"
#include "furrow/datasets/trajectory_io.hpp"
#include "furrow/report/run_report.hpp"
#include "furrow/slam/ledger.hpp"
#include "furrow/slam/loop_keyframes.hpp"
#include "furrow/slam/pipeline.hpp"
#include "furrow/vocab/io.hpp"

namespace furrow::apps::cli {
namespace {

namespace fs = std::filesystem;

struct RunArgs {
  std::string log, out, config, vocab, gt, calib;
  std::string gt_frame =
      NameOf(datasets::kGroundTruthFrameNames, datasets::DatasetOptions{}.ground_truth_frame);
  std::string align = eval::AlignmentModeName(eval::EvalConfig{}.alignment);
  datasets::BagTopics bag;  ///< --left, --right, --left-info, --right-info, --gt-topic
  bool no_loops = false, strict = false;
  std::optional<double> max_ate, max_drift_pct, inject_false_loops;
  std::optional<int> min_loops;
  std::string command_line;
};

struct DemoArgs {
  std::string out = "furrow-demo", cache, vocab;
  std::uint64_t seed = 1;
  double scale = 0.5, duration_s = 180.0;
};

double PeakMemoryMb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux: kilobytes
}

/// One line rewritten in place on a terminal (stderr); silent when stderr is not one.
/// The run's progress line after `done` of `total` frames, with the keyframes and loops so far.
void ShowProgress(ProgressLine* line, std::size_t done, std::size_t total,
                  const slam::Pipeline& p) {
  if (!line->shown()) return;
  line->Update(done, total,
               ", " + std::to_string(p.keyframes().size()) + " keyframes, " +
                   std::to_string(report::AcceptedLoops(p)) + " loops");
}

/// Everything needed before the first frame, checked up front.
struct Prepared {
  config::FurrowConfig config;
  std::unique_ptr<datasets::Dataset> dataset;
  std::optional<vocab::Vocabulary> vocabulary;
  report::RunInfo info;
  eval::EvalConfig eval;
};

Prepared Prepare(const RunArgs& args) {
  Prepared p;
  p.config = args.config.empty() ? config::FurrowConfig{} : config::LoadConfig(args.config);
  if (args.no_loops) p.config.pipeline.loops = false;
  if (args.inject_false_loops) {
    if (!(*args.inject_false_loops >= 0.0 && *args.inject_false_loops <= 1.0)) {
      throw InputError("--inject-false-loops", "", "must be a fraction in [0, 1]");
    }
    if (!p.config.pipeline.loops) {
      throw InputError("--inject-false-loops", "", "needs loops on (not with --no-loops)");
    }
    p.config.pipeline.inject_false_loops = *args.inject_false_loops;
  }
  p.eval.alignment = ParseName("--align", "alignment", eval::kAlignmentModeNames, args.align);
  if (args.max_ate && !(*args.max_ate > 0.0)) {
    throw InputError("--max-ate", "", "must be positive, metres");
  }
  if (args.max_drift_pct && !(*args.max_drift_pct > 0.0)) {
    throw InputError("--max-drift-pct", "", "must be positive, percent");
  }
  if (args.min_loops && *args.min_loops < 0) {
    throw InputError("--min-loops", "", "must be 0 or more");
  }
  if (args.min_loops && *args.min_loops > 0 && !p.config.pipeline.loops) {
    throw InputError("--min-loops", "", "cannot be met with loops off (--no-loops)");
  }
  if (p.config.pipeline.loops) {
    p.info.vocabulary = ResolveVocabulary(args.vocab);
    p.vocabulary = vocab::ReadVocabulary(p.info.vocabulary);
    p.info.vocabulary_checksum = vocab::ChecksumHex(vocab::VocabularyChecksum(*p.vocabulary));
  }
  datasets::DatasetOptions options;
  options.config = p.config.dataset;
  options.ground_truth = args.gt;
  options.ground_truth_frame = ParseName("--gt-frame", "ground-truth frame",
                                         datasets::kGroundTruthFrameNames, args.gt_frame);
  options.calibration = args.calib;
  options.bag = args.bag;
  RequireBagForTopics(args.log, args.bag);
  if (!args.bag.ground_truth.empty() && !args.gt.empty()) {
    throw InputError("--gt-topic", "", "give either --gt FILE or --gt-topic TOPIC, not both");
  }
  p.dataset = datasets::OpenDataset(args.log, options);
  if (p.dataset->Size() == 0) throw InputError(args.log, "", "holds no frames");
  p.eval.position_only = p.dataset->GroundTruthPositionsOnly();
  if (args.max_drift_pct && p.eval.position_only) {
    throw InputError(args.log, "",
                     "--max-drift-pct needs ground-truth orientations (KITTI drift), and the "
                     "ground truth has positions only; use --max-ate");
  }
  if ((args.max_ate || args.max_drift_pct) && !p.dataset->GroundTruth()) {
    throw InputError(
        args.log, "",
        std::string(args.max_ate ? "--max-ate" : "--max-drift-pct") +
            " needs ground truth (the log has none; give --gt FILE, or --gt-topic for a bag)");
  }
  report::RunInfo& info = p.info;
  info.input = args.log;
  info.kind = p.dataset->Kind();
  info.config_yaml = config::ToYaml(p.config);
  info.frames = p.dataset->Size();
  info.command_line = args.command_line;
  info.alignment = eval::AlignmentModeName(p.eval.alignment);
  info.gt_positions_only = p.eval.position_only;
  info.warnings = p.dataset->Warnings();
  info.data_s = p.dataset->Stamp(p.dataset->Size() - 1) - p.dataset->Stamp(0);
  if (p.dataset->Size() > 1) {
    info.data_s += info.data_s / static_cast<double>(p.dataset->Size() - 1);
  }
  return p;
}

slam::PipelineSettings Settings(const config::FurrowConfig& c) {
  slam::PipelineSettings s;
  s.frontend = c.frontend;
  s.loop = c.loop;
  s.backend = c.backend;
  s.pipeline = c.pipeline;
  return s;
}

/// KITTI files pair poses with frames by line number: one pose for every frame of the log, a
/// frame without a pose (lost, unreadable) holding the last pose before it (the first pose for
/// frames before it).
Trajectory EveryFrame(const slam::Pipeline& pipeline, const Trajectory& with_pose) {
  Trajectory out;
  if (with_pose.empty()) return out;
  std::size_t next = 0;  // with_pose holds the frames with a pose, in frame order
  for (const slam::FrameRecord& f : pipeline.frames()) {
    if (f.T_w_c_odometry) ++next;
    out.push_back({f.t_s, with_pose[next == 0 ? 0 : next - 1].pose});
  }
  return out;
}

/// Every file `furrow run` may write into its output folder.
const std::vector<std::string>& RunOutputNames() {
  static const std::vector<std::string> names = {"trajectory_odometry.txt",
                                                 "trajectory_loops.txt",
                                                 "trajectory_odometry.kitti",
                                                 "trajectory_loops.kitti",
                                                 "ground_truth.txt",
                                                 "keyframes.csv",
                                                 "loops.csv",
                                                 "graph.g2o",
                                                 "run.yaml",
                                                 "report.html",
                                                 "metrics.json"};
  return names;
}

void WriteStaged(const fs::path& out, const slam::Pipeline& pipeline, const report::RunInfo& info);

/// Writes the outputs into the staging folder and moves them into place (staged_output.hpp).
void WriteOutputs(StagedOutput* staged, const slam::Pipeline& pipeline,
                  const report::RunInfo& info) {
  const fs::path out = staged->Path();
  try {
    WriteStaged(out, pipeline, info);
  } catch (const EnvironmentError& e) {  // a full disk: name the file asked for, not the staging
    throw EnvironmentError(staged->InOutputTerms(e.what()));
  }
  staged->Commit();
}

void WriteStaged(const fs::path& out, const slam::Pipeline& pipeline, const report::RunInfo& info) {
  datasets::WriteTrajectory(out / "trajectory_odometry.txt", pipeline.OdometryTrajectory(),
                            datasets::TrajectoryFormat::kTum);
  datasets::WriteTrajectory(out / "trajectory_loops.txt", pipeline.Trajectory(),
                            datasets::TrajectoryFormat::kTum);
  if (info.kind == "kitti" || info.kind == "kitti-raw") {
    datasets::WriteTrajectory(out / "trajectory_odometry.kitti",
                              EveryFrame(pipeline, pipeline.OdometryTrajectory()),
                              datasets::TrajectoryFormat::kKitti);
    datasets::WriteTrajectory(out / "trajectory_loops.kitti",
                              EveryFrame(pipeline, pipeline.Trajectory()),
                              datasets::TrajectoryFormat::kKitti);
  }
  if (info.kind == "rosbag" && !info.ground_truth.empty()) {
    // The bag's ground truth at the frames' stamps, for other tools (evo, furrow eval).
    datasets::WriteTrajectory(out / "ground_truth.txt", info.ground_truth,
                              datasets::TrajectoryFormat::kTum);
  }
  WriteFileAtomic(out / "keyframes.csv", report::KeyframesCsv(pipeline));
  WriteFileAtomic(out / "loops.csv", report::LoopsCsv(pipeline, info));
  backend::WriteG2o((out / "graph.g2o").string(), report::FinalGraph(pipeline));
  WriteFileAtomic(out / "run.yaml", report::RunYaml(info));
  WriteFileAtomic(out / "report.html", report::ReportHtml(pipeline, info));
  WriteFileAtomic(out / "metrics.json", report::MetricsJson(pipeline, info));
}

/// The run's targets; returns the exit code (0, or 3 with one line on stderr).
int CheckTargets(const RunArgs& args, const slam::Pipeline& pipeline, const report::RunInfo& info) {
  char line[200];
  if (args.min_loops && report::AcceptedLoops(pipeline) < *args.min_loops) {
    std::snprintf(line, sizeof(line), "%d loops accepted < --min-loops %d",
                  report::AcceptedLoops(pipeline), *args.min_loops);
    std::cerr << "furrow run: target missed: " << line << "\n";
    return kTargetMissed;
  }
  const eval::EvalResult* loops = info.evaluation ? &info.evaluation->loops : nullptr;
  if (args.max_ate) {
    if (!loops || !loops->valid || !(loops->ate.rmse <= *args.max_ate)) {
      std::snprintf(line, sizeof(line), "ATE %.4f m > --max-ate %g m",
                    loops && loops->valid ? loops->ate.rmse : std::nan(""), *args.max_ate);
      std::cerr << "furrow run: target missed: " << line << "\n";
      return kTargetMissed;
    }
  }
  if (args.max_drift_pct) {
    if (!loops || !loops->valid || !loops->kitti) {
      std::cerr << "furrow run: target missed: --max-drift-pct cannot be checked: the "
                   "trajectory is shorter than the shortest KITTI segment (100 m)\n";
      return kTargetMissed;
    }
    if (!(loops->kitti->t_err_pct <= *args.max_drift_pct)) {
      std::snprintf(line, sizeof(line), "KITTI drift %.3f %% > --max-drift-pct %g %%",
                    loops->kitti->t_err_pct, *args.max_drift_pct);
      std::cerr << "furrow run: target missed: " << line << "\n";
      return kTargetMissed;
    }
  }
  return 0;
}

std::string Ate(const eval::EvalResult& r) {
  char b[64];
  std::snprintf(b, sizeof(b), "%.3f m", r.ate.rmse);
  return r.valid ? b : "n/a (" + r.reason + ")";
}

/// The run itself: the pipeline after Finish() and what the outputs need besides it.
struct Outcome {
  std::unique_ptr<slam::Pipeline> pipeline;
  report::RunInfo info;
};

/// After the last frame: the final solve, the evaluation against ground truth, peak memory.
void Conclude(Prepared& p, const Stopwatch& watch, Outcome* o) {
  o->pipeline->Finish();
  const frontend::RectificationHealth& rect = o->pipeline->rectification();
  if (rect.warn) {
    const std::string warning =
        "the stereo rectification is off (right camera: " + rect.Describe() + "); furrow " +
        (rect.correcting ? "corrected it online" : "did not correct it") +
        ", but the rig needs recalibrating (or a new calib file)";
    std::cerr << "run: warning: " << warning << "\n";
    o->info.warnings.push_back(warning);
  }
  o->info.wall_s = watch.ElapsedS();
  if (p.dataset->GroundTruth()) {
    o->info.ground_truth = *p.dataset->GroundTruth();
    eval::LoopMetricsConfig metrics;
    metrics.min_gap_s = p.config.loop.retrieval.min_gap_s;
    metrics.position_only = p.eval.position_only;
    o->info.evaluation =
        slam::EvaluateRun(*o->pipeline, o->info.ground_truth,
                          datasets::GroundTruthPerFrame(*p.dataset), p.eval, metrics);
  }
  o->info.peak_memory_mb = PeakMemoryMb();
}

Outcome Execute(const RunArgs& args, Prepared& p) {
  Outcome o;
  o.info = std::move(p.info);
  const Stopwatch watch;
  o.pipeline = std::make_unique<slam::Pipeline>(
      p.dataset->Camera(), p.vocabulary ? &*p.vocabulary : nullptr, Settings(p.config));
  slam::Pipeline& pipeline = *o.pipeline;
  {
    ProgressLine progress("run: frame", "frames");
    for (std::size_t i = 0; i < p.dataset->Size(); ++i) {
      InterruptGuard::ThrowIfInterrupted();
      StereoFrame frame;
      bool readable = true;
      const Stopwatch read;
      try {
        frame = p.dataset->Frame(i);
      } catch (const datasets::ImageSizeMismatch&) {
        throw;  // the calibration is not the images': every frame would be a gap
      } catch (const InputError& e) {
        if (args.strict) throw;
        readable = false;
        const std::string warning =
            "frame " + std::to_string(i) + ": " + e.what() + "; treated as a gap";
        std::cerr << "run: warning: " << warning << "\n";
        o.info.warnings.push_back(warning);
      }
      pipeline.timer().Add("read", read.ElapsedMs());
      if (readable) {
        pipeline.Feed(frame);
      } else {
        pipeline.FeedGap(i, p.dataset->Stamp(i));
        ++o.info.unreadable;
      }
      ShowProgress(&progress, i + 1, p.dataset->Size(), pipeline);
    }
  }
  Conclude(p, watch, &o);
  return o;
}

void PrintSummary(const slam::Pipeline& pipeline, const report::RunInfo& info,
                  const std::string& out) {
  std::printf(
      "run: %zu frames (%zu tracked, %zu lost, %zu unreadable), %d segment(s), %zu "
      "keyframes, %.1f m\n",
      info.frames, report::TrackedFrames(pipeline), report::LostFrames(pipeline), info.unreadable,
      report::Segments(pipeline), pipeline.keyframes().size(), report::LengthM(pipeline, info));
  std::printf("rectification: %s\n", pipeline.rectification().Describe().c_str());
  // Candidates reached the geometric check; those that passed it were accepted or rejected.
  const int verified = report::AcceptedLoops(pipeline) + report::RejectedLoops(pipeline);
  std::printf(
      "loops: %zu candidates, %d failed the geometric check, %d verified: %d accepted, %d "
      "rejected\n",
      pipeline.loops().size(), static_cast<int>(pipeline.loops().size()) - verified, verified,
      report::AcceptedLoops(pipeline), report::RejectedLoops(pipeline));
  if (pipeline.odometry_information_scale() < 1.0) {
    const slam::DriftAllowance& drift = pipeline.loop_acceptance().drift();
    std::printf(
        "loops: the accepted loops show the odometry drifting %.2f %% (%.2f deg/100 m), more than "
        "pipeline.drift_allowance_*; its information in the graph was scaled by %.3g (a "
        "miscalibrated stereo rig? check the rectification)\n",
        drift.observed_pct, drift.observed_deg_per_100m, pipeline.odometry_information_scale());
  }
  if (pipeline.settings().pipeline.inject_false_loops > 0.0) {
    std::printf("false loops injected: %d, of which accepted %d\n",
                report::InjectedLoops(pipeline, false), report::InjectedLoops(pipeline, true));
  }
  if (info.evaluation) {
    const slam::RunEvaluation& e = *info.evaluation;
    std::printf("ATE (%s): odometry %s -> with loops %s\n", info.alignment.c_str(),
                Ate(e.odometry).c_str(), Ate(e.loops).c_str());
    int helpful = 0, neutral = 0, harmful = 0;
    for (const slam::LedgerEntry& l : e.ledger) {
      if (!l.accepted) continue;
      helpful += l.verdict == "helpful";
      neutral += l.verdict == "neutral";
      harmful += l.verdict == "harmful";
    }
    std::printf("accepted loops: %d helpful, %d neutral, %d harmful\n", helpful, neutral, harmful);
  }
  std::cout << report::TimingTable(pipeline, info);
  std::printf("outputs in %s; metrics: %s; report: %s\n", out.c_str(),
              (fs::path(out) / "metrics.json").c_str(), (fs::path(out) / "report.html").c_str());
}

/// A run in which no frame was tracked has no result: bad input (a calibration that is not the
/// images', images without texture), said with the frontend's reason for the first frame.
void RequireTrackedFrame(const std::string& log, const slam::Pipeline& pipeline) {
  std::string why = "the log has no frames";
  for (const slam::FrameRecord& f : pipeline.frames()) {
    if (f.T_w_c_odometry) return;
    if (why == "the log has no frames") {
      why = "frame " + std::to_string(f.index) + ": " + (f.gap ? "unreadable" : f.reason);
    }
  }
  throw InputError(log, "", "no frame could be tracked (" + why + ")");
}

int RunCommand(const RunArgs& args) {
  const InterruptGuard interrupts;
  StagedOutput staged(args.out, RunOutputNames());
  Prepared p = Prepare(args);
  for (const std::string& w : p.info.warnings)
    std::cerr << "run: warning: " << w << "\n";
  Outcome o = Execute(args, p);
  RequireTrackedFrame(args.log, *o.pipeline);
  WriteOutputs(&staged, *o.pipeline, o.info);
  PrintSummary(*o.pipeline, o.info, args.out);
  return CheckTargets(args, *o.pipeline, o.info);
}

/// Where simulated demo logs are kept: --cache, else $FURROW_CACHE, else the build folder.
std::string CacheRoot(const DemoArgs& args) {
  if (!args.cache.empty()) return args.cache;
  const char* env = std::getenv("FURROW_CACHE");
  if (env != nullptr && *env != '\0') return env;
  return std::string(FURROW_BUILD_DIR) + "/sim-cache";
}

/// The demo's cached log of the field: the folder, and whether it is complete with the same
/// world (its complete.yaml holds world.yaml's text, written last).
struct DemoLog {
  fs::path dir;
  bool cached = false;
};

DemoLog FindDemoLog(const DemoArgs& args, const sim::Simulator& simulator) {
  const sim::SimConfig& c = simulator.config();
  char name[96];
  std::snprintf(name, sizeof(name), "field-seed%llu-scale%g-%gs",
                static_cast<unsigned long long>(c.seed), c.scale, c.duration_s);
  DemoLog log;
  log.dir = fs::path(CacheRoot(args)) / name;
  std::ifstream in(log.dir / "complete.yaml");
  std::stringstream cached;
  cached << in.rdbuf();
  log.cached = in.good() && cached.str() == datasets::WorldYaml(simulator);
  return log;
}

int DemoCommand(const DemoArgs& args) {
  const InterruptGuard interrupts;
  StagedOutput staged(args.out, RunOutputNames());
  sim::SimConfig sim_config;
  sim_config.seed = args.seed;
  sim_config.scale = args.scale;
  sim_config.duration_s = args.duration_s;
  const sim::Simulator simulator(sim_config);
  RunArgs run;
  run.out = args.out;
  run.vocab = ResolveVocabulary(args.vocab);  // before the simulation: fail early
  const DemoLog log = FindDemoLog(args, simulator);
  run.log = log.dir.string();
  run.command_line = "furrow run " + run.log + " -o " + args.out;
  Outcome o;
  if (log.cached) {
    std::printf("demo: the simulated field from the cache, %s\n", run.log.c_str());
    Prepared p = Prepare(run);
    o = Execute(run, p);
  } else {
    // Not cached: render, write the log and run the pipeline on each frame as it is rendered
    // (the next frame renders meanwhile). The frames are the ones the log holds (PNG is
    // lossless), so a later run from the cache gives the same result.
    std::error_code ec;
    fs::remove(log.dir / "complete.yaml", ec);
    const vocab::Vocabulary vocabulary = vocab::ReadVocabulary(run.vocab);
    const Stopwatch watch;
    o.pipeline = std::make_unique<slam::Pipeline>(simulator.Camera(), &vocabulary,
                                                  Settings(config::FurrowConfig{}));
    {
      ProgressLine progress("run: frame", "frames");
      datasets::WriteSimulatedLog(
          simulator, run.log, /*force=*/true,
          [&](const sim::SimFrame& f) {
            InterruptGuard::ThrowIfInterrupted();
            o.pipeline->Feed(f.stereo);
          },
          [&](std::size_t done) { ShowProgress(&progress, done, simulator.size(), *o.pipeline); });
    }
    WriteFileAtomic(log.dir / "complete.yaml", datasets::WorldYaml(simulator));
    std::printf("demo: simulated %zu stereo pairs of the field into %s (cached for next time)\n",
                simulator.size(), run.log.c_str());
    Prepared p = Prepare(run);
    o.info = std::move(p.info);
    Conclude(p, watch, &o);
  }
  WriteOutputs(&staged, *o.pipeline, o.info);
  const slam::Pipeline& pipeline = *o.pipeline;
  std::printf("\nfurrow demo: the default field, %.0f s of stereo at %gx scale (%dx%d)\n",
              o.info.data_s, args.scale, simulator.Camera().width, simulator.Camera().height);
  std::printf("  distance travelled     %8.1f m\n", report::LengthM(pipeline, o.info));
  std::printf("  keyframes              %8zu\n", pipeline.keyframes().size());
  std::printf("  loops accepted         %8d\n", report::AcceptedLoops(pipeline));
  std::printf("  loops rejected         %8d\n", report::RejectedLoops(pipeline));
  if (o.info.evaluation) {
    std::printf("  ATE without loops      %10.3f m\n", o.info.evaluation->odometry.ate.rmse);
    std::printf("  ATE with loops         %10.3f m\n", o.info.evaluation->loops.ate.rmse);
  }
  std::printf("  time                   %8.0f s (%s)\n", o.info.wall_s,
              log.cached ? "the run" : "simulation and run together");
  std::printf("  report                 %s\n", (fs::path(args.out) / "report.html").c_str());
  std::printf("  metrics                %s\n", (fs::path(args.out) / "metrics.json").c_str());
  return 0;
}

std::string Joined(int argc, char** argv) {
  std::string s;
  for (int i = 0; i < argc; ++i)
    s += (i ? " " : "") + std::string(argv[i]);
  return s;
}

}  // namespace

Runner AddRunCommand(CLI::App& app, int argc, char** argv) {
  auto args = std::make_shared<RunArgs>();
  args->command_line = Joined(argc, argv);
  CLI::App* sub = app.add_subcommand(
      "run", "Reconstruct a trajectory from a stereo log: odometry, loops, pose graph, report");
  sub->add_option("log", args->log,
                  "The log: furrow log, KITTI sequence or EuRoC folder, or a ROS1 bag")
      ->required();
  sub->add_option("-o,--output", args->out, "Output folder (created)")->required();
  sub->add_option("--config", args->config, "YAML config (see config/README.md)");
  sub->add_option("--vocab", args->vocab,
                  "Vocabulary file (default: $FURROW_VOCAB or the shipped one)");
  sub->add_option("--gt", args->gt, "Ground truth (TUM, KITTI or EuRoC csv); default: the log's");
  sub->add_option("--gt-frame", args->gt_frame,
                  "EuRoC: frame of the --gt csv, body (EuRoC's own) or cam0 (the left camera)")
      ->capture_default_str();
  sub->add_option("--calib", args->calib,
                  "Camera file replacing the log's own calibration (also a ROS stereo YAML)");
  AddBagTopicOptions(sub, &args->bag);
  sub->add_option("--align", args->align,
                  "Alignment for ATE: " + Alternatives(eval::kAlignmentModeNames))
      ->capture_default_str();
  sub->add_flag("--no-loops", args->no_loops, "Odometry only: no loop detection");
  sub->add_flag("--strict", args->strict,
                "An unreadable image is an error (default: a warning and a gap)");
  sub->add_option("--max-ate", args->max_ate,
                  "Exit 3 when the loop-corrected ATE RMSE exceeds this, metres");
  sub->add_option("--max-drift-pct", args->max_drift_pct,
                  "Exit 3 when the loop-corrected KITTI drift exceeds this, percent");
  sub->add_option("--min-loops", args->min_loops, "Exit 3 when fewer loops than this are accepted");
  sub->add_option("--inject-false-loops", args->inject_false_loops,
                  "Robustness experiment: give this fraction of the verified loops an aliased twin "
                  "one crop row (pipeline.false_loop_offset_m) to the side, marked in the outputs");
  return [args]() { return RunCommand(*args); };
}

Runner AddDemoCommand(CLI::App& app) {
  auto args = std::make_shared<DemoArgs>();
  CLI::App* sub = app.add_subcommand(
      "demo", "Simulate the default field (cached), run the whole pipeline, print the result");
  sub->add_option("-o,--output", args->out, "Output folder")->capture_default_str();
  sub->add_option("--seed", args->seed, "Seed of the simulated field")->capture_default_str();
  sub->add_option("--scale", args->scale, "Image scale of the simulation")->capture_default_str();
  sub->add_option("--duration-s", args->duration_s, "Length of the simulated run, seconds")
      ->capture_default_str();
  sub->add_option("--cache", args->cache,
                  "Folder of cached simulations (default: $FURROW_CACHE or the build folder)");
  sub->add_option("--vocab", args->vocab, "Vocabulary file");
  return [args]() { return DemoCommand(*args); };
}

}  // namespace furrow::apps::cli
