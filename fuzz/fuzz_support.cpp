#include "fuzz_support.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>

namespace furrow::fuzz {

namespace fs = std::filesystem;

namespace {

/// Where the per-input files go: /dev/shm (tmpfs) when there is one. On ext4, a file truncated
/// and written again is flushed to the disk on close (auto_da_alloc), which made the file-based
/// targets five times slower in /tmp. FURROW_FUZZ_TMPDIR overrides.
fs::path TempBase() {
  if (const char* dir = std::getenv("FURROW_FUZZ_TMPDIR"); dir != nullptr && *dir != '\0') {
    return dir;
  }
  std::error_code ec;
  if (fs::is_directory("/dev/shm", ec) && ::access("/dev/shm", W_OK) == 0) return "/dev/shm";
  return fs::temp_directory_path();
}

}  // namespace

TempFolder::TempFolder(const std::string& tag)
    : path_(TempBase() /
            ("furrow-fuzz-" + tag + "-" + std::to_string(static_cast<long>(getpid())))) {
  std::error_code ec;
  fs::create_directories(path_, ec);
  if (ec) {
    std::fprintf(stderr, "fuzz: cannot create %s: %s\n", path_.c_str(), ec.message().c_str());
    std::abort();
  }
}

TempFolder::~TempFolder() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

std::string TempFolder::Write(const std::string& relative, std::string_view bytes) const {
  const fs::path file = path_ / relative;
  std::error_code ec;
  fs::create_directories(file.parent_path(), ec);
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) {
    std::fprintf(stderr, "fuzz: cannot write %s\n", file.c_str());
    std::abort();
  }
  return file.string();
}

std::vector<std::string_view> SplitParts(std::string_view input, std::size_t count,
                                         std::vector<bool>* present) {
  std::vector<std::string_view> parts(count);
  std::vector<bool> have(count, false);
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t end = i + 1 == count ? std::string_view::npos : input.find(kPartSeparator);
    parts[i] = input.substr(0, end);
    have[i] = true;
    if (end == std::string_view::npos) break;
    input.remove_prefix(end + kPartSeparator.size());
  }
  if (present) *present = have;
  return parts;
}

}  // namespace furrow::fuzz
