// check_outputs() (core/output_path.h): no output may be an input or another output, whatever
// the spelling, and every output that would fail late fails first, naming the path.
#include "core/output_path.h"

#include <unistd.h>

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "fixtures.h"

using namespace dfnf;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

// Runs `body` in `folder` and returns to the old working folder, also when it throws.
template <class F>
void in_folder(const fs::path& folder, F body) {
  const fs::path old = fs::current_path();
  fs::current_path(folder);
  try {
    body();
  } catch (...) {
    fs::current_path(old);
    throw;
  }
  fs::current_path(old);
}

const std::vector<std::string> kCloud{"ply", "xyz"};

}  // namespace

TEST_CASE("same_file: one file by different spellings", "[core]") {
  test::TempDir dir;
  test::write_text(dir.file("w.ply"), "cloud");
  fs::create_directory(dir.path / "sub");
  fs::create_symlink(dir.path / "w.ply", dir.path / "link.ply");
  fs::create_hard_link(dir.path / "w.ply", dir.path / "hard.ply");
  CHECK(same_file(dir.file("w.ply"), dir.file("w.ply")));
  CHECK(same_file(dir.file("w.ply"), dir.file("./w.ply")));
  CHECK(same_file(dir.file("w.ply"), dir.file("sub/../w.ply")));
  CHECK(same_file(dir.file("w.ply"), dir.file("link.ply")));
  CHECK(same_file(dir.file("w.ply"), dir.file("hard.ply")));
  CHECK_FALSE(same_file(dir.file("w.ply"), dir.file("other.ply")));
  // Neither exists yet: the same canonical folder plus name.
  CHECK(same_file(dir.file("new.ply"), dir.file("sub/../new.ply")));
  CHECK_FALSE(same_file(dir.file("new.ply"), dir.file("sub/new.ply")));
  CHECK(same_file(dir.file("new"), dir.file("new/nosuch/..")));  // no trailing separator counts
  in_folder(dir.path, [&] { CHECK(same_file("w.ply", dir.file("./w.ply"))); });
}

TEST_CASE("check_outputs refuses an output that is an input, whatever the spelling", "[core][errors]") {
  test::TempDir dir;
  test::write_text(dir.file("w.ply"), "the user's cloud");
  fs::create_symlink(dir.path / "w.ply", dir.path / "link.ply");
  fs::create_hard_link(dir.path / "w.ply", dir.path / "hard.ply");
  // nosuch/ does not exist: dfnf would create it and write through it onto w.ply.
  for (const std::string& out : {dir.file("w.ply"), dir.file("./w.ply"), dir.file("link.ply"), dir.file("hard.ply"),
                                 dir.file("nosuch/../w.ply"), dir.file("nosuch/deeper/../../w.ply")})
    REQUIRE_THROWS_WITH(check_outputs({{out, "--output", kCloud}}, {{dir.file("w.ply"), "--input"}}),
                        Contains(out) && Contains("destroy the input"));
  in_folder(dir.path, [] {
    REQUIRE_THROWS_WITH(check_outputs({{"./w.ply", "--output", kCloud}}, {{"w.ply", "--input"}}),
                        Contains("destroy the input"));
  });
  CHECK(read_all(dir.file("w.ply")) == "the user's cloud");
  CHECK_NOTHROW(check_outputs({{dir.file("out.ply"), "--output", kCloud}}, {{dir.file("w.ply"), "--input"}}));
}

TEST_CASE("check_outputs refuses two outputs of one run in one file", "[core][errors]") {
  test::TempDir dir;
  REQUIRE_THROWS_WITH(check_outputs({{dir.file("r.json"), "--json", {}}, {dir.file("sub/../r.json"), "--report", {}}}),
                      Contains("--report") && Contains("--json") && Contains("both"));
}

TEST_CASE("check_outputs refuses a folder output that holds an input", "[core][errors]") {
  test::TempDir dir;
  fs::create_directory(dir.path / "data");
  test::write_text(dir.file("data/config.yaml"), "x");
  REQUIRE_THROWS_WITH(check_outputs({{dir.file("data"), "--output", {}, true}}, {{dir.file("data/config.yaml"), "--config"}}),
                      Contains("lies in this folder"));
  REQUIRE_THROWS_WITH(check_outputs({{dir.file("."), "--output", {}, true}}, {{dir.file("data"), "--meshes"}}),
                      Contains("lies in this folder"));
  REQUIRE_THROWS_WITH(check_outputs({{dir.file("data/nosuch/.."), "--output", {}, true}}, {{dir.file("data/config.yaml"), "--config"}}),
                      Contains("lies in this folder"));
  CHECK_NOTHROW(check_outputs({{dir.file("out"), "--output", {}, true}}, {{dir.file("data/config.yaml"), "--config"}}));
  // A folder that may hold inputs (dfnf-train --resume) is checked only for what it writes.
  CHECK_NOTHROW(check_outputs({{dir.file("data"), "--output", {}, true, false}}, {{dir.file("data/config.yaml"), "--config"}}));
}

TEST_CASE("check_outputs: wrong extensions, folders and long names fail first, naming the path", "[core][errors]") {
  test::TempDir dir;
  for (const char* name : {"x.off", "x.obj", "x.txt", "x"})
    REQUIRE_THROWS_WITH(check_outputs({{dir.file(name), "--output", kCloud}}), Contains(name) && Contains(".ply or .xyz"));
  CHECK_NOTHROW(check_outputs({{dir.file("x.PLY"), "--output", kCloud}}));

  fs::create_directory(dir.path / "folder.ply");
  REQUIRE_THROWS_WITH(check_outputs({{dir.file("folder.ply"), "--output", kCloud}}), Contains("folder.ply") && Contains("is a folder") && Contains("folder.ply/out.ply"));
  test::write_text(dir.file("plain"), "x");
  REQUIRE_THROWS_WITH(check_outputs({{dir.file("plain/out.ply"), "--output", kCloud}}), Contains("plain") && Contains("is a file"));
  REQUIRE_THROWS_WITH(check_outputs({{dir.file("plain"), "--output", {}, true}}), Contains("is a file"));

  const long limit = ::pathconf(dir.path.c_str(), _PC_NAME_MAX);
  const std::string longest = std::string(limit - 4, 'a') + ".ply";
  REQUIRE_THROWS_WITH(check_outputs({{dir.file("b" + longest), "--output", kCloud}}), Contains("bytes"));
  // The longest legal name works, temporary file included.
  CHECK_NOTHROW(check_outputs({{dir.file(longest), "--output", kCloud}}));
  write_file_atomically(dir.file(longest), [](std::ostream& out) { out << "ok"; });
  CHECK(read_all(dir.file(longest)) == "ok");
}

TEST_CASE("the writability probe never touches a user's file", "[core]") {
  test::TempDir dir;
  for (const char* name : {".dfnf-write-probe", ".dfnf-probe", ".dfnf-tmp"}) test::write_text(dir.file(name), "mine");
  check_writable(dir.file("out.ply"));
  check_outputs({{dir.file("out.ply"), "--output", kCloud}});
  write_file_atomically(dir.file("out.ply"), [](std::ostream& out) { out << "new"; });
  for (const char* name : {".dfnf-write-probe", ".dfnf-probe", ".dfnf-tmp"}) CHECK(read_all(dir.file(name)) == "mine");
  size_t files = 0;
  for (const auto& entry : fs::directory_iterator(dir.path)) files += entry.is_regular_file();
  CHECK(files == 4);  // the three of the user's and out.ply: no probe or temporary left
}

