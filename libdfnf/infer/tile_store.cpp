#include "infer/tile_store.h"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "core/atomic_file.h"
#include "core/error.h"

namespace dfnf {

namespace fs = std::filesystem;

TileStore::TileStore(std::string folder) : folder_(std::move(folder)) {
  std::error_code error;
  fs::create_directories(folder_, error);
  if (error || !fs::is_directory(folder_))
    throw Error(folder_ + ": cannot create the tiles' folder" + (error ? " (" + error.message() + ")" : std::string()));
}

std::string TileStore::path(size_t tile, const std::string& column) const {
  return (fs::path(folder_) / ("t" + std::to_string(tile) + "." + column)).string();
}

void TileStore::write_bytes(size_t tile, const std::string& column, const void* data, size_t size) const {
  write_file_atomically(path(tile, column), [&](std::ostream& out) {
    out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
  });
}

void TileStore::read_bytes(size_t tile, const std::string& column, size_t value_size,
                           const std::function<void*(size_t)>& buffer, size_t offset, size_t length) const {
  const std::string file = path(tile, column);
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if (!in) throw Error(file + ": a tile's column is missing (was the tiles' folder removed during the run?)");
  const std::streamsize size = in.tellg();
  if (size < 0 || static_cast<size_t>(size) % value_size != 0)
    throw Error(file + ": a tile's column of " + std::to_string(size) + " bytes, not a whole number of values");
  const size_t begin = std::min(offset, static_cast<size_t>(size));
  const size_t bytes = std::min(length, static_cast<size_t>(size) - begin);
  void* data = buffer(bytes);
  in.seekg(static_cast<std::streamoff>(begin));
  if (bytes > 0 && !in.read(static_cast<char*>(data), static_cast<std::streamsize>(bytes)))
    throw Error(file + ": cannot read a tile's column");
}

void TileStore::rename(size_t tile, const std::string& from, const std::string& to) const {
  std::error_code error;
  fs::rename(path(tile, from), path(tile, to), error);
  if (error) throw Error(path(tile, from) + ": cannot rename a tile's column (" + error.message() + ")");
}

void TileStore::remove() const noexcept {
  std::error_code error;
  const std::string temporary = ".dfnf-tmp-" + std::to_string(::getpid()) + "-";
  fs::directory_iterator entry(folder_, error), end;
  std::vector<fs::path> doomed;
  for (; !error && entry != end; entry.increment(error)) {
    const std::string name = entry->path().filename().string();
    const size_t dot = name.find('.');
    const bool column = name.size() > 1 && name[0] == 't' && dot != std::string::npos && dot > 1 &&
                        name.find_first_not_of("0123456789", 1) == dot;
    if (column || name.rfind(temporary, 0) == 0) doomed.push_back(entry->path());
  }
  for (const fs::path& file : doomed) fs::remove(file, error);
  fs::remove(folder_, error);  // only if empty
}

}  // namespace dfnf
