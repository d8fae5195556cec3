// `furrow loops LOG`: loop detection alone on a log, as in the paper's experiments.
// Keyframes come from the frontend's odometry (or, with --keyframes-from-gt, every 0.5 m or
// 10 degrees of ground truth); the loop detector runs over them; with ground truth each
// detection is judged (cameras within --gt-radius, T_m_q within 1 m). Writes DIR/loops.csv,
// loops.json, loops_map.svg and loops_errors.svg with -o DIR, prints a summary or --json.
// `furrow loops verify LOG --query I --match J`: the geometric check of one pair of frames.
// Bad input throws InputError; main prints one line and exits 2.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands/commands.hpp"
#include "furrow/config/config.hpp"
#include "furrow/core/atomic_file.hpp"
#include "furrow/core/errors.hpp"
#include "furrow/core/json.hpp"
#include "furrow/core/progress.hpp"
#include "furrow/core/stopwatch.hpp"
#include "furrow/datasets/dataset.hpp"
#include "furrow/loop/geometry.hpp"
#include "furrow/report/loops_report.hpp"
#include "furrow/slam/loop_keyframes.hpp"
#include "furrow/vocab/io.hpp"

namespace furrow::apps::cli {
namespace {

namespace fs = std::filesystem;

struct CommonArgs {
  std::string log, gt, config, mode;
  datasets::BagTopics bag;
  bool json = false;
};

struct LoopsArgs {
  CommonArgs common;
  std::string out, vocab;
  bool keyframes_from_gt = false;
  double gt_radius_m = 2.0;
};

struct VerifyArgs {
  CommonArgs common;
  long long query = -1, match = -1;
};

/// The config file (or the defaults) with --mode applied.
config::FurrowConfig LoadSettings(const CommonArgs& args) {
  config::FurrowConfig c =
      args.config.empty() ? config::FurrowConfig{} : config::LoadConfig(args.config);
  if (!args.mode.empty()) c.loop.mode = ParseName("--mode", "mode", loop::kModeNames, args.mode);
  return c;
}

std::unique_ptr<datasets::Dataset> Open(const CommonArgs& args, const config::FurrowConfig& c) {
  datasets::DatasetOptions options;
  options.config = c.dataset;
  options.ground_truth = args.gt;
  options.bag = args.bag;
  RequireBagForTopics(args.log, args.bag);
  if (!args.bag.ground_truth.empty() && !args.gt.empty()) {
    throw InputError("--gt-topic", "", "give either --gt FILE or --gt-topic TOPIC, not both");
  }
  return datasets::OpenDataset(args.log, options);
}

void WriteOutputs(const std::string& dir, const report::LoopsRun& run) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw EnvironmentError("cannot create output folder " + dir + ": " + ec.message());
  const fs::path out(dir);
  WriteFileAtomic(out / "loops.csv", report::LoopsCsv(run));
  WriteFileAtomic(out / "loops.json", report::LoopsJson(run));
  if (!run.metrics) return;
  WriteFileAtomic(out / "loops_map.svg", report::LoopsMapSvg(run));
  WriteFileAtomic(out / "loops_errors.svg", report::LoopsErrorsSvg(run));
}

/// The keyframes of the frontend's odometry, or every 0.5 m / 10 deg of ground truth, with a
/// progress line; `seconds` is the wall time they took.
std::vector<slam::KeyframeRecord> MakeKeyframes(const datasets::Dataset& dataset,
                                                const std::vector<std::optional<Pose>>& gt,
                                                const frontend::FrontendConfig& config,
                                                bool from_gt, double* seconds) {
  const Stopwatch watch;
  std::vector<slam::KeyframeRecord> keyframes;
  if (from_gt) {
    ProgressLine progress("loops: features, keyframe", "keyframes");
    keyframes = slam::GroundTruthKeyframes(dataset, gt, config, progress.Callback());
  } else {
    ProgressLine progress("loops: frontend, frame", "frames");
    keyframes = slam::OdometryKeyframes(dataset, gt, config, progress.Callback());
  }
  *seconds = watch.ElapsedS();
  return keyframes;
}

int RunLoops(const LoopsArgs& args) {
  const config::FurrowConfig c = LoadSettings(args.common);
  const std::string vocab_path = ResolveVocabulary(args.vocab);
  if (!(args.gt_radius_m > 0.0)) throw InputError("--gt-radius", "", "must be positive, metres");
  const std::unique_ptr<datasets::Dataset> dataset = Open(args.common, c);
  for (const std::string& w : dataset->Warnings())
    std::cerr << "loops: warning: " << w << "\n";
  report::LoopsRun run;
  run.log = args.common.log;
  run.frames = dataset->Size();
  run.gt_frames = datasets::GroundTruthPerFrame(*dataset);
  if (args.keyframes_from_gt && !dataset->GroundTruth()) {
    throw InputError(args.common.log, "",
                     "--keyframes-from-gt needs ground truth (give --gt FILE)");
  }
  const vocab::Vocabulary vocabulary = vocab::ReadVocabulary(vocab_path);
  run.keyframe_source = args.keyframes_from_gt ? "ground truth every 0.5 m / 10 deg" : "frontend";
  run.keyframes =
      MakeKeyframes(*dataset, run.gt_frames, c.frontend, args.keyframes_from_gt, &run.keyframes_s);
  if (run.keyframes.empty()) throw InputError(args.common.log, "", "gives no keyframe");
  const double span_s = run.keyframes.back().t_s - run.keyframes.front().t_s;
  const double rate = span_s > 0.0 ? static_cast<double>(run.keyframes.size()) / span_s : 10.0;
  const loop::LoopConfig loop_config = slam::EffectiveLoopConfig(c.loop, c.frontend, rate);
  run.mode = loop_config.mode;
  const Stopwatch detection;
  {
    ProgressLine progress("loops: loop detection, keyframe", "keyframes");
    run.results = slam::DetectLoops(run.keyframes, vocabulary, dataset->Camera(), loop_config,
                                    progress.Callback());
  }
  run.detection_s = detection.ElapsedS();
  for (slam::KeyframeRecord& kf : run.keyframes)
    kf.features = {};
  eval::LoopMetricsConfig metrics;
  metrics.gt_radius_m = args.gt_radius_m;
  metrics.min_gap_s = loop_config.retrieval.min_gap_s;
  metrics.position_only = dataset->GroundTruthPositionsOnly();
  report::Evaluate(metrics, &run);
  if (!args.out.empty()) WriteOutputs(args.out, run);
  std::cout << (args.common.json ? report::LoopsJson(run) : report::LoopsText(run));
  if (!args.common.json && args.out.empty()) std::cout << "(give -o DIR for loops.csv and plots)\n";
  return 0;
}

std::size_t CheckedFrame(long long index, const char* option, const datasets::Dataset& dataset) {
  if (index < 0 || static_cast<std::size_t>(index) >= dataset.Size()) {
    throw InputError(option, "",
                     "frame " + std::to_string(index) + " is out of range: the log has " +
                         std::to_string(dataset.Size()) + " frames (0.." +
                         std::to_string(dataset.Size() - 1) + ")");
  }
  return static_cast<std::size_t>(index);
}

const char* FailedStage(const loop::GeometryDiagnostics& d, const loop::GeometryConfig& g) {
  if (d.matches_left < g.min_matches) return "matches_left";
  if (d.matches_right >= 0 && d.matches_right < g.min_matches) return "matches_right";
  if (d.four_way >= 0 && d.four_way < g.min_matches) return "four_way";
  if (d.in_band >= 0 && d.in_band < g.min_matches) return "in_band";
  return "inliers";
}

/// What `loops verify` found for one pair, for the two printers below.
struct VerifyReport {
  long long query = 0, match = 0;
  std::size_t features_query = 0, features_match = 0;
  loop::GeometryResult result;
  loop::GeometryConfig geometry;
  std::optional<eval::DetectionCheck> check;
  const char* Status() const { return result.ok ? "LOOP_DETECTED" : "NO_GEOMETRICAL_CONSISTENCY"; }
};

void PrintVerifyJson(const VerifyReport& v) {
  const loop::GeometryDiagnostics& d = v.result.diag;
  const Eigen::Vector3d& t = v.result.T_m_q.translation();
  const Eigen::Quaterniond& q = v.result.T_m_q.quaternion();
  JsonWriter json;
  json.BeginObject("", JsonWriter::Layout::kInline);
  json.Integer("query", v.query);
  json.Integer("match", v.match);
  json.String("status", v.Status());
  if (v.result.ok) {
    json.Null("failed_stage");
  } else {
    json.String("failed_stage", FailedStage(d, v.geometry));
  }
  json.Integer("stereo_features_query", static_cast<long long>(v.features_query));
  json.Integer("stereo_features_match", static_cast<long long>(v.features_match));
  json.Integer("matches_left", d.matches_left);
  json.Integer("matches_right", d.matches_right);
  json.Integer("four_way", d.four_way);
  json.Integer("in_band", d.in_band);
  json.Integer("ransac_inliers", d.ransac_inliers);
  json.Integer("inliers", d.inliers);
  json.Number("rms_px", d.rms_px);
  if (v.result.has_pose) {
    json.BeginObject("T_m_q");
    json.NumberArray("t", {t.x(), t.y(), t.z()});
    json.NumberArray("q", {q.x(), q.y(), q.z(), q.w()});
    json.EndObject();
  }
  if (v.check) {
    json.Number("gt_distance_m", v.check->gt_distance_m);
    if (v.result.has_pose) {
      json.Number("translation_error_m", v.check->translation_error_m);
      json.Number("rotation_error_deg", v.check->rotation_error_deg);
    }
  }
  json.EndObject();
  std::cout << json.str() << "\n";
}

void PrintVerifyText(const VerifyReport& v) {
  const loop::GeometryDiagnostics& d = v.result.diag;
  const loop::GeometryConfig& g = v.geometry;
  const Eigen::Vector3d& t = v.result.T_m_q.translation();
  const Eigen::Quaterniond& q = v.result.T_m_q.quaternion();
  std::printf("verify: query frame %lld (%zu stereo features), match frame %lld (%zu)\n", v.query,
              v.features_query, v.match, v.features_match);
  std::printf("  ratio matches left %d, right %d (need %d each); 4-way %d; in depth band %d\n",
              d.matches_left, d.matches_right, g.min_matches, d.four_way, d.in_band);
  std::printf(
      "  RANSAC inliers %d; inliers after refinement %d (need %d and %.0f %%), rms %.3f px\n",
      d.ransac_inliers, d.inliers, g.min_inliers, 100.0 * g.min_inlier_ratio, d.rms_px);
  std::printf("  status %s%s%s\n", v.Status(), v.result.ok ? "" : ", failed at ",
              v.result.ok ? "" : FailedStage(d, g));
  if (v.result.has_pose) {
    std::printf("  T_m_q: t [%.4f %.4f %.4f] m, q [%.5f %.5f %.5f %.5f] (x y z w)\n", t.x(), t.y(),
                t.z(), q.x(), q.y(), q.z(), q.w());
  }
  if (!v.check) return;
  std::printf("  ground truth: cameras %.3f m apart", v.check->gt_distance_m);
  if (v.result.has_pose) {
    std::printf("; T_m_q error %.4f m, %.3f deg", v.check->translation_error_m,
                v.check->rotation_error_deg);
  }
  std::printf("\n");
}

int RunVerify(const VerifyArgs& args) {
  config::FurrowConfig c = LoadSettings(args.common);
  const std::unique_ptr<datasets::Dataset> dataset = Open(args.common, c);
  const std::size_t iq = CheckedFrame(args.query, "--query", *dataset);
  const std::size_t im = CheckedFrame(args.match, "--match", *dataset);
  if (iq == im) {
    throw InputError(
        "--match", "",
        "is the query frame (" + std::to_string(iq) + "): a loop needs two different frames");
  }
  const frontend::StereoFeatures fq =
      slam::FrameFeatures(dataset->Frame(iq), dataset->Camera(), c.frontend);
  const frontend::StereoFeatures fm =
      slam::FrameFeatures(dataset->Frame(im), dataset->Camera(), c.frontend);
  const loop::LoopConfig lc = slam::EffectiveLoopConfig(c.loop, c.frontend, 10.0);
  VerifyReport v;
  v.query = args.query;
  v.match = args.match;
  v.features_query = fq.left.size();
  v.features_match = fm.left.size();
  v.geometry = lc.geometry;
  v.result = loop::VerifyPair(loop::MakeEntryFeatures(fq), loop::MakeEntryFeatures(fm),
                              dataset->Camera(), lc.geometry, lc.mode, lc.geometry.seed);
  const std::vector<std::optional<Pose>> gt = datasets::GroundTruthPerFrame(*dataset);
  if (gt[iq] && gt[im]) {
    v.check = eval::CheckDetection(*gt[iq], *gt[im], v.result.has_pose, v.result.T_m_q, {});
  }
  if (args.common.json) {
    PrintVerifyJson(v);
  } else {
    PrintVerifyText(v);
  }
  return 0;
}

void AddCommon(CLI::App* sub, CommonArgs* args) {
  sub->add_option("--gt", args->gt, "Ground truth (TUM, KITTI or EuRoC csv; default: the log's)");
  sub->add_option("--config", args->config, "furrow config file (YAML; default: built-in)");
  sub->add_option(
      "--mode", args->mode,
      "Loop detector mode: " + Alternatives(loop::kModeNames) + " (default: the config's)");
  AddBagTopicOptions(sub, &args->bag);
  sub->add_flag("--json", args->json, "Print one JSON object instead of the summary");
}

constexpr const char* kFooter =
    "Output with -o DIR: loops.csv (one row per keyframe: status, stage counts, scores, T_m_q, "
    "error versus ground truth), loops.json (as --json), and with ground truth loops_map.svg "
    "(the path from above, detections as crosses coloured by error) and loops_errors.svg (box "
    "plots). A detection is correct when the ground-truth cameras are within --gt-radius and "
    "T_m_q is within 1 m of the truth. Faithful and mono modes count windows in keyframes: "
    "loop.retrieval.*_frames are read at 10 Hz and rescaled to the keyframe rate. Vocabulary: "
    "--vocab, else $FURROW_VOCAB, else the shipped vocab/furrow_default.fvoc. Example: furrow "
    "loops field/ -o field_loops --keyframes-from-gt";

}  // namespace

