#include "core/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cerrno>
#include <climits>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/error.h"

namespace dfnf {

namespace fs = std::filesystem;

namespace {

// The temporary files being written, for remove_temporary_files() in a signal handler: fixed
// slots, no allocation. A write that finds no free slot is simply not listed.
struct InFlight {
  std::atomic<bool> used{false};
  std::atomic<bool> ready{false};
  char path[PATH_MAX] = {};
};
std::array<InFlight, 32> g_in_flight;

InFlight* register_temporary(const std::string& path) {
  if (path.size() >= PATH_MAX) return nullptr;
  for (InFlight& slot : g_in_flight)
    if (!slot.used.exchange(true)) {
      std::memcpy(slot.path, path.c_str(), path.size() + 1);
      slot.ready = true;
      return &slot;
    }
  return nullptr;
}

void unregister_temporary(InFlight* slot) {
  if (!slot) return;
  slot->ready = false;
  slot->used = false;
}

// Creates a new, empty file named PREFIX-PID-N in `folder` with O_EXCL, so that it is ours
// alone; returns its path. The name does not depend on the target's, so it always fits.
std::string create_own_file(const fs::path& folder, const char* prefix, const std::string& target) {
  static std::atomic<unsigned> counter{0};
  for (int attempt = 0; attempt < 1000; ++attempt) {
    const std::string name =
        std::string(prefix) + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter.fetch_add(1));
    const std::string path = (folder / name).string();
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      ::close(fd);
      return path;
    }
    if (errno != EEXIST) throw Error(target + ": cannot create a file in " + folder.string() + ": " + std::strerror(errno));
  }
  throw Error(target + ": cannot find a free temporary name in " + folder.string());
}

fs::path folder_of(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  return parent.empty() ? fs::path(".") : parent;
}

void create_folder_of(const std::string& path) {
  const fs::path target(path);
  if (!target.has_parent_path()) return;
  std::error_code ec;
  fs::create_directories(target.parent_path(), ec);
  if (ec) throw Error(path + ": cannot create folder " + target.parent_path().string() + ": " + ec.message());
}

}  // namespace

void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  create_folder_of(path);
  const std::string tmp = create_own_file(folder_of(path), ".dfnf-tmp", path);
  InFlight* slot = register_temporary(tmp);
  std::error_code ec;
  try {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(path + ": cannot open temporary file " + tmp + ": " + std::strerror(errno));
    write(out);
    out.flush();
    if (!out) throw Error(path + ": write failed (disk full?)");
    out.close();
    if (out.fail()) throw Error(path + ": closing the temporary file failed");
    fs::rename(tmp, fs::path(path), ec);
    if (ec) throw Error(path + ": cannot rename " + tmp + " into place: " + ec.message());
  } catch (...) {
    fs::remove(tmp, ec);
    unregister_temporary(slot);
    throw;
  }
  unregister_temporary(slot);
}

void check_writable(const std::string& path, size_t reserve_bytes) {
  try {
    create_folder_of(path);
    const std::string probe = create_own_file(folder_of(path), ".dfnf-probe", path);
    const int fd = ::open(probe.c_str(), O_WRONLY | O_CLOEXEC);
    bool ok = fd >= 0;
    int error = ok ? 0 : errno;
    const std::string block(std::min<size_t>(reserve_bytes, 1 << 16), '\0');
    for (size_t written = 0; ok && written < reserve_bytes;) {
      const ssize_t n = ::write(fd, block.data(), std::min(block.size(), reserve_bytes - written));
      if (n <= 0) {
        ok = false;
        error = n < 0 ? errno : ENOSPC;
      } else {
        written += static_cast<size_t>(n);
      }
    }
    if (fd >= 0 && ::close(fd) != 0 && ok) {
      ok = false;
      error = errno;
    }
    ::unlink(probe.c_str());  // the probe is ours (O_EXCL): nothing else is removed
    if (!ok) throw Error(path + ": writing " + std::to_string(reserve_bytes) + " bytes failed: " + std::strerror(error));
  } catch (const Error& e) {
    throw Error(path + ": cannot write the output there (" + e.what() + ")");
  }
}

namespace {
// About when this process started (static initialisation runs before main), less a second:
// the file system stamps files with a coarse clock, which can put a file written just after
// the start a few milliseconds before it.
const fs::file_time_type g_process_start = fs::file_time_type::clock::now() - std::chrono::seconds(1);

// The PID in ".dfnf-tmp-PID-N" or ".dfnf-probe-PID-N", or -1 when `name` is not one of ours.
long own_temporary_pid(const std::string& name) {
  size_t i = 0;
  for (const char* prefix : {".dfnf-tmp-", ".dfnf-probe-"})
    if (name.rfind(prefix, 0) == 0) i = std::strlen(prefix);
  if (i == 0) return -1;
  const size_t dash = name.find('-', i);
  if (dash == std::string::npos || dash == i || dash + 1 == name.size()) return -1;
  for (size_t k = i; k < name.size(); ++k)
    if (k != dash && !std::isdigit(static_cast<unsigned char>(name[k]))) return -1;
  return std::stol(name.substr(i, dash - i));
}
}  // namespace

size_t remove_stale_temporaries(const std::string& folder) {
  std::error_code ec;
  size_t removed = 0;
  fs::directory_iterator it(folder.empty() ? fs::path(".") : fs::path(folder), ec), end;
  for (; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const long pid = own_temporary_pid(name);
    if (pid < 0 || !it->is_regular_file(ec) || it->is_symlink(ec)) continue;
    if (pid == ::getpid() || ::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;  // still running
    const auto modified = fs::last_write_time(it->path(), ec);
    if (ec || modified >= g_process_start) continue;
    if (fs::remove(it->path(), ec)) ++removed;
  }
  return removed;
}

void remove_temporary_files() noexcept {
  for (InFlight& slot : g_in_flight)
    if (slot.ready.load()) ::unlink(slot.path);
}

}  // namespace dfnf
