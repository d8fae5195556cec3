// Names of the loop module's enums, as used in loops.csv, JSON and config files.
#include "furrow/loop/config.hpp"
#include "furrow/loop/result.hpp"

namespace furrow::loop {

const char* ToString(LoopStatus status) {
  switch (status) {
    case LoopStatus::kLoopDetected:
      return "LOOP_DETECTED";
    case LoopStatus::kCloseMatchesOnly:
      return "CLOSE_MATCHES_ONLY";
    case LoopStatus::kNoDbResults:
      return "NO_DB_RESULTS";
    case LoopStatus::kLowNssFactor:
      return "LOW_NSS_FACTOR";
    case LoopStatus::kLowScores:
      return "LOW_SCORES";
    case LoopStatus::kNoGroups:
      return "NO_GROUPS";
    case LoopStatus::kNoTemporalConsistency:
      return "NO_TEMPORAL_CONSISTENCY";
    case LoopStatus::kNoGeometricalConsistency:
      return "NO_GEOMETRICAL_CONSISTENCY";
  }
  return "UNKNOWN";
}

const char* ToString(Mode mode) {
  return NameOf(kModeNames, mode);
}

}  // namespace furrow::loop
