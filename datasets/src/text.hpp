// Line-oriented text parsing shared by the dataset readers and the trajectory files: every
// failure is an InputError naming the file, the line and the reason.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace furrow::datasets::detail {

/// One non-empty line of a text file, with `#` comments and surrounding blanks removed.
struct TextLine {
  int number = 0;  ///< 1-based line number in the file
  std::string text;
};

/// "line 12".
std::string LineLocation(int number);
/// Reads the data lines of a text file. Throws InputError when it cannot be opened.
std::vector<TextLine> ReadDataLines(const std::string& path);
/// Splits on whitespace (sep == ' ') or on `sep`, trimming each field.
std::vector<std::string> SplitFields(const std::string& text, char sep = ' ');
/// Parses a whole field as a finite number; what names the field in the error ("field 3"),
/// which quotes the field as an Excerpt (short and printable, whatever the file holds).
double ParseNumber(const std::string& field, const std::string& file, int line,
                   const std::string& what);
/// Parses a nanosecond stamp ("1403715273262142976" or with a fraction) into seconds, keeping
/// the precision a double allows.
double ParseNanoseconds(const std::string& field, const std::string& file, int line);
/// The numbers after `key:` on the first line that starts with it (`count` of them; 0: any
/// number), or nullopt when no line does. A wrong count or a bad number is an InputError naming
/// the line ("P0 needs 12 numbers, got 11"; field names "P0[3]").
std::optional<std::vector<double>> KeyNumbers(const std::vector<TextLine>& lines,
                                              const std::string& key, std::size_t count,
                                              const std::string& file);
/// Nanoseconds of a stamp in seconds, as an integer string (inverse of ParseNanoseconds).
std::string FormatNanoseconds(double t_s);

}  // namespace furrow::datasets::detail
