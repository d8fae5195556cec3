// KITTI raw drive (Geiger et al., IJRR 2013): image_00/ and image_01/ (the grayscale pair), each
// with data/NNNNNNNNNN.{png,jpg} and timestamps.txt ("YYYY-MM-DD HH:MM:SS.nnnnnnnnn", one line
// per frame number); calib_cam_to_cam.txt in the drive folder or its parent (the date folder);
// optionally oxts/ (data/NNNNNNNNNN.txt, timestamps.txt) with calib_imu_to_velo.txt and
// calib_velo_to_cam.txt for ground truth.
//
// Unrectified images (size S_0i) are undistorted and rectified with K_0i, D_0i, R_rect_0i and
// P_rect_0i to S_rect_00, exactly as CameraInfo's K, D, R, P (rectify.cpp); images already of
// size S_rect_00 (the "synced + rectified" download) are used as they are. The camera is
// P_rect_00's, the baseline -P_rect_01(0,3) / P_rect_01(0,0).
//
// Stamps are seconds since the first line of image_00/timestamps.txt, as KITTI odometry's
// times.txt counts from the sequence's start. The two cameras are triggered together, so frames
// pair by number; a pair whose stamps differ by more than half the median frame period is
// skipped with a warning, as are frame numbers only one camera has.
//
// Ground truth T_w_c of the rectified left camera: a --gt file (taken in that frame, as KITTI
// odometry's poses are), else the OXTS records converted as the KITTI devkit's convertOxtsToPose
// does (Mercator with the first record's latitude, R = Rz(yaw) Ry(pitch) Rx(roll)), moved to the
// camera with T_rect_imu = R_rect_00 T_cam0_velo T_velo_imu, interpolated to the frame stamps
// (dataset.oxts_max_dt_s) and expressed relative to the first frame's camera.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>

#include "common.hpp"
#include "furrow/core/angles.hpp"
#include "furrow/core/errors.hpp"
#include "furrow/core/excerpt.hpp"
#include "furrow/core/format.hpp"
#include "text.hpp"

