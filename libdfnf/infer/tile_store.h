#pragma once
/// \file
/// The columns of a tiled run (infer/tiled_filter.h), kept on disk between its stages so that a
/// process holds one tile at a time. Tile t's column `name` is the file FOLDER/t<t>.<name>: one
/// value per core point of the tile, in the tile's order, as raw bytes. Each write goes to a
/// temporary and is renamed over the column (core/atomic_file.h), so a reader sees the old
/// column or the whole new one. The ranks of a run on several processes share the folder (one
/// machine, or a file system they all mount).
#include <cstring>
#include <functional>
#include <string>
#include <type_traits>
#include <vector>

#include "core/types.h"

namespace dfnf {

/// The values a column holds as raw bytes: trivially copyable ones, and Vec3 (three doubles,
/// whose copy Eigen declares itself).
template <class T>
inline constexpr bool kRawBytes = std::is_trivially_copyable_v<T> || std::is_same_v<T, Vec3>;

class TileStore {
 public:
  /// Creates `folder` if needed. Throws dfnf::Error naming it if it cannot be created.
  explicit TileStore(std::string folder);

  template <class T>
  void write(size_t tile, const std::string& column, const std::vector<T>& values) const {
    static_assert(kRawBytes<T>);
    write_bytes(tile, column, values.data(), values.size() * sizeof(T));
  }
  /// Throws dfnf::Error naming the file if it is missing or not a whole number of values.
  template <class T>
  std::vector<T> read(size_t tile, const std::string& column) const {
    static_assert(kRawBytes<T>);
    std::vector<T> values;
    read_bytes(tile, column, sizeof(T), [&](size_t size) {
      values.resize(size / sizeof(T));
      return static_cast<void*>(values.data());
    });
    return values;
  }
  /// Values [first, first + count) of a column (fewer where it ends sooner).
  template <class T>
  std::vector<T> read_range(size_t tile, const std::string& column, size_t first, size_t count) const {
    static_assert(kRawBytes<T>);
    std::vector<T> values;
    read_bytes(tile, column, sizeof(T), [&](size_t size) {
      values.resize(size / sizeof(T));
      return static_cast<void*>(values.data());
    }, first * sizeof(T), count * sizeof(T));
    return values;
  }
  /// Renames column `from` of `tile` to `to`, replacing it.
  void rename(size_t tile, const std::string& from, const std::string& to) const;
  /// Removes every column (t<N>.<name>) and this process's temporaries from the folder, and
  /// the folder if it is then empty: the folder is the run's own (infer/tiled_filter.h checks
  /// that it was new or empty). Throws nothing.
  void remove() const noexcept;

  const std::string& folder() const { return folder_; }
  std::string path(size_t tile, const std::string& column) const;

 private:
  void write_bytes(size_t tile, const std::string& column, const void* data, size_t size) const;
  // Reads bytes [offset, offset + length) of the column (all of it by default, fewer where it
  // ends sooner) into the buffer that `buffer(size)` returns for their size.
  void read_bytes(size_t tile, const std::string& column, size_t value_size, const std::function<void*(size_t)>& buffer,
                  size_t offset = 0, size_t length = static_cast<size_t>(-1)) const;
  std::string folder_;
};

}  // namespace dfnf
