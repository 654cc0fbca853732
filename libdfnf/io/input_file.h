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

/// The whole of a text file a user gave (a config, a split list), after a UTF-8 BOM, with the
/// errors of open_input_file() except that an empty file gives "".
std::string read_text_file(const std::string& path, const std::string& what);

/// Throws dfnf::Error naming PATH when the cloud's numbers leave the range in which dfnf's
/// geometry is exact to rounding: "coordinates up to X are too large" when a coordinate's
/// magnitude exceeds kMaxCoordinate, and "spans only X" when the bounding box's diagonal is
/// positive but below kMinExtent. Covariances and plane fits multiply squared distances, so
/// their fourth powers must neither overflow nor underflow: a cloud scaled by 1e±100 gives
/// the same normals as at scale 1, while scales of 1e110 to 1e140 or 1e-120 to 1e-160 turned
/// its normals by a median 1–7°.
void check_coordinate_range(const Points& points, const std::string& path);

constexpr double kMaxCoordinate = 1e100;
constexpr double kMinExtent = 1e-100;

}  // namespace dfnf
