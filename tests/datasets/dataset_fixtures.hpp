// Test fixtures for the dataset readers: a temporary folder per test and writers of small
// synthetic furrow logs, KITTI sequences and EuRoC folders, so each reader and each kind of bad
// input can be checked without real data.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "furrow/core/frame.hpp"
#include "furrow/core/stereo_camera.hpp"
#include "support/temp_dir.hpp"
#include "support/test_camera.hpp"

namespace furrow::datasets::testing {

namespace fs = std::filesystem;

using furrow::testing::TempDir;

/// Writes a text file, creating its folder.
void WriteText(const fs::path& path, const std::string& text);
/// Seeded random texture, CV_8UC1 (or CV_8UC3 when color).
cv::Mat Texture(const cv::Size& size, std::uint64_t seed, bool color = false);
/// Writes an image (PNG), creating its folder.
void WriteImage(const fs::path& path, const cv::Mat& image);
/// "000012.png".
std::string IndexName(int i);

/// Rectified test camera of the given size: f = 50, centred principal point, baseline 0.1 m.
/// A 50 px camera of the given size (0.1 m baseline).
StereoCamera TestCamera(const cv::Size& size);
/// A smooth trajectory of n poses at t0 + i * dt.
Trajectory TestTrajectory(int n, double t0, double dt);

/// furrow log with `frames` frames at 1.0 + 0.1 i s, images of camera's size.
void WriteFurrowLog(const fs::path& dir, int frames, const StereoCamera& camera);
/// KITTI sequence with `frames` frames at 0.1 i s, calib.txt for camera.
void WriteKitti(const fs::path& dir, int frames, const StereoCamera& camera);
/// calib.txt of a KITTI sequence (P0..P3) for camera.
std::string KittiCalib(const StereoCamera& camera);

/// A EuRoC sensor.yaml with no distortion unless given.
std::string EurocSensorYaml(const Pose& T_B_S, const cv::Size& size, double f, double cx, double cy,
                            const std::vector<double>& distortion = {0, 0, 0, 0});
/// A EuRoC camera folder: data.csv with these nanosecond stamps and an image for each.
void WriteEurocCamera(const fs::path& cam_dir, const std::vector<std::int64_t>& stamps_ns,
                      const cv::Size& size, const std::string& sensor_yaml);
/// EuRoC csv text of a trajectory (`ns,px,py,pz,qw,qx,qy,qz`).
std::string EurocCsv(const Trajectory& trajectory);

/// The message of the InputError that f throws; a test failure when it throws none.
std::string InputErrorOf(const std::function<void()>& f);
/// Passes when text contains every one of parts.
::testing::AssertionResult Contains(const std::string& text, const std::vector<std::string>& parts);

}  // namespace furrow::datasets::testing
