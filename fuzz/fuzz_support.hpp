// Helpers of the fuzz targets (fuzz/*.cpp, README "Fuzzing"): a per-process temporary folder for
// parsers that only take a path, and inputs that hold several files. Not part of any library.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace furrow::fuzz {

/// The fuzz input as bytes.
inline std::string_view Input(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// A folder of this process, <base>/furrow-fuzz-<tag>-<pid> (base: /dev/shm when present, see
/// fuzz_support.cpp), created on construction and removed
/// with its contents on destruction. A target keeps one for the whole run (a function-local
/// static), so that each input costs one file write, not a folder.
class TempFolder {
 public:
  explicit TempFolder(const std::string& tag);
  ~TempFolder();
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;

  const std::filesystem::path& path() const { return path_; }
  /// Writes `bytes` to `relative` (folders created as needed), replacing it; returns its path.
  /// Aborts when the file cannot be written: the harness, not the input, is at fault.
  std::string Write(const std::string& relative, std::string_view bytes) const;

 private:
  std::filesystem::path path_;
};

/// The line that separates the files of an input holding several of them.
inline constexpr std::string_view kPartSeparator = "\n=====\n";
/// Splits `input` at kPartSeparator into at most `count` parts (the last takes the rest); parts
/// the input does not have are empty and flagged false in `present`.
std::vector<std::string_view> SplitParts(std::string_view input, std::size_t count,
                                         std::vector<bool>* present = nullptr);

}  // namespace furrow::fuzz
