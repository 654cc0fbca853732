#include "core/output_path.h"

#include <spdlog/spdlog.h>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <climits>
#include <filesystem>

#include "core/atomic_file.h"
#include "core/error.h"

namespace dfnf {

namespace fs = std::filesystem;

namespace {

struct Identity {
  bool exists = false;
  dev_t device = 0;
  ino_t inode = 0;
  fs::path canonical;  ///< canonical folder plus name, for a path that does not exist yet
};

Identity identify(const std::string& path) {
  Identity id;
  std::error_code ec;
  id.canonical = fs::weakly_canonical(fs::absolute(path, ec), ec);
  if (ec) id.canonical = fs::absolute(path).lexically_normal();
  if (id.canonical.filename().empty()) id.canonical = id.canonical.parent_path();  // `dir/x/..` is `dir`
  // A path through folders that do not exist yet (`new/../w.ply`) names, once they are made,
  // the file its canonical form names: stat that one too.
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 || ::stat(id.canonical.c_str(), &st) == 0) {
    id.exists = true;
    id.device = st.st_dev;
    id.inode = st.st_ino;
  }
  return id;
}

bool same_identity(const Identity& a, const Identity& b) {
  if (a.exists && b.exists) return a.device == b.device && a.inode == b.inode;
  if (a.exists != b.exists) return false;  // one exists, the other does not: different files now
  return a.canonical == b.canonical;
}

std::string lower_extension(const fs::path& path) {
  std::string ext = path.extension().string();
  if (!ext.empty()) ext.erase(0, 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

std::string join(const std::vector<std::string>& extensions) {
  std::string text;
  for (size_t i = 0; i < extensions.size(); ++i)
    text += (i == 0 ? "." : i + 1 == extensions.size() ? " or ." : ", .") + extensions[i];
  return text;
}

// The deepest part of `folder` that exists; "." for a relative path none of whose parts does.
fs::path existing_ancestor(fs::path folder) {
  if (folder.empty()) folder = ".";
  std::error_code ec;
  while (!fs::exists(folder, ec) && folder.has_relative_path() && folder != folder.parent_path())
    folder = folder.parent_path().empty() ? fs::path(".") : folder.parent_path();
  return folder;
}

long name_max(const fs::path& folder) {
  const long limit = ::pathconf(existing_ancestor(folder).c_str(), _PC_NAME_MAX);
  return limit > 0 ? limit : NAME_MAX;
}

[[noreturn]] void fail(const OutputPath& out, const std::string& reason) {
  throw Error(out.option + " " + out.path + ": " + reason);
}

void check_shape(const OutputPath& out) {
  if (out.path.empty()) fail(out, "empty path");
  const fs::path path(out.path);
  std::error_code ec;
  const fs::path folder = out.folder ? path : path.parent_path();
  const fs::path ancestor = existing_ancestor(folder);
  if (!fs::is_directory(ancestor, ec))
    fail(out, ancestor.string() + " is a file, not a folder, so nothing can be written below it");
  if (out.folder) {
    if (fs::exists(path, ec) && !fs::is_directory(path, ec)) fail(out, "this is a file; give a folder");
    return;
  }
  if (fs::is_directory(path, ec))
    fail(out, "this is a folder; give a file name such as " +
                  (path / ("out" + (out.extensions.empty() ? std::string() : "." + out.extensions.front()))).string());
  const std::string name = path.filename().string();
  if (name.empty() || name == "." || name == "..") fail(out, "no file name; give one such as out.ply");
  const long limit = name_max(folder);
  if (static_cast<long>(name.size()) > limit)
    fail(out, "the file name has " + std::to_string(name.size()) + " bytes; this file system allows " +
                  std::to_string(limit));
  if (static_cast<long>(kTemporaryNameLength) > limit)
    fail(out, "the file system allows only " + std::to_string(limit) + "-byte names");
  if (!out.extensions.empty()) {
    const std::string ext = lower_extension(path);
    if (std::find(out.extensions.begin(), out.extensions.end(), ext) == out.extensions.end())
      fail(out, (ext.empty() ? std::string("no extension") : "cannot write '." + ext + "'") + "; use " +
                    join(out.extensions));
  }
}

}  // namespace

bool same_file(const std::string& a, const std::string& b) { return same_identity(identify(a), identify(b)); }

bool is_inside(const std::string& path, const std::string& folder) {
  const Identity target = identify(folder);
  fs::path p = identify(path).canonical;
  for (;;) {
    if (same_identity(identify(p.string()), target)) return true;
    if (p == p.parent_path() || p.empty()) return false;
    p = p.parent_path();
  }
}

void check_outputs(const std::vector<OutputPath>& outputs, const std::vector<InputPath>& inputs, size_t reserve_bytes) {
  for (const OutputPath& out : outputs) check_shape(out);
  for (size_t i = 0; i < outputs.size(); ++i) {
    const OutputPath& out = outputs[i];
    for (const InputPath& in : inputs) {
      if (in.path.empty()) continue;
      if (same_file(out.path, in.path))
        fail(out, "this is the input " + in.option + " " + in.path +
                      (out.folder ? "; writing into it could overwrite inputs. Give another output folder"
                                  : "; writing it would destroy the input. Give another output name"));
      if (out.folder && out.holds_no_inputs && is_inside(in.path, out.path))
        fail(out, "the input " + in.option + " " + in.path + " lies in this folder; give another output folder");
    }
    for (size_t j = 0; j < i; ++j)
      if (same_file(out.path, outputs[j].path))
        fail(out, "this is also the output of " + outputs[j].option + " (" + outputs[j].path +
                      "); one run cannot write both to one file");
  }
  std::vector<std::string> probed;  // one probe per folder is enough
  for (const OutputPath& out : outputs) {
    const std::string file = out.folder ? (fs::path(out.path) / "x").string() : out.path;
    const std::string folder = fs::path(file).parent_path().string();
    if (std::any_of(probed.begin(), probed.end(), [&](const std::string& f) { return same_file(f, folder.empty() ? "." : folder); }))
      continue;
    check_writable(file, reserve_bytes);
    probed.push_back(folder.empty() ? "." : folder);
    // A run killed earlier (kill -9) left its temporaries here; this run would write the same.
    if (const size_t removed = remove_stale_temporaries(folder))
      spdlog::info("removed {} temporary file(s) left in {} by an earlier run that was killed", removed,
                   folder.empty() ? "." : folder);
  }
}

}  // namespace dfnf