namespace furrow::datasets {
namespace {

namespace fs = std::filesystem;

constexpr std::int64_t kNsPerS = 1000000000LL;

/// Days from 1970-01-01 to a civil date (proleptic Gregorian).
std::int64_t DaysFromCivil(std::int64_t y, int m, int d) {
  y -= m <= 2 ? 1 : 0;
  const std::int64_t era = (y >= 0 ? y : y - 399) / 400;
  const std::int64_t yoe = y - era * 400;
  const std::int64_t doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const std::int64_t doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + doe - 719468;
}

bool Digits(const std::string& s, std::size_t from, std::size_t count, int* out) {
  if (from + count > s.size()) return false;
  int value = 0;
  for (std::size_t i = from; i < from + count; ++i) {
    if (s[i] < '0' || s[i] > '9') return false;
    value = value * 10 + (s[i] - '0');
  }
  *out = value;
  return true;
}

/// "2011-09-26 14:05:55.111499264" as nanoseconds since the epoch (the stamps carry no zone; the
/// reader only uses differences). Throws InputError naming the line.
std::int64_t ParseDateTime(const std::string& text, const std::string& file, int line) {
  int year = 0, month = 0, day = 0, hour = 0, minute = 0, second = 0;
  const bool shape = text.size() >= 19 && Digits(text, 0, 4, &year) && text[4] == '-' &&
                     Digits(text, 5, 2, &month) && text[7] == '-' && Digits(text, 8, 2, &day) &&
                     text[10] == ' ' && Digits(text, 11, 2, &hour) && text[13] == ':' &&
                     Digits(text, 14, 2, &minute) && text[16] == ':' &&
                     Digits(text, 17, 2, &second);
  std::int64_t fraction_ns = 0;
  bool fraction = true;
  if (shape && text.size() > 19) {
    const std::size_t n = text.size() - 20;
    fraction = text[19] == '.' && n >= 1 && n <= 9;
    for (std::size_t i = 20; fraction && i < text.size(); ++i) {
      fraction = text[i] >= '0' && text[i] <= '9';
      fraction_ns = fraction_ns * 10 + (text[i] - '0');
    }
    for (std::size_t i = n; fraction && i < 9; ++i)
      fraction_ns *= 10;
  }
  if (!shape || !fraction) {
    throw InputError(
        file, detail::LineLocation(line),
        "expected a stamp `YYYY-MM-DD HH:MM:SS.nnnnnnnnn`, got '" + Excerpt(text) + "'");
  }
  if (month < 1 || month > 12 || day < 1 || day > 31 || hour > 23 || minute > 59 || second > 60) {
    throw InputError(file, detail::LineLocation(line),
                     "stamp '" + Excerpt(text) + "' is not a valid date and time");
  }
  // Nanoseconds since 1970 fit in 64 bits from 1678 to 2262.
  if (year < 1900 || year > 2200) {
    throw InputError(file, detail::LineLocation(line),
                     "stamp '" + Excerpt(text) + "' is not between the years 1900 and 2200");
  }
  const std::int64_t days = DaysFromCivil(year, month, day);
  return ((days * 24 + hour) * 60 + minute) * 60 * kNsPerS + second * kNsPerS + fraction_ns;
}

/// The stamps of a timestamps.txt, line k for frame number k; they must not decrease.
std::vector<std::int64_t> ReadStamps(const std::string& file) {
  detail::RequireFile(file, "KITTI raw timestamps");
  std::vector<std::int64_t> stamps;
  for (const detail::TextLine& line : detail::ReadDataLines(file)) {
    stamps.push_back(ParseDateTime(line.text, file, line.number));
    if (stamps.size() > 1 && stamps.back() < stamps[stamps.size() - 2]) {
      throw InputError(file, detail::LineLocation(line.number),
                       "stamp is before the previous one: stamps must not decrease");
    }
  }
  if (stamps.empty()) throw InputError(file, "", "no stamps");
  return stamps;
}

/// Frame number of a file named NNNNNNNNNN.ext; throws otherwise.
std::size_t FrameNumber(const std::string& path) {
  const std::string stem = fs::path(path).stem().string();
  const bool digits =
      !stem.empty() && stem.size() <= 12 &&
      std::all_of(stem.begin(), stem.end(), [](char c) { return c >= '0' && c <= '9'; });
  if (!digits) {
    throw InputError(path, "", "KITTI raw file names are frame numbers (0000000000.png)");
  }
  return static_cast<std::size_t>(std::stoull(stem));
}

/// Files of a data/ folder by frame number; each must have a line in `stamps`.
std::map<std::size_t, std::string> NumberedFiles(const std::vector<std::string>& files,
                                                 std::size_t stamps,
                                                 const std::string& stamps_file) {
  std::map<std::size_t, std::string> out;
  for (const std::string& file : files) {
    const std::size_t number = FrameNumber(file);
    if (number >= stamps) {
      throw InputError(stamps_file, "",
                       "has " + std::to_string(stamps) + " stamps, but " + file +
                           " is frame number " + std::to_string(number));
    }
    out.emplace(number, file);
  }
  return out;
}

/// The `key:` line of a KITTI calibration file as numbers (`count` of them; 0: any).
struct CalibFile {
  std::string path;
  std::vector<detail::TextLine> lines;

