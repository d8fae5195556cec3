// The furrow CLI's subcommands. Each Add*Command registers a CLI11 subcommand on `app` and
// returns the function main() runs when that subcommand was selected; it returns the exit code.
// Bad input is reported by throwing (InputError and friends); main prints one line, exits 2.
#pragma once

#include <CLI/CLI.hpp>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "furrow/core/enum_names.hpp"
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

/// "a", "a or b", "a, b or c": the allowed names of an option, for help and errors.
std::string Alternatives(const std::vector<std::string>& names);
/// Throws InputError(option): "unknown <what> '<text>' (expected <Alternatives(names)>)".
[[noreturn]] void ThrowUnknownName(const std::string& option, const std::string& what,
                                   const std::string& text, const std::vector<std::string>& names);
/// The value of an enum-valued option, looked up in the enum's name table (enum_names.hpp);
/// an unknown name is bad input: ThrowUnknownName(option, what, text, the table's names).
template <typename E, std::size_t N>
E ParseName(const std::string& option, const std::string& what, const EnumName<E> (&table)[N],
            const std::string& text) {
  if (const std::optional<E> value = EnumFromName(table, text)) return *value;
  ThrowUnknownName(option, what, text, NameList(table));
}
/// Alternatives() of an enum's names, for an option's help text.
template <typename E, std::size_t N>
std::string Alternatives(const EnumName<E> (&table)[N]) {
  return Alternatives(NameList(table));
}

}  // namespace furrow::apps::cli
