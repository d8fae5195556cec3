#include "furrow/core/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace furrow {

ProgressLine::ProgressLine(std::string label, std::string unit)
    : label_(std::move(label)), unit_(std::move(unit)), tty_(::isatty(STDERR_FILENO) != 0) {}

ProgressLine::~ProgressLine() {
  if (drawn_) std::fprintf(stderr, "\n");
}

void ProgressLine::Update(std::size_t done, std::size_t total, const std::string& extra) {
  if (!tty_ || (done % 10 != 0 && done != total)) return;
  const double s = std::max(1e-9, watch_.ElapsedS());
  const double rate = static_cast<double>(done) / s;
  const double eta = done < total ? static_cast<double>(total - done) / std::max(rate, 1e-9) : 0.0;
  std::fprintf(stderr, "\r%s %zu/%zu, %.1f %s/s%s, ETA %.0f s   ", label_.c_str(), done, total,
               rate, unit_.c_str(), extra.c_str(), eta);
  drawn_ = true;
}

void ProgressLine::Show(const std::string& text) {
  if (!tty_) return;
  std::fprintf(stderr, "\r%s   ", text.c_str());
  drawn_ = true;
}

ProgressFn ProgressLine::Callback() {
  return [this](std::size_t done, std::size_t total) { Update(done, total); };
}

}  // namespace furrow
