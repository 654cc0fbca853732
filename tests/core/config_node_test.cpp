#include "core/config_node.h"

#include <catch2/catch.hpp>

#include <filesystem>

#include "core/error.h"
#include "data/dataset_config.h"
#include "fixtures.h"

using namespace dfnf;
using Catch::Matchers::Contains;

TEST_CASE("config sections read into structs, missing keys keep defaults", "[core][config]") {
  const ConfigNode root = ConfigNode::parse("a:\n  n: 7\n  x: 0.5\n  list: [1, 2.5]\n", "test.yaml");
  int n = 1, missing = 42;
  double x = 0;
  std::vector<double> list;
  const ConfigNode a = root.section("a");
  a.read("n", n);
  a.read("x", x);
  a.read("list", list);
  a.read("missing", missing);
  REQUIRE_NOTHROW(root.finish());
  CHECK(n == 7);
  CHECK(x == 0.5);
  CHECK(list == std::vector<double>{1, 2.5});
  CHECK(missing == 42);
}

TEST_CASE("unknown and ill-typed keys are errors naming the key and line", "[core][config][errors]") {
  SECTION("unknown key") {
    const ConfigNode root = ConfigNode::parse("a:\n  n: 7\n  nn: 8\n", "test.yaml");
    int n = 0;
    root.section("a").read("n", n);
    REQUIRE_THROWS_WITH(root.finish(), Contains("test.yaml") && Contains("'a.nn'") && Contains("line 3"));
  }
  SECTION("unknown section") {
    const ConfigNode root = ConfigNode::parse("b:\n  n: 7\n", "test.yaml");
    REQUIRE_THROWS_WITH(root.finish(), Contains("'b'"));
  }
  SECTION("wrong type") {
    const ConfigNode root = ConfigNode::parse("a:\n  n: seven\n", "test.yaml");
    int n = 0;
    REQUIRE_THROWS_WITH(root.section("a").read("n", n), Contains("'a.n'") && Contains("line 2") && Contains("integer"));
  }
  SECTION("not a finite number") {
    for (const char* text : {"a:\n  x: .nan\n", "a:\n  x: -.inf\n"}) {
      const ConfigNode root = ConfigNode::parse(text, "test.yaml");
      double x = 1;
      REQUIRE_THROWS_WITH(root.section("a").read("x", x), Contains("'a.x'") && Contains("line 2") && Contains("finite"));
    }
  }
  SECTION("syntax error") {
    REQUIRE_THROWS_WITH(ConfigNode::parse("a: [1, 2\n", "bad.yaml"), Contains("bad.yaml") && Contains("line"));
  }
}

TEST_CASE("the shipped dataset config loads, and a typo in it is caught", "[core][config]") {
  const DatasetConfig config = load_dataset_config(std::string(DFNF_SOURCE_DIR) + "/configs/dataset.yaml");
  CHECK(config.noise_levels == std::vector<double>{0.005, 0.01, 0.015, 0.02});
  CHECK(config.ground_truth.sampling.num_points == 20000);
  test::TempDir dir;
  test::write_text(dir.file("d.yaml"), "sampling:\n  num_point: 100\n");
  REQUIRE_THROWS_WITH(load_dataset_config(dir.file("d.yaml")), Contains("'sampling.num_point'") && Contains("line 2"));
  test::write_text(dir.file("l.yaml"), "dataset:\n  noise_levels: [0.01, 2]\n");
  REQUIRE_THROWS_WITH(load_dataset_config(dir.file("l.yaml")), Contains("'dataset.noise_levels'"));
}

TEST_CASE("a repeated key is an error naming the key and both lines", "[core][config][errors]") {
  REQUIRE_THROWS_WITH(ConfigNode::parse("model:\n  width: 16\n  stem: small\n  width: 64\n", "dup.yaml"),
                      Contains("dup.yaml") && Contains("'model.width'") && Contains("line 4") && Contains("first at line 2"));
  REQUIRE_THROWS_WITH(ConfigNode::parse("run: {}\nrun: {epochs: 3}\n", "dup.yaml"), Contains("'run'") && Contains("line 2"));
  // The same key in different sections is no repeat.
  CHECK_NOTHROW(ConfigNode::parse("a: {n: 1}\nb: {n: 2}\n", "ok.yaml"));
}

TEST_CASE("a config file that is a folder, missing or empty says so, and a BOM is skipped", "[core][config][errors]") {
  test::TempDir dir;
  std::filesystem::create_directory(dir.path / "cfg");
  REQUIRE_THROWS_WITH(ConfigNode::load(dir.file("cfg")), Contains("cfg") && Contains("is a folder"));
  REQUIRE_THROWS_WITH(ConfigNode::load(dir.file("none.yaml")), Contains("none.yaml") && Contains("no such file"));
  test::write_text(dir.file("empty.yaml"), "");
  CHECK_FALSE(ConfigNode::load(dir.file("empty.yaml")).has("a"));
  test::write_text(dir.file("bom.yaml"), "\xEF\xBB\xBF" "a:\n  n: 3\n");
  int n = 0;
  ConfigNode::load(dir.file("bom.yaml")).section("a").read("n", n);
  CHECK(n == 3);
  REQUIRE_THROWS_WITH(read_split(dir.file("cfg")), Contains("is a folder"));
}
