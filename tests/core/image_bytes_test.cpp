// EncodedImageDefect: PNG and JPEG files encoded by OpenCV pass; truncated, bit-flipped and
// absurd ones are named before any decoder sees them (issue 19: a truncated PNG printed two
// "libpng error" lines before furrow's own).
#include "furrow/core/image_bytes.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

namespace furrow {
namespace {

std::vector<unsigned char> Encoded(const std::string& ext, std::vector<int> params = {}) {
  cv::Mat image(48, 64, CV_8U);
  cv::RNG(7).fill(image, cv::RNG::UNIFORM, 0, 255);
  std::vector<unsigned char> bytes;
  EXPECT_TRUE(cv::imencode(ext, image, bytes, params));
  return bytes;
}

std::string Defect(const std::vector<unsigned char>& b) {
  return EncodedImageDefect(b.data(), b.size());
}

TEST(EncodedImageDefect, AcceptsWhatOpenCvWrites) {
  EXPECT_EQ(Defect(Encoded(".png")), "");
  EXPECT_EQ(Defect(Encoded(".jpg")), "");
  EXPECT_EQ(Defect(Encoded(".jpg", {cv::IMWRITE_JPEG_PROGRESSIVE, 1})), "");
  EXPECT_EQ(Defect(Encoded(".jpg", {cv::IMWRITE_JPEG_RST_INTERVAL, 1})), "");
  EXPECT_EQ(Defect(Encoded(".pgm")), "");  // not checked: left to the decoder
  EXPECT_EQ(Defect({}), "");
}

TEST(EncodedImageDefect, NamesATruncatedFileAtEveryLength) {
  for (const char* ext : {".png", ".jpg"}) {
    const std::vector<unsigned char> whole = Encoded(ext);
    const std::string format = std::string(ext) == ".png" ? "PNG" : "JPEG";
    for (std::size_t n = 10; n + 1 < whole.size(); n += 7) {
      const std::vector<unsigned char> cut(whole.begin(), whole.begin() + n);
      EXPECT_NE(Defect(cut).find(format), std::string::npos) << ext << " cut at " << n;
    }
  }
  const std::vector<unsigned char> png = Encoded(".png");
  const std::string why = Defect({png.begin(), png.begin() + 60});
  EXPECT_EQ(why.rfind("truncated PNG: chunk ", 0), 0u) << why;
  EXPECT_NE(why.find(" at byte 33 needs "), std::string::npos) << why;
  EXPECT_EQ(Defect({png.begin(), png.begin() + 40}),
            "truncated PNG: no IEND chunk (40 bytes in all)");
}

TEST(EncodedImageDefect, CatchesAFlippedBitInAnyPngChunk) {
  const std::vector<unsigned char> whole = Encoded(".png");
  for (std::size_t i = 8; i < whole.size(); i += 5) {
    std::vector<unsigned char> bad = whole;
    bad[i] ^= 0x10;
    EXPECT_NE(Defect(bad), "") << "byte " << i;
  }
}

TEST(EncodedImageDefect, RefusesAbsurdSizes) {
  std::vector<unsigned char> png = Encoded(".png");
  // IHDR's width at bytes 16..19 set to 2^31 - 1 and its CRC (bytes 29..32) left: a CRC error.
  std::vector<unsigned char> huge = png;
  huge[16] = 0x7F;
  EXPECT_NE(Defect(huge).find("CRC"), std::string::npos);
  // A JPEG frame header of 0 rows.
  std::vector<unsigned char> jpg = Encoded(".jpg");
  for (std::size_t i = 2; i + 9 < jpg.size(); ++i) {
    if (jpg[i] == 0xFF && jpg[i + 1] == 0xC0) {
      jpg[i + 5] = jpg[i + 6] = 0;
      break;
    }
  }
  EXPECT_EQ(Defect(jpg), "JPEG image size 64x0 is not 1..20000 px a side");
}

}  // namespace
}  // namespace furrow
