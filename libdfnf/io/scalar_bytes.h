#pragma once
/// \file
/// One scalar of a binary point-cloud body (PLY, PCD) to and from its bytes, for every
/// ScalarType. Writing rounds and clamps a value into an integer type's range (NaN gives 0).
#include <cstddef>
#include <ostream>

#include "core/point_cloud.h"

namespace dfnf {

/// Bytes a value of `type` takes.
size_t scalar_size(ScalarType type);

/// The value whose bytes start at `bytes`; `swap` reverses them (a big-endian file).
double decode_scalar(const char* bytes, ScalarType type, bool swap = false);

/// Writes `value` as `type`, little-endian.
void put_scalar(std::ostream& out, double value, ScalarType type);

/// `value` rounded and clamped to an integer type's range, as put_scalar writes it.
double integer_value(double value, ScalarType type);

}  // namespace dfnf
