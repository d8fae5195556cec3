// Stages 2-5 of DLoopDetector's detectLoop (ALGORITHM.md 4.3), in seconds for the improved mode.
#include "furrow/loop/retrieval.hpp"

#include <algorithm>

namespace furrow::loop {
namespace {

bool CountsFrames(Mode mode) {
  return mode != Mode::kImproved;
}

/// Island from candidates [begin, end) of a list sorted by time.
Island MakeIsland(std::vector<Candidate>::const_iterator begin,
                  std::vector<Candidate>::const_iterator end) {
  Island island;
  island.first_entry = begin->entry;
  island.first_id = begin->keyframe_id;
  island.t_first = begin->t_s;
  island.last_entry = (end - 1)->entry;
  island.last_id = (end - 1)->keyframe_id;
  island.t_last = (end - 1)->t_s;
  island.members.assign(begin, end);
  island.best = *begin;
  for (const Candidate& c : island.members) {
    island.score += c.score;
    if (c.score > island.best.score) island.best = c;
  }
  std::stable_sort(island.members.begin(), island.members.end(),
                   [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
  return island;
}

bool SpanOk(const Island& island, const RetrievalConfig& config, Mode mode) {
  if (CountsFrames(mode)) {
    return static_cast<int>(island.last_entry - island.first_entry) + 1 >=
           config.min_island_span_frames;
  }
  return island.t_last - island.t_first >= config.min_island_span_s;
}

}  // namespace

QueryOutcome QueryOlder(const vocab::Database& db, const vocab::BowVector& v, double t_s,
                        vocab::EntryId query_entry, const LoopConfig& config,
                        vocab::QueryScratch* scratch) {
  QueryOutcome out;
  if (CountsFrames(config.mode)) {
    out.max_entry = static_cast<int>(query_entry) - config.retrieval.dislocal_frames;
  } else {
    out.max_entry = db.EntriesBefore(t_s - config.retrieval.min_gap_s);
  }
  out.max_entry = std::min(out.max_entry, static_cast<int>(db.Size()));
  if (out.max_entry <= 0) {
    out.close_matches_only = true;
    out.max_entry = 0;
    return out;
  }
  vocab::QueryScratch local;
  const std::vector<vocab::QueryResult> results = db.Query(
      v, config.retrieval.max_results, out.max_entry, scratch != nullptr ? *scratch : local);
  out.results.reserve(results.size());
  for (const vocab::QueryResult& r : results) {
    out.results.push_back({r.entry, static_cast<std::int64_t>(r.keyframe_id), r.t_s, r.score, 0.0});
  }
  return out;
}

NormaliseOutcome Normalise(const std::vector<Candidate>& results, double ns,
                           const RetrievalConfig& config) {
  NormaliseOutcome out;
  if (!(ns >= config.min_ns)) {
    out.low_ns = true;
    return out;
  }
  out.normaliser = std::max(ns, config.ns_floor);
  for (const Candidate& c : results) {
    if (c.score < config.alpha * out.normaliser) continue;
    out.kept.push_back(c);
    out.kept.back().normalised = c.score / out.normaliser;
  }
  return out;
}

std::vector<Island> GroupIslands(const std::vector<Candidate>& candidates,
                                 const RetrievalConfig& config, Mode mode) {
  std::vector<Island> islands;
  if (candidates.empty()) return islands;
  if (candidates.size() == 1 && CountsFrames(mode)) {  // DLD's single-result quirk
    islands.push_back(MakeIsland(candidates.begin(), candidates.end()));
    return islands;
  }
  std::vector<Candidate> sorted = candidates;
  std::sort(sorted.begin(), sorted.end(),
            [](const Candidate& a, const Candidate& b) { return a.entry < b.entry; });
  auto begin = sorted.cbegin();
  for (auto it = sorted.cbegin() + 1;; ++it) {
    bool split = it == sorted.cend();
    if (!split) {
      const auto prev = it - 1;
      split = CountsFrames(mode)
                  ? static_cast<int>(it->entry - prev->entry) >= config.max_intragroup_gap_frames
                  : it->t_s - prev->t_s >= config.max_island_gap_s;
    }
    if (split) {
      Island island = MakeIsland(begin, it);
      if (SpanOk(island, config, mode)) islands.push_back(std::move(island));
      begin = it;
    }
    if (it == sorted.cend()) break;
  }
  return islands;
}

int BestIsland(const std::vector<Island>& islands) {
  int best = -1;
  for (std::size_t i = 0; i < islands.size(); ++i) {
    if (best < 0 || islands[i].score > islands[static_cast<std::size_t>(best)].score) {
      best = static_cast<int>(i);
    }
  }
  return best;
}

int TemporalWindow::Update(const Island& island, vocab::EntryId query_entry, double query_t_s,
                           const RetrievalConfig& config, Mode mode) {
  const bool frames = CountsFrames(mode);
  bool extend = false;
  if (has_last_) {
    const bool queries_close =
        frames ? static_cast<int>(query_entry - last_entry_) <= config.max_query_gap_frames
               : query_t_s - last_t_s_ <= config.max_query_gap_s;
    if (queries_close) {
      // Overlap, or the gap between the intervals within max_group_gap (DLD's max(a1-b2, b1-a2)).
      if (frames) {
        const int a1 = static_cast<int>(last_.first_entry), a2 = static_cast<int>(last_.last_entry);
        const int b1 = static_cast<int>(island.first_entry),
                  b2 = static_cast<int>(island.last_entry);
        const bool overlap = (b1 <= a1 && a1 <= b2) || (a1 <= b1 && b1 <= a2);
        extend = overlap || std::max(a1 - b2, b1 - a2) <= config.max_group_gap_frames;
      } else {
        const double gap = std::max(last_.t_first - island.t_last, island.t_first - last_.t_last);
        extend = gap <= config.max_group_gap_s;  // gap <= 0: the intervals overlap
      }
    }
  }
  chain_ = extend ? chain_ + 1 : 1;
  has_last_ = true;
  last_ = island;
  last_.members.clear();
  last_entry_ = query_entry;
  last_t_s_ = query_t_s;
  return chain_;
}

}  // namespace furrow::loop
