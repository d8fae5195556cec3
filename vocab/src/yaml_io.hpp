// DBoW2 YAML/XML vocabularies (kept out of the public headers): read by furrow's own parser,
// written through cv::FileStorage.
#pragma once

#include <string>
#include <string_view>

#include "furrow/vocab/large_vector.hpp"
#include "furrow/vocab/vocabulary.hpp"

namespace furrow::vocab {

/// A DBoW2/DBoW3 vocabulary from the bytes of a YAML or OpenCV XML file, gzip-compressed or not
/// (detected from the bytes; the compressed bytes are freed once inflated); `path` names it in
/// errors.
Vocabulary ParseYamlVocabulary(LargeVector<char> file, const std::string& path);
void WriteYamlVocabulary(const Vocabulary& voc, const std::string& path);

}  // namespace furrow::vocab
