// Progress of long work. Libraries report it through a ProgressFn callback and never print; the
// furrow command shows it as one ProgressLine on stderr, rewritten in place on a terminal and
// silent when stderr is not one (a pipe, a log file, CI).
#pragma once

#include <cstddef>
#include <functional>
#include <string>

#include "furrow/core/stopwatch.hpp"

namespace furrow {

/// Called after each item of long work: `done` of `total` items.
using ProgressFn = std::function<void(std::size_t done, std::size_t total)>;

/// "<label> done/total, R <unit>/s<extra>, ETA N s", redrawn at most every 10th item (and at the
/// last), or any text (Show); the destructor ends the line.
class ProgressLine {
 public:
  /// `label`: what is counted ("run: frame"); `unit`: the rate's ("frames"). Neither is needed
  /// for a line of Show() only.
  explicit ProgressLine(std::string label = "", std::string unit = "");
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  /// Redraws the line; `extra` is appended after the rate (", 12 keyframes").
  void Update(std::size_t done, std::size_t total, const std::string& extra = "");
  /// Redraws the line as `text` alone, for steps without a rate ("training: level 2/6 done").
  void Show(const std::string& text);
  /// A ProgressFn that calls Update (this line must outlive it).
  ProgressFn Callback();
  /// Whether anything is shown (stderr is a terminal).
  bool shown() const { return tty_; }

 private:
  std::string label_, unit_;
  bool tty_;
  bool drawn_ = false;
  Stopwatch watch_;
};

}  // namespace furrow
