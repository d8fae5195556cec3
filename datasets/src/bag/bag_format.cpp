// bag_format.hpp: record headers, records in a buffer, chunk decompression (bz2, lz4).
#include "bag_format.hpp"

#include <bzlib.h>
#include <roslz4/lz4s.h>

#include <algorithm>
#include <cstdio>

namespace furrow::datasets::bag {
namespace {

/// LZ4 writes at most 255 bytes of output per input byte (a length byte of 255); the roslz4 frame
/// adds a header and checksums.
constexpr std::size_t kLz4MaxRatio = 256, kLz4FrameBytes = 4096;

bool DecompressBz2(const char* data, std::size_t n, std::uint32_t size, std::vector<char>* out,
                   std::string* why) {
  bz_stream s{};
  if (BZ2_bzDecompressInit(&s, 0, 0) != BZ_OK) {
    *why = "bz2 decompression could not start";
    return false;
  }
  s.next_in = const_cast<char*>(data);
  s.avail_in = static_cast<unsigned int>(n);
  // The buffer grows with what the data really decompress to, up to one byte over `size` (to
  // tell "more than declared" apart), so a damaged size allocates nothing.
  const std::size_t limit = static_cast<std::size_t>(size) + 1;
  out->resize(std::min(limit, std::max<std::size_t>(4 * n, 1u << 16)));
  std::size_t produced = 0;
  int rc = BZ_OK;
  while (rc == BZ_OK) {
    if (produced == out->size()) {
      if (out->size() == limit) break;
      out->resize(std::min(limit, 2 * out->size()));
    }
    s.next_out = out->data() + produced;
    s.avail_out = static_cast<unsigned int>(out->size() - produced);
    const unsigned int in_before = s.avail_in, out_before = s.avail_out;
    rc = BZ2_bzDecompress(&s);
    produced = out->size() - s.avail_out;
    if (rc == BZ_OK && s.avail_in == in_before && s.avail_out == out_before) break;  // stalled
  }
  BZ2_bzDecompressEnd(&s);
  if (rc != BZ_STREAM_END) {
    *why = produced == limit
               ? "bz2 data decompress to more than the declared " + std::to_string(size) + " bytes"
               : "bz2 data do not decompress (corrupt or cut short)";
    return false;
  }
  if (produced != size) {
    *why = "bz2 data decompress to " + std::to_string(produced) + " bytes, the chunk declares " +
           std::to_string(size);
    return false;
  }
  out->resize(size);
  return true;
}

bool DecompressLz4(const char* data, std::size_t n, std::uint32_t size, std::vector<char>* out,
                   std::string* why) {
  if (size > kLz4MaxRatio * n + kLz4FrameBytes) {
    *why = "declared size " + std::to_string(size) + " is more than " + std::to_string(n) +
           " bytes of lz4 data can hold";
    return false;
  }
  out->resize(static_cast<std::size_t>(size) + 1);  // room for one byte more tells "too long"
  unsigned int out_size = size + 1;
  const int rc = roslz4_buffToBuffDecompress(const_cast<char*>(data), static_cast<unsigned int>(n),
                                             out->data(), &out_size);
  if (rc != ROSLZ4_OK || out_size != size) {
    *why = rc != ROSLZ4_OK ? "lz4 data do not decompress (corrupt or cut short)"
                           : "lz4 data decompress to " + std::to_string(out_size) +
                                 " bytes, the chunk declares " + std::to_string(size);
    return false;
  }
  out->resize(size);
  return true;
}

}  // namespace

std::string Printable(std::string_view text) {
  std::string out;
  for (const char c : text.substr(0, 40)) {
    if (c >= 0x20 && c < 0x7f) {
      out += c;
    } else {
      char hex[8];
      std::snprintf(hex, sizeof(hex), "\\x%02x",
                    static_cast<unsigned>(static_cast<std::uint8_t>(c)));
      out += hex;
    }
  }
  return text.size() > 40 ? out + "..." : out;
}

bool Fields::Parse(const char* p, std::size_t n) {
  fields_.clear();
  std::size_t at = 0;
  while (at < n) {
    if (n - at < 4) {
      why_ = "header ends inside a field length (offset " + std::to_string(at) + ")";
      return false;
    }
    const std::uint32_t len = ReadU32(p + at);
    at += 4;
    if (len > n - at) {
      why_ = "header field of " + std::to_string(len) + " bytes at offset " +
             std::to_string(at - 4) + " runs past the header's " + std::to_string(n) + " bytes";
      return false;
    }
    const std::string_view field(p + at, len);
    const std::size_t eq = field.find('=');
    if (eq == std::string_view::npos || eq == 0) {
      why_ = "header field at offset " + std::to_string(at - 4) + " is not name=value";
      return false;
    }
    fields_.emplace_back(field.substr(0, eq), field.substr(eq + 1));
    at += len;
  }
  return true;
}

const std::string_view* Fields::Find(std::string_view name) const {
  for (const auto& [key, value] : fields_) {
    if (key == name) return &value;
  }
  return nullptr;
}

int Fields::Op() const {
  const std::string_view* op = Find("op");
  return op == nullptr || op->size() != 1 ? -1 : static_cast<std::uint8_t>((*op)[0]);
}

bool RecordAt(const char* p, std::size_t n, std::size_t at, RecordView* r, std::string* why) {
  if (at > n || n - at < 4) {
    *why = "record length cut off";
    return false;
  }
  r->header_len = ReadU32(p + at);
  r->header_at = at + 4;
  if (r->header_len > kMaxHeaderBytes || r->header_len > n - r->header_at ||
      n - r->header_at - r->header_len < 4) {
    *why = "header length " + std::to_string(r->header_len) + " runs past the end";
    return false;
  }
  r->data_len = ReadU32(p + r->header_at + r->header_len);
  r->data_at = r->header_at + r->header_len + 4;
  if (r->data_len > n - r->data_at) {
    *why = "data length " + std::to_string(r->data_len) + " runs past the end";
    return false;
  }
  r->end = r->data_at + r->data_len;
  return true;
}

bool DecompressChunk(const std::string& compression, const char* data, std::size_t n,
                     std::uint32_t size, std::vector<char>* out, std::string* why) {
  if (size > kMaxChunkBytes) {
    *why = "declared size " + std::to_string(size) + " is over the " +
           std::to_string(kMaxChunkBytes) + "-byte cap";
    return false;
  }
  if (compression == "none") {
    if (n != size) {
      *why = "uncompressed chunk holds " + std::to_string(n) + " bytes, declares " +
             std::to_string(size);
      return false;
    }
    out->assign(data, data + n);
    return true;
  }
  if (compression == "bz2") return DecompressBz2(data, n, size, out, why);
  if (compression == "lz4") return DecompressLz4(data, n, size, out, why);
  *why = "unknown compression '" + Printable(compression) + "' (none, bz2 or lz4)";
  return false;
}

}  // namespace furrow::datasets::bag
