#pragma once
/// \file
/// PCD, the Point Cloud Library's format (versions 0.6 and 0.7): ASCII and binary bodies are
/// read, binary is written.
///
/// Fields: x y z are the positions; normal_x normal_y normal_z the normals; `rgb` or `rgba`
/// (one 4-byte value packing 0xAARRGGBB, as PCL stores colour) becomes the uchar fields red,
/// green, blue (and alpha); `_` padding is skipped; a field of COUNT n becomes the fields
/// NAME_0 ... NAME_{n-1}; every other field is kept with its type. A VIEWPOINT other than
/// PCL's default (0 0 0 1 0 0 0) becomes the cloud's viewpoint, the scanner's position.
/// The writer packs uchar red, green, blue fields into `rgb` the same way.
#include <istream>
#include <ostream>
#include <string>

#include "core/point_cloud.h"

namespace dfnf {

/// Throws dfnf::Error naming `file` and the header line or the point that is wrong: a
/// malformed or inconsistent header, `DATA binary_compressed` (not supported: convert it with
/// PCL's pcl_convert_pcd_ascii_binary), a truncated body, or a point with a non-finite x, y or
/// z (an organised cloud's empty pixels: remove them first).
PointCloud read_pcd(std::istream& in, const std::string& file);

/// Binary PCD with WIDTH = N and HEIGHT = 1; x y z and the normals as float (`float_coordinates`,
/// what PCL's point types hold) or double.
void write_pcd(std::ostream& out, const PointCloud& cloud, bool float_coordinates);
/// The same in pieces, for a cloud written chunk by chunk (see write_ply_point_cloud_header).
void write_pcd_header(std::ostream& out, size_t total, const PointCloud& layout, bool float_coordinates);
void write_pcd_rows(std::ostream& out, const PointCloud& rows, bool float_coordinates);

}  // namespace dfnf
