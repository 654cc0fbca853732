#pragma once
/// \file
/// Atomic file writes: the content goes to a temporary file beside the target, which is
/// renamed over the target only once it has been written completely. A reader therefore sees
/// either the old file or the whole new one, never a half file, even if the writer throws.
#include <functional>
#include <ostream>
#include <string>

namespace dfnf {

/// Calls `write(stream)` on a binary stream to a temporary file in the same folder as `path`,
/// then renames it to `path`. Creates missing parent folders.
/// Throws dfnf::Error naming `path` if any step fails; the temporary file is then removed and
/// `path` is left untouched. Exceptions thrown by `write` are rethrown after the clean-up.
void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write);

/// Checks, before long work, that `path` can be written later: its folder can be created, a
/// probe file of `reserve_bytes` can be written there (a full disk fails here, not after hours)
/// and removed. Throws dfnf::Error naming `path` otherwise; leaves nothing behind.
void check_writable(const std::string& path, size_t reserve_bytes = 1 << 20);

}  // namespace dfnf
