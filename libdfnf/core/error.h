#pragma once
/// \file
/// The one error type of dfnf. Every function at the library's boundary throws dfnf::Error
/// with a message a user can act on: it names the file and line, the config key, or the
/// argument that was wrong, and says what to do where that is not obvious.
#include <stdexcept>
#include <string>

namespace dfnf {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace dfnf
