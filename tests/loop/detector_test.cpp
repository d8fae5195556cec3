// The whole detector on a synthetic corridor of landmarks driven twice (the second pass 0.4 m to
// the side and turned 3 degrees): statuses in order, loops found only on the revisit, after the
// temporal chain passes, with T_m_q matching the ground truth; rejection when the revisit's
// geometry is scrambled; the faithful and mono modes on the same keyframes.
#include <gtest/gtest.h>

#include <cstdlib>
#include <map>

#include "furrow/frontend/keyframe.hpp"
#include "furrow/loop/detector.hpp"
#include "furrow/vocab/io.hpp"
#include "synthetic.hpp"

namespace furrow::loop {
namespace {

using test::Deg;

const vocab::Vocabulary& DefaultVocabulary() {
  const char* dir = std::getenv("FURROW_SOURCE_DIR");
  static const vocab::Vocabulary voc =
      vocab::ReadVocabulary(std::string(dir != nullptr ? dir : ".") + "/vocab/furrow_default.fvoc");
  return voc;
}

struct Corridor {
  StereoCamera camera = test::TestCamera();
  std::vector<frontend::Keyframe> keyframes;
  std::map<std::int64_t, Pose> truth;  // T_w_c per keyframe id
  int first_pass = 0;                  // keyframes of the first pass
};

/// Keyframes every 0.5 s at 1 m/s along +z: a first pass of 60 s, then 20 s over the same start.
/// scramble_revisit: the revisit's left keypoints shuffled (descriptors kept, geometry lost);
/// random_right: the revisit's right descriptors replaced by random ones (BoW uses the left).
Corridor MakeCorridor(std::uint64_t seed, bool scramble_revisit = false,
                      bool random_right = false) {
  std::mt19937_64 rng(seed);
  Corridor c;
  const auto landmarks = test::MakeLandmarks(3000, {-10.0, -3.0, 0.0}, {10.0, 2.0, 120.0}, 3, rng);
  test::ObserveOptions options;
  options.sigma_px = 0.7;
  options.sigma_disparity_px = 0.2;
  options.max_depth_m = 15.0;
  std::int64_t id = 0;
  for (int pass = 0; pass < 2; ++pass) {
    const int count = pass == 0 ? 120 : 40;
    for (int i = 0; i < count; ++i, ++id) {
      const double t = 0.5 * static_cast<double>(id);
      const double z = 0.5 * i;
      const Pose T_w_c = pass == 0 ? Pose(Eigen::Quaterniond::Identity(), {0.0, 0.0, z})
                                   : Pose(ExpSO3({0.0, 3.0 * M_PI / 180.0, 0.0}), {0.4, 0.0, z});
      frontend::Keyframe kf;
      kf.id = id;
      kf.t_s = t;
      kf.T_w_c = T_w_c;
      kf.features = test::Observe(landmarks, c.camera, T_w_c, options, rng);
      if (pass == 1 && scramble_revisit) {
        std::shuffle(kf.features.left.begin(), kf.features.left.end(), rng);
      }
      if (pass == 1 && random_right) {
        vocab::Descriptors random(kf.features.size());
        for (vocab::Descriptor& d : random)
          d = test::RandomDescriptor(rng);
        kf.features.right_descriptors = vocab::DescriptorsToMat(random);
      }
      c.truth[id] = T_w_c;
      c.keyframes.push_back(std::move(kf));
    }
    if (pass == 0) c.first_pass = count;
  }
  return c;
}

struct RunSummary {
  std::vector<LoopResult> results;
  std::map<LoopStatus, int> status_counts;
  int loops = 0, loops_first_pass = 0;
  double max_translation_error_m = 0.0, max_rotation_error_deg = 0.0;
};

RunSummary RunDetector(const Corridor& c, const LoopConfig& config) {
  Detector detector(DefaultVocabulary(), c.camera, config);
  RunSummary s;
  for (const frontend::Keyframe& kf : c.keyframes) {
    s.results.push_back(detector.Process(kf));
    const LoopResult& r = s.results.back();
    ++s.status_counts[r.status];
    if (r.status != LoopStatus::kLoopDetected) continue;
    ++s.loops;
    if (kf.id < c.first_pass) ++s.loops_first_pass;
    if (!r.has_pose) continue;
    const Pose T_m_q_gt = c.truth.at(r.match_id).Inverse() * c.truth.at(r.query_id);
    const Pose error = T_m_q_gt.Inverse() * r.T_m_q;
    s.max_translation_error_m = std::max(s.max_translation_error_m, error.translation().norm());
    s.max_rotation_error_deg = std::max(s.max_rotation_error_deg, Deg(error.AngleRad()));
  }
  return s;
}

TEST(Detector, FindsTheRevisitAfterTheTemporalChainWithTheTruePose) {
  const Corridor c = MakeCorridor(1);
  const RunSummary s = RunDetector(c, {});
  std::cout << "[ loop detector ] " << s.loops << " loops of " << c.keyframes.size() - c.first_pass
            << " revisit keyframes; max error " << 100.0 * s.max_translation_error_m << " cm, "
            << s.max_rotation_error_deg << " deg\n";
  for (const auto& [status, count] : s.status_counts) {
    std::cout << "[ loop detector ]   " << ToString(status) << " " << count << "\n";
  }
  for (std::size_t i = 0; i < 40; ++i) {  // 20 s of keyframes: nothing old enough
    EXPECT_EQ(s.results[i].status, LoopStatus::kCloseMatchesOnly) << i;
  }
  EXPECT_GT(s.status_counts.count(LoopStatus::kLowScores), 0u);  // the first pass, after 20 s
  EXPECT_EQ(s.loops_first_pass, 0);
  EXPECT_GE(s.loops, 30);
  EXPECT_LT(s.max_translation_error_m, 0.05);
  EXPECT_LT(s.max_rotation_error_deg, 0.5);
  // On the revisit the chain starts at 1 and grows by one per keyframe: the loop comes at a
  // chain of k + 1 = 6, the five before are NO_TEMPORAL_CONSISTENCY.
  std::size_t start = static_cast<std::size_t>(c.first_pass);
  while (start < s.results.size() && s.results[start].retrieval.chain != 1)
    ++start;
  ASSERT_LT(start + 5, s.results.size());
  EXPECT_LT(start, static_cast<std::size_t>(c.first_pass) + 2);
  for (std::size_t i = start; i < start + 5; ++i) {
    EXPECT_EQ(s.results[i].status, LoopStatus::kNoTemporalConsistency) << i;
    EXPECT_EQ(s.results[i].retrieval.chain, static_cast<int>(i - start) + 1);
  }
  const LoopResult& loop = s.results[start + 5];
  ASSERT_EQ(loop.status, LoopStatus::kLoopDetected);
  EXPECT_EQ(loop.retrieval.chain, 6);
  EXPECT_TRUE(loop.has_pose);
  EXPECT_GE(loop.inliers, 20);
  EXPECT_GT(loop.retrieval.best_normalised, 0.3);
  EXPECT_LE(loop.retrieval.island_first, loop.match_id);
  EXPECT_GE(loop.retrieval.island_last, loop.match_id);
  EXPECT_GT(loop.information.determinant(), 0.0);
  EXPECT_GT(loop.geometry.four_way, 20);
}

TEST(Detector, RejectsARevisitWhoseGeometryIsScrambled) {
  const Corridor c = MakeCorridor(1, /*scramble_revisit=*/true);
  RunSummary s = RunDetector(c, {});
  EXPECT_EQ(s.loops, 0);
  EXPECT_GT(s.status_counts[LoopStatus::kNoGeometricalConsistency], 15);
  for (const LoopResult& r : s.results) {  // the island's best entries were tried
    if (r.status == LoopStatus::kNoGeometricalConsistency) {
      EXPECT_EQ(r.entries_tried,
                std::min(LoopConfig{}.geometry.max_entries_tried, r.retrieval.island_size));
    }
  }
}

TEST(Detector, TrackingTheRevisitKeepsEveryLoopRightAndLosesNone) {
  // After a loop, the entry the loop predicts is tried after the best (track_window_s): on the
  // corridor's revisit it finds at least the loops the scores alone find, each as accurate.
  const Corridor c = MakeCorridor(3);
  LoopConfig off;
  off.geometry.track_window_s = 0.0;
  off.geometry.max_entries_tried = 2;
  LoopConfig on = off;
  on.geometry.track_window_s = LoopConfig{}.geometry.track_window_s;
  ASSERT_GT(on.geometry.track_window_s, 0.0);
  const RunSummary without = RunDetector(c, off), with = RunDetector(c, on);
  EXPECT_GT(without.loops, 0);
  EXPECT_GE(with.loops, without.loops);
  EXPECT_EQ(with.loops_first_pass, 0);
  EXPECT_LT(with.max_translation_error_m, 0.05);
  EXPECT_LT(with.max_rotation_error_deg, 0.5);
}

TEST(Detector, RejectsARevisitWhoseRightDescriptorsAreRandom) {
  const Corridor c = MakeCorridor(1, /*scramble_revisit=*/false, /*random_right=*/true);
  RunSummary s = RunDetector(c, {});
  EXPECT_EQ(s.loops, 0);
  EXPECT_GT(s.status_counts[LoopStatus::kNoGeometricalConsistency], 15);
  for (const LoopResult& r : s.results) {  // M_L passes, M_R fails: the 4-way stage not reached
    if (r.status != LoopStatus::kNoGeometricalConsistency) continue;
    EXPECT_GE(r.geometry.matches_left, 20);
    EXPECT_LT(r.geometry.matches_right, 20);
    EXPECT_EQ(r.geometry.four_way, -1);
  }
}

TEST(Detector, ReportsNoDatabaseResultsForAnEmptyKeyframe) {
  const Corridor c = MakeCorridor(2);
  Detector detector(DefaultVocabulary(), c.camera);
  for (int i = 0; i < 50; ++i)
    detector.Process(c.keyframes[static_cast<std::size_t>(i)]);
  const LoopResult r = detector.Process(1000, 30.0, frontend::StereoFeatures{});
  EXPECT_EQ(r.status, LoopStatus::kNoDbResults);
  EXPECT_EQ(r.query_id, 1000);
  EXPECT_EQ(detector.size(), 51u);
}

LoopConfig FramesAtTwoHertz(Mode mode) {
  LoopConfig config;
  config.mode = mode;
  RetrievalConfig& r = config.retrieval;  // SLD's counts at 10 Hz, for 2 keyframes per second
  r.dislocal_frames = 40;
  r.max_intragroup_gap_frames = 6;
  r.min_island_span_frames = 2;
  r.max_group_gap_frames = 6;
  r.max_query_gap_frames = 4;
  return config;
}

TEST(Detector, FaithfulAndMonoModesFindTheRevisitToo) {
  const Corridor c = MakeCorridor(3);
  const RunSummary faithful = RunDetector(c, FramesAtTwoHertz(Mode::kFaithful));
  const RunSummary mono = RunDetector(c, FramesAtTwoHertz(Mode::kMono));
  std::cout << "[ loop detector ] faithful " << faithful.loops << " loops (max error "
            << 100.0 * faithful.max_translation_error_m << " cm), mono " << mono.loops << "\n";
  EXPECT_EQ(faithful.loops_first_pass, 0);
  EXPECT_GE(faithful.loops, 30);
  EXPECT_LT(faithful.max_translation_error_m, 0.2);
  EXPECT_EQ(mono.loops_first_pass, 0);
  EXPECT_GE(mono.loops, 30);
  for (const LoopResult& r : mono.results)
    EXPECT_FALSE(r.has_pose);
}

TEST(Names, StatusesAndModes) {
  EXPECT_STREQ(ToString(LoopStatus::kLoopDetected), "LOOP_DETECTED");
  EXPECT_STREQ(ToString(LoopStatus::kNoGeometricalConsistency), "NO_GEOMETRICAL_CONSISTENCY");
  EXPECT_EQ(EnumFromName(kModeNames, "faithful"), Mode::kFaithful);
  EXPECT_FALSE(EnumFromName(kModeNames, "Faithful").has_value());
  EXPECT_STREQ(ToString(Mode::kMono), "mono");
}

}  // namespace
}  // namespace furrow::loop