  explicit CalibFile(std::string file) : path(std::move(file)) {
    detail::RequireFile(path, "KITTI calibration");
    lines = detail::ReadDataLines(path);
  }
  std::vector<double> Numbers(const std::string& key, std::size_t count) const {
    std::optional<std::vector<double>> values = detail::KeyNumbers(lines, key, count, path);
    if (!values) throw InputError(path, "key " + key, "missing");
    return std::move(*values);
  }
  cv::Size Size(const std::string& key) const {
    const std::vector<double> s = Numbers(key, 2);
    const bool whole = s[0] == std::floor(s[0]) && s[1] == std::floor(s[1]);
    if (!whole || !(s[0] >= 1.0 && s[0] <= 1e5) || !(s[1] >= 1.0 && s[1] <= 1e5)) {
      throw InputError(path, "key " + key, "image size must be two whole numbers in [1, 100000]");
    }
    return {static_cast<int>(s[0]), static_cast<int>(s[1])};
  }
  /// The 9 numbers of `key` as a rotation (orthonormal within 1e-5, re-orthonormalised).
  Eigen::Matrix3d Rotation(const std::string& key) const {
    const std::vector<double> r = Numbers(key, 9);
    const Eigen::Matrix3d R =
        Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(r.data());
    const double off = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    if (!(off < 1e-5) || !(R.determinant() > 0.0))
      throw InputError(path, "key " + key, "not a rotation");
    return Eigen::Quaterniond(R).normalized().toRotationMatrix();
  }
  /// R and T of a rigid transform file (calib_velo_to_cam.txt): x_to = R x_from + T.
  Pose Rigid() const {
    const std::vector<double> t = Numbers("T", 3);
    return Pose(Rotation("R"), Eigen::Vector3d(t[0], t[1], t[2]));
  }
};

config::RosCameraCalibration CameraOf(const CalibFile& calib, const std::string& i,
                                      const cv::Size& raw, bool rectified) {
  config::RosCameraCalibration cam;
  cam.width = raw.width;
  cam.height = raw.height;
  cam.distortion_model = "plumb_bob";
  cam.P = calib.Numbers("P_rect_" + i, 12);
  if (rectified) {
    cam.K = {cam.P[0], cam.P[1], cam.P[2], cam.P[4], cam.P[5], cam.P[6], 0.0, 0.0, 1.0};
    cam.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  } else {
    cam.K = calib.Numbers("K_" + i, 9);
    cam.D = calib.Numbers("D_" + i, 0);
    cam.R = calib.Numbers("R_rect_" + i, 9);
  }
  return cam;
}

/// The rectified setup of calib_cam_to_cam.txt for images of size `image` (raw or rectified).
/// `R_rect_00` gets the rotation from the raw left camera to the rectified one.
detail::StereoSetup CameraSetup(const std::string& file, const cv::Size& image, Pose* R_rect_00) {
  const CalibFile calib(file);
  const cv::Size raw = calib.Size("S_00"), rect = calib.Size("S_rect_00");
  if (calib.Size("S_01") != raw || calib.Size("S_rect_01") != rect) {
    throw InputError(file, "key S_01", "camera 01's image sizes differ from camera 00's");
  }
  const bool rectified = image == rect && image != raw;
  if (!rectified && image != raw) {
    throw InputError(file, "key S_00",
                     "the images are " + detail::SizeText(image) + ", neither S_00 (" +
                         detail::SizeText(raw) + ") nor S_rect_00 (" + detail::SizeText(rect) +
                         ")");
  }
  config::RosStereoCalibration ros;
  ros.left = CameraOf(calib, "00", image, rectified);
  ros.right = CameraOf(calib, "01", image, rectified);
  *R_rect_00 = Pose(calib.Rotation("R_rect_00"), Eigen::Vector3d::Zero());
  return detail::RectifyFromRos(ros, file, "camera 00", "camera 01", rect);
}

/// A calibration file (`name`: calib_cam_to_cam.txt and the others) of a drive folder: in it, or
/// in the date folder above it.
std::string FindCalibration(const fs::path& root, const std::string& name) {
  std::error_code ec;
  if (fs::is_regular_file(root / name, ec)) return root / name;
  const fs::path parent = fs::absolute(root, ec).parent_path();
  if (fs::is_regular_file(parent / name, ec)) return parent / name;
  throw InputError(root / name, "",
                   "missing KITTI raw calibration (looked in the drive folder and its parent)");
}

/// One OXTS record's IMU pose in the devkit's Mercator frame; `scale` is cos(lat0).
Pose OxtsPose(const std::vector<double>& v, double scale) {
  constexpr double kEarthRadiusM = 6378137.0;
  const double lat = v[0], lon = v[1], alt = v[2], roll = v[3], pitch = v[4], yaw = v[5];
  const Eigen::Vector3d t(scale * lon * kPi * kEarthRadiusM / 180.0,
                          scale * kEarthRadiusM * std::log(std::tan((90.0 + lat) * kPi / 360.0)),
                          alt);
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  return Pose(R, t);
}

/// Ground truth from oxts/, or nullopt (with a warning) when the drive has none; T_rect_c0 is
/// the rotation from the raw left camera to the rectified one the frames are in.
std::optional<Trajectory> OxtsGroundTruth(const fs::path& root, const Pose& T_rect_c0,
                                          std::int64_t t0_ns, const std::vector<double>& stamps,
                                          double max_dt_s, std::vector<std::string>* warnings) {
  std::error_code ec;
  const fs::path oxts = root / "oxts";
  if (!fs::is_directory(oxts / "data", ec)) return std::nullopt;
  if (!fs::is_regular_file(oxts / "timestamps.txt", ec)) {
    warnings->push_back((oxts / "data").string() +
                        " has no timestamps.txt beside it: no ground truth from it (give --gt)");
    return std::nullopt;
  }
  const std::string stamps_file = oxts / "timestamps.txt";
  const std::vector<std::int64_t> oxts_ns = ReadStamps(stamps_file);
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(oxts / "data", ec)) {
    if (entry.path().extension() == ".txt") files.push_back(entry.path().string());
  }
  const auto numbered = NumberedFiles(files, oxts_ns.size(), stamps_file);
  if (numbered.empty()) throw InputError((oxts / "data").string(), "", "no OXTS records");
  const Pose T_velo_imu = CalibFile(FindCalibration(root, "calib_imu_to_velo.txt")).Rigid();
  const Pose T_cam0_velo = CalibFile(FindCalibration(root, "calib_velo_to_cam.txt")).Rigid();
  const Pose T_imu_rect = (T_rect_c0 * T_cam0_velo * T_velo_imu).Inverse();

