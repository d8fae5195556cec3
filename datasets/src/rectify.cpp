#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>

#include "common.hpp"
#include "furrow/core/errors.hpp"

namespace furrow::datasets::detail {
namespace {

constexpr double kMinBaselineM = 1e-6;
// Rectification maps take 12 bytes a pixel for the pair: image sizes beyond any camera's are
// refused before the maps are allocated (a 100000 x 100000 raw_stereo file: 40 GB of maps).
constexpr int kMaxImageSide = 16384;
constexpr long long kMaxImagePixels = 1LL << 26;

/// Non-positive sizes are left to RequireValidCamera.
void RequirePlausibleSize(const cv::Size& size, const std::string& file, const std::string& where) {
  if (size.width > kMaxImageSide || size.height > kMaxImageSide ||
      static_cast<long long>(size.width) * size.height > kMaxImagePixels) {
    throw InputError(file, where,
                     "image size " + SizeText(size) +
                         " is beyond any camera's (at most 16384 a side and 2^26 pixels)");
  }
}

cv::Mat IntrinsicMatrix(const config::PinholeCamera& cam) {
  return (cv::Mat_<double>(3, 3) << cam.fu, 0.0, cam.cu, 0.0, cam.fv, cam.cv, 0.0, 0.0, 1.0);
}

cv::Mat DistortionVector(const config::PinholeCamera& cam, const std::string& file) {
  const std::size_t n = cam.distortion.size();
  if (n != 4 && n != 5 && n != 8) {
    throw InputError(file, "distortion",
                     "expected 4, 5 or 8 radial-tangential coefficients, got " + std::to_string(n));
  }
  return cv::Mat(cam.distortion, true).reshape(1, 1);
}

Eigen::Matrix3d ToEigen(const cv::Mat& m) {
  Eigen::Matrix3d out;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c)
      out(r, c) = m.at<double>(r, c);
  }
  return out;
}

/// OpenCV's (R, T) for stereoRectify: the transform from left to right camera coordinates.
void RightFromLeft(const Pose& T_left_right, cv::Mat* R, cv::Mat* T) {
  const Pose T_right_left = T_left_right.Inverse();
  const Eigen::Matrix3d Rm = T_right_left.rotation();
  const Eigen::Vector3d t = T_right_left.translation();
  *R = cv::Mat(3, 3, CV_64F);
  *T = cv::Mat(3, 1, CV_64F);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c)
      R->at<double>(r, c) = Rm(r, c);
    T->at<double>(r) = t(r);
  }
}

StereoCamera RectifiedCamera(const cv::Mat& P1, const cv::Mat& P2, const cv::Size& size,
                             const std::string& file, const std::string& key) {
  if (std::abs(P2.at<double>(1, 3)) > std::abs(P2.at<double>(0, 3))) {
    throw InputError(file, "key " + key,
                     "the cameras are stacked vertically; only side-by-side stereo is supported");
  }
  StereoCamera camera;
  camera.fx = P1.at<double>(0, 0);
  camera.fy = P1.at<double>(1, 1);
  camera.cx = P1.at<double>(0, 2);
  camera.cy = P1.at<double>(1, 2);
  camera.baseline_m = -P2.at<double>(0, 3) / P2.at<double>(0, 0);
  camera.width = size.width;
  camera.height = size.height;
  RequireValidCamera(camera, file);
  return camera;
}

// ROS calibration (sensor_msgs/CameraInfo): K raw intrinsics, D distortion, R raw -> rectified
// rotation, P = [fx 0 cx tx; 0 fy cy ty; 0 0 1 0] the rectified projection, tx = -fx * baseline
// for the right camera.

/// One ROS camera's matrices, checked.
struct RosCamera {
  Eigen::Matrix3d K, R;
  Eigen::Matrix<double, 3, 4> P;
  bool fisheye = false;  ///< equidistant distortion
  /// D all zero, R identity, P's left 3x3 equal to K: the images are already rectified.
  bool rectified = false;
};

/// "" when `model` takes `n` coefficients, else the reason.
std::string DistortionReason(const std::string& model, std::size_t n) {
  const std::string got = ", got " + std::to_string(n);
  if (model == "equidistant")
    return n == 4 ? "" : "equidistant distortion takes 4 coefficients" + got;
  if (!model.empty() && model != "plumb_bob" && model != "rational_polynomial") {
    return "unsupported distortion model " + model +
           " (supported: plumb_bob, rational_polynomial, equidistant)";
  }
  if (n == 0 || n == 4 || n == 5 || n == 8) return "";
  return (model.empty() ? "plumb_bob" : model) + " distortion takes 0, 4, 5 or 8 coefficients" +
         got;
}

