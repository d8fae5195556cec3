// Trajectory checks shared by the tests.
#pragma once

#include <gtest/gtest.h>

#include <cstddef>

#include "furrow/core/trajectory.hpp"

namespace furrow::testing {

/// The two trajectories are identical bit for bit: same stamps, translations and quaternion
/// coefficients, pose by pose (`what` names them in a failure).
inline void ExpectIdenticalTrajectories(const Trajectory& a, const Trajectory& b,
                                        const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].t_s, b[i].t_s) << what << " pose " << i;
    ASSERT_EQ(a[i].pose.translation(), b[i].pose.translation()) << what << " pose " << i;
    ASSERT_EQ(a[i].pose.quaternion().coeffs(), b[i].pose.quaternion().coeffs())
        << what << " pose " << i;
  }
}

}  // namespace furrow::testing