  Trajectory samples;
  double scale = 0.0;
  Pose T_first_inv;
  for (const auto& [number, file] : numbered) {
    const auto lines = detail::ReadDataLines(file);
    if (lines.empty()) throw InputError(file, "", "empty OXTS record");
    const auto fields = detail::SplitFields(lines.front().text);
    if (fields.size() < 6) {
      throw InputError(file, detail::LineLocation(lines.front().number),
                       "an OXTS record starts with lat lon alt roll pitch yaw; got " +
                           std::to_string(fields.size()) + " fields");
    }
    std::vector<double> v(6);
    static const char* const kNames[] = {"lat", "lon", "alt", "roll", "pitch", "yaw"};
    for (std::size_t i = 0; i < 6; ++i)
      v[i] = detail::ParseNumber(fields[i], file, lines.front().number, kNames[i]);
    if (!(std::abs(v[0]) < 85.0) || !(std::abs(v[1]) <= 180.0)) {
      throw InputError(file, detail::LineLocation(lines.front().number),
                       "latitude must be within +-85 deg and longitude within +-180");
    }
    if (samples.empty()) {
      scale = std::cos(v[0] * kPi / 180.0);
      T_first_inv = OxtsPose(v, scale).Inverse();
    }
    const double t_s = static_cast<double>(oxts_ns[number] - t0_ns) * 1e-9;
    if (!samples.empty() && !(t_s > samples.back().t_s)) continue;  // a repeated stamp
    samples.push_back({t_s, T_first_inv * OxtsPose(v, scale) * T_imu_rect});
  }
  Trajectory at_frames = detail::InterpolateAt(samples, stamps, max_dt_s);
  detail::WarnUncovered((oxts / "data").string(), at_frames.size(), stamps.size(), warnings);
  if (at_frames.empty()) return at_frames;
  const Pose T_c0_w = at_frames.front().pose.Inverse();
  for (StampedPose& p : at_frames)
    p.pose = T_c0_w * p.pose;
  return at_frames;
}

}  // namespace

