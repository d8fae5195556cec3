// Format dispatch and whole-file reading for the vocabulary readers and writers.
#include "furrow/vocab/io.hpp"

#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>

#include "binary_io.hpp"
#include "furrow/core/atomic_file.hpp"
#include "furrow/core/errors.hpp"
#include "yaml_io.hpp"

namespace furrow::vocab {
namespace {

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::ifstream Open(const std::string& path, std::size_t* size) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw InputError(path, "", std::string("cannot open: ") + std::strerror(errno));
  const std::streamoff end = in.tellg();
  if (end < 0) throw InputError(path, "", "cannot read (is it a folder?)");
  in.seekg(0);
  *size = static_cast<std::size_t>(end);
  return in;
}

/// The whole file in one read (into huge-page memory: ORBvoc.txt is ~140 MB).
LargeVector<char> ReadAll(const std::string& path) {
  std::size_t size = 0;
  std::ifstream in = Open(path, &size);
  LargeVector<char> bytes(size);
  if (!in.read(bytes.data(), static_cast<std::streamsize>(size))) {
    throw InputError(path, "", "read failed");
  }
  return bytes;
}

Vocabulary ReadBinaryFile(const std::string& path) {
  struct File : ByteSource {
    File(std::ifstream in, const std::string& p) : stream(std::move(in)), name(p) {}
    void Read(void* dst, std::size_t n) override {
      if (!stream.read(static_cast<char*>(dst), static_cast<std::streamsize>(n))) {
        throw InputError(name, "", "read failed");
      }
    }
    std::ifstream stream;
    const std::string& name;
  };
  std::size_t size = 0;
  File file(Open(path, &size), path);
  return DecodeBinary(file, size, path);
}

}  // namespace

VocabFormat FormatFromPath(const std::string& path) {
  std::string lower(path);
  for (char& c : lower)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (EndsWith(lower, ".gz")) lower.resize(lower.size() - 3);
  if (EndsWith(lower, ".fvoc")) return VocabFormat::kBinary;
  if (EndsWith(lower, ".dbow3")) return VocabFormat::kDbow3;
  if (EndsWith(lower, ".txt")) return VocabFormat::kText;
  if (EndsWith(lower, ".yml") || EndsWith(lower, ".yaml") || EndsWith(lower, ".xml")) {
    return VocabFormat::kYaml;
  }
  throw InputError(path, "",
                   "unknown vocabulary format: expected .fvoc (binary), .txt (ORB-SLAM "
                   "text), .yml/.yml.gz/.xml (DBoW2, DBoW3) or .dbow3 (DBoW3 binary); say "
                   "which with --from or --format");
}

Vocabulary ReadVocabulary(const std::string& path) {
  return ReadVocabulary(path, FormatFromPath(path));
}

Vocabulary ReadVocabulary(const std::string& path, VocabFormat format) {
  switch (format) {
    case VocabFormat::kText: {
      const LargeVector<char> text = ReadAll(path);
      return ParseText(std::string_view(text.data(), text.size()), path);
    }
    case VocabFormat::kBinary:
      return ReadBinaryFile(path);
    case VocabFormat::kDbow3: {
      const LargeVector<char> bytes = ReadAll(path);
      return ParseDbow3(std::string_view(bytes.data(), bytes.size()), path);
    }
    case VocabFormat::kYaml:
      break;
  }
  return ParseYamlVocabulary(ReadAll(path), path);
}

void WriteVocabulary(const Vocabulary& voc, const std::string& path, VocabFormat format) {
  switch (format) {
    case VocabFormat::kText:
      WriteFileAtomic(path, FormatText(voc));
      return;
    case VocabFormat::kBinary:
      WriteFileAtomic(path, FormatBinary(voc));
      return;
    case VocabFormat::kDbow3:
      WriteFileAtomic(path, FormatDbow3(voc));
      return;
    case VocabFormat::kYaml:
      WriteYamlVocabulary(voc, path);
      return;
  }
}

}  // namespace furrow::vocab
