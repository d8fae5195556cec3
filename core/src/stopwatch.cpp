#include "furrow/core/stopwatch.hpp"

#include <iomanip>
#include <sstream>

namespace furrow {

void StageTimer::Add(const std::string& stage, double ms) {
  auto it = samples_.find(stage);
  if (it == samples_.end()) {
    order_.push_back(stage);
    it = samples_.emplace(stage, std::vector<double>{}).first;
  }
  it->second.push_back(ms);
}

std::vector<StageStats> StageTimer::Stats() const {
  std::vector<StageStats> out;
  for (const auto& stage : order_)
    out.push_back({stage, Summarise(samples_.at(stage))});
  return out;
}

std::string StageTimer::Table() const {
  // A stream, not a fixed buffer: a long stage name must not truncate the row and its newline.
  std::ostringstream out;
  out << std::fixed << std::left << std::setw(28) << "stage" << std::right << ' ' << std::setw(8)
      << "count" << ' ' << std::setw(10) << "mean ms" << ' ' << std::setw(10) << "median ms" << ' '
      << std::setw(10) << "p95 ms" << ' ' << std::setw(12) << "total ms" << '\n';
  for (const auto& s : Stats()) {
    out << std::left << std::setw(28) << s.stage << std::right << ' ' << std::setw(8) << s.ms.count
        << std::setprecision(3) << ' ' << std::setw(10) << s.ms.mean << ' ' << std::setw(10)
        << s.ms.median << ' ' << std::setw(10) << s.ms.p95 << std::setprecision(1) << ' '
        << std::setw(12) << s.ms.total << '\n';
  }
  return out.str();
}

StageTimer::Scope::Scope(StageTimer& timer, std::string stage)
    : timer_(timer), stage_(std::move(stage)) {}

StageTimer::Scope::~Scope() {
  timer_.Add(stage_, watch_.ElapsedMs());
}

}  // namespace furrow
