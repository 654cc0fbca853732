#include "io/input_file.h"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <iterator>

#include "core/error.h"

namespace dfnf {

std::ifstream open_input_file(const std::string& path, const std::string& what, InputKind kind) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (std::filesystem::is_directory(status)) throw Error(path + ": is a folder, not a " + what);
  // A folder on the way that cannot be entered is "Permission denied", not a missing file.
  if (ec && ec != std::errc::no_such_file_or_directory && ec != std::errc::not_a_directory)
    throw Error(path + ": cannot open " + what + ": " + ec.message());
  if (!std::filesystem::exists(status)) throw Error(path + ": cannot open " + what + ": no such file");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int err = errno;
    throw Error(path + ": cannot open " + what + ": " + (err ? std::strerror(err) : "unknown reason"));
  }
  char head[512];
  in.read(head, sizeof head);
  const size_t n = static_cast<size_t>(in.gcount());
  in.clear();
  if (n == 0) throw Error(path + ": empty file");
  if (n >= 2 && static_cast<unsigned char>(head[0]) == 0x1f && static_cast<unsigned char>(head[1]) == 0x8b)
    throw Error(path + ": is gzip-compressed; decompress it first (gunzip)");
  size_t start = 0;
  if (n >= 3 && std::memcmp(head, "\xEF\xBB\xBF", 3) == 0) start = 3;  // UTF-8 byte-order mark
  if (kind == InputKind::Text) {
    // Text has no NUL and few control characters; a binary file has many of either.
    size_t control = 0;
    for (size_t i = start; i < n; ++i) {
      const unsigned char c = static_cast<unsigned char>(head[i]);
      if (c == 0) throw Error(path + ": is a binary file, not a text " + what);
      if (c < 32 && c != '\n' && c != '\r' && c != '\t' && c != '\f' && c != '\v') ++control;
    }
    if (control * 10 > n - start) throw Error(path + ": is a binary file, not a text " + what);
  }
  in.seekg(static_cast<std::streamoff>(start));
  return in;
}

std::string read_text_file(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec) && std::filesystem::file_size(path, ec) == 0 && !ec) return "";
  std::ifstream in = open_input_file(path, what, InputKind::Text);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw Error(path + ": cannot read " + what + ": " + std::strerror(errno));
  return text;
}

void check_coordinate_range(const Points& points, const std::string& path) {
  if (points.empty()) return;
  double largest = 0;
  Vec3 low = points.front(), high = points.front();
  for (const Vec3& p : points) {
    largest = std::max(largest, p.cwiseAbs().maxCoeff());
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  if (largest > kMaxCoordinate)
    throw Error(fmt::format("{}: coordinates up to {:g} are too large (above {:g}, the squares of squared distances "
                            "overflow); rescale the cloud",
                            path, largest, kMaxCoordinate));
  const double extent = (high - low).norm();
  if (extent > 0 && extent < kMinExtent)
    throw Error(fmt::format("{}: the points span only {:g} (below {:g}, the squares of squared distances underflow); "
                            "rescale the cloud",
                            path, extent, kMinExtent));
}

}  // namespace dfnf
