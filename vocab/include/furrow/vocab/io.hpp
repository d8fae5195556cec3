// Vocabulary files (ALGORITHM.md 3.6): ORB-SLAM text (ORBvoc.txt), DBoW2 YAML/XML (.yml, .yml.gz
// through cv::FileStorage; DBoW3's YAML too), DBoW3's binary format (.dbow3, uncompressed; layout
// in vocab/src/dbow3_io.cpp) and furrow's binary format (.fvoc). Readers validate the whole tree
// and throw InputError(file, "line N" / key / "byte N", reason); writers are atomic.
//
// Binary format (.fvoc), version 1, little endian. A 64-byte header:
//   0 "FRWVOCAB" | 8 u64 checksum | 16 u32 version | 20 u32 k | 24 u32 L | 28 u32 scoring |
//   32 u32 weighting | 36 u32 nodes | 40 u32 words | 44 u32 0 | 48 u64 payload bytes | 56 u64 0
// then the payload: u32 parent per node (root 0; padded with zeros to 8 bytes), 32 descriptor
// bytes per node, f64 weight per word (words = leaves in node-id order). The checksum is
// Checksum64 of everything from byte 16 to the end of the file.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "furrow/core/enum_names.hpp"
#include "furrow/vocab/vocabulary.hpp"

namespace furrow::vocab {

enum class VocabFormat { kText, kYaml, kBinary, kDbow3 };
/// The formats' names on the command line (--from, --format).
inline constexpr EnumName<VocabFormat> kVocabFormatNames[] = {{VocabFormat::kText, "text"},
                                                              {VocabFormat::kYaml, "yaml"},
                                                              {VocabFormat::kBinary, "binary"},
                                                              {VocabFormat::kDbow3, "dbow3"}};

/// By extension: .txt text; .yml .yaml .xml (also .gz) YAML; .fvoc binary; .dbow3 DBoW3 binary.
/// Throws InputError.
VocabFormat FormatFromPath(const std::string& path);

Vocabulary ReadVocabulary(const std::string& path);  ///< format from the extension
Vocabulary ReadVocabulary(const std::string& path, VocabFormat format);
void WriteVocabulary(const Vocabulary& voc, const std::string& path, VocabFormat format);

/// In-memory forms; `name` is the file name used in error messages.
Vocabulary ParseText(std::string_view text, const std::string& name);
std::string FormatText(const Vocabulary& voc);
Vocabulary ParseBinary(std::string_view bytes, const std::string& name);
std::string FormatBinary(const Vocabulary& voc);
/// DBoW3's binary file; a QuickLZ-compressed one is an InputError saying so. The writer's file
/// is uncompressed, which DBoW3 reads.
Vocabulary ParseDbow3(std::string_view bytes, const std::string& name);
std::string FormatDbow3(const Vocabulary& voc);

/// The checksum written in the binary header: the same for a vocabulary whichever file it was
/// read from. Shown as 16 hex digits by ChecksumHex.
std::uint64_t VocabularyChecksum(const Vocabulary& voc);
std::string ChecksumHex(std::uint64_t checksum);
/// The hash itself: 64-bit words in 4 interleaved FNV-1a-style lanes (xor, multiply by the FNV
/// prime, xor-shift), lanes folded with byte-wise FNV-1a. `bytes` must be a multiple of 8.
std::uint64_t Checksum64(const void* data, std::size_t bytes);

}  // namespace furrow::vocab