std::unique_ptr<Dataset> OpenKittiRaw(const std::string& path, const DatasetOptions& options) {
  using namespace detail;
  RequireFolder(path, "KITTI raw drive folder");
  const fs::path root(path);
  const fs::path cam0 = root / "image_00", cam1 = root / "image_01";
  RequireFolder(cam0 / "data", "KITTI raw image_00/data folder");
  RequireFolder(cam1 / "data", "KITTI raw image_01/data folder");
  const std::vector<std::int64_t> ns0 = ReadStamps(cam0 / "timestamps.txt");
  const std::vector<std::int64_t> ns1 = ReadStamps(cam1 / "timestamps.txt");
  const auto left = NumberedFiles(ListImages(cam0 / "data"), ns0.size(), cam0 / "timestamps.txt");
  const auto right = NumberedFiles(ListImages(cam1 / "data"), ns1.size(), cam1 / "timestamps.txt");

  DatasetContents c;
  c.kind = "kitti-raw";
  c.path = path;
  const std::int64_t t0 = ns0.front();
  // Half the median frame period bounds the stamp difference of a pair.
  std::vector<std::int64_t> periods;
  for (std::size_t k = 1; k < ns0.size(); ++k)
    periods.push_back(ns0[k] - ns0[k - 1]);
  std::nth_element(periods.begin(), periods.begin() + periods.size() / 2, periods.end());
  const std::int64_t max_dt = periods.empty() ? kNsPerS : periods[periods.size() / 2] / 2;
  std::size_t one_side = 0, far_apart = 0;
  for (const auto& [number, file] : left) {
    const auto other = right.find(number);
    if (other == right.end()) {
      ++one_side;
      continue;
    }
    if (std::llabs(ns1[number] - ns0[number]) > max_dt) {
      ++far_apart;
      continue;
    }
    c.frames.push_back({static_cast<double>(ns0[number] - t0) * 1e-9, file, other->second});
  }
  for (const auto& entry : right)
    one_side += left.count(entry.first) == 0 ? 1 : 0;
  if (one_side > 0) {
    c.warnings.push_back(std::to_string(one_side) +
                         " frame number(s) have an image of only one camera and are skipped");
  }
  if (far_apart > 0) {
    c.warnings.push_back(std::to_string(far_apart) + " pair(s) whose stamps differ by more than " +
                         Fixed(static_cast<double>(max_dt) * 1e-9, 3) + " s are skipped");
  }
  RequireFrames(c.frames, cam0 / "data");
  for (std::size_t k = 1; k < c.frames.size(); ++k) {
    if (!(c.frames[k].t_s > c.frames[k - 1].t_s)) {
      throw InputError(cam0 / "timestamps.txt", "",
                       "two frames share the stamp " + Fixed(c.frames[k].t_s, 9) + " s");
    }
  }

  Pose T_rect_c0;
  if (options.calibration.empty()) {
    c.setup = CameraSetup(FindCalibration(root, "calib_cam_to_cam.txt"),
                          ImageSize(c.frames.front().left), &T_rect_c0);
  } else {
    c.setup = LoadCameraFile(options.calibration, options.config.rectify_alpha);
    T_rect_c0 = c.setup.T_c0_crect().Inverse();
  }
  const std::vector<double> stamps = StampsOf(c.frames);
  if (!options.ground_truth.empty()) {
    c.ground_truth = LoadGroundTruth(options.ground_truth, Pose(), stamps,
                                     options.config.gt_max_dt_s, &c.warnings);
  } else {
    c.ground_truth =
        OxtsGroundTruth(root, T_rect_c0, t0, stamps, options.config.oxts_max_dt_s, &c.warnings);
  }
  return MakeDataset(std::move(c));
}

}  // namespace furrow::datasets
