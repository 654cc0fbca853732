#pragma once
/// \file
/// Opens a file a user gave as input, with errors that name the cause: a folder, a missing
/// file, a file that cannot be read (the system's reason), an empty file, a gzip-compressed
/// or binary file where text is expected. A UTF-8 byte-order mark is skipped.
#include <fstream>
#include <string>

#include "core/types.h"

namespace dfnf {

/// What the caller will parse, for the checks on the first bytes.
enum class InputKind {
  Text,      ///< XYZ, OFF, OBJ: binary or compressed content is an error
  MaybeBinary,  ///< PLY: the header is text, the body may be binary; only compression is an error
};

/// Opens `path` for reading (binary mode, positioned after a UTF-8 BOM if there is one).
/// `what` names the file in messages ("point cloud file", "mesh file").
/// Throws dfnf::Error "PATH: ...": "is a folder, not a WHAT", "no such file", the strerror of
/// another open failure ("Permission denied"), "empty file", "is gzip-compressed; decompress
/// it first (gunzip)", "is a binary file, not a text WHAT".
std::ifstream open_input_file(const std::string& path, const std::string& what, InputKind kind = InputKind::Text);

/// Throws dfnf::Error "PATH: coordinates up to X are too large for doubles ..." when a
/// coordinate's magnitude exceeds kMaxCoordinate, above which squared distances overflow to
/// infinity (and every later step would see coinciding or infinitely far points).
void check_coordinate_range(const Points& points, const std::string& path);

/// |x| above this overflows x² + y² + z² for differences of two points (1e308 / 3 / 4 ≈ 1e153).
constexpr double kMaxCoordinate = 1e150;

}  // namespace dfnf
