// OpenBag: a ROS1 bag as a Dataset. At open, one pass over the image, camera_info and
// ground-truth topics collects the header stamps (read from the serialised header, without
// decoding the images), the first CameraInfo of each camera and the ground-truth poses; the
// stereo pairs are the left and right stamps within dataset.max_pair_dt_s of each other. Frame(i)
// then streams the two image topics again, keeping only the images that arrived before their
// partner, so memory does not grow with the bag.
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/CompressedImage.h>
#include <sensor_msgs/Image.h>

#include <algorithm>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <unordered_map>

#include "../common.hpp"
#include "bag_format.hpp"
#include "bag_stream.hpp"
#include "furrow/core/image_bytes.hpp"
#include "furrow/datasets/rosbag.hpp"
#include "pose_topic.hpp"

namespace furrow::datasets {
namespace {

constexpr char kImage[] = "sensor_msgs/Image";
constexpr char kCompressed[] = "sensor_msgs/CompressedImage";
constexpr char kCameraInfo[] = "sensor_msgs/CameraInfo";

using Connections = std::vector<std::pair<std::string, std::string>>;

std::string TypeOf(const Connections& connections, const std::string& topic) {
  for (const auto& [name, type] : connections) {
    if (name == topic) return type;
  }
  return "";
}

std::string TopicsOfType(const Connections& connections, std::initializer_list<const char*> types) {
  std::string out;
  for (const auto& [name, type] : connections) {
    for (const char* t : types) {
      if (type == t) out += (out.empty() ? "" : ", ") + name;
    }
  }
  return out.empty() ? "none" : out;
}

std::string StampText(std::int64_t ns) {
  char text[32];
  std::snprintf(text, sizeof(text), "%lld.%09lld", static_cast<long long>(ns / 1000000000),
                static_cast<long long>(ns % 1000000000));
  return text;
}

/// The header stamp of an Image or CompressedImage: both start with std_msgs/Header
/// (uint32 seq, time stamp), so it is read without decoding the pixels.
std::int64_t HeaderStampNs(const bag::Message& m, const std::string& path) {
  if (m.size < 12) throw InputError(path, "topic " + *m.topic, "message too short for a header");
  std::uint32_t sec = 0, nsec = 0;
  std::memcpy(&sec, m.data + 4, 4);
  std::memcpy(&nsec, m.data + 8, 4);
  return bag::StampNs(sec, nsec);
}

/// An 8-bit gray image from a sensor_msgs/Image (no copy for mono8).
cv::Mat GrayOf(const sensor_msgs::Image& msg, const std::string& path, const std::string& where) {
  const std::string& e = msg.encoding;
  int channels = 0, code = -1;
  if (e == "mono8" || e == "8UC1") {
    channels = 1;
  } else if (e == "bgr8" || e == "8UC3") {
    channels = 3, code = cv::COLOR_BGR2GRAY;
  } else if (e == "rgb8") {
    channels = 3, code = cv::COLOR_RGB2GRAY;
  } else if (e == "bgra8" || e == "8UC4") {
    channels = 4, code = cv::COLOR_BGRA2GRAY;
  } else if (e == "rgba8") {
    channels = 4, code = cv::COLOR_RGBA2GRAY;
  } else if (e == "bayer_rggb8") {  // ROS names the pattern's first row, OpenCV its second
    channels = 1, code = cv::COLOR_BayerBG2GRAY;
  } else if (e == "bayer_bggr8") {
    channels = 1, code = cv::COLOR_BayerRG2GRAY;
  } else if (e == "bayer_gbrg8") {
    channels = 1, code = cv::COLOR_BayerGR2GRAY;
  } else if (e == "bayer_grbg8") {
    channels = 1, code = cv::COLOR_BayerGB2GRAY;
  } else if (e == "yuv422" || e == "uyvy") {
    channels = 2, code = cv::COLOR_YUV2GRAY_UYVY;
  } else if (e == "yuv422_yuy2" || e == "yuyv") {
    channels = 2, code = cv::COLOR_YUV2GRAY_YUY2;
  } else {
    throw InputError(path, where,
                     "image encoding '" + bag::Printable(e) +
                         "' is not supported (mono8, bgr8, rgb8, bgra8, rgba8, bayer_*8, yuv422)");
  }
  const std::size_t row = static_cast<std::size_t>(msg.width) * static_cast<std::size_t>(channels);
  if (msg.width == 0 || msg.height == 0 || msg.step < row ||
      msg.data.size() < static_cast<std::size_t>(msg.step) * msg.height) {
    throw InputError(path, where,
                     "image data do not match its size (" + std::to_string(msg.width) + "x" +
                         std::to_string(msg.height) + ", step " + std::to_string(msg.step) + ", " +
                         std::to_string(msg.data.size()) + " bytes)");
  }
  const cv::Mat wrapped(static_cast<int>(msg.height), static_cast<int>(msg.width), CV_8UC(channels),
                        const_cast<std::uint8_t*>(msg.data.data()), msg.step);
  cv::Mat gray;
  if (code < 0) {
    gray = wrapped.clone();
  } else {
    cv::cvtColor(wrapped, gray, code);
  }
  return gray;
}

cv::Mat DecodeImage(const bag::Message& m, const std::string& path, const std::string& where) {
  if (*m.type == kCompressed) {
    const auto msg = bag::Decode<sensor_msgs::CompressedImage>(m, path);
    const std::string defect = EncodedImageDefect(msg.data.data(), msg.data.size());
    if (!defect.empty()) throw InputError(path, where, "compressed image: " + defect);
    cv::Mat gray;
    try {
      if (!msg.data.empty()) gray = cv::imdecode(msg.data, cv::IMREAD_GRAYSCALE);
    } catch (const cv::Exception&) {  // e.g. a damaged header declaring a huge image
      gray = cv::Mat();
    }
    if (gray.empty()) {
      throw InputError(path, where,
                       "compressed image ('" + bag::Printable(msg.format) + "') does not decode");
    }
    return gray;
  }
  return GrayOf(bag::Decode<sensor_msgs::Image>(m, path), path, where);
}

/// `camera_info` beside an image topic: /a/b/image_raw -> /a/b/camera_info, then /a/camera_info.
std::string SiblingInfo(const Connections& connections, const std::string& image_topic) {
  std::string base = image_topic;
  for (int up = 0; up < 3; ++up) {
    const std::size_t slash = base.find_last_of('/');
    if (slash == std::string::npos) {
      if (up == 0 && TypeOf(connections, "camera_info") == kCameraInfo) return "camera_info";
      return "";
    }
    base.resize(slash);
    const std::string candidate = base + "/camera_info";
    if (TypeOf(connections, candidate) == kCameraInfo) return candidate;
  }
  return "";
}

/// Whether the images are already rectified: BagTopics::images, or by image_proc's topic names
/// (image_rect, image_rect_color, ...) when "auto".
bool RectifiedImages(const BagTopics& topics) {
  if (topics.images != "auto") return topics.images == "rectified";
  const auto rect = [](const std::string& topic) {
    std::string name = topic;
    if (name.size() > 11 && name.compare(name.size() - 11, 11, "/compressed") == 0) {
      name.resize(name.size() - 11);
    }
    const std::size_t slash = name.find_last_of('/');
    return name.compare(slash == std::string::npos ? 0 : slash + 1, 10, "image_rect") == 0;
  };
  return rect(topics.left) && rect(topics.right);
}

struct Pair {
  std::int64_t left_ns = 0, right_ns = 0;
  double t_s = 0.0;
};

class BagDataset final : public Dataset {
 public:
  BagDataset(std::shared_ptr<const bag::Layout> layout, BagTopics topics, std::vector<Pair> pairs,
             detail::StereoSetup setup, std::optional<Trajectory> ground_truth, bool positions_only,
             std::vector<std::string> warnings)
      : layout_(std::move(layout)),
        path_(layout_->path),
        topics_(std::move(topics)),
        pairs_(std::move(pairs)),
        setup_(std::move(setup)),
        ground_truth_(std::move(ground_truth)),
        positions_only_(positions_only),
        warnings_(std::move(warnings)) {
    for (std::size_t i = 0; i < pairs_.size(); ++i) {
      left_frame_.emplace(pairs_[i].left_ns, i);
      right_frame_.emplace(pairs_[i].right_ns, i);
    }
  }

