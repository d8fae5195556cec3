// `furrow pgo IN.g2o -o OUT.g2o`: reads a g2o pose graph, optimises it with furrow::backend
// (chordal initialisation, Levenberg-Marquardt with SuiteSparse), writes the result atomically and
// prints vertices, edges, costs, iterations, time, and the repaired/rejected counts, or one JSON
// object with --json. Bad input (unreadable or malformed file, absurd values) throws InputError
// naming the line; a diverged solution is an error too, and nothing is written. SIGINT/SIGTERM
// during the write remove the temporary (temp_files.hpp): OUT is the old file or the whole new one.

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "commands/commands.hpp"
#include "commands/numeric_options.hpp"
#include "furrow/backend/backend.hpp"
#include "furrow/backend/g2o.hpp"
#include "furrow/core/errors.hpp"
#include "furrow/core/format.hpp"
#include "furrow/core/json.hpp"
#include "furrow/core/temp_files.hpp"

namespace furrow::apps::cli {
namespace {

struct PgoArgs {
  std::string input, output;
  std::string init = NameOf(backend::kInitModeNames, backend::BackendConfig{}.init);
  std::string robust = NameOf(backend::kLossKindNames, backend::LossKind::kNone);
  bool json = false;
  double loop_chi2 = 0.0;  // 0: the config's default for the graph's dimension
  backend::BackendConfig config;
};

// --robust: none = plain least squares (the convention of the benchmark costs), gnc = per-loop
// rejection, huber/cauchy = a robust loss on the loop edges. Its names: the backend's losses and
// pgo's own kGnc.
constexpr const char* kGnc = "gnc";

// Bounds of the numeric options: far beyond any use, short of overflow or runaway work.
constexpr double kMaxRobustScale = 1e6;  // sigmas
constexpr double kMaxLoopChi2 = 1e12;
constexpr double kMaxIterations = 1e6;
constexpr double kMaxThreads = 256;

backend::BackendConfig Config(const PgoArgs& args) {
  backend::BackendConfig config = args.config;
  config.init = ParseName("--init", "initial estimate", backend::kInitModeNames, args.init);
  config.reject_loops = args.robust == kGnc;
  if (args.loop_chi2 > 0.0) config.loop_chi2_3d = config.loop_chi2_2d = args.loop_chi2;
  const std::optional<backend::LossKind> loss = EnumFromName(backend::kLossKindNames, args.robust);
  if (!loss && !config.reject_loops) {
    std::vector<std::string> names = NameList(backend::kLossKindNames);
    names.insert(names.begin() + 1, kGnc);
    ThrowUnknownName("--robust", "robust mode", args.robust, names);
  }
  config.loop_loss = loss.value_or(backend::LossKind::kNone);
  return config;
}

// "rejected_loops": the edge ids; "rejections": edge, its vertices, chi2 and reason of each.
void WriteRejected(const backend::Summary& summary, const PoseGraph& graph, JsonWriter* json) {
  json->BeginArray("rejected_loops");
  for (const backend::RejectedLoop& r : summary.rejected_loops)
    json->Integer("", r.edge_id);
  json->EndArray();
  json->BeginArray("rejections");
  for (const backend::RejectedLoop& r : summary.rejected_loops) {
    json->BeginObject();
    json->Number("edge", static_cast<double>(r.edge_id));
    for (const PoseGraphEdge& e : graph.edges) {
      if (e.id != r.edge_id) continue;
      json->Number("a", static_cast<double>(e.a));
      json->Number("b", static_cast<double>(e.b));
    }
    json->Number("chi2", r.chi2);
    json->String("reason", r.reason);
    json->EndObject();
  }
  json->EndArray();
}

// One line; counts other than the rejected ids are written as doubles (JsonNumber), as this
// output always has been.
std::string Json(const PgoArgs& args, const PoseGraph& graph, const backend::Summary& s) {
  JsonWriter o;
  o.BeginObject("", JsonWriter::Layout::kInline);
  o.String("input", args.input);
  o.String("output", args.output);
  o.Number("vertices", static_cast<double>(graph.nodes.size()));
  o.Number("edges", static_cast<double>(graph.edges.size()));
  o.Bool("planar", graph.planar);
  o.String("init", args.init);
  o.String("robust", args.robust);
  o.Number("initial_cost", s.initial_cost);
  o.Number("initialised_cost", s.initialised_cost);
  o.Number("final_cost", s.final_cost);
  o.Number("iterations", static_cast<double>(s.iterations));
  o.Number("time_s", s.time_s);
  o.Number("init_time_s", s.init_time_s);
  o.String("termination", s.termination);
  o.Bool("converged", s.converged);
  o.Number("repaired_information", static_cast<double>(s.repaired_information));
  o.Number("components", static_cast<double>(s.components));
  WriteRejected(s, graph, &o);
  o.EndObject();
  return o.str();
}

void PrintText(const PgoArgs& args, const PoseGraph& graph, const backend::Summary& s) {
  std::printf("%s: %zu vertices, %zu edges (%s)\n", args.input.c_str(), graph.nodes.size(),
              graph.edges.size(), graph.planar ? "SE(2)" : "SE(3)");
  std::printf("cost: initial %.9g, after %s initialisation %.9g, final %.9g\n", s.initial_cost,
              args.init.c_str(), s.initialised_cost, s.final_cost);
  std::printf("solver: %d iterations, %.3f s (initialisation %.3f s), %s\n", s.iterations, s.time_s,
              s.init_time_s, s.termination.c_str());
  std::printf("information repaired: %d, loops rejected: %zu (robust: %s)\n",
              s.repaired_information, s.rejected_loops.size(), args.robust.c_str());
  for (const backend::RejectedLoop& r : s.rejected_loops) {
    std::printf("  rejected edge %lld: %s\n", static_cast<long long>(r.edge_id), r.reason.c_str());
  }
  std::printf("wrote %s\n", args.output.c_str());
}

// A solution that is not finite is never written nor reported as a success.
void CheckFinite(const PgoArgs& args, const PoseGraph& graph, const backend::Summary& s) {
  bool finite = std::isfinite(s.final_cost);
  for (const auto& [id, node] : graph.nodes)
    finite = finite && node.T_w_k.IsFinite();
  if (!finite) {
    throw InputError(
        args.input, "",
        "the optimisation diverged (final cost " + Shortest(s.final_cost) + "); nothing written");
  }
}

int Run(const PgoArgs& args) {
  InstallTempFileCleanup();
  const backend::BackendConfig config = Config(args);
  PoseGraph graph = backend::ReadG2o(args.input);
  const backend::Summary summary = backend::Optimize(graph, config);
  CheckFinite(args, graph, summary);
  WriteFileAtomicGuarded(args.output, backend::FormatG2o(graph));
  if (args.json) {
    std::cout << Json(args, graph, summary) << "\n";
  } else {
    PrintText(args, graph, summary);
  }
  return 0;
}

}  // namespace

Runner AddPgoCommand(CLI::App& app) {
  auto args = std::make_shared<PgoArgs>();
  CLI::App* sub = app.add_subcommand(
      "pgo", "Optimise a g2o pose graph (chordal initialisation, Levenberg-Marquardt, CHOLMOD)");
  sub->add_option("input", args->input, "g2o file (VERTEX_SE3:QUAT/EDGE_SE3:QUAT or SE2, FIX)")
      ->required();
  sub->add_option("-o,--output", args->output, "optimised graph, written as g2o")->required();
  sub->add_option("--init", args->init,
                  "initial estimate, " + Alternatives(backend::kInitModeNames) +
                      ": chordal relaxation, or the file's poses")
      ->capture_default_str();
  sub->add_option("--robust", args->robust,
                  "loop edges (|b - a| != 1): none = plain least squares (benchmark costs); "
                  "gnc = reject outlier loops one by one (GNC, truncated least squares); "
                  "huber, cauchy = robust loss on loops")
      ->capture_default_str();
  sub->add_option("--robust-scale", args->config.loop_loss_scale,
                  "huber/cauchy scale, whitened residual units (sigmas)")
      ->check(FinitePositive(kMaxRobustScale))
      ->capture_default_str();
  sub->add_option("--loop-chi2", args->loop_chi2,
                  "gnc: threshold on a loop's squared whitened residual (default chi-square "
                  "99 %: " +
                      Shortest(args->config.loop_chi2_3d) + " in 3D, " +
                      Shortest(args->config.loop_chi2_2d) + " in 2D)")
      ->check(FinitePositive(kMaxLoopChi2));
  sub->add_option("--max-iterations", args->config.max_iterations,
                  "Levenberg-Marquardt iterations of the final solve at most")
      ->check(FiniteIn(0, kMaxIterations))
      ->capture_default_str();
  sub->add_option("--threads", args->config.num_threads, "Ceres threads")
      ->check(FiniteIn(1, kMaxThreads))
      ->capture_default_str();
  sub->add_flag("--json", args->json, "print one JSON object instead of text");
  return [args]() { return Run(*args); };
}

}  // namespace furrow::apps::cli
