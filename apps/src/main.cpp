// furrow: one executable, git-style subcommands (ARCHITECTURE.md "The command line").
// Bad input anywhere below is an exception; it is caught here once, printed as one line, and
// the process exits with code 2. Internal errors (bugs) exit with code 4; a missed target of
// `furrow run` (--max-ate, ...) is the command's own exit code 3 (commands.hpp: ExitCode).
#include <glog/logging.h>
#include <CLI/CLI.hpp>

#include <iostream>
#include <map>
#include <opencv2/core.hpp>
#include <string>

#include "commands/commands.hpp"
#include "furrow/core/errors.hpp"
#include "furrow/core/staged_output.hpp"

namespace {

using furrow::apps::cli::Runner;

using furrow::apps::cli::kBadInput;
using furrow::apps::cli::kInternalError;

void Register(CLI::App& app, std::map<std::string, Runner>& runners, Runner runner) {
  const auto subs = app.get_subcommands([](CLI::App*) { return true; });
  runners[subs.back()->get_name()] = std::move(runner);
}

int Dispatch(CLI::App& app, const std::map<std::string, Runner>& runners) {
  for (CLI::App* sub : app.get_subcommands())
    return runners.at(sub->get_name())();
  std::cout << app.help();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  namespace cli = furrow::apps::cli;
  CLI::App app{"furrow: stereo visual SLAM with loop closure for agricultural and open fields"};
  app.set_version_flag("--version", "furrow 0.1.0");
  app.require_subcommand(0, 1);

  std::map<std::string, Runner> runners;
  Register(app, runners, cli::AddRunCommand(app, argc, argv));
  Register(app, runners, cli::AddDemoCommand(app));
  Register(app, runners, cli::AddSimulateCommand(app));
  Register(app, runners, cli::AddLoopsCommand(app));
  Register(app, runners, cli::AddPgoCommand(app));
  Register(app, runners, cli::AddEvalCommand(app));
  Register(app, runners, cli::AddVocabCommand(app));
  Register(app, runners, cli::AddBagCommand(app));
  Register(app, runners, cli::AddDatasetCommand(app));

  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "furrow: " << e.what() << " (see furrow --help)\n";
    return kBadInput;
  }

  try {
    // Ceres logs through glog (the minimizer's warnings, on stderr): furrow's own lines are the
    // only ones a command prints, its result or one error line (run, demo and pgo solve).
    FLAGS_minloglevel = google::GLOG_FATAL;
    cv::setNumThreads(0);  // threading, if any, is the pipeline's own, never OpenCV's pool
    return Dispatch(app, runners);
  } catch (const furrow::Interrupted& e) {
    std::cerr << "furrow: " << e.what() << "\n";
    return 128 + e.signal();
  } catch (const furrow::InternalError& e) {
    std::cerr << "furrow: " << e.what() << "\n";
    return kInternalError;
  } catch (const std::exception& e) {
    std::cerr << "furrow: error: " << e.what() << "\n";
    return kBadInput;
  }
}
