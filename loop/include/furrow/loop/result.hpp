// What the loop detector says about one keyframe: a status (DLoopDetector's eight, same order),
// the counts of every stage, and for LOOP_DETECTED the relative pose T_m_q (query camera in the
// match camera) with a 6x6 information in the tangent of frontend/keyframe.hpp: the true pose is
// T = (R^ Exp(dtheta), t^ + dp), delta = (dp, dtheta), dp in the match camera's frame.
#pragma once

#include <cstdint>

#include "furrow/core/pose.hpp"

namespace furrow::loop {

enum class LoopStatus {
  kLoopDetected,              ///< verified loop: T_m_q and information are valid
  kCloseMatchesOnly,          ///< no database entry is old enough yet
  kNoDbResults,               ///< no old entry shares a word with the query
  kLowNssFactor,              ///< score with the previous keyframe below min_ns
  kLowScores,                 ///< no result reaches alpha * normaliser
  kNoGroups,                  ///< no island survives the span rule
  kNoTemporalConsistency,     ///< chain of consistent islands not longer than k
  kNoGeometricalConsistency,  ///< every tried entry failed the geometric check
};
/// "LOOP_DETECTED", "CLOSE_MATCHES_ONLY", ... (DLoopDetector's names).
const char* ToString(LoopStatus status);

/// Counts of the geometric check of one (query, match) pair; -1 = stage not reached.
struct GeometryDiagnostics {
  int matches_left = -1;    ///< ratio matches match-left -> query-left (M_L)
  int matches_right = -1;   ///< ratio matches match-right -> query-right (M_R)
  int four_way = -1;        ///< pairs in both M_L and M_R
  int in_band = -1;         ///< triangulated candidate points inside the depth band
  int ransac_inliers = -1;  ///< inliers of the best minimal-solver hypothesis (mono: F inliers)
  int inliers = -1;         ///< after refinement (faithful: all points given to PnP)
  double rms_px = 0.0;      ///< inliers' reprojection RMS, pixels
};

/// Retrieval stages (2-5) of one query.
struct RetrievalDiagnostics {
  int db_results = 0;              ///< results of the database query
  double ns = 0.0;                 ///< score with the previous keyframe
  double normaliser = 0.0;         ///< max(ns, ns_floor)
  int above_alpha = 0;             ///< results with score >= alpha * normaliser
  double best_normalised = 0.0;    ///< best score / normaliser
  int islands = 0;                 ///< islands kept by the span rule
  std::int64_t island_first = -1;  ///< keyframe ids bounding the best island
  std::int64_t island_last = -1;
  double island_t_first = 0.0, island_t_last = 0.0;  ///< their stamps, seconds
  double island_score = 0.0;                         ///< summed raw scores of the best island
  int island_size = 0;                               ///< results in the best island
  int chain = 0;                                     ///< temporal chain length after this query
};

struct LoopTimes {
  double bow_ms = 0.0;        ///< BoW transform
  double query_ms = 0.0;      ///< database query and add
  double retrieval_ms = 0.0;  ///< normalisation, islands, temporal window
  double geometry_ms = 0.0;   ///< geometric check (0 when it did not run)
};

struct LoopResult {
  LoopStatus status = LoopStatus::kCloseMatchesOnly;
  std::int64_t query_id = 0;  ///< keyframe id of the query
  double query_t_s = 0.0;
  bool has_match = false;  ///< match_id set (from NO_GROUPS on: the best candidate so far)
  std::int64_t match_id = -1;
  double match_t_s = 0.0;
  bool has_pose = false;  ///< T_m_q and information valid (LOOP_DETECTED, not mono)
  Pose T_m_q;             ///< query camera in the match camera
  Matrix6d information = Matrix6d::Zero();  ///< of delta (see above); zero in faithful mode
  int inliers = 0;
  double rms_px = 0.0;
  int entries_tried = 0;  ///< island entries geometrically checked
  int features = 0;       ///< the query's stereo-matched features (its BoW and database entry)
  RetrievalDiagnostics retrieval;
  GeometryDiagnostics geometry;  ///< of the last entry tried (the accepted one on success)
  LoopTimes times;
};

}  // namespace furrow::loop
