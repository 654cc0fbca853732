#pragma once
/// \file
/// Atomic file writes: the content goes to a temporary file beside the target, which is
/// renamed over the target only once it has been written completely. A reader therefore sees
/// either the old file or the whole new one, never a half file, even if the writer throws.
/// dfnf removes only files it created itself: temporary and probe files are made with
/// O_CREAT | O_EXCL under names of their own, never derived from a user's file name.
#include <cstddef>
#include <functional>
#include <ostream>
#include <string>

namespace dfnf {

/// The longest name of a temporary or probe file (".dfnf-tmp-PID-N"), whatever the target's
/// name: any name the file system allows can be written atomically.
constexpr size_t kTemporaryNameLength = 40;

/// Calls `write(stream)` on a binary stream to a temporary file in the same folder as `path`,
/// then renames it to `path`. Creates missing parent folders.
/// Throws dfnf::Error naming `path` if any step fails; the temporary file is then removed and
/// `path` is left untouched. Exceptions thrown by `write` are rethrown after the clean-up.
void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write);

/// Checks, before long work, that `path` can be written later: its folder can be created, a
/// probe file of `reserve_bytes` can be written there (a full disk fails here, not after hours)
/// and removed. The probe is a new file of dfnf's own (O_EXCL), so no user file is touched.
/// Throws dfnf::Error naming `path` otherwise; leaves no file behind.
void check_writable(const std::string& path, size_t reserve_bytes = 1 << 20);

/// Removes the leftovers of earlier runs that were killed (SIGKILL, a crash, a power cut) in
/// `folder`: only files named as dfnf names its own (`.dfnf-tmp-PID-N`, `.dfnf-probe-PID-N`),
/// last modified over a second before this process started, whose PID is no running process.
/// A user's file of any other name, and the temporaries of a dfnf run still going, are never
/// touched.
/// Returns how many it removed; a file it cannot remove is left (no error).
size_t remove_stale_temporaries(const std::string& folder);

/// Removes the temporary files of the writes in progress. Async-signal-safe: for a SIGINT
/// handler, so that an interrupted run leaves neither a half file nor a stray temporary.
void remove_temporary_files() noexcept;

}  // namespace dfnf