Runner AddLoopsCommand(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("loops", "Loop detection alone on a log with ground truth");
  sub->footer(kFooter);
  sub->require_subcommand(0, 1);
  auto args = std::make_shared<LoopsArgs>();
  sub->add_option("LOG", args->common.log, "Log folder (furrow log, KITTI, EuRoC)");
  AddCommon(sub, &args->common);
  sub->add_option("-o,--output", args->out, "Folder for loops.csv, loops.json and the plots");
  sub->add_option("--vocab", args->vocab, "Vocabulary (.fvoc, .txt, .yml)");
  sub->add_flag("--keyframes-from-gt", args->keyframes_from_gt,
                "Keyframes every 0.5 m or 10 deg of ground truth instead of the frontend's");
  sub->add_option("--gt-radius", args->gt_radius_m,
                  "Ground-truth camera distance of a correct loop, m")
      ->capture_default_str();
  CLI::App* verify = sub->add_subcommand(
      "verify", "Geometric check of one pair of frames: every stage's count, T_m_q, its error");
  auto vargs = std::make_shared<VerifyArgs>();
  verify->add_option("LOG", vargs->common.log, "Log folder")->required();
  verify->add_option("--query", vargs->query, "Query frame index in the log")->required();
  verify->add_option("--match", vargs->match, "Match frame index in the log")->required();
  AddCommon(verify, &vargs->common);
  return [args, vargs, verify]() {
    if (verify->parsed()) return RunVerify(*vargs);
    if (args->common.log.empty()) throw InputError("LOG", "", "give the log folder (see --help)");
    return RunLoops(*args);
  };
}

}  // namespace furrow::apps::cli
