// Timing: furrow::Stopwatch measures one duration (steady clock); furrow::StageTimer accumulates
// durations per named stage for timing tables (median, p95, mean). Owned by whoever times (a
// pipeline, a benchmark); libraries never print the table.
#pragma once

#include <chrono>
#include <map>
#include <string>
#include <vector>

#include "furrow/core/statistics.hpp"

namespace furrow {

/// Wall time since construction or the last Restart(), on the steady clock.
class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  void Restart() { start_ = std::chrono::steady_clock::now(); }
  double ElapsedMs() const { return Elapsed<std::milli>(); }
  double ElapsedS() const { return Elapsed<std::ratio<1>>(); }

 private:
  template <class Unit>
  double Elapsed() const {
    return std::chrono::duration<double, Unit>(std::chrono::steady_clock::now() - start_).count();
  }

  std::chrono::steady_clock::time_point start_;
};

struct StageStats {
  std::string stage;
  SampleStats ms;  ///< of the stage's samples, milliseconds
};

class StageTimer {
 public:
  /// Adds one sample for a stage, in milliseconds.
  void Add(const std::string& stage, double ms);
  /// Stages in the order they were first seen.
  std::vector<StageStats> Stats() const;
  /// A fixed-width text table of Stats(), one line per stage.
  std::string Table() const;

  /// RAII scope: measures from construction to destruction and adds it to the timer.
  class Scope {
   public:
    Scope(StageTimer& timer, std::string stage);
    ~Scope();
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    StageTimer& timer_;
    std::string stage_;
    Stopwatch watch_;
  };

 private:
  std::vector<std::string> order_;
  std::map<std::string, std::vector<double>> samples_;
};

}  // namespace furrow
