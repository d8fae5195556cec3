// furrow_fuzz_make_corpus FOLDER: writes the binary seeds of fuzz/corpus/ (FOLDER is
// fuzz/corpus) with furrow's own writers: a tiny vocabulary in every format, small images, small
// ROS1 bags (tests/support's writer) and a serialised CameraInfo pair. The text seeds beside them
// are written by hand. Built on request only (`ninja furrow_fuzz_make_corpus`).
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "furrow/vocab/io.hpp"

#ifdef FURROW_FUZZ_WITH_BAGS
#include <ros/serialization.h>
#include <sensor_msgs/CameraInfo.h>

#include "support/bag_writer.hpp"
#endif

namespace {

namespace fs = std::filesystem;

void Write(const fs::path& path, const std::string& bytes) {
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << bytes;
}

furrow::vocab::Descriptor Bytes01(std::uint8_t b0, std::uint8_t b1) {
  furrow::vocab::Descriptor d{};
  d[0] = std::uint64_t{b0} | (std::uint64_t{b1} << 8);
  return d;
}

/// k = 2, L = 2: two inner nodes with two leaves each, one shallow leaf.
furrow::vocab::Vocabulary TinyVocabulary() {
  furrow::vocab::VocabularyNodes t;
  t.params = {2, 2, furrow::vocab::Weighting::kTfIdf, furrow::vocab::Scoring::kL1};
  t.parent = {0, 0, 0, 1, 1};
  t.descriptor = {furrow::vocab::Descriptor{}, Bytes01(0x00, 0), Bytes01(0xff, 0xff),
                  Bytes01(0x00, 0), Bytes01(0x0f, 0)};
  t.weight = {0.0, 0.0, 0.5, 1.0, 2.0};
  return furrow::vocab::Vocabulary(std::move(t));
}

void WriteVocabularies(const fs::path& corpus) {
  using furrow::vocab::VocabFormat;
  const furrow::vocab::Vocabulary voc = TinyVocabulary();
  Write(corpus / "vocab_text" / "tiny.txt", furrow::vocab::FormatText(voc));
  Write(corpus / "vocab_binary" / "tiny.fvoc", furrow::vocab::FormatBinary(voc));
  Write(corpus / "vocab_dbow3" / "tiny.dbow3", furrow::vocab::FormatDbow3(voc));
  fs::create_directories(corpus / "vocab_yaml");
  fs::create_directories(corpus / "vocab_gzip");
  furrow::vocab::WriteVocabulary(voc, (corpus / "vocab_yaml" / "tiny.yml").string(),
                                 VocabFormat::kYaml);
  furrow::vocab::WriteVocabulary(voc, (corpus / "vocab_gzip" / "tiny.yml.gz").string(),
                                 VocabFormat::kYaml);
}

cv::Mat Pattern(int type) {
  cv::Mat image(16, 32, type);
  image.forEach<std::uint8_t>([](std::uint8_t& v, const int* rc) {
    v = static_cast<std::uint8_t>((rc[0] * 37 + rc[1] * 11) % 256);
  });
  return image;
}

std::string Encoded(const std::string& ext, const cv::Mat& image) {
  std::vector<std::uint8_t> bytes;
  cv::imencode(ext, image, bytes);
  return std::string(bytes.begin(), bytes.end());
}

void WriteImages(const fs::path& corpus) {
  const cv::Mat gray = Pattern(CV_8UC1);
  cv::Mat color;
  cv::merge(std::vector<cv::Mat>{gray, 255 - gray, gray / 2}, color);
  Write(corpus / "image" / "gray.png", Encoded(".png", gray));
  Write(corpus / "image" / "color.png", Encoded(".png", color));
  Write(corpus / "image" / "gray.jpg", Encoded(".jpg", gray));
  Write(corpus / "image" / "color.jpg", Encoded(".jpg", color));
  Write(corpus / "image" / "gray.pgm", Encoded(".pgm", gray));
  cv::Mat wide;
  gray.convertTo(wide, CV_16U, 257.0);
  Write(corpus / "image" / "gray16.png", Encoded(".png", wide));
}

#ifdef FURROW_FUZZ_WITH_BAGS
void WriteBags(const fs::path& corpus) {
  namespace t = furrow::datasets::testing;
  t::TestBag bag;
  bag.camera = {20.0, 20.0, 15.5, 7.5, 0.5, 32, 16};
  for (int i = 0; i < 2; ++i) {
    const std::int64_t ns = t::Ns(1000.0 + 0.1 * i);
    bag.left.push_back({ns, Pattern(CV_8UC1)});
    bag.right.push_back({ns, Pattern(CV_8UC1)});
    bag.ground_truth.push_back({1000.0 + 0.1 * i, furrow::Pose()});
  }
  bag.compression = "none";
  bag.chunk_bytes = 1024;
  fs::create_directories(corpus / "rosbag");
  t::WriteTestBag((corpus / "rosbag" / "stereo_none.bag").string(), bag);
  bag.compression = "lz4";
  bag.encoding = "png";
  bag.ground_truth.clear();
  t::WriteTestBag((corpus / "rosbag" / "stereo_lz4_png.bag").string(), bag);
  t::WriteFixBag((corpus / "rosbag" / "fix_odom.bag").string(),
                 {{1000.0, 55.0, 10.0, 20.0, 0}, {1000.5, 55.00001, 10.00001, 20.0, 1}});
}

std::string Serialised(const sensor_msgs::CameraInfo& info) {
  std::vector<std::uint8_t> bytes(ros::serialization::serializationLength(info));
  ros::serialization::OStream out(bytes.data(), static_cast<std::uint32_t>(bytes.size()));
  ros::serialization::serialize(out, info);
  return std::string(bytes.begin(), bytes.end());
}

/// u32 length of the left message, then the left and right CameraInfo (fuzz/camera_info.cpp).
void WriteCameraInfo(const fs::path& corpus) {
  sensor_msgs::CameraInfo left;
  left.width = 32;
  left.height = 16;
  left.distortion_model = "plumb_bob";
  left.D = {-0.1, 0.01, 0.0, 0.0, 0.0};
  left.K = {20.0, 0.0, 15.5, 0.0, 20.0, 7.5, 0.0, 0.0, 1.0};
  left.R = {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
  left.P = {20.0, 0.0, 15.5, 0.0, 0.0, 20.0, 7.5, 0.0, 0.0, 0.0, 1.0, 0.0};
  sensor_msgs::CameraInfo right = left;
  right.P[3] = -10.0;
  const std::string l = Serialised(left), r = Serialised(right);
  const std::uint32_t n = static_cast<std::uint32_t>(l.size());
  std::string bytes(sizeof(n), '\0');
  std::memcpy(bytes.data(), &n, sizeof(n));
  Write(corpus / "camera_info" / "plumb_bob.bin", bytes + l + r);
  left.D.clear();
  right.D.clear();
  const std::string l0 = Serialised(left), r0 = Serialised(right);
  const std::uint32_t n0 = static_cast<std::uint32_t>(l0.size());
  std::memcpy(bytes.data(), &n0, sizeof(n0));
  Write(corpus / "camera_info" / "rectified.bin", bytes + l0 + r0);
}
#endif

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: furrow_fuzz_make_corpus FOLDER (fuzz/corpus)\n");
    return 2;
  }
  const fs::path corpus = argv[1];
  WriteVocabularies(corpus);
  WriteImages(corpus);
#ifdef FURROW_FUZZ_WITH_BAGS
  WriteBags(corpus);
  WriteCameraInfo(corpus);
#endif
  return 0;
}
