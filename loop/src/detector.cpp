// Detector::Process reads as DLoopDetector's detectLoop (ALGORITHM.md 4.3): BoW, query older
// entries, add, normalise by the previous keyframe, islands, temporal window, geometric check.
#include "furrow/loop/detector.hpp"

#include <algorithm>
#include <cmath>

#include "furrow/core/errors.hpp"
#include "furrow/core/stopwatch.hpp"
#include "furrow/loop/geometry.hpp"

namespace furrow::loop {
namespace {

/// A reproducible seed per (query, attempt): splitmix64 of the configured seed.
std::uint64_t SeedFor(std::uint64_t seed, vocab::EntryId query, int attempt) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (static_cast<std::uint64_t>(query) * 8u +
                                                    static_cast<std::uint64_t>(attempt) + 1u);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

}  // namespace

Detector::Detector(const vocab::Vocabulary& vocabulary, const StereoCamera& camera,
                   const LoopConfig& config)
    : vocabulary_(vocabulary),
      camera_(camera),
      config_(config),
      database_(vocabulary, /*use_direct_index=*/false) {
  FURROW_CHECK(camera.Validate().empty(), "loop::Detector needs a valid camera");
}

LoopResult Detector::Process(const frontend::Keyframe& keyframe) {
  return Process(keyframe.id, keyframe.t_s, keyframe.features);
}

LoopResult Detector::Process(std::int64_t keyframe_id, double t_s,
                             const frontend::StereoFeatures& features) {
  FURROW_CHECK(keyframe_id >= 0, "keyframe ids are non-negative");
  LoopResult result;
  result.query_id = keyframe_id;
  result.query_t_s = t_s;
  result.features = static_cast<int>(features.size());
  const vocab::EntryId entry = static_cast<vocab::EntryId>(entries_.size());

  // 1. Bag of words of the stereo-matched left descriptors.
  Stopwatch watch;
  const vocab::BowVector bow =
      vocabulary_.Transform(vocab::DescriptorsFromMat(features.left_descriptors));
  result.times.bow_ms = watch.ElapsedMs();

  // 2. Query the older entries, then add this keyframe whatever the query returned.
  watch.Restart();
  const QueryOutcome query = QueryOlder(database_, bow, t_s, entry, config_, &scratch_);
  database_.Add(bow, {}, {static_cast<std::uint64_t>(keyframe_id), t_s});
  entries_.push_back(MakeEntryFeatures(features));
  result.times.query_ms = watch.ElapsedMs();

  const double ns = has_previous_ ? vocabulary_.Score(bow, previous_bow_) : 0.0;
  previous_bow_ = bow;
  has_previous_ = true;
  result.retrieval.ns = ns;
  result.retrieval.db_results = static_cast<int>(query.results.size());
  if (query.close_matches_only) {
    result.status = LoopStatus::kCloseMatchesOnly;
    return result;
  }
  if (query.results.empty()) {
    result.status = LoopStatus::kNoDbResults;
    return result;
  }
  Detect(query.results, ns, entry, &result);
  return result;
}

void Detector::Detect(const std::vector<Candidate>& results, double ns, vocab::EntryId query_entry,
                      LoopResult* result) {
  const Stopwatch watch;
  RetrievalDiagnostics& diag = result->retrieval;
  // 3. Normalised score.
  const NormaliseOutcome normalised = Normalise(results, ns, config_.retrieval);
  diag.normaliser = normalised.normaliser;
  diag.above_alpha = static_cast<int>(normalised.kept.size());
  if (normalised.low_ns) {
    result->status = LoopStatus::kLowNssFactor;
    result->times.retrieval_ms = watch.ElapsedMs();
    return;
  }
  if (normalised.kept.empty()) {
    result->status = LoopStatus::kLowScores;
    result->times.retrieval_ms = watch.ElapsedMs();
    return;
  }
  diag.best_normalised = normalised.kept.front().normalised;
  result->has_match = true;
  result->match_id = normalised.kept.front().keyframe_id;
  result->match_t_s = normalised.kept.front().t_s;

  // 4. Islands; the best by summed score.
  const std::vector<Island> islands =
      GroupIslands(normalised.kept, config_.retrieval, config_.mode);
  diag.islands = static_cast<int>(islands.size());
  const int best = BestIsland(islands);
  if (best < 0) {
    result->status = LoopStatus::kNoGroups;
    result->times.retrieval_ms = watch.ElapsedMs();
    return;
  }
  const Island& island = islands[static_cast<std::size_t>(best)];
  diag.island_first = island.first_id;
  diag.island_last = island.last_id;
  diag.island_t_first = island.t_first;
  diag.island_t_last = island.t_last;
  diag.island_score = island.score;
  diag.island_size = static_cast<int>(island.members.size());
  result->match_id = island.best.keyframe_id;
  result->match_t_s = island.best.t_s;

  // 5. Temporal consistency: strictly more than k consistent islands in a row.
  diag.chain =
      window_.Update(island, query_entry, result->query_t_s, config_.retrieval, config_.mode);
  result->times.retrieval_ms = watch.ElapsedMs();
  if (!TemporalWindow::Passes(diag.chain, config_.retrieval.k)) {
    result->status = LoopStatus::kNoTemporalConsistency;
    return;
  }
  // 6. Geometric check.
  const Stopwatch geometry;
  VerifyIsland(island, results, query_entry, result);
  result->times.geometry_ms = geometry.ElapsedMs();
}

namespace {

/// The island's entries to verify, best first: up to max_entries_tried (one outside improved
/// mode) by descending score, with `predicted`, when set, second.
std::vector<const Candidate*> EntriesToTry(const Island& island, const LoopConfig& config,
                                           const Candidate* predicted) {
  const std::size_t tries =
      config.mode == Mode::kImproved
          ? static_cast<std::size_t>(std::max(1, config.geometry.max_entries_tried))
          : 1;
  std::vector<const Candidate*> picked{&island.best};
  if (predicted != nullptr && predicted->entry != island.best.entry && tries > 1)
    picked.push_back(predicted);
  for (const Candidate& c : island.members) {
    if (picked.size() >= tries) break;
    const bool taken = std::any_of(picked.begin(), picked.end(),
                                   [&](const Candidate* p) { return p->entry == c.entry; });
    if (!taken) picked.push_back(&c);
  }
  return picked;
}

/// The result nearest in time to `t_s`, if within `window_s`; null when none.
const Candidate* Nearest(const std::vector<Candidate>& results, double t_s, double window_s) {
  const Candidate* best = nullptr;
  for (const Candidate& c : results) {
    if (std::abs(c.t_s - t_s) <= window_s &&
        (best == nullptr || std::abs(c.t_s - t_s) < std::abs(best->t_s - t_s)))
      best = &c;
  }
  return best;
}

}  // namespace

void Detector::VerifyIsland(const Island& island, const std::vector<Candidate>& results,
                            vocab::EntryId query_entry, LoopResult* result) {
  result->status = LoopStatus::kNoGeometricalConsistency;
  const Candidate* predicted = nullptr;
  const double since_loop = result->query_t_s - last_loop_query_t_s_;
  if (config_.mode == Mode::kImproved && has_last_loop_ && config_.geometry.track_window_s > 0.0 &&
      since_loop <= config_.retrieval.max_query_gap_s) {
    predicted =
        Nearest(results, last_loop_match_t_s_ + since_loop, config_.geometry.track_window_s);
  }
  const std::vector<const Candidate*> tries = EntriesToTry(island, config_, predicted);
  for (std::size_t attempt = 0; attempt < tries.size(); ++attempt) {
    const Candidate& candidate = *tries[attempt];
    const GeometryResult g = VerifyPair(
        entries_[query_entry], entries_[candidate.entry], camera_, config_.geometry, config_.mode,
        SeedFor(config_.geometry.seed, query_entry, static_cast<int>(attempt)));
    result->entries_tried = static_cast<int>(attempt) + 1;
    result->geometry = g.diag;
    if (!g.ok) continue;
    result->status = LoopStatus::kLoopDetected;
    has_last_loop_ = true;
    last_loop_query_t_s_ = result->query_t_s;
    last_loop_match_t_s_ = candidate.t_s;
    result->match_id = candidate.keyframe_id;
    result->match_t_s = candidate.t_s;
    result->has_pose = g.has_pose;
    result->T_m_q = g.T_m_q;
    result->information = g.information;
    result->inliers = g.diag.inliers;
    result->rms_px = g.diag.rms_px;
    return;
  }
}

}  // namespace furrow::loop
