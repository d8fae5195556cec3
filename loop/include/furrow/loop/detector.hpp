// furrow::loop::Detector: the stereo loop detector of Soncini, Civera & Pire (JFR 2024) as
// ALGORITHM.md specifies it. Input: keyframes in time order (stereo-matched features, stamps).
// Each is added to the place database; the older ones are searched for a loop through the
// stages of retrieval.hpp and geometry.hpp. Output per keyframe: a LoopResult (result.hpp) with
// the status, every stage's counts and, for a loop, T_m_q (query camera in the match camera,
// rectified left cameras) and its 6x6 information. No I/O; deterministic for the same input.
#pragma once

#include <cstdint>
#include <vector>

#include "furrow/core/stereo_camera.hpp"
#include "furrow/frontend/keyframe.hpp"
#include "furrow/loop/config.hpp"
#include "furrow/loop/matching.hpp"
#include "furrow/loop/result.hpp"
#include "furrow/loop/retrieval.hpp"
#include "furrow/vocab/database.hpp"
#include "furrow/vocab/vocabulary.hpp"

namespace furrow::loop {

class Detector {
 public:
  /// `vocabulary` is referenced, not copied: it must outlive the detector. The camera must be
  /// valid (StereoCamera::Validate()).
  Detector(const vocab::Vocabulary& vocabulary, const StereoCamera& camera,
           const LoopConfig& config = {});

  /// Adds the keyframe and looks for a loop. Stamps must not decrease from call to call.
  LoopResult Process(const frontend::Keyframe& keyframe);
  LoopResult Process(std::int64_t keyframe_id, double t_s,
                     const frontend::StereoFeatures& features);

  std::size_t size() const { return entries_.size(); }  ///< keyframes added
  const LoopConfig& config() const { return config_; }
  /// Stored features of the keyframe added as entry `entry` (0 = the first Process call).
  const EntryFeatures& Features(vocab::EntryId entry) const { return entries_[entry]; }

 private:
  /// Stages 3-6 on the query results; fills `result`.
  void Detect(const std::vector<Candidate>& results, double ns, vocab::EntryId query_entry,
              LoopResult* result);
  /// Stage 6 over the island's best entries, best first.
  /// `results` (the database's, best first) hold the entry a recent loop predicts.
  void VerifyIsland(const Island& island, const std::vector<Candidate>& results,
                    vocab::EntryId query_entry, LoopResult* result);

  const vocab::Vocabulary& vocabulary_;
  StereoCamera camera_;
  LoopConfig config_;
  vocab::Database database_;
  vocab::QueryScratch scratch_;
  std::vector<EntryFeatures> entries_;  ///< per database entry
  vocab::BowVector previous_bow_;       ///< the previous keyframe's, for ns
  bool has_previous_ = false;
  /// The last loop detected (improved mode), for the entry it predicts (track_window_s).
  bool has_last_loop_ = false;
  double last_loop_query_t_s_ = 0.0, last_loop_match_t_s_ = 0.0;
  TemporalWindow window_;
};

}  // namespace furrow::loop
