#include "common.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "furrow/core/errors.hpp"
#include "furrow/core/image_bytes.hpp"
#include "furrow/datasets/dataset.hpp"
#include "furrow/datasets/trajectory_io.hpp"

namespace furrow::datasets::detail {
namespace fs = std::filesystem;

namespace {

bool IsImageName(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".pgm";
}

constexpr std::uintmax_t kMaxImageFileBytes = std::uintmax_t{1} << 30;

cv::Mat ReadGray(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw InputError(path, "", "image file does not exist");
  // Read here and checked before decoding: a damaged PNG or JPEG is one line of ours, never
  // libpng's or libjpeg's own lines on stderr (core/image_bytes.hpp).
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw InputError(path, "", "cannot read the image: " + ec.message());
  if (size > kMaxImageFileBytes) {
    throw InputError(path, "", "image file of " + std::to_string(size) + " bytes is too large");
  }
  std::vector<unsigned char> bytes(static_cast<std::size_t>(size));
  std::ifstream in(path, std::ios::binary);
  if (!in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size))) {
    throw InputError(path, "", "cannot read the image");
  }
  if (bytes.empty()) throw InputError(path, "", "unreadable or empty image (0 bytes)");
  const std::string defect = EncodedImageDefect(bytes.data(), bytes.size());
  if (!defect.empty()) throw InputError(path, "", defect);
  cv::Mat image;
  try {
    image = cv::imdecode(bytes, cv::IMREAD_GRAYSCALE | cv::IMREAD_IGNORE_ORIENTATION);
  } catch (const cv::Exception& e) {  // e.g. a header whose size exceeds OpenCV's limits
    throw InputError(path, "", "unreadable image: " + e.err);
  }
  if (image.empty()) throw InputError(path, "", "unreadable or empty image");
  return image;
}

}  // namespace

void RequireFrames(const std::vector<FrameFiles>& frames, const std::string& where) {
  if (frames.empty()) throw InputError(where, "", "empty sequence: no stereo frames found");
}

std::vector<double> StampsOf(const std::vector<FrameFiles>& frames) {
  std::vector<double> stamps;
  for (const FrameFiles& f : frames)
    stamps.push_back(f.t_s);
  return stamps;
}

void RequireFolder(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path, "", what + " does not exist");
  if (!fs::is_directory(path, ec)) throw InputError(path, "", what + " is not a folder");
}

void RequireFile(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path, "", what + " does not exist");
  if (!fs::is_regular_file(path, ec)) throw InputError(path, "", what + " is not a file");
}

std::vector<std::string> ListImages(const std::string& folder) {
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    if (entry.is_regular_file() && IsImageName(entry.path())) files.push_back(entry.path());
  }
  if (ec) throw InputError(folder, "", "cannot list folder: " + ec.message());
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<FrameFiles> PairByName(const std::vector<std::string>& left,
                                   const std::vector<std::string>& right,
                                   const std::string& left_folder,
                                   const std::string& right_folder) {
  if (left.size() != right.size()) {
    throw InputError(right_folder, "",
                     "holds " + std::to_string(right.size()) + " images but " + left_folder +
                         " holds " + std::to_string(left.size()) +
                         ": left and right counts must match");
  }
  std::vector<FrameFiles> frames;
  for (std::size_t i = 0; i < left.size(); ++i) {
    const std::string name = fs::path(left[i]).filename();
    if (fs::path(right[i]).filename() != name) {
      throw InputError(left[i], "", "has no right image of the same name in " + right_folder);
    }
    frames.push_back({0.0, left[i], right[i]});
  }
  return frames;
}

void AssignStamps(const std::string& times_path, std::vector<FrameFiles>* frames) {
  RequireFile(times_path, "times file");
  const std::vector<double> times = ReadTimes(times_path);
  if (times.size() != frames->size()) {
    throw InputError(times_path, "",
                     "holds " + std::to_string(times.size()) + " stamps for " +
                         std::to_string(frames->size()) + " image pairs");
  }
  for (std::size_t i = 0; i < times.size(); ++i)
    (*frames)[i].t_s = times[i];
}

cv::Mat LoadGray(const std::string& path, const cv::Size& expected) {
  cv::Mat image = ReadGray(path);
  if (image.size() != expected) {
    throw ImageSizeMismatch(
        path, "",
        "image is " + SizeText(image.size()) + " but the calibration says " + SizeText(expected));
  }
  return image;
}

cv::Size ImageSize(const std::string& path) {
  return ReadGray(path).size();
}

std::string SizeText(const cv::Size& size) {
  return std::to_string(size.width) + "x" + std::to_string(size.height);
}

}  // namespace furrow::datasets::detail
