// Retrieval stages of the loop detector (ALGORITHM.md 4.3, steps 4-8), pure functions on
// database results: query older entries, normalise by the previous keyframe's score, group into
// islands, keep a temporal chain. Improved mode measures gaps in seconds (keyframe stamps);
// faithful and mono count database entries, as DLoopDetector counts frames.
#pragma once

#include <cstdint>
#include <vector>

#include "furrow/loop/config.hpp"
#include "furrow/vocab/database.hpp"

namespace furrow::loop {

struct Candidate {
  vocab::EntryId entry = 0;
  std::int64_t keyframe_id = 0;
  double t_s = 0.0;
  double score = 0.0;       ///< L1 score with the query, [0, 1]
  double normalised = 0.0;  ///< score / normaliser (set by Normalise)
};

/// Stage 2. `query_entry` is the entry id the query gets (the database size before adding it).
struct QueryOutcome {
  bool close_matches_only = false;  ///< no entry old enough (DLD: t <= dislocal)
  int max_entry = 0;                ///< results have entry id < max_entry
  std::vector<Candidate> results;   ///< best first, at most max_results
};
QueryOutcome QueryOlder(const vocab::Database& db, const vocab::BowVector& v, double t_s,
                        vocab::EntryId query_entry, const LoopConfig& config,
                        vocab::QueryScratch* scratch = nullptr);

/// Stage 3. low_ns when ns < min_ns (nothing kept); else keeps score >= alpha * normaliser,
/// normaliser = max(ns, ns_floor), and sets each kept candidate's normalised score.
struct NormaliseOutcome {
  bool low_ns = false;
  double normaliser = 0.0;
  std::vector<Candidate> kept;  ///< order of the input
};
NormaliseOutcome Normalise(const std::vector<Candidate>& results, double ns,
                           const RetrievalConfig& config);

/// Stage 4. Islands of candidates close in time; score = sum of raw scores.
struct Island {
  vocab::EntryId first_entry = 0, last_entry = 0;
  std::int64_t first_id = 0, last_id = 0;  ///< keyframe ids
  double t_first = 0.0, t_last = 0.0;
  double score = 0.0;
  Candidate best;                  ///< highest single score
  std::vector<Candidate> members;  ///< by descending score
};
/// Improved: sort by stamp, split where the gap is >= max_island_gap_s, keep islands with
/// t_last - t_first >= min_island_span_s. Faithful/mono: by entry id with the frame counts, and
/// DLD's quirk that a single result is an island whatever its span (ALGORITHM.md 6.9).
std::vector<Island> GroupIslands(const std::vector<Candidate>& candidates,
                                 const RetrievalConfig& config, Mode mode);
/// Index of the island with the highest summed score (first on ties); -1 when empty.
int BestIsland(const std::vector<Island>& islands);

/// Stage 5. DLD's temporal window: the chain grows by one when the new best island overlaps the
/// previous one or lies within max_group_gap of it and the previous query (one that had an
/// island) is at most max_query_gap back; otherwise it restarts at 1. It is not reset after a
/// detection. The check passes only when the chain is STRICTLY longer than k: with k = 5 a loop
/// needs six consecutive consistent queries (DLD's `nentries > k`).
class TemporalWindow {
 public:
  /// Adds the best island of a query; returns the chain length including it.
  int Update(const Island& island, vocab::EntryId query_entry, double query_t_s,
             const RetrievalConfig& config, Mode mode);
  int chain() const { return chain_; }
  static bool Passes(int chain, int k) { return chain > k; }

 private:
  bool has_last_ = false;
  Island last_;
  vocab::EntryId last_entry_ = 0;
  double last_t_s_ = 0.0;
  int chain_ = 0;
};

}  // namespace furrow::loop
