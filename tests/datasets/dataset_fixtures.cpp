#include "dataset_fixtures.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "furrow/config/camera_files.hpp"
#include "furrow/core/errors.hpp"

namespace furrow::datasets::testing {

void WriteText(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream out(path);
  out << text;
  ASSERT_TRUE(out.good()) << path;
}

cv::Mat Texture(const cv::Size& size, std::uint64_t seed, bool color) {
  cv::RNG rng(seed);
  cv::Mat small(size.height / 4 + 1, size.width / 4 + 1, color ? CV_8UC3 : CV_8UC1);
  rng.fill(small, cv::RNG::UNIFORM, 0, 256);
  cv::Mat image;
  cv::resize(small, image, size, 0, 0, cv::INTER_NEAREST);
  return image;
}

void WriteImage(const fs::path& path, const cv::Mat& image) {
  fs::create_directories(path.parent_path());
  ASSERT_TRUE(cv::imwrite(path.string(), image)) << path;
}

std::string IndexName(int i) {
  char name[32];
  std::snprintf(name, sizeof(name), "%06d.png", i);
  return name;
}

StereoCamera TestCamera(const cv::Size& size) {
  return furrow::testing::TestCamera(size.width, size.height, 50.0, 0.1);
}

Trajectory TestTrajectory(int n, double t0, double dt) {
  Trajectory trajectory;
  for (int i = 0; i < n; ++i) {
    const double s = 0.1 * i;
    const Eigen::Vector3d t(s, 0.5 * s * s, -0.2 * s);
    const Eigen::Quaterniond q = ExpSO3(Eigen::Vector3d(0.05 * s, -0.1 * s, 0.3 * s));
    trajectory.push_back({t0 + i * dt, Pose(q, t)});
  }
  return trajectory;
}

void WriteFurrowLog(const fs::path& dir, int frames, const StereoCamera& camera) {
  const cv::Size size(camera.width, camera.height);
  std::string times;
  for (int i = 0; i < frames; ++i) {
    WriteImage(dir / "left" / IndexName(i), Texture(size, 2 * i));
    WriteImage(dir / "right" / IndexName(i), Texture(size, 2 * i + 1));
    times += std::to_string(1.0 + 0.1 * i) + "\n";
  }
  fs::create_directories(dir / "left");
  fs::create_directories(dir / "right");
  WriteText(dir / "times.txt", times);
  config::WriteRectifiedCamera(dir / "calib.yaml", camera);
}

std::string KittiCalib(const StereoCamera& c) {
  auto row = [&](const std::string& key, double tx) {
    char line[256];
    std::snprintf(line, sizeof(line), "%s: %.12e 0 %.12e %.12e 0 %.12e %.12e 0 0 0 1 0\n",
                  key.c_str(), c.fx, c.cx, tx, c.fy, c.cy);
    return std::string(line);
  };
  return row("P0", 0.0) + row("P1", -c.fx * c.baseline_m) + row("P2", 0.0) + row("P3", 0.0);
}

void WriteKitti(const fs::path& dir, int frames, const StereoCamera& camera) {
  const cv::Size size(camera.width, camera.height);
  std::string times;
  for (int i = 0; i < frames; ++i) {
    WriteImage(dir / "image_0" / IndexName(i), Texture(size, 2 * i));
    WriteImage(dir / "image_1" / IndexName(i), Texture(size, 2 * i + 1));
    times += std::to_string(0.1 * i) + "\n";
  }
  WriteText(dir / "times.txt", times);
  WriteText(dir / "calib.txt", KittiCalib(camera));
}

std::string Exact(double v) {
  char text[64];
  std::snprintf(text, sizeof(text), "%.17g", v);
  return text;
}

std::string EurocSensorYaml(const Pose& T_B_S, const cv::Size& size, double f, double cx, double cy,
                            const std::vector<double>& distortion) {
  const Eigen::Matrix4d T = T_B_S.Matrix4();
  std::string data;
  for (int i = 0; i < 16; ++i) {
    data += (i ? ", " : "") + Exact(T(i / 4, i % 4));
  }
  std::string coeffs;
  for (std::size_t i = 0; i < distortion.size(); ++i) {
    coeffs += (i ? ", " : "") + Exact(distortion[i]);
  }
  return "%YAML:1.0\nsensor_type: camera\ncomment: test\nT_BS:\n  cols: 4\n  rows: 4\n  data: [" +
         data + "]\nrate_hz: 20\nresolution: [" + std::to_string(size.width) + ", " +
         std::to_string(size.height) + "]\ncamera_model: pinhole\nintrinsics: [" + Exact(f) + ", " +
         Exact(f) + ", " + Exact(cx) + ", " + Exact(cy) +
         "]\ndistortion_model: radial-tangential\n" + "distortion_coefficients: [" + coeffs + "]\n";
}

void WriteEurocCamera(const fs::path& cam_dir, const std::vector<std::int64_t>& stamps_ns,
                      const cv::Size& size, const std::string& sensor_yaml) {
  std::string csv = "#timestamp [ns],filename\n";
  for (std::size_t i = 0; i < stamps_ns.size(); ++i) {
    const std::string name = std::to_string(stamps_ns[i]) + ".png";
    csv += std::to_string(stamps_ns[i]) + "," + name + "\n";
    WriteImage(cam_dir / "data" / name, Texture(size, i));
  }
  WriteText(cam_dir / "data.csv", csv);
  WriteText(cam_dir / "sensor.yaml", sensor_yaml);
}

std::string EurocCsv(const Trajectory& trajectory) {
  std::string csv = "#timestamp [ns],p x,p y,p z,q w,q x,q y,q z\n";
  for (const StampedPose& sp : trajectory) {
    const Eigen::Vector3d& t = sp.pose.translation();
    const Eigen::Quaterniond& q = sp.pose.quaternion();
    const double whole = std::floor(sp.t_s);
    const long long ns =
        static_cast<long long>(whole) * 1000000000LL + std::llround((sp.t_s - whole) * 1e9);
    char line[512];
    std::snprintf(line, sizeof(line), "%lld,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", ns, t.x(),
                  t.y(), t.z(), q.w(), q.x(), q.y(), q.z());
    csv += line;
  }
  return csv;
}

std::string InputErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError";
  return "";
}

::testing::AssertionResult Contains(const std::string& text,
                                    const std::vector<std::string>& parts) {
  for (const std::string& part : parts) {
    if (text.find(part) == std::string::npos) {
      return ::testing::AssertionFailure() << "'" << text << "' lacks '" << part << "'";
    }
  }
  return ::testing::AssertionSuccess();
}

}  // namespace furrow::datasets::testing
