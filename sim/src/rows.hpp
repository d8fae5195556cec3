// Row-parallel loops of the renderer and the sensor: rows split over threads in fixed interleaved
// chunks. Every row is a pure function of its inputs, so results do not depend on the threads.
#pragma once

#include <algorithm>
#include <thread>
#include <vector>

namespace furrow::sim {

constexpr int kRowChunk = 8;

/// Runs row(y) for every row, rows split over threads in interleaved chunks.
template <class RowFn>
void ForRows(int height, int threads, const RowFn& row) {
  auto work = [&](int k) {
    for (int y0 = k * kRowChunk; y0 < height; y0 += threads * kRowChunk) {
      for (int y = y0; y < std::min(height, y0 + kRowChunk); ++y)
        row(y);
    }
  };
  if (threads <= 1) return work(0);
  std::vector<std::thread> pool;
  for (int k = 1; k < threads; ++k)
    pool.emplace_back(work, k);
  work(0);
  for (std::thread& t : pool)
    t.join();
}

}  // namespace furrow::sim