  std::string Kind() const override { return "rosbag"; }
  const std::string& Path() const override { return path_; }
  std::size_t Size() const override { return pairs_.size(); }
  double Stamp(std::size_t i) const override { return At(i).t_s; }
  const StereoCamera& Camera() const override { return setup_.camera; }
  const std::optional<Trajectory>& GroundTruth() const override { return ground_truth_; }
  bool GroundTruthPositionsOnly() const override { return positions_only_; }
  const std::vector<std::string>& Warnings() const override { return warnings_; }

  StereoFrame Frame(std::size_t i) const override {
    const Pair& pair = At(i);
    if (!stream_ || i < next_) {
      stream_ = std::make_unique<bag::MessageStream>(
          layout_, std::vector<std::string>{topics_.left, topics_.right});
      pending_[0].clear();
      pending_[1].clear();
    }
    next_ = i + 1;
    // Drop what belongs to earlier frames (skipped by the caller).
    for (auto& side : pending_) {
      for (auto it = side.begin(); it != side.end();) {
        it = it->second.frame < i ? side.erase(it) : std::next(it);
      }
    }
    bag::Message m;
    while (!(pending_[0].count(pair.left_ns) && pending_[1].count(pair.right_ns))) {
      if (!stream_->Next(&m)) {
        throw InputError(path_, "frame " + std::to_string(i),
                         "its images (stamp " + StampText(pair.left_ns) +
                             ") were not found reading the bag again");
      }
      const int side = *m.topic == topics_.left ? 0 : 1;
      const auto& frames = side == 0 ? left_frame_ : right_frame_;
      const auto f = frames.find(HeaderStampNs(m, path_));
      if (f == frames.end() || f->second < i) continue;  // unpaired, or a frame already given
      Pending& p = pending_[side][f->first];
      if (!p.bytes.empty()) continue;  // a repeated stamp: the first one is the frame
      p.frame = f->second;
      p.topic = *m.topic;
      p.type = *m.type;
      p.md5 = *m.md5;
      p.bytes.assign(m.data, m.data + m.size);
    }
    StereoFrame frame;
    frame.index = i;
    frame.t_s = pair.t_s;
    frame.left = Take(0, pair.left_ns);
    frame.right = Take(1, pair.right_ns);
    const auto& rect = setup_.rectification;
    if (rect) {
      cv::Mat left, right;
      cv::remap(frame.left, left, rect->left_map1, rect->left_map2, cv::INTER_LINEAR);
      cv::remap(frame.right, right, rect->right_map1, rect->right_map2, cv::INTER_LINEAR);
      frame.left = left;
      frame.right = right;
    }
    return frame;
  }

