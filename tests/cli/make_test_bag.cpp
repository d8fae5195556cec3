// furrow_make_test_bag OUT.bag [SECONDS]: the simulated field (half scale) as a ROS1 bag for the
// process tests of `furrow run BAG`: /cam0,/cam1 image_raw and camera_info, /ground_truth/pose
// (PoseStamped, the left camera) and /gps/fix (NavSatFix of the left camera's position, about
// 55.0 N 10.0 E). Stamps start at 1000 s.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "furrow/sim/simulator.hpp"
#include "support/bag_writer.hpp"

int main(int argc, char** argv) {
  using namespace furrow;
  if (argc < 2 || argc > 3) {
    std::fprintf(stderr, "usage: furrow_make_test_bag OUT.bag [SECONDS]\n");
    return 2;
  }
  try {
    sim::SimConfig config;
    config.sensor = sim::PresetModel(sim::SensorPreset::kIdeal);
    config.scale = 0.5;
    config.duration_s = argc == 3 ? std::atof(argv[2]) : 4.0;
    const sim::Simulator simulator(config);
    datasets::testing::TestBag bag;
    bag.camera = simulator.Camera();
    for (std::size_t i = 0; i < simulator.size(); ++i) {
      const sim::SimFrame f = simulator.Render(i);
      const std::int64_t t = datasets::testing::Ns(1000.0 + f.stereo.t_s);
      bag.left.push_back({t, f.stereo.left});
      bag.right.push_back({t, f.stereo.right});
    }
    // Local east-north-up to WGS84 for a small area: metres per degree from the radii of
    // curvature at the origin (the sub-millimetre error over a few hundred metres is immaterial).
    const double lat0 = 55.0, lon0 = 10.0, a = 6378137.0, e2 = 0.00669437999014;
    const double s = std::sin(lat0 * M_PI / 180.0);
    const double m = a * (1 - e2) / std::pow(1 - e2 * s * s, 1.5),
                 n = a / std::sqrt(1 - e2 * s * s);
    for (StampedPose p : simulator.GroundTruth()) {
      p.t_s += 1000.0;
      bag.ground_truth.push_back(p);
      const Eigen::Vector3d enu = p.pose.translation();
      bag.fixes.push_back({p.t_s, lat0 + enu.y() / m * 180.0 / M_PI,
                           lon0 + enu.x() / (n * std::cos(lat0 * M_PI / 180.0)) * 180.0 / M_PI,
                           40.0 + enu.z(), 2});
    }
    datasets::testing::WriteTestBag(argv[1], bag);
    std::printf("%s: %zu stereo pairs\n", argv[1], simulator.size());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "furrow_make_test_bag: %s\n", e.what());
    return 1;
  }
  return 0;
}
