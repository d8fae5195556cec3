// Results or nothing: a command's output files are written into a hidden staging folder beside
// the output folder and moved into place only when every one is complete. A failure (bad input,
// a full disk, an interrupt) removes the staging folder and leaves the output folder as it was.
// The files of an earlier run that this run does not write (ground_truth.txt of a bag run, say)
// are removed, so one folder never mixes two runs. Interrupts: InterruptGuard turns SIGINT and
// SIGTERM into a flag that long loops poll (ThrowIfInterrupted); a second signal kills at once.
#pragma once

#include <csignal>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace furrow {

/// What InterruptGuard's owner throws when a signal arrived; main exits 128 + signal.
class Interrupted : public std::runtime_error {
 public:
  /// what(): "interrupted by SIGINT; <consequence>".
  explicit Interrupted(int signal, const std::string& consequence = "no outputs written");
  int signal() const { return signal_; }

 private:
  int signal_;
};

/// Installs the SIGINT/SIGTERM handlers and ignores SIGXFSZ while alive (restoring the previous
/// dispositions after). `furrow pgo` and `eval` use temp_files.hpp instead: they write one file
/// each, where removing the registered temporary in the handler is enough.
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
  /// The signal received since construction, 0 when none.
  static int Received();
  /// Throws Interrupted when a signal was received.
  static void ThrowIfInterrupted();

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
  struct sigaction old_xfsz_ {};
};

class StagedOutput {
 public:
  /// `dir` is the output folder; `names` every file name the command may write there. Throws
  /// InputError when `dir` is not a folder or one of `names` in it is not a regular file (a
  /// folder named metrics.json, say): checked here, before any work.
  StagedOutput(std::string dir, std::vector<std::string> names);
  /// Removes the staging folder if Commit() did not move it.
  ~StagedOutput();
  StagedOutput(const StagedOutput&) = delete;
  StagedOutput& operator=(const StagedOutput&) = delete;

  /// The staging folder (created on first call): write the outputs here, under their names.
  const std::filesystem::path& Path();
  /// `message` (an error of a writer) with the staging folder's path replaced by the output
  /// folder's, so that it names the file the user asked for.
  std::string InOutputTerms(const std::string& message) const;
  /// Moves the staged files into the output folder and removes the earlier run's other files
  /// of `names`. Throws EnvironmentError (the output folder untouched) on failure; Interrupted
  /// when a signal came before the move.
  void Commit();

 private:
  void Check() const;
  std::filesystem::path dir_, staging_;
  std::vector<std::string> names_;
};

}  // namespace furrow