 private:
  struct Pending {
    std::size_t frame = 0;
    std::string topic, type, md5;
    std::vector<std::uint8_t> bytes;
  };

  const Pair& At(std::size_t i) const {
    FURROW_CHECK(i < pairs_.size(), "frame index out of range");
    return pairs_[i];
  }

  cv::Mat Take(int side, std::int64_t stamp) const {
    auto it = pending_[side].find(stamp);
    const Pending p = std::move(it->second);
    pending_[side].erase(it);
    bag::Message m;
    m.topic = &p.topic;
    m.type = &p.type;
    m.md5 = &p.md5;
    m.data = p.bytes.data();
    m.size = static_cast<std::uint32_t>(p.bytes.size());
    const std::string where = "topic " + p.topic + " stamp " + StampText(stamp);
    cv::Mat gray = DecodeImage(m, path_, where);
    const auto& rect = setup_.rectification;
    const cv::Size size =
        rect ? rect->raw_size : cv::Size(setup_.camera.width, setup_.camera.height);
    if (gray.size() != size) {
      throw InputError(path_, where,
                       "image is " + detail::SizeText(gray.size()) + ", the calibration says " +
                           detail::SizeText(size));
    }
    return gray;
  }

  std::shared_ptr<const bag::Layout> layout_;  ///< checked once, read again by Frame()
  std::string path_;
  BagTopics topics_;
  std::vector<Pair> pairs_;
  detail::StereoSetup setup_;
  std::optional<Trajectory> ground_truth_;
  bool positions_only_ = false;
  std::vector<std::string> warnings_;
  std::unordered_map<std::int64_t, std::size_t> left_frame_, right_frame_;
  // The stream Frame() reads from and the images that came before their partner: a cursor, so
  // Frame() is for one thread at a time.
  mutable std::unique_ptr<bag::MessageStream> stream_;
  mutable std::size_t next_ = 0;
  mutable std::map<std::int64_t, Pending> pending_[2];
};

/// Sorted, repeated stamps removed (counted in *repeated).
std::vector<std::int64_t> SortedUnique(std::vector<std::int64_t> v, std::size_t* repeated) {
  std::sort(v.begin(), v.end());
  const std::size_t before = v.size();
  v.erase(std::unique(v.begin(), v.end()), v.end());
  *repeated += before - v.size();
  return v;
}

std::vector<Pair> PairStamps(const std::vector<std::int64_t>& left,
                             const std::vector<std::int64_t>& right, std::int64_t max_dt_ns,
                             std::size_t* left_only, std::size_t* right_only) {
  std::vector<Pair> pairs;
  std::size_t a = 0, b = 0;
  while (a < left.size() && b < right.size()) {
    const std::int64_t d = left[a] - right[b];
    if (std::abs(d) <= max_dt_ns) {
      // The nearer of this right image and the next one, when both are in reach.
      if (b + 1 < right.size() && std::abs(left[a] - right[b + 1]) < std::abs(d) &&
          (a + 1 >= left.size() ||
           std::abs(left[a + 1] - right[b + 1]) >= std::abs(left[a] - right[b + 1]))) {
        ++b, ++*right_only;
        continue;
      }
      pairs.push_back({left[a], right[b], 0.0});
      ++a, ++b;
    } else if (d < 0) {
      ++a, ++*left_only;
    } else {
      ++b, ++*right_only;
    }
  }
  *left_only += left.size() - a;
  *right_only += right.size() - b;
  return pairs;
}

void RequireTopic(const std::string& path, const Connections& connections, const std::string& topic,
                  const std::string& role, std::initializer_list<const char*> types) {
  const std::string type = TypeOf(connections, topic);
  if (type.empty()) {
    throw InputError(path, "topic " + topic,
                     "not in the bag (" + role +
                         "; topics of that kind here: " + TopicsOfType(connections, types) + ")");
  }
  for (const char* t : types) {
    if (type == t) return;
  }
  std::string expected;
  for (const char* t : types)
    expected += (expected.empty() ? "" : " or ") + std::string(t);
  throw InputError(path, "topic " + topic, "holds " + type + ", expected " + expected);
}

}  // namespace

std::unique_ptr<Dataset> OpenBag(const std::string& path, const DatasetOptions& options) {
  BagTopics topics = options.bag;
  const auto layout = bag::CheckBag(path);
  const Connections connections = bag::Connections(layout);
  if (topics.left.empty() || topics.right.empty()) {
    throw InputError(path, "",
                     "a bag needs --left and --right image topics (image topics here: " +
                         TopicsOfType(connections, {kImage, kCompressed}) + ")");
  }
  if (topics.left == topics.right) {
    throw InputError(path, "topic " + topics.left, "given as both the left and the right images");
  }
  RequireTopic(path, connections, topics.left, "left images", {kImage, kCompressed});
  RequireTopic(path, connections, topics.right, "right images", {kImage, kCompressed});
  if (topics.images != "auto" && topics.images != "rectified" && topics.images != "raw") {
    throw InputError("--images", "",
                     "expected auto, rectified or raw, got '" + topics.images + "'");
  }
  if (topics.left_info.empty() != topics.right_info.empty()) {
    throw InputError(path, "", "give both --left-info and --right-info, or neither");
  }
  if (!topics.left_info.empty() && !options.calibration.empty()) {
    throw InputError(options.calibration, "",
                     "give either a calibration file or camera_info topics, not both");
  }
  if (topics.left_info.empty() && options.calibration.empty()) {
    topics.left_info = SiblingInfo(connections, topics.left);
    topics.right_info = SiblingInfo(connections, topics.right);
    if (topics.left_info.empty() || topics.right_info.empty() ||
        topics.left_info == topics.right_info) {
      throw InputError(path, "",
                       "no calibration: give --calib FILE or --left-info and --right-info "
                       "(CameraInfo topics here: " +
                           TopicsOfType(connections, {kCameraInfo}) + ")");
    }
  }
  if (!topics.left_info.empty()) {
    RequireTopic(path, connections, topics.left_info, "left camera_info", {kCameraInfo});
    RequireTopic(path, connections, topics.right_info, "right camera_info", {kCameraInfo});
  }
  std::optional<PoseTopicReader> gt;
  if (!topics.ground_truth.empty()) {
    const std::string type = TypeOf(connections, topics.ground_truth);
    if (type.empty()) {
      throw InputError(
          path, "topic " + topics.ground_truth,
          "not in the bag (ground truth; pose topics here: " + PoseTopicsOf(connections) + ")");
    }
    gt.emplace(path, topics.ground_truth, type, options.config.gnss_min_status);
  }

  // The pass at open: stamps, calibration, ground truth.
  std::vector<std::string> wanted{topics.left, topics.right};
  for (const std::string& t : {topics.left_info, topics.right_info, topics.ground_truth}) {
    if (!t.empty() && std::find(wanted.begin(), wanted.end(), t) == wanted.end()) {
      wanted.push_back(t);
    }
  }
  std::vector<std::int64_t> left, right;
  std::optional<sensor_msgs::CameraInfo> left_info, right_info;
  bag::MessageStream stream(layout, wanted);
  bag::Message m;
  while (stream.Next(&m)) {
    const std::string& topic = *m.topic;
    if (topic == topics.left) left.push_back(HeaderStampNs(m, path));
    if (topic == topics.right) right.push_back(HeaderStampNs(m, path));
    if (topic == topics.left_info && !left_info) {
      left_info = bag::Decode<sensor_msgs::CameraInfo>(m, path);
    }
    if (topic == topics.right_info && !right_info) {
      right_info = bag::Decode<sensor_msgs::CameraInfo>(m, path);
    }
    if (gt && topic == topics.ground_truth) gt->Add(m);
  }
  std::vector<std::string> warnings = stream.warnings();

  detail::StereoSetup setup;
  if (!options.calibration.empty()) {
    setup = detail::LoadCameraFile(options.calibration, options.config.rectify_alpha);
  } else {
    if (!left_info || !right_info) {
      throw InputError(path, "topic " + (left_info ? topics.right_info : topics.left_info),
                       "holds no CameraInfo message");
    }
    config::RosStereoCalibration calibration{bag::CalibrationOf(*left_info),
                                             bag::CalibrationOf(*right_info)};
    if (RectifiedImages(topics)) {
      // image_proc's convention: image_rect shares the raw camera's CameraInfo, whose P is the
      // rectified camera; K, D and R describe the raw image and do not apply.
      for (config::RosCameraCalibration* c : {&calibration.left, &calibration.right}) {
        if (c->P.size() == 12)
          c->K = {c->P[0], c->P[1], c->P[2], c->P[4], c->P[5], c->P[6], c->P[8], c->P[9], c->P[10]};
        c->D.assign(c->D.size(), 0.0);
        c->R = {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
        c->distortion_model = "plumb_bob";
      }
      warnings.push_back("the images are taken as rectified (" + topics.left + " says so): " +
                         "only the projection matrices P of the CameraInfo are used");
    }
    setup = detail::RectifyFromRos(calibration, path, "topic " + topics.left_info,
                                   "topic " + topics.right_info);
  }

  std::size_t repeated = 0, left_only = 0, right_only = 0;
  const std::vector<std::int64_t> left_sorted = SortedUnique(left, &repeated);
  const std::vector<std::int64_t> right_sorted = SortedUnique(right, &repeated);
  const auto max_dt_ns = static_cast<std::int64_t>(options.config.max_pair_dt_s * 1e9 + 0.5);
  std::vector<Pair> pairs =
      PairStamps(left_sorted, right_sorted, max_dt_ns, &left_only, &right_only);
  if (left.empty() || right.empty()) {
    throw InputError(path, "topic " + (left.empty() ? topics.left : topics.right),
                     "holds no image: empty sequence");
  }
  if (pairs.empty()) {
    throw InputError(path, "",
                     "no stereo pair: no left image (first stamp " + StampText(left_sorted[0]) +
                         ") has a right image (first stamp " + StampText(right_sorted[0]) +
                         ") within dataset.max_pair_dt_s");
  }
  if (left_only + right_only > 0) {
    warnings.push_back(std::to_string(left_only) + " left and " + std::to_string(right_only) +
                       " right image(s) have no partner within dataset.max_pair_dt_s (" +
                       std::to_string(options.config.max_pair_dt_s) + " s): skipped");
  }
  if (repeated > 0) {
    warnings.push_back(std::to_string(repeated) +
                       " image(s) repeat an earlier stamp of their topic: the first one is used");
  }
  std::vector<double> stamps;
  for (Pair& p : pairs) {
    p.t_s = bag::StampSeconds(static_cast<std::uint32_t>(p.left_ns / 1000000000),
                              static_cast<std::uint32_t>(p.left_ns % 1000000000));
    stamps.push_back(p.t_s);
  }

  std::optional<Trajectory> ground_truth;
  bool positions_only = false;
  if (gt) {
    PoseTopic poses = gt->Finish({});
    for (const std::string& w : poses.warnings)
      warnings.push_back(w);
    positions_only = poses.position_only;
    if (positions_only) {
      warnings.push_back("ground truth " + topics.ground_truth +
                         " is NavSatFix: positions only (east-north-up of the first fix); "
                         "rotation errors, RPE and KITTI drift are not computed, loops are "
                         "judged by their distance error");
    }
    const Pose T_x_crect = setup.T_c0_crect();
    for (StampedPose& s : poses.poses)
      s.pose = s.pose * T_x_crect;
    ground_truth = detail::InterpolateAt(poses.poses, stamps, options.config.bag_gt_max_dt_s);
    detail::WarnUncovered(topics.ground_truth, ground_truth->size(), stamps.size(), &warnings);
  } else if (!options.ground_truth.empty()) {
    ground_truth = detail::LoadGroundTruth(options.ground_truth, setup.T_c0_crect(), stamps,
                                           options.config.gt_max_dt_s, &warnings);
  }
  return std::make_unique<BagDataset>(layout, std::move(topics), std::move(pairs), std::move(setup),
                                      std::move(ground_truth), positions_only, std::move(warnings));
}

}  // namespace furrow::datasets
