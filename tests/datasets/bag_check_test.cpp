// Damaged ROS1 bags: the checker in front of rosbag_storage. Small bags written with the rosbag
// API, then damaged at records found by the walk below (written here from the format, apart from
// the reader): each damage is an InputError naming the file and the byte, a bag cut short is read
// up to the cut or refused, and the valid bags still read. Also the message decoding on garbled
// serialised bytes.
#include <gtest/gtest.h>

#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/CompressedImage.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/NavSatFix.h>

#include <cstring>
#include <functional>
#include <random>

#include "bag/bag_stream.hpp"
#include "bag_bytes.hpp"
#include "dataset_fixtures.hpp"
#include "furrow/core/errors.hpp"
#include "furrow/datasets/dataset.hpp"
#include "furrow/datasets/rosbag.hpp"
#include "support/bag_writer.hpp"

namespace furrow::datasets::testing {
namespace {

DatasetOptions StereoTopics() {
  DatasetOptions o;
  o.bag.left = "/cam0/image_raw";
  o.bag.right = "/cam1/image_raw";
  o.bag.ground_truth = "/ground_truth/pose";
  return o;
}

/// Four frames in 8 KB chunks (several chunks, each with its index records).
TestBag FourFrames(const std::string& compression) {
  TestBag bag;
  const cv::Size size(48, 32);
  bag.camera = TestCamera(size);
  bag.compression = compression;
  bag.chunk_bytes = 8 * 1024;
  for (int i = 0; i < 4; ++i) {
    const std::int64_t t = 1000000000000LL + i * 100000000LL;
    bag.left.push_back({t, Texture(size, 2 * static_cast<std::uint64_t>(i) + 1)});
    bag.right.push_back({t, Texture(size, 2 * static_cast<std::uint64_t>(i) + 2)});
    bag.ground_truth.push_back({1000.0 + 0.1 * i, Pose()});
  }
  return bag;
}

/// Reads `path` as `bag info`, `bag trajectory` and `furrow run` would; InputError on damage.
std::size_t ReadAll(const std::string& path) {
  const BagInfo info = ReadBagInfo(path);
  const auto dataset = OpenDataset(path, StereoTopics());
  for (std::size_t i = 0; i < dataset->Size(); ++i)
    dataset->Frame(i);
  return info.messages + ReadPoseTopic(path, "/ground_truth/pose", 0).poses.size();
}

TEST(BagCheck, ValidBagsOfEveryCompressionStillRead) {
  TempDir dir;
  for (const char* compression : {"none", "lz4", "bz2"}) {
    const std::string path = dir / (std::string(compression) + ".bag");
    WriteTestBag(path, FourFrames(compression));
    const BagInfo info = ReadBagInfo(path);
    EXPECT_TRUE(info.indexed) << compression;
    EXPECT_TRUE(info.warnings.empty()) << compression;
    ASSERT_EQ(info.chunks.count(compression), 1u) << compression;
    EXPECT_GT(info.chunks.at(compression), 2u) << compression;
    EXPECT_EQ(OpenDataset(path, StereoTopics())->Size(), 4u) << compression;
    EXPECT_EQ(ReadAll(path), 4u * 5 + 4u) << compression;  // 2 images, 2 infos, 1 pose a frame
  }
}

struct Damage {
  const char* what;
  std::function<void(std::string*)> apply;
  std::vector<std::string> says;
};

TEST(BagCheck, EachDamageIsAnInputErrorNamingTheFileAndTheByte) {
  TempDir dir;
  WriteTestBag(dir / "valid.bag", FourFrames("none"));
  const std::string valid = Slurp(dir / "valid.bag");
  const std::vector<BagRecord> top = BagRecords(valid, 13, valid.size());
  const BagRecord& header = top[0];
  const BagRecord& chunk = FirstRecord(top, 0x05);
  const BagRecord& index = FirstRecord(top, 0x04);
  const BagRecord& info = FirstRecord(top, 0x06);
  const std::vector<BagRecord> inner =
      BagRecords(valid, chunk.data_at, chunk.data_at + chunk.data_len);
  const BagRecord& message = FirstRecord(inner, 0x02);
  const std::string at_chunk = "byte " + std::to_string(chunk.pos) + ":";
  const std::vector<Damage> damages = {
      {"header length beyond the file",
       [&](std::string* b) { PutU32(b, chunk.pos, static_cast<std::uint32_t>(b->size())); },
       {at_chunk, "runs past the end of the file", "before the index"}},
      {"header length over the cap",
       [&](std::string* b) { PutU32(b, chunk.pos, 0x7fffffff); },
       {at_chunk, "over the"}},
      {"field length beyond the header",
       [&](std::string* b) {
         PutU32(b, chunk.pos + 4, static_cast<std::uint32_t>(chunk.header_len));
       },
       {at_chunk, "runs past the header"}},
      {"missing op",
       [&](std::string* b) { (*b)[chunk.values.at("op") - 2] = 'q'; },
       {at_chunk, "without a one-byte op"}},
      {"unknown op",
       [&](std::string* b) { (*b)[index.values.at("op")] = 0x09; },
       {"byte " + std::to_string(index.pos) + ":", "unknown record op 0x09"}},
      {"index_pos not at a record",
       [&](std::string* b) { PutU64(b, header.values.at("index_pos"), chunk.pos + 3); },
       {"byte " + std::to_string(chunk.pos + 3) + ":", "not at a record boundary"}},
      {"index_pos at a chunk",
       [&](std::string* b) { PutU64(b, header.values.at("index_pos"), chunk.pos); },
       {at_chunk, "expected a connection"}},
      {"conn_count too large",
       [&](std::string* b) { PutU32(b, header.values.at("conn_count"), 99); },
       {"expected a connection", "the bag header says 99"}},
      {"chunk_pos elsewhere",
       [&](std::string* b) { PutU64(b, info.values.at("chunk_pos"), chunk.pos + 8); },
       {"byte " + std::to_string(info.pos) + ":", "is not a chunk"}},
      {"chunk info count",
       [&](std::string* b) { PutU32(b, info.values.at("count"), 1000); },
       {"byte " + std::to_string(info.pos) + ":", "expected 8 each"}},
      {"chunk size mismatch",
       [&](std::string* b) {
         PutU32(b, chunk.values.at("size"), static_cast<std::uint32_t>(chunk.data_len + 1));
       },
       {at_chunk, "declares"}},
      {"unknown compression",
       [&](std::string* b) { (*b)[chunk.values.at("compression")] = 'X'; },
       {at_chunk, "unknown compression 'Xone'"}},
      {"index entry elsewhere",
       [&](std::string* b) { PutU32(b, index.data_at + 8, U32At(*b, index.data_at + 8) + 1); },
       {"byte " + std::to_string(index.pos) + ":", "index entry 0 points at offset"}},
      {"index count",
       [&](std::string* b) { PutU32(b, index.values.at("count"), 0x40000000); },
       {"byte " + std::to_string(index.pos) + ":", "expected 12 each"}},
      {"message of no connection",
       [&](std::string* b) { PutU32(b, message.values.at("conn"), 77); },
       {"not at a message of connection"}},
      {"message time of 4 bytes",
       [&](std::string* b) { PutU32(b, message.pos + 4, 3); },
       {"byte " + std::to_string(message.pos) + ":", "in a chunk"}},
      {"inner record beyond the chunk",
       [&](std::string* b) { PutU32(b, message.data_at - 4, 1u << 30); },
       {"byte " + std::to_string(message.pos) + ":", "data length"}},
      {"message time of over a second of nanoseconds",
       [&](std::string* b) { PutU32(b, message.values.at("time") + 4, 1000000000u); },
       {"byte " + std::to_string(message.pos) + ":", "field time holds a second or more"}},
      {"index entry time of over a second of nanoseconds",
       [&](std::string* b) { PutU32(b, index.data_at + 4, 4000000000u); },
       {"byte " + std::to_string(index.pos) + ":", "index entry 0 holds a second or more"}},
      {"a second bag header",
       [&](std::string* b) { (*b)[index.values.at("op")] = 0x03; },
       {"a second bag header"}},
  };
  for (const Damage& d : damages) {
    std::string bytes = valid;
    d.apply(&bytes);
    const std::string path = dir / "damaged.bag";
    Spit(path, bytes);
    std::vector<std::string> says = d.says;
    says.push_back(path + ":byte ");
    EXPECT_TRUE(Contains(InputErrorOf([&] { ReadBagInfo(path); }), says)) << d.what;
    EXPECT_TRUE(Contains(InputErrorOf([&] { OpenDataset(path, StereoTopics()); }), says)) << d.what;
  }
}

TEST(BagCheck, TheMagicLineThenRandomBytesIsAnInputError) {
  TempDir dir;
  std::mt19937_64 rng(19);
  for (const std::size_t n : {0u, 1u, 7u, 8u, 100u, 5000u, 100000u}) {
    for (int seed = 0; seed < 8; ++seed) {
      std::string bytes = "#ROSBAG V2.0\n";
      for (std::size_t i = 0; i < n; ++i)
        bytes += static_cast<char>(rng() & 0xff);
      Spit(dir / "random.bag", bytes);
      const std::string message = InputErrorOf([&] { ReadBagInfo(dir / "random.bag"); });
      EXPECT_TRUE(Contains(message, {"random.bag:byte 13: "})) << n << " bytes: " << message;
    }
  }
}

TEST(BagCheck, ACutBagIsReadUpToTheCutOrRefused) {
  TempDir dir;
  WriteTestBag(dir / "valid.bag", FourFrames("lz4"));
  const std::string valid = Slurp(dir / "valid.bag");
  std::size_t read = 0, refused = 0;
  for (std::size_t keep = 0; keep < valid.size(); keep += 1 + keep / 7) {
    Spit(dir / "cut.bag", valid.substr(0, keep));
    try {
      const BagInfo info = ReadBagInfo(dir / "cut.bag");
      EXPECT_FALSE(info.indexed) << keep;
      ASSERT_EQ(info.warnings.size(), 2u) << keep;
      EXPECT_TRUE(Contains(info.warnings[0], {"index is missing or damaged", "cut short"}));
      EXPECT_TRUE(Contains(info.warnings[1], {"complete chunk(s) before it"}));
      ++read;
    } catch (const InputError& e) {
      EXPECT_TRUE(Contains(e.what(), {"cut.bag"})) << keep;
      ++refused;
    }
  }
  EXPECT_GT(read, 10u);
  EXPECT_GT(refused, 10u);  // within the first 13 bytes and the bag header
  Spit(dir / "cut.bag", valid.substr(0, 2000));
  EXPECT_TRUE(Contains(InputErrorOf([&] { ReadBagInfo(dir / "cut.bag"); }),
                       {"cut.bag:byte 13: the file ends inside the bag header"}));
}

/// Flipped bytes in compressed chunks: bz2 and roslz4 check sums, so nearly each is an
/// InputError at its chunk; the rest change nothing decompressed (unused bits) and read.
TEST(BagCheck, FlippedBytesInCompressedChunksAreInputErrors) {
  TempDir dir;
  std::mt19937_64 rng(7);
  for (const char* compression : {"lz4", "bz2"}) {
    WriteTestBag(dir / "valid.bag", FourFrames(compression));
    const std::string valid = Slurp(dir / "valid.bag");
    std::vector<BagRecord> chunks;
    for (const BagRecord& r : BagRecords(valid, 13, valid.size())) {
      if (r.op == 0x05) chunks.push_back(r);
    }
    int unseen = 0;
    for (int k = 0; k < 40; ++k) {
      std::string bytes = valid;
      const BagRecord& chunk = chunks[rng() % chunks.size()];
      const std::size_t at = chunk.data_at + rng() % chunk.data_len;
      bytes[at] = static_cast<char>(bytes[at] ^ (1 + rng() % 255));
      Spit(dir / "flipped.bag", bytes);
      try {
        EXPECT_EQ(ReadAll(dir / "flipped.bag"), 4u * 5 + 4u);
        ++unseen;
      } catch (const InputError& e) {
        EXPECT_TRUE(Contains(e.what(), {"flipped.bag:byte " + std::to_string(chunk.pos) +
                                        ": chunk: " + compression + " data"}))
            << compression << " byte " << at;
      }
    }
    EXPECT_LE(unseen, 2) << compression;
  }
}

template <class T>
std::vector<std::uint8_t> Serialised(const T& msg) {
  std::vector<std::uint8_t> bytes(ros::serialization::serializationLength(msg));
  ros::serialization::OStream s(bytes.data(), static_cast<std::uint32_t>(bytes.size()));
  ros::serialization::serialize(s, msg);
  return bytes;
}

/// Every cut of the bytes is an InputError; every u32 set to a huge count decodes or is one.
template <class T>
void GarbleAndDecode(const T& msg) {
  const std::vector<std::uint8_t> whole = Serialised(msg);
  const std::string topic = "/t", type = ros::message_traits::DataType<T>::value(),
                    md5 = ros::message_traits::MD5Sum<T>::value();
  bag::Message m;
  m.topic = &topic;
  m.type = &type;
  m.md5 = &md5;
  m.data = whole.data();
  m.size = static_cast<std::uint32_t>(whole.size());
  EXPECT_NO_THROW(bag::Decode<T>(m, "x.bag")) << type;
  for (std::uint32_t n = 0; n < whole.size(); ++n) {
    m.size = n;
    EXPECT_TRUE(Contains(InputErrorOf([&] { bag::Decode<T>(m, "x.bag"); }),
                         {"x.bag:topic /t: corrupt " + type}))
        << n;
  }
  std::vector<std::uint8_t> garbled;
  for (std::size_t at = 0; at + 4 <= whole.size(); ++at) {
    garbled = whole;
    std::memset(garbled.data() + at, 0xff, 4);
    m.data = garbled.data();
    m.size = static_cast<std::uint32_t>(garbled.size());
    try {
      bag::Decode<T>(m, "x.bag");
    } catch (const InputError&) {
    }
  }
}

TEST(BagCheck, ShortOrGarbledMessagesAreInputErrorsWithoutHugeAllocations) {
  sensor_msgs::Image image;
  image.header.frame_id = "cam0";
  image.height = 2, image.width = 3, image.step = 3, image.encoding = "mono8";
  image.data.assign(6, 7);
  GarbleAndDecode(image);
  sensor_msgs::CompressedImage compressed;
  compressed.format = "png";
  compressed.data.assign(10, 1);
  GarbleAndDecode(compressed);
  sensor_msgs::CameraInfo info;
  info.distortion_model = "plumb_bob";
  info.D.assign(5, 0.1);
  GarbleAndDecode(info);
  GarbleAndDecode(geometry_msgs::PoseStamped());
  nav_msgs::Odometry odometry;
  odometry.child_frame_id = "base";
  GarbleAndDecode(odometry);
  GarbleAndDecode(sensor_msgs::NavSatFix());
}

}  // namespace
}  // namespace furrow::datasets::testing
