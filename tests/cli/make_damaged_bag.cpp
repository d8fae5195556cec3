// Damaged ROS1 bags for the process tests of `furrow bag` (tests/cli/bag_damage_tests.cmake):
//   furrow_make_damaged_bag random OUT.bag BYTES SEED   the magic line, then seeded random bytes
//   furrow_make_damaged_bag flip SRC.bag OUT.bag OFFSET...   SRC with each byte at OFFSET inverted
// A missing SRC prints "SKIP: ..." (the test is skipped, not failed).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace {

int Write(const char* path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) {
    std::fprintf(stderr, "%s: cannot write\n", path);
    return 1;
  }
  return 0;
}

int Random(const char* out, std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::string bytes = "#ROSBAG V2.0\n";
  for (std::size_t i = 0; i < n; ++i)
    bytes += static_cast<char>(rng() & 0xff);
  return Write(out, bytes);
}

int Flip(const char* src, const char* out, int count, char** offsets) {
  if (!std::filesystem::exists(src)) {
    std::printf("SKIP: %s is absent\n", src);
    return 0;
  }
  std::string bytes(std::filesystem::file_size(src), '\0');
  std::ifstream(src, std::ios::binary)
      .read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  for (int i = 0; i < count; ++i) {
    const std::size_t at = std::strtoull(offsets[i], nullptr, 10);
    if (at >= bytes.size()) {
      std::fprintf(stderr, "offset %zu is past the end of %s\n", at, src);
      return 1;
    }
    bytes[at] = static_cast<char>(~bytes[at]);
  }
  return Write(out, bytes);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "random" && argc == 5) {
    return Random(argv[2], std::strtoull(argv[3], nullptr, 10),
                  std::strtoull(argv[4], nullptr, 10));
  }
  if (mode == "flip" && argc >= 5) return Flip(argv[2], argv[3], argc - 4, argv + 4);
  std::fprintf(stderr,
               "usage: furrow_make_damaged_bag random OUT.bag BYTES SEED\n"
               "       furrow_make_damaged_bag flip SRC.bag OUT.bag OFFSET...\n");
  return 2;
}
