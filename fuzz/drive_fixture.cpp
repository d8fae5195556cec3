#include "drive_fixture.hpp"

#include <opencv2/imgcodecs.hpp>

namespace furrow::fuzz {
namespace {

std::string Png() {
  cv::Mat image(16, 32, CV_8UC1);
  for (int r = 0; r < image.rows; ++r) {
    for (int c = 0; c < image.cols; ++c)
      image.at<std::uint8_t>(r, c) = static_cast<std::uint8_t>((r * 37 + c * 11) % 256);
  }
  std::vector<std::uint8_t> bytes;
  cv::imencode(".png", image, bytes);
  return std::string(bytes.begin(), bytes.end());
}

constexpr char kRawStamps[] =
    "2011-09-26 13:02:25.964389445\n"
    "2011-09-26 13:02:26.067700456\n";

}  // namespace

const char kKittiRawCalib[] =
    "calib_time: 09-Jan-2012 13:57:47\n"
    "corner_dist: 9.950000e-02\n"
    "S_00: 3.200000e+01 1.600000e+01\n"
    "K_00: 2.262e+01 0 1.586e+01 0 2.254e+01 5.36e+00 0 0 1\n"
    "D_00: -3.728755e-01 2.037299e-01 2.219027e-03 1.383707e-03 -7.233722e-02\n"
    "R_00: 1 0 0 0 1 0 0 0 1\n"
    "T_00: 0 0 0\n"
    "S_rect_00: 3.000000e+01 1.400000e+01\n"
    "R_rect_00: 9.999239e-01 9.837760e-03 -7.445048e-03 -9.869795e-03 9.999421e-01 "
    "-4.278459e-03 7.402527e-03 4.351614e-03 9.999631e-01\n"
    "P_rect_00: 1.658e+01 0 1.401e+01 0 0 1.658e+01 3.97e+00 0 0 0 1 0\n"
    "S_01: 3.200000e+01 1.600000e+01\n"
    "K_01: 2.275e+01 0 1.614e+01 0 2.271e+01 5.64e+00 0 0 1\n"
    "D_01: -3.644661e-01 1.790019e-01 1.148107e-03 -6.298563e-04 -5.314062e-02\n"
    "R_01: 9.993513e-01 1.860866e-02 -3.083487e-02 -1.887662e-02 9.997863e-01 -8.421873e-03 "
    "3.067156e-02 8.998467e-03 9.994890e-01\n"
    "T_01: -5.370000e-01 4.822061e-03 -1.252488e-02\n"
    "S_rect_01: 3.000000e+01 1.400000e+01\n"
    "R_rect_01: 9.996878e-01 -8.976826e-03 2.331651e-02 8.876121e-03 9.999508e-01 "
    "4.418952e-03 -2.335503e-02 -4.210612e-03 9.997184e-01\n"
    "P_rect_01: 1.658e+01 0 1.401e+01 -8.906e+00 0 1.658e+01 3.97e+00 0 0 0 1 0\n";

const char kOxtsRecord0[] =
    "49.011212804408 8.4228850417969 112.83492279053 0.022447 1e-05 -1.2219096732051 "
    "-3.3256321640686 1.1384311814592 3.5147680214713 0.037625160413037 -0.03878884255623\n";
const char kOxtsRecord1[] =
    "49.011200000000 8.4228700000000 112.83500000000 0.022400 1e-05 -1.2220000000000 "
    "-3.3256321640686 1.1384311814592 3.5147680214713 0.037625160413037 -0.03878884255623\n";
const char kOxtsStamps[] =
    "2011-09-26 13:02:25.951199337\n"
    "2011-09-26 13:02:26.061248780\n";

void WriteKittiSequence(const TempFolder& folder) {
  const std::string png = Png();
  for (const char* side : {"image_0", "image_1"}) {
    folder.Write(std::string(side) + "/000000.png", png);
    folder.Write(std::string(side) + "/000001.png", png);
  }
  folder.Write("times.txt", "0.000000e+00\n1.036023e-01\n");
}

void WriteKittiRawDrive(const TempFolder& folder) {
  const std::string png = Png();
  for (const char* side : {"image_00", "image_01"}) {
    folder.Write(std::string(side) + "/data/0000000000.png", png);
    folder.Write(std::string(side) + "/data/0000000001.png", png);
    folder.Write(std::string(side) + "/timestamps.txt", kRawStamps);
  }
  folder.Write("calib_cam_to_cam.txt", kKittiRawCalib);
  folder.Write("calib_imu_to_velo.txt",
               "calib_time: 25-May-2012 16:47:16\n"
               "R: 9.999976e-01 7.553071e-04 -2.035826e-03 -7.854027e-04 9.998898e-01 "
               "-1.482298e-02 2.024406e-03 1.482454e-02 9.998881e-01\n"
               "T: -8.086759e-01 3.195559e-01 -7.997231e-01\n");
  folder.Write("calib_velo_to_cam.txt",
               "calib_time: 15-Mar-2012 11:37:16\n"
               "R: 7.533745e-03 -9.999714e-01 -6.166020e-04 1.480249e-02 7.280733e-04 "
               "-9.998902e-01 9.998621e-01 7.523790e-03 1.480755e-02\n"
               "T: -4.069766e-03 -7.631618e-02 -2.717806e-01\n");
  folder.Write("oxts/data/0000000000.txt", kOxtsRecord0);
  folder.Write("oxts/data/0000000001.txt", kOxtsRecord1);
  folder.Write("oxts/timestamps.txt", kOxtsStamps);
}

}  // namespace furrow::fuzz
