// The text formats of OpenCV's cv::FileStorage, read by furrow's own code (DBoW2 and DBoW3 save
// vocabularies in them): YAML, in the block and flow styles OpenCV and other writers use, and
// OpenCV's XML. Each is walked once as a stream of events, without building a tree, so that a
// vocabulary of a million nodes costs no more than its records. Bounded by the text: nesting is
// capped, every loop advances through the input, and a malformed file is an InputError naming
// its line. Not a general YAML implementation: anchors, aliases and block scalars (| >) are
// refused with a message saying so (no vocabulary writer uses them).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace furrow::vocab {

/// What a document holds, in order. Keys come before their value inside a map; a value is a
/// scalar or a nested map or sequence, closed by End. `line` is where the event's text starts.
/// A string_view is valid only during the call.
class StorageEvents {
 public:
  virtual ~StorageEvents() = default;
  virtual void BeginMap(std::size_t line) = 0;
  virtual void BeginSeq(std::size_t line) = 0;
  virtual void Key(std::string_view key, std::size_t line) = 0;
  virtual void Scalar(std::string_view value, std::size_t line) = 0;
  virtual void End(std::size_t line) = 0;
};

/// Deepest nesting of maps and sequences a document may have.
inline constexpr int kMaxStorageDepth = 64;

/// Parses YAML `text` (of file `name`, for messages) into `events`. A document that is empty
/// gives no events.
void ParseYamlEvents(std::string_view text, const std::string& name, StorageEvents* events);

/// Parses OpenCV's XML (`<opencv_storage>` holding elements; an element whose children are all
/// `<_>` is a sequence, one with other children a map, one with text only a scalar).
void ParseXmlEvents(std::string_view text, const std::string& name, StorageEvents* events);

}  // namespace furrow::vocab