/// "" when the matrices of `cam` (see RosCamera) are what CameraInfo says, else the reason.
std::string RosCameraReason(const RosCamera& cam) {
  const Eigen::Matrix3d& K = cam.K;
  if (K.row(2) != Eigen::RowVector3d(0.0, 0.0, 1.0) || K(1, 0) != 0.0) {
    return "K is not a pinhole camera matrix (last row 0 0 1, K(1,0) = 0)";
  }
  if (!(K(0, 0) > 0.0) || !(K(1, 1) > 0.0)) return "K's focal lengths must be positive";
  const double off =
      (cam.R.transpose() * cam.R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (!(off < 1e-6) || !(cam.R.determinant() > 0.0)) return "R is not a rotation";
  const Eigen::Matrix<double, 3, 4>& P = cam.P;
  if (P.row(2) != Eigen::RowVector4d(0.0, 0.0, 1.0, 0.0) || P(1, 0) != 0.0 || P(0, 1) != 0.0) {
    return "P is not a rectified projection [fx 0 cx tx; 0 fy cy ty; 0 0 1 0]";
  }
  if (!(P(0, 0) > 0.0) || !(P(1, 1) > 0.0)) return "P's focal lengths must be positive";
  return "";
}

RosCamera CheckRosCamera(const config::RosCameraCalibration& c, const std::string& file,
                         const std::string& where) {
  if (c.K.size() != 9 || c.R.size() != 9 || c.P.size() != 12) {
    throw InputError(file, where, "K and R take 9 numbers, P 12");
  }
  std::string reason = DistortionReason(c.distortion_model, c.D.size());
  if (!reason.empty()) throw InputError(file, where, reason);
  RosCamera cam;
  cam.K = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(c.K.data());
  cam.R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(c.R.data());
  cam.P = Eigen::Map<const Eigen::Matrix<double, 3, 4, Eigen::RowMajor>>(c.P.data());
  const bool finite =
      cam.K.allFinite() && cam.R.allFinite() && cam.P.allFinite() &&
      std::all_of(c.D.begin(), c.D.end(), [](double d) { return std::isfinite(d); });
  reason = finite ? RosCameraReason(cam) : "K, D, R and P must be finite";
  if (!reason.empty()) throw InputError(file, where, reason);
  cam.fisheye = c.distortion_model == "equidistant";
  cam.rectified = !cam.fisheye &&
                  std::all_of(c.D.begin(), c.D.end(), [](double d) { return d == 0.0; }) &&
                  cam.R == Eigen::Matrix3d::Identity() && cam.P.leftCols<3>() == cam.K;
  return cam;
}

bool SameValue(double a, double b) {
  return std::abs(a - b) <= 1e-6 * std::max(std::abs(a), std::abs(b));
}

/// The rectified left camera of a checked pair; throws when the two P do not form one.
StereoCamera RosRectifiedCamera(const RosCamera& left, const RosCamera& right, const cv::Size& size,
                                const std::string& file, const std::string& left_where,
                                const std::string& right_where) {
  const auto& Pl = left.P;
  const auto& Pr = right.P;
  if (Pl(0, 3) != 0.0 || Pl(1, 3) != 0.0) {
    throw InputError(file, left_where, "P(0,3) and P(1,3) must be 0 (the reference camera)");
  }
  if (Pr(1, 3) != 0.0) {
    throw InputError(file, right_where,
                     "P(1,3) must be 0: the cameras are offset vertically; only side-by-side "
                     "stereo is supported");
  }
  StereoCamera camera;
  camera.baseline_m = -Pr(0, 3) / Pr(0, 0);
  if (!(camera.baseline_m > 0.0)) {
    throw InputError(file, right_where,
                     "the baseline -P(0,3) / P(0,0) must be positive (right camera at +x)");
  }
  if (!SameValue(Pl(0, 0), Pr(0, 0)) || !SameValue(Pl(1, 1), Pr(1, 1)) ||
      !SameValue(Pl(1, 2), Pr(1, 2))) {
    throw InputError(file, right_where, "P's fx, fy and cy must equal the left camera's");
  }
  camera.fx = Pl(0, 0);
  camera.fy = Pl(1, 1);
  camera.cx = Pl(0, 2);
  camera.cy = Pl(1, 2);
  camera.width = size.width;
  camera.height = size.height;
  RequireValidCamera(camera, file);
  return camera;
}

cv::Mat ToCv(const Eigen::Matrix3d& m) {
  cv::Mat out(3, 3, CV_64F);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c)
      out.at<double>(r, c) = m(r, c);
  }
  return out;
}

