// The furrow CLI's subcommands. Each Add*Command registers a CLI11 subcommand on `app` and
// returns the function main() runs when that subcommand was selected; it returns the exit code.
// Bad input is reported by throwing (InputError and friends); main prints one line, exits 2.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

#include "furrow/datasets/dataset.hpp"

namespace furrow::apps::cli {

/// The exit codes of furrow (README "The furrow command").
enum ExitCode : int {
  kDone = 0,          ///< the command did what was asked
  kBadInput = 2,      ///< bad input or environment: one line names the file and the problem
  kTargetMissed = 3,  ///< `furrow run`: a --max-* / --min-loops target was missed
  kInternalError = 4  ///< a bug in furrow (a broken invariant)
};

using Runner = std::function<int()>;

Runner AddEvalCommand(CLI::App& app);
Runner AddSimulateCommand(CLI::App& app);
Runner AddDatasetCommand(CLI::App& app);
Runner AddVocabCommand(CLI::App& app);
Runner AddPgoCommand(CLI::App& app);
Runner AddLoopsCommand(CLI::App& app);
/// `furrow run`; argc/argv are kept for run.yaml's record of the command line.
Runner AddRunCommand(CLI::App& app, int argc, char** argv);
Runner AddDemoCommand(CLI::App& app);
/// `furrow bag info|trajectory`.
Runner AddBagCommand(CLI::App& app);
/// --left, --right, --left-info, --right-info, --gt-topic of a command that opens datasets.
void AddBagTopicOptions(CLI::App* sub, datasets::BagTopics* topics);
/// Throws InputError when bag topics are given for a `path` that is not a bag.
void RequireBagForTopics(const std::string& path, const datasets::BagTopics& topics);
/// --vocab, else $FURROW_VOCAB, else the shipped vocab/furrow_default.fvoc of the source tree.
/// Throws InputError naming the path when the file does not exist.
std::string ResolveVocabulary(const std::string& option);

}  // namespace furrow::apps::cli
