// A structural check of an encoded image before a decoder sees it. libpng and libjpeg print
// their own lines to stderr on damaged files (and a truncated PNG gave two "libpng error" lines
// before furrow's); a file that fails here is reported in one line and never decoded.
//   PNG: the signature, every chunk's length within the file and its CRC-32, IHDR first (13
//        bytes, a size of 1..kMaxEncodedSidePx a side), at least one IDAT, IEND.
//   JPEG: SOI, every marker segment's length within the file, a frame header (SOF) with a size
//        of 1..kMaxEncodedSidePx a side before the first scan, and the end-of-image marker.
// Other formats (PGM, BMP, TIFF, ...) are left to the decoder.
#pragma once

#include <cstddef>
#include <string>

namespace furrow {

constexpr int kMaxEncodedSidePx = 20000;

/// Empty when `data` passes the check above (or is not PNG or JPEG), else the reason, e.g.
/// "truncated PNG: chunk IDAT at byte 33 needs 8192 bytes, 1203 left".
std::string EncodedImageDefect(const unsigned char* data, std::size_t size);

}  // namespace furrow