/// cv::remap maps taking the raw image of `cam` to the rectified camera `P_new` (3x3).
void RosMaps(const RosCamera& cam, const std::vector<double>& D, const Eigen::Matrix3d& P_new,
             const cv::Size& size, cv::Mat* map1, cv::Mat* map2) {
  const cv::Mat K = ToCv(cam.K), R = ToCv(cam.R), P = ToCv(P_new);
  const cv::Mat d = D.empty() ? cv::Mat() : cv::Mat(D, true).reshape(1, 1);
  if (cam.fisheye) {
    cv::fisheye::initUndistortRectifyMap(K, d, R, P, size, CV_16SC2, *map1, *map2);
  } else {
    cv::initUndistortRectifyMap(K, d, R, P, size, CV_16SC2, *map1, *map2);
  }
}

}  // namespace

void RequireValidCamera(const StereoCamera& camera, const std::string& file) {
  const std::string reason = camera.Validate();
  if (!reason.empty()) throw InputError(file, "", "invalid calibration: " + reason);
}

StereoSetup RectifyRig(const config::RawStereoRig& rig, double alpha, const std::string& file,
                       const std::string& key) {
  if (rig.T_left_right.translation().norm() < kMinBaselineM) {
    throw InputError(file, "key " + key, "zero baseline: both cameras are at the same place");
  }
  const cv::Size size(rig.width, rig.height);
  RequirePlausibleSize(size, file, "");
  const cv::Mat K1 = IntrinsicMatrix(rig.left), K2 = IntrinsicMatrix(rig.right);
  const cv::Mat D1 = DistortionVector(rig.left, file), D2 = DistortionVector(rig.right, file);
  cv::Mat R, T, R1, R2, P1, P2, Q;
  RightFromLeft(rig.T_left_right, &R, &T);
  cv::stereoRectify(K1, D1, K2, D2, size, R, T, R1, R2, P1, P2, Q, cv::CALIB_ZERO_DISPARITY, alpha,
                    size);
  StereoSetup setup;
  setup.camera = RectifiedCamera(P1, P2, size, file, key);
  Rectification rect;
  rect.raw_size = size;
  rect.T_c0_crect = Pose(ToEigen(R1).transpose(), Eigen::Vector3d::Zero());
  cv::initUndistortRectifyMap(K1, D1, R1, P1, size, CV_16SC2, rect.left_map1, rect.left_map2);
  cv::initUndistortRectifyMap(K2, D2, R2, P2, size, CV_16SC2, rect.right_map1, rect.right_map2);
  setup.rectification = std::move(rect);
  return setup;
}

StereoSetup RectifyFromRos(const config::RosStereoCalibration& calib, const std::string& file,
                           const std::string& left_where, const std::string& right_where,
                           cv::Size rectified_size) {
  const cv::Size size(calib.left.width, calib.left.height);
  if (calib.right.width != size.width || calib.right.height != size.height) {
    throw InputError(file, right_where,
                     "image size " + SizeText(cv::Size(calib.right.width, calib.right.height)) +
                         " differs from the left camera's " + SizeText(size));
  }
  RequirePlausibleSize(size, file, left_where);
  if (rectified_size.empty()) rectified_size = size;
  RequirePlausibleSize(rectified_size, file, left_where);
  const RosCamera left = CheckRosCamera(calib.left, file, left_where);
  const RosCamera right = CheckRosCamera(calib.right, file, right_where);
  StereoSetup setup;
  setup.camera = RosRectifiedCamera(left, right, rectified_size, file, left_where, right_where);
  // The right image is rectified with the left camera's cx, which StereoCamera shares.
  Eigen::Matrix3d P_right = right.P.leftCols<3>();
  P_right(0, 2) = setup.camera.cx;
  if (left.rectified && right.rectified && P_right == right.K && rectified_size == size) {
    return setup;
  }
  Rectification rect;
  rect.raw_size = size;
  rect.T_c0_crect = Pose(left.R.transpose(), Eigen::Vector3d::Zero());
  RosMaps(left, calib.left.D, left.P.leftCols<3>(), rectified_size, &rect.left_map1,
          &rect.left_map2);
  RosMaps(right, calib.right.D, P_right, rectified_size, &rect.right_map1, &rect.right_map2);
  setup.rectification = std::move(rect);
  return setup;
}

StereoSetup LoadCameraFile(const std::string& path, double alpha) {
  RequireFile(path, "calibration file");
  const std::string model = config::CameraFileModel(path);
  if (model == "raw_stereo") {
    return RectifyRig(config::LoadRawStereoRig(path), alpha, path, "camera.T_left_right");
  }
  if (model == "ros_stereo") {
    return RectifyFromRos(config::LoadRosStereoCalibration(path), path, "left camera",
                          "right camera");
  }
  StereoSetup setup;
  setup.camera = config::LoadRectifiedCamera(path);
  RequireValidCamera(setup.camera, path);
  return setup;
}

}  // namespace furrow::datasets::detail
