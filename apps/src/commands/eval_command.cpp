// `furrow eval REF EST [EST...]`: reads the trajectories (TUM, KITTI, EuRoC csv; detected from
// content unless --format), evaluates each estimate against REF with furrow::eval, and prints
// one table row per estimate, or JSON (--json on stdout, --json-out FILE), and an SVG plot from
// above (--plot FILE.svg); RPE columns say n/a when no pose pair is --rpe-delta apart. Bad input
// (unreadable files, absurd values, lengths that cannot pair, no common stamps, a single pose,
// figures that are not finite) throws InputError naming the file; main prints it and exits 2.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "commands/commands.hpp"
#include "commands/numeric_options.hpp"
#include "furrow/core/errors.hpp"
#include "furrow/core/stopwatch.hpp"
#include "furrow/core/temp_files.hpp"
#include "furrow/datasets/trajectory_io.hpp"
#include "furrow/eval/eval.hpp"
#include "furrow/eval/json.hpp"
#include "furrow/report/svg.hpp"

namespace furrow::apps::cli {
namespace {

// Largest |--offset|: beyond the epoch stamps of any recording (2e9 s is the year 2033).
constexpr double kMaxOffsetS = 1e10;

struct EvalArgs {
  std::string ref;
  std::vector<std::string> estimates;
  std::string format;  // empty: detect per file
  std::string ref_times, est_times;
  std::string associate = "auto";
  double max_dt_s = 0.02;
  double offset_s = 0.0;
  std::string align = eval::AlignmentModeName(eval::EvalConfig{}.alignment);
  std::string plane = "auto";
  double rpe_delta = 1.0;
  std::string rpe_unit = "frames";
  bool rpe_all_pairs = false;
  bool json = false;
  std::string json_out;
  std::string plot;
};

struct Input {
  std::string path;
  datasets::TrajectoryFormat format = datasets::TrajectoryFormat::kTum;
  bool stamped = true;  // false: KITTI without a times file, t_s is the index
  Trajectory trajectory;
};

/// --format, or std::nullopt to detect each file's.
std::optional<datasets::TrajectoryFormat> ForcedFormat(const EvalArgs& args) {
  if (args.format.empty()) return std::nullopt;
  return ParseName("--format", "trajectory format", datasets::kTrajectoryFormatNames, args.format);
}

Input ReadInput(const std::string& path, const EvalArgs& args, const std::string& times) {
  Input input;
  input.path = path;
  const std::optional<datasets::TrajectoryFormat> forced = ForcedFormat(args);
  input.format = forced ? *forced : datasets::DetectTrajectoryFormat(path);
  const bool kitti = input.format == datasets::TrajectoryFormat::kKitti;
  input.stamped = !kitti || !times.empty();
  input.trajectory = datasets::ReadTrajectory(path, input.format, kitti ? times : "");
  if (input.trajectory.size() < 2) {
    throw InputError(path, "", "holds a single pose; evaluation needs at least 2");
  }
  return input;
}

// The plane's two axes (0 = x, 1 = y, 2 = z); "auto" takes the reference's two widest axes.
std::array<int, 2> PlaneAxes(const std::string& plane, const Trajectory& ref) {
  if (plane == "xy") return {0, 1};
  if (plane == "xz") return {0, 2};
  if (plane == "yz") return {1, 2};
  Eigen::Vector3d lo = ref.front().pose.translation(), hi = lo;
  for (const StampedPose& p : ref) {
    lo = lo.cwiseMin(p.pose.translation());
    hi = hi.cwiseMax(p.pose.translation());
  }
  Eigen::Vector3d::Index narrowest = 0;
  (hi - lo).minCoeff(&narrowest);
  if (narrowest == 0) return {1, 2};
  return narrowest == 1 ? std::array<int, 2>{0, 2} : std::array<int, 2>{0, 1};
}

eval::EvalConfig MakeConfig(const EvalArgs& args, const Input& ref, const Input& est) {
  eval::EvalConfig config;
  const bool by_index =
      args.associate == "index" || (args.associate == "auto" && !(ref.stamped && est.stamped));
  config.association = by_index ? eval::AssociationMode::kIndex : eval::AssociationMode::kTime;
  config.time.max_dt_s = args.max_dt_s;
  config.time.offset_s = args.offset_s;
  config.alignment = ParseName("--align", "alignment", eval::kAlignmentModeNames, args.align);
  const std::array<int, 2> axes = PlaneAxes(args.plane, ref.trajectory);
  config.up = Eigen::Vector3d::Zero();
  config.up[3 - axes[0] - axes[1]] = 1.0;  // posyaw turns about the plot plane's normal
  config.rpe.delta = args.rpe_delta;
  config.rpe.unit = args.rpe_unit == "m" ? eval::RpeUnit::kMetres : eval::RpeUnit::kFrames;
  config.rpe.all_pairs = args.rpe_all_pairs;
  return config;
}

std::string Span(const Trajectory& t) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.3f..%.3f s", t.front().t_s, t.back().t_s);
  return buffer;
}

void CheckPairable(const Input& ref, const Input& est, const eval::EvalConfig& config) {
  const std::size_t n_ref = ref.trajectory.size(), n_est = est.trajectory.size();
  if (config.association == eval::AssociationMode::kIndex && n_ref != n_est) {
    throw InputError(est.path, "",
                     "holds " + std::to_string(n_est) + " poses but the reference " + ref.path +
                         " holds " + std::to_string(n_ref) + " (its pose " +
                         std::to_string(std::min(n_ref, n_est) + 1) +
                         " has no partner); poses without stamps (KITTI) pair by index, so the "
                         "counts must match "
                         "(or give --ref-times/--est-times to pair by stamp)");
  }
}

void CheckResult(const eval::EvalResult& result, const Input& ref, const Input& est,
                 const eval::EvalConfig& config) {
  if (result.valid) return;
  if (config.association == eval::AssociationMode::kTime && result.matched < 2) {
    char dt[96];
    std::snprintf(dt, sizeof(dt), "within --max-dt %g s (offset %g s)", config.time.max_dt_s,
                  config.time.offset_s);
    throw InputError(est.path, "",
                     std::to_string(result.matched) + " stamps match the reference " + ref.path +
                         " " + dt + "; the estimate spans " + Span(est.trajectory) +
                         ", the reference " + Span(ref.trajectory));
  }
  throw InputError(est.path, "", result.reason);
}

std::string DescribeConfig(const eval::EvalConfig& config) {
  char pairing[128] = "association by index";
  if (config.association == eval::AssociationMode::kTime) {
    std::snprintf(pairing, sizeof(pairing), "association by stamp (max-dt %g s, offset %g s)",
                  config.time.max_dt_s, config.time.offset_s);
  }
  char buffer[256];
  std::snprintf(buffer, sizeof(buffer), "%s | alignment %s | RPE delta %g %s, %s pairs", pairing,
                eval::AlignmentModeName(config.alignment).c_str(), config.rpe.delta,
                config.rpe.unit == eval::RpeUnit::kFrames ? "frames" : "m",
                config.rpe.all_pairs ? "all" : "consecutive");
  return buffer;
}

struct Row {
  std::string name;
  eval::EvalConfig config;
  eval::EvalResult result;
};

void PrintTable(const Input& ref, const std::vector<Row>& rows, double ms) {
  std::size_t width = 8;
  for (const Row& row : rows)
    width = std::max(width, row.name.size());
  const int w = static_cast<int>(width);
  std::printf("reference  %s (%s, %zu poses)\n", ref.path.c_str(),
              datasets::FormatName(ref.format).c_str(), ref.trajectory.size());
  std::printf("%s\n\n", DescribeConfig(rows.front().config).c_str());
  std::printf("%-*s %7s %9s %7s | %-47s | %8s | %-17s | %-17s | %8s\n", w, "", "", "", "",
              "ATE translation [m]", "ATE rot", "RPE", "KITTI drift", "length");
  std::printf("%-*s %7s %9s %7s | %7s %7s %7s %7s %7s %7s | %8s | %8s %8s | %8s %8s | %8s\n", w,
              "estimate", "matched", "dropped", "scale", "rmse", "mean", "median", "std", "min",
              "max", "rmse deg", "trans m", "rot deg", "t_err %", "deg/100m", "m");
  for (const Row& row : rows) {
    const eval::EvalResult& r = row.result;
    const std::string dropped = std::to_string(r.ref_dropped) + "/" + std::to_string(r.est_dropped);
    std::printf("%-*s %7zu %9s %7.4f | %7.5f %7.5f %7.5f %7.5f %7.5f %7.5f | %8.4f |", w,
                row.name.c_str(), r.matched, dropped.c_str(), r.alignment.scale, r.ate.rmse,
                r.ate.mean, r.ate.median, r.ate.std, r.ate.min, r.ate.max, r.ate_rot_deg.rmse);
    if (r.rpe.trans.count > 0) {
      std::printf(" %8.5f %8.4f |", r.rpe.trans.rmse, r.rpe.rot_deg.rmse);
    } else {
      std::printf(" %8s %8s |", "n/a", "n/a");  // no pair at this --rpe-delta
    }
    if (r.kitti) {
      std::printf(" %8.4f %8.4f |", r.kitti->t_err_pct, r.kitti->r_err_deg_per_100m);
    } else {
      std::printf(" %8s %8s |", "-", "-");
    }
    std::printf(" %8.2f\n", r.ref_length_m);
  }
  std::printf(
      "\ndropped = reference/estimate poses without a partner; KITTI drift needs >= 100 m; RPE "
      "n/a: no pose pair --rpe-delta apart\n");
  std::printf("evaluated %zu estimate%s in %.1f ms\n", rows.size(), rows.size() == 1 ? "" : "s",
              ms);
}

/// One object, or an array of them with several estimates.
std::string JsonDocument(const std::vector<Row>& rows) {
  if (rows.size() == 1) return eval::ToJson(rows.front().result, rows.front().name) + "\n";
  JsonWriter json;
  json.BeginArray();
  for (const Row& row : rows)
    eval::WriteJson(row.result, row.name, &json);
  json.EndArray();
  return json.str() + "\n";
}

std::string BaseName(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

/// The --plot SVG: the trajectories in `plane`, coloured by their error.
std::string PlotSvg(const Input& ref, const std::vector<Row>& rows, const std::string& plane) {
  const std::array<int, 2> axes = PlaneAxes(plane, ref.trajectory);
  const auto project = [&](const Pose& p) {
    return Eigen::Vector2d(p.translation()[axes[0]], p.translation()[axes[1]]);
  };
  report::TrajectoryPlot plot;
  plot.title = "furrow eval: reference " + BaseName(ref.path) + ", alignment " +
               eval::AlignmentModeName(rows.front().config.alignment);
  const char* names = "xyz";
  plot.x_axis = std::string(1, names[axes[0]]);
  plot.y_axis = std::string(1, names[axes[1]]);
  plot.error_label = "translation error after alignment (ATE) [m]";
  for (const StampedPose& p : ref.trajectory)
    plot.reference_m.push_back(project(p.pose));
  for (const Row& row : rows) {
    report::PlotEstimate estimate;
    char rmse[48];
    std::snprintf(rmse, sizeof(rmse), "  ATE rmse %.4f m", row.result.ate.rmse);
    estimate.label = BaseName(row.name) + rmse;
    for (const StampedPose& p : row.result.est_aligned)
      estimate.points_m.push_back(project(p.pose));
    for (const eval::ErrorSample& e : row.result.errors)
      estimate.error_m.push_back(e.trans_m);
    plot.estimates.push_back(std::move(estimate));
  }
  return report::RenderTrajectoryPlot(plot);
}

void CheckArgs(const EvalArgs& args) {
  // The names of --format and --align, before any file is read (each use parses them again).
  ForcedFormat(args);
  ParseName("--align", "alignment", eval::kAlignmentModeNames, args.align);
  if (args.rpe_unit == "frames" && args.rpe_delta != std::round(args.rpe_delta)) {
    throw InputError("--rpe-delta", "", "must be a whole number of frames with --rpe-unit frames");
  }
}

int RunEval(const EvalArgs& args) {
  InstallTempFileCleanup();
  CheckArgs(args);
  const Input ref = ReadInput(args.ref, args, args.ref_times);
  std::vector<Row> rows;
  double ms = 0.0;
  for (const std::string& path : args.estimates) {
    const Input est = ReadInput(path, args, args.est_times);
    Row row{path, MakeConfig(args, ref, est), {}};
    CheckPairable(ref, est, row.config);
    const Stopwatch watch;
    row.result = eval::Evaluate(ref.trajectory, est.trajectory, row.config);
    ms += watch.ElapsedMs();
    CheckResult(row.result, ref, est, row.config);
    rows.push_back(std::move(row));
  }
  // --json-out and --plot: both or neither (a plot that cannot be written leaves no JSON).
  std::vector<std::pair<std::string, std::string>> files;
  if (!args.json_out.empty()) files.emplace_back(args.json_out, JsonDocument(rows));
  if (!args.plot.empty()) files.emplace_back(args.plot, PlotSvg(ref, rows, args.plane));
  WriteFilesAtomicGuarded(files);
  if (args.json) {
    std::cout << JsonDocument(rows);
  } else {
    PrintTable(ref, rows, ms);
  }
  return 0;
}

constexpr const char* kFooter =
    "Output: a table on stdout, one row per estimate. --json prints JSON instead (one object, an "
    "array when several estimates); --json-out FILE writes the same JSON to FILE. KITTI files "
    "carry no stamps: they pair by index unless --ref-times/--est-times give stamps. ATE is "
    "evo's APE, RPE evo's RPE (pairs chosen on the estimate). The KITTI drift is the devkit's "
    "(segments of 100..800 m on REF, one every 10 frames); no rigid alignment changes it, "
    "--align sim3 scale-corrects it. Example: furrow eval gt.txt odometry.txt loops.txt --plot "
    "eval.svg";

}  // namespace

Runner AddEvalCommand(CLI::App& app) {
  CLI::App* sub = app.add_subcommand(
      "eval", "Compare trajectories: ATE, RPE, KITTI drift (evo / KITTI devkit definitions)");
  sub->footer(kFooter);
  auto args = std::make_shared<EvalArgs>();
  sub->add_option("REF", args->ref, "Reference (ground-truth) trajectory")->required();
  sub->add_option("EST", args->estimates, "One or more estimated trajectories")->required();
  sub->add_option("--format", args->format,
                  "Force the format of every file, " +
                      Alternatives(datasets::kTrajectoryFormatNames) + " (default: detect)");
  sub->add_option("--ref-times", args->ref_times, "Stamps (times.txt) for a KITTI reference");
  sub->add_option("--est-times", args->est_times, "Stamps (times.txt) for KITTI estimates");
  sub->add_option("--associate", args->associate,
                  "Pairing: by stamp (time), by index, or auto (index when a file has no stamps)")
      ->check(CLI::IsMember({"auto", "time", "index"}))
      ->capture_default_str();
  sub->add_option("--max-dt", args->max_dt_s, "Largest stamp difference of a pair, s")
      ->check(FinitePositive())
      ->capture_default_str();
  sub->add_option("--offset", args->offset_s, "Added to the estimates' stamps before pairing, s")
      ->check(FiniteIn(-kMaxOffsetS, kMaxOffsetS))
      ->capture_default_str();
  sub->add_option("--align", args->align,
                  "Alignment: none, se3 (Umeyama), sim3 (with scale), origin (first pose), "
                  "posyaw (translation + yaw about the --plane normal)")
      ->capture_default_str();
  sub->add_option("--rpe-delta", args->rpe_delta, "RPE pair spacing, in --rpe-unit")
      ->check(FinitePositive())
      ->capture_default_str();
  sub->add_option("--rpe-unit", args->rpe_unit, "RPE delta unit: frames, or m of travelled path")
      ->check(CLI::IsMember({"frames", "m"}))
      ->capture_default_str();
  sub->add_flag("--rpe-all-pairs", args->rpe_all_pairs,
                "RPE from every pose, not only consecutive steps of delta");
  sub->add_flag("--json", args->json, "Print JSON on stdout instead of the table");
  sub->add_option("--json-out", args->json_out, "Also write the JSON to this file");
  sub->add_option("--plot", args->plot, "Write an SVG of the trajectories from above");
  sub->add_option("--plane", args->plane,
                  "Plot plane: xy, xz, yz, or auto (the reference's two widest axes)")
      ->check(CLI::IsMember({"auto", "xy", "xz", "yz"}))
      ->capture_default_str();
  return [args]() { return RunEval(*args); };
}

}  // namespace furrow::apps::cli
