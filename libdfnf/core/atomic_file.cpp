#include "core/atomic_file.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/error.h"

namespace dfnf {

namespace fs = std::filesystem;

void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  static std::atomic<unsigned> counter{0};
  const fs::path target(path);
  std::error_code ec;
  if (target.has_parent_path()) {
    fs::create_directories(target.parent_path(), ec);
    if (ec) throw Error(path + ": cannot create folder " + target.parent_path().string() + ": " + ec.message());
  }
  const std::string tmp =
      path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter.fetch_add(1));
  try {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(path + ": cannot open temporary file " + tmp + ": " + std::strerror(errno));
    write(out);
    out.flush();
    if (!out) throw Error(path + ": write failed (disk full?)");
    out.close();
    if (out.fail()) throw Error(path + ": closing the temporary file failed");
    fs::rename(tmp, target, ec);
    if (ec) throw Error(path + ": cannot rename " + tmp + " into place: " + ec.message());
  } catch (...) {
    fs::remove(tmp, ec);
    throw;
  }
}

void check_writable(const std::string& path, size_t reserve_bytes) {
  const std::string probe_target = (fs::path(path).has_parent_path() ? fs::path(path).parent_path() / ".dfnf-write-probe"
                                                                       : fs::path(".dfnf-write-probe")).string();
  try {
    const std::string block(std::min<size_t>(reserve_bytes, 1 << 16), '\0');
    write_file_atomically(probe_target, [&](std::ostream& out) {
      for (size_t written = 0; written < reserve_bytes; written += block.size()) out.write(block.data(), block.size());
    });
  } catch (const Error& e) {
    throw Error(path + ": cannot write the output there (" + e.what() + ")");
  }
  std::error_code ec;
  fs::remove(probe_target, ec);
}

}  // namespace dfnf
