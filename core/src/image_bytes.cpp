#include "furrow/core/image_bytes.hpp"

#include <algorithm>
#include <array>
#include <cstdint>

namespace furrow {
namespace {

using Bytes = const unsigned char*;

std::uint32_t Be32(Bytes p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         std::uint32_t{p[3]};
}

std::uint32_t Be16(Bytes p) {
  return (std::uint32_t{p[0]} << 8) | std::uint32_t{p[1]};
}

/// CRC-32 of PNG (ISO 3309, polynomial 0xEDB88320 reflected), over `n` bytes.
std::uint32_t Crc32(Bytes p, std::size_t n) {
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k)
        c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  std::uint32_t c = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < n; ++i)
    c = table[(c ^ p[i]) & 0xFFu] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

bool IsLetter(unsigned char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z');
}

std::string SizeDefect(const char* format, std::uint32_t w, std::uint32_t h) {
  if (w >= 1 && h >= 1 && w <= kMaxEncodedSidePx && h <= kMaxEncodedSidePx) return "";
  return std::string(format) + " image size " + std::to_string(w) + "x" + std::to_string(h) +
         " is not 1.." + std::to_string(kMaxEncodedSidePx) + " px a side";
}

std::string PngDefect(Bytes data, std::size_t size) {
  std::size_t pos = 8;
  int idat = 0;
  bool first = true;
  while (true) {
    if (size - pos < 12) {
      return "truncated PNG: no IEND chunk (" + std::to_string(size) + " bytes in all)";
    }
    const std::uint32_t length = Be32(data + pos);
    Bytes type = data + pos + 4;
    const std::string name(reinterpret_cast<const char*>(type), 4);
    if (!IsLetter(type[0]) || !IsLetter(type[1]) || !IsLetter(type[2]) || !IsLetter(type[3])) {
      return "damaged PNG: no chunk type at byte " + std::to_string(pos + 4);
    }
    if (length > 0x7FFFFFFFu || length > size - pos - 12) {
      return "truncated PNG: chunk " + name + " at byte " + std::to_string(pos) + " needs " +
             std::to_string(std::uint64_t{length} + 12) + " bytes, " + std::to_string(size - pos) +
             " left";
    }
    if (Crc32(type, length + 4) != Be32(type + 4 + length)) {
      return "damaged PNG: chunk " + name + " at byte " + std::to_string(pos) + " fails its CRC";
    }
    if (first) {
      if (name != "IHDR" || length != 13) return "damaged PNG: the first chunk is not IHDR";
      const std::string defect = SizeDefect("PNG", Be32(type + 4), Be32(type + 8));
      if (!defect.empty()) return defect;
      first = false;
    }
    if (name == "IDAT") ++idat;
    if (name == "IEND") return idat > 0 ? "" : "damaged PNG: no image data (IDAT)";
    pos += std::size_t{length} + 12;
  }
}

bool IsSof(unsigned char m) {
  return m >= 0xC0 && m <= 0xCF && m != 0xC4 && m != 0xC8 && m != 0xCC;
}

bool IsStandalone(unsigned char m) {
  return m == 0x01 || (m >= 0xD0 && m <= 0xD7);
}

std::string JpegDefect(Bytes data, std::size_t size) {
  const std::string truncated = "truncated JPEG: no end-of-image marker";
  std::size_t pos = 2;
  bool frame = false;
  while (true) {
    if (pos >= size) return truncated;
    if (data[pos] != 0xFF) return "damaged JPEG: no marker at byte " + std::to_string(pos);
    while (pos < size && data[pos] == 0xFF)
      ++pos;  // fill bytes
    if (pos >= size) return truncated;
    const unsigned char marker = data[pos++];
    if (marker == 0xD9) return frame ? "" : "damaged JPEG: no frame header (SOF)";
    if (IsStandalone(marker)) continue;
    if (size - pos < 2) return truncated;
    const std::uint32_t length = Be16(data + pos);
    if (length < 2 || length > size - pos) return truncated;
    if (IsSof(marker)) {
      if (length < 8) return "damaged JPEG: short frame header at byte " + std::to_string(pos);
      const std::string defect = SizeDefect("JPEG", Be16(data + pos + 5), Be16(data + pos + 3));
      if (!defect.empty()) return defect;
      frame = true;
    }
    pos += length;
    if (marker != 0xDA) continue;
    if (!frame) return "damaged JPEG: a scan before the frame header (SOF)";
    // Entropy-coded data up to the next marker: 0xFF followed by neither 0x00 nor a restart.
    while (pos + 1 < size && !(data[pos] == 0xFF && data[pos + 1] != 0x00 &&
                               !(data[pos + 1] >= 0xD0 && data[pos + 1] <= 0xD7))) {
      ++pos;
    }
    if (pos + 1 >= size) return truncated;
  }
}

}  // namespace

std::string EncodedImageDefect(const unsigned char* data, std::size_t size) {
  static constexpr unsigned char kPng[8] = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};
  if (size >= 8 && std::equal(kPng, kPng + 8, data)) return PngDefect(data, size);
  if (size >= 3 && data[0] == 0xFF && data[1] == 0xD8 && data[2] == 0xFF) {
    return JpegDefect(data, size);
  }
  return "";
}

}  // namespace furrow
