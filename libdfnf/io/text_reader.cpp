#include "io/text_reader.h"

#include <cctype>
#include <cmath>

namespace dfnf {

bool parse_double(std::string_view text, double& value) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return ec == std::errc() && ptr == end;
}

bool parse_integer(std::string_view text, long& value) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return ec == std::errc() && ptr == end;
}

bool TextReader::next_line(bool skip_comments) {
  while (std::getline(in_, line_)) {
    ++line_number_;
    if (!line_.empty() && line_.back() == '\r') line_.pop_back();
    tokens_.clear();
    const char* s = line_.data();
    const size_t n = line_.size();
    const auto splits = [&](char c) {
      return std::isspace(static_cast<unsigned char>(c)) || (!separators_.empty() && separators_.find(c) != std::string::npos);
    };
    size_t i = 0;
    while (i < n) {
      while (i < n && splits(s[i])) ++i;
      size_t j = i;
      while (j < n && !splits(s[j])) ++j;
      if (j > i) tokens_.emplace_back(s + i, j - i);
      i = j;
    }
    if (tokens_.empty()) continue;
    if (skip_comments && tokens_[0].front() == '#') continue;
    return true;
  }
  tokens_.clear();
  return false;
}

void TextReader::fail(const std::string& message) const {
  throw Error(file_ + ":" + std::to_string(line_number_) + ": " + message);
}

double TextReader::number(size_t i, const char* what, bool finite) const {
  if (i >= tokens_.size()) fail(std::string("missing ") + what);
  double value = 0;
  if (!parse_double(tokens_[i], value)) fail(std::string("'") + std::string(tokens_[i]) + "' is not a number (" + what + ")");
  if (finite && !std::isfinite(value)) fail(std::string(what) + " is " + std::string(tokens_[i]) + "; coordinates must be finite");
  return value;
}

long TextReader::integer(size_t i, const char* what) const {
  if (i >= tokens_.size()) fail(std::string("missing ") + what);
  long value = 0;
  if (!parse_integer(tokens_[i], value)) fail(std::string("'") + std::string(tokens_[i]) + "' is not an integer (" + what + ")");
  return value;
}

}  // namespace dfnf
