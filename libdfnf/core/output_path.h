#pragma once
/// \file
/// Checks every output of a run before any work: each binary lists what it will write and
/// what it reads, and check_outputs() refuses, with one error naming the path and the reason,
/// anything that would fail only after the computation or would destroy a user's file.
#include <cstddef>
#include <string>
#include <vector>

namespace dfnf {

/// One file or folder a run will write.
struct OutputPath {
  std::string path;
  std::string option = "--output";      ///< the argument that named it, for messages
  std::vector<std::string> extensions;  ///< allowed, lower case, without the dot; empty = any
  bool folder = false;                  ///< a folder the run writes files into
  /// For a folder: no input may lie inside it (or be it). A run that reads its own earlier
  /// outputs from the folder (dfnf-train --resume) lists the files it writes instead.
  bool holds_no_inputs = true;
};

/// One file or folder a run reads.
struct InputPath {
  std::string path;
  std::string option = "--input";
};

/// True when `a` and `b` name the same file, whatever the spelling (`./`, `..`, a symlink, a
/// hard link): by device and inode where both exist, else by canonical folder plus name.
bool same_file(const std::string& a, const std::string& b);

/// True when `path` is `folder` or lies somewhere below it (by file identity, as same_file).
bool is_inside(const std::string& path, const std::string& folder);

/// Checks, before any work, that every output can be written and that writing it destroys
/// no input:
/// - a file output has an allowed extension, is not an existing folder, its name (and so the
///   temporary name that write_file_atomically() uses beside it) fits the file system's
///   NAME_MAX, and no existing part of its folder is a plain file;
/// - no output is an input (by file identity, see same_file()); no two outputs are the same
///   file; no input lies inside a folder output that holds no inputs;
/// - each output's folder is writable with `reserve_bytes` free (check_writable(); missing
///   folders are created, as the write would create them).
/// Throws dfnf::Error naming the option, the path and the reason.
void check_outputs(const std::vector<OutputPath>& outputs, const std::vector<InputPath>& inputs = {},
                   size_t reserve_bytes = 1 << 20);

}  // namespace dfnf
