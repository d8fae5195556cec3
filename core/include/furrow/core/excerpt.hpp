// Excerpts of input for error lines. An error that quotes what a file holds (a token, a field, a
// line) quotes it through Excerpt: whatever the file is (binary garbage, terminal escape
// sequences, a megabyte without a newline), the line stays short and printable.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace furrow {

/// Length cap of an excerpt, in characters of the result (before the "..." that marks a cut).
inline constexpr std::size_t kExcerptChars = 40;

/// `text` as an error line may show it: printable ASCII kept, every other byte as \xNN (a
/// backslash as \\), at most `max_chars` characters, then "..." when anything was left out.
std::string Excerpt(std::string_view text, std::size_t max_chars = kExcerptChars);

}  // namespace furrow
