// dfnf-render as a process: -o NAME.ply writes the input cloud with the colour map as uchar
// red, green, blue; any extension but .png and .ply is refused before any work.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <fstream>

#include "fixtures.h"
#include "io/point_cloud_io.h"

namespace {
int run(const std::string& arguments, const std::string& log) {
  const int status = std::system((std::string(DFNF_RENDER_BINARY) + " " + arguments + " > '" + log + "' 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}
}  // namespace

TEST_CASE("dfnf-render -o x.ply colours the cloud per point for MeshLab and CloudCompare", "[render]") {
  dfnf::test::TempDir dir;
  dfnf::PointCloud cloud;
  for (int a = 0; a < 30; ++a)
    for (int b = 0; b < 30; ++b) cloud.points.emplace_back(a * 0.1, b * 0.1, 0.01 * std::sin(a + b));
  cloud.normals.assign(cloud.size(), dfnf::Vec3::UnitZ());
  std::vector<double> label(cloud.size(), 0);
  for (size_t i = 0; i < 90; ++i) label[i] = 1;
  cloud.set_scalar("label", label, dfnf::ScalarType::UInt8);
  std::vector<double> quality(cloud.size());
  for (size_t i = 0; i < cloud.size(); ++i) quality[i] = static_cast<double>(i) / (cloud.size() - 1);
  cloud.set_scalar("quality", quality);
  dfnf::write_point_cloud(dir.file("in.ply"), cloud);
  REQUIRE(run("-i " + dir.file("in.ply") + " --color features -o " + dir.file("out.ply"), dir.file("log")) == 0);
  const dfnf::PointCloud out = dfnf::read_point_cloud(dir.file("out.ply"));
  REQUIRE(out.size() == cloud.size());
  CHECK(out.points == cloud.points);
  for (const char* name : {"red", "green", "blue"}) {
    REQUIRE(out.find_scalar(name));
    CHECK(out.find_scalar(name)->type == dfnf::ScalarType::UInt8);
  }
  CHECK(out.find_scalar("red")->values[0] == 220);    // a feature point: red
  CHECK(out.find_scalar("green")->values[0] == 40);
  CHECK(out.find_scalar("red")->values[500] == 176);  // the others: grey-blue
  CHECK(out.find_scalar("label")->values == label);   // the input's fields stay
  SECTION("--color score: the quality field as a heat map, low and high apart") {
    REQUIRE(run("-i " + dir.file("in.ply") + " --color score -o " + dir.file("score.ply"), dir.file("log")) == 0);
    const dfnf::PointCloud scored = dfnf::read_point_cloud(dir.file("score.ply"));
    REQUIRE(scored.find_scalar("red"));
    const auto& red = scored.find_scalar("red")->values;
    const auto& blue = scored.find_scalar("blue")->values;
    CHECK(blue.front() > red.front());  // score 0: the cold end
    CHECK(red.back() > blue.back());    // score 1: the hot end
    dfnf::PointCloud bare;
    bare.points = cloud.points;
    dfnf::write_point_cloud(dir.file("bare.ply"), bare);
    CHECK(run("-i " + dir.file("bare.ply") + " --color score -o " + dir.file("bare_score.ply"), dir.file("log")) == 1);
    std::ifstream log(dir.file("log"));
    const std::string text((std::istreambuf_iterator<char>(log)), {});
    CHECK(text.find("'quality'") != std::string::npos);
    CHECK_FALSE(std::ifstream(dir.file("bare_score.ply")).good());
  }
  SECTION("wrong extensions and two inputs are errors, and nothing is written") {
    CHECK(run("-i " + dir.file("in.ply") + " -o " + dir.file("x.jpg"), dir.file("log")) == 1);
    CHECK(run("-i " + dir.file("in.ply") + " -i " + dir.file("in.ply") + " -o " + dir.file("two.ply"), dir.file("log")) == 1);
    std::ifstream log(dir.file("log"));
    const std::string text((std::istreambuf_iterator<char>(log)), {});
    CHECK(text.find("one --input") != std::string::npos);
    CHECK(run("-i " + dir.file("in.ply") + " -o " + dir.file("grey.ply"), dir.file("log")) == 1);  // --color shade
    std::ifstream shade_log(dir.file("log"));
    const std::string shade_text((std::istreambuf_iterator<char>(shade_log)), {});
    CHECK(shade_text.find("--color features, score or error") != std::string::npos);
    CHECK_FALSE(std::ifstream(dir.file("grey.ply")).good());
    CHECK_FALSE(std::ifstream(dir.file("x.jpg")).good());
    CHECK_FALSE(std::ifstream(dir.file("two.ply")).good());
  }
  SECTION("a missing font is one clear line naming the file, and no picture is written") {
    CHECK(run("-i " + dir.file("in.ply") + " -o " + dir.file("x.png"), dir.file("log")) == 0);  // the default font
    const std::string command = "DFNF_FONT=" + dir.file("no-font.ttf") + " " + std::string(DFNF_RENDER_BINARY) + " -i " +
                                dir.file("in.ply") + " -o " + dir.file("y.png") + " > '" + dir.file("log") + "' 2>&1";
    const int status = std::system(command.c_str());
    CHECK((WIFEXITED(status) ? WEXITSTATUS(status) : -1) == 1);
    std::ifstream log(dir.file("log"));
    const std::string text((std::istreambuf_iterator<char>(log)), {});
    CHECK(text.find("no-font.ttf") != std::string::npos);
    CHECK(text.find("fonts-dejavu-core") != std::string::npos);
    CHECK_FALSE(std::ifstream(dir.file("y.png")).good());
  }
}
