#pragma once
/// \file
/// Line-by-line tokenizer for the text formats (OFF, OBJ, XYZ, ASCII PLY). Every parse error
/// it raises names the file and the line, so that a user can open the file at that line.
#include <charconv>
#include <cstdint>
#include <istream>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"

namespace dfnf {

class TextReader {
 public:
  /// Reads from `in`; `file` names it in messages.
  TextReader(std::istream& in, std::string file) : in_(in), file_(std::move(file)) {}

  /// Characters that split tokens besides whitespace (CSV: ",;").
  void set_separators(std::string separators) { separators_ = std::move(separators); }

  /// Advances to the next line that is not blank and, when `skip_comments`, does not start with
  /// '#'. Splits it on whitespace (and the separators) into tokens(). Returns false at the end
  /// of the input.
  bool next_line(bool skip_comments = true);

  const std::vector<std::string_view>& tokens() const { return tokens_; }
  const std::string& line() const { return line_; }
  long line_number() const { return line_number_; }
  const std::string& file() const { return file_; }

  /// Parses token `i` of the current line. Throws naming file:line if it is missing or not a
  /// number; `finite` rejects NaN and infinity.
  double number(size_t i, const char* what, bool finite = true) const;
  long integer(size_t i, const char* what) const;

  /// Throws dfnf::Error "file:line: message".
  [[noreturn]] void fail(const std::string& message) const;

 private:
  std::istream& in_;
  std::string file_;
  std::string line_;
  std::string separators_;
  std::vector<std::string_view> tokens_;
  long line_number_ = 0;
};

/// Parses a whole string as a double / integer; false if it is not one.
bool parse_double(std::string_view text, double& value);
bool parse_integer(std::string_view text, long& value);

}  // namespace dfnf
