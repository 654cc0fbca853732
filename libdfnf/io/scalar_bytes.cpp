#include "io/scalar_bytes.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <utility>

namespace dfnf {

namespace {

template <class T>
T load(const char* bytes, bool swap) {
  char buf[sizeof(T)];
  std::memcpy(buf, bytes, sizeof(T));
  if (swap)
    for (size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(buf[i], buf[sizeof(T) - 1 - i]);
  T value;
  std::memcpy(&value, buf, sizeof(T));
  return value;
}

template <class T>
T to_integer(double value) {
  if (std::isnan(value)) return 0;
  return static_cast<T>(std::clamp(std::round(value), static_cast<double>(std::numeric_limits<T>::lowest()),
                                   static_cast<double>(std::numeric_limits<T>::max())));
}

template <class T>
void put(std::ostream& out, T value) {
  out.write(reinterpret_cast<const char*>(&value), sizeof(T));  // x86-64 is little-endian
}

}  // namespace

size_t scalar_size(ScalarType type) {
  switch (type) {
    case ScalarType::Int8: case ScalarType::UInt8: return 1;
    case ScalarType::Int16: case ScalarType::UInt16: return 2;
    case ScalarType::Int32: case ScalarType::UInt32: case ScalarType::Float32: return 4;
    case ScalarType::Float64: return 8;
  }
  return 0;
}

double decode_scalar(const char* bytes, ScalarType type, bool swap) {
  switch (type) {
    case ScalarType::Int8: return load<int8_t>(bytes, swap);
    case ScalarType::UInt8: return load<uint8_t>(bytes, swap);
    case ScalarType::Int16: return load<int16_t>(bytes, swap);
    case ScalarType::UInt16: return load<uint16_t>(bytes, swap);
    case ScalarType::Int32: return load<int32_t>(bytes, swap);
    case ScalarType::UInt32: return load<uint32_t>(bytes, swap);
    case ScalarType::Float32: return load<float>(bytes, swap);
    case ScalarType::Float64: return load<double>(bytes, swap);
  }
  return 0;
}

double integer_value(double value, ScalarType type) {
  switch (type) {
    case ScalarType::Int8: return to_integer<int8_t>(value);
    case ScalarType::UInt8: return to_integer<uint8_t>(value);
    case ScalarType::Int16: return to_integer<int16_t>(value);
    case ScalarType::UInt16: return to_integer<uint16_t>(value);
    case ScalarType::Int32: return to_integer<int32_t>(value);
    case ScalarType::UInt32: return to_integer<uint32_t>(value);
    case ScalarType::Float32: case ScalarType::Float64: return value;
  }
  return value;
}

void put_scalar(std::ostream& out, double value, ScalarType type) {
  switch (type) {
    case ScalarType::Int8: return put(out, to_integer<int8_t>(value));
    case ScalarType::UInt8: return put(out, to_integer<uint8_t>(value));
    case ScalarType::Int16: return put(out, to_integer<int16_t>(value));
    case ScalarType::UInt16: return put(out, to_integer<uint16_t>(value));
    case ScalarType::Int32: return put(out, to_integer<int32_t>(value));
    case ScalarType::UInt32: return put(out, to_integer<uint32_t>(value));
    case ScalarType::Float32: return put(out, static_cast<float>(value));
    case ScalarType::Float64: return put(out, value);
  }
}

}  // namespace dfnf
