// dfnf-infer as a process (infer/infer_main.cpp): an output that is the input is refused before
// any model is loaded, and the exit codes follow core/run_main.h.
#include <torch/torch.h>  // before Catch: glog's CHECK must not replace Catch's

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "fixtures.h"
#include "geometry/kd_tree.h"
#include "ground_truth/sample_mesh.h"
#include "io/point_cloud_io.h"
#include "io/read_mesh.h"
#include "noise/gaussian_noise.h"
#include "noise/outliers.h"

extern char** environ;

namespace {

struct Finished {
  int code = -1;
  double seconds = 0;
  std::string log;  ///< stdout and stderr
};

// `errors_only`: the log holds stderr alone, stdout goes to /dev/null.
Finished run(const std::vector<std::string>& args, const std::string& folder, bool errors_only = false) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const std::string log = (std::filesystem::path(folder) / "log.txt").string();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (errors_only) {
    posix_spawn_file_actions_addopen(&actions, 2, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  } else {
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
  }
  const auto start = std::chrono::steady_clock::now();
  pid_t pid = 0;
  REQUIRE(posix_spawn(&pid, args[0].c_str(), &actions, nullptr, argv.data(), environ) == 0);
  posix_spawn_file_actions_destroy(&actions);
  int status = 0;
  waitpid(pid, &status, 0);
  Finished done;
  done.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  done.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(log);
  done.log.assign(std::istreambuf_iterator<char>(in), {});
  std::filesystem::remove(log);
  return done;
}

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

}  // namespace

TEST_CASE("dfnf-infer -i w.ply -o ./w.ply leaves the input alone and exits 1 before loading models", "[infer][errors]") {
  dfnf::test::TempDir dir;
  const std::string cloud = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                            "property float z\nend_header\n0 0 0\n1 0 0\n0 1 0\n";
  dfnf::test::write_text(dir.file("w.ply"), cloud);
  // The models folder does not exist: a run that got as far as loading models would say so.
  for (const std::string& output : {dir.file("w.ply"), dir.file("./w.ply"), (dir.path / "." / "w.ply").string()}) {
    const Finished done = run({DFNF_INFER_BINARY, "-m", dir.file("no-models"), "-i", dir.file("w.ply"), "-o", output,
                               "-k", "1"}, dir.path.string());
    CHECK(done.code == 1);
    CHECK(done.seconds < 10);
    CHECK(done.log.find("destroy the input") != std::string::npos);
    CHECK(done.log.find("no-models") == std::string::npos);
    CHECK(read_all(dir.file("w.ply")) == cloud);
  }
  // --save-iterations writes OUTPUT_iterK: chain_iter1.ply is the input here.
  dfnf::test::write_text(dir.file("chain_iter1.ply"), cloud);
  const Finished chain = run({DFNF_INFER_BINARY, "-m", dir.file("no-models"), "-i", dir.file("chain_iter1.ply"), "-o",
                              dir.file("chain.ply"), "--save-iterations", "-k", "2"}, dir.path.string());
  CHECK(chain.code == 1);
  CHECK(chain.log.find("--save-iterations") != std::string::npos);
  CHECK(read_all(dir.file("chain_iter1.ply")) == cloud);
  CHECK_FALSE(std::filesystem::exists(dir.file("chain.ply")));
}

TEST_CASE("dfnf-infer: a usage error exits 2, --version and --help exit 0", "[infer][errors]") {
  dfnf::test::TempDir dir;
  CHECK(run({DFNF_INFER_BINARY, "--no-such-option"}, dir.path.string()).code == 2);
  CHECK(run({DFNF_INFER_BINARY, "-i", "x.ply"}, dir.path.string()).code == 2);  // --output is required
  CHECK(run({DFNF_INFER_BINARY, "-i", "x.ply", "-o", "y.ply", "-k", "many"}, dir.path.string()).code == 2);
  const Finished version = run({DFNF_INFER_BINARY, "--version"}, dir.path.string());
  CHECK(version.code == 0);
  CHECK(version.log.find("dfnf-infer 0.") != std::string::npos);
  const Finished help = run({DFNF_INFER_BINARY, "--help"}, dir.path.string());
  CHECK(help.code == 0);
  CHECK(help.log.find("Exit codes") != std::string::npos);
}

TEST_CASE("dfnf-infer: a malformed option value exits 2 before any work", "[infer][errors]") {
  dfnf::test::TempDir dir;
  dfnf::test::write_text(dir.file("w.xyz"), "0 0 0\n1 0 0\n0 1 0\n");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases{{{"--orient", "bogus"}, "bogus"},
                                                                            {{"--orient", "viewpoint:1,2"}, "viewpoint"},
                                                                            {{"--columns", "x,y"}, "--columns"},
                                                                            {{"--tile-points", "10"}, "--tile-points"}};
  for (const auto& [options, named] : cases) {
    std::vector<std::string> args{DFNF_INFER_BINARY, "-m", dir.file("no-models"), "-i", dir.file("w.xyz"), "-o",
                                  dir.file("out.ply")};
    args.insert(args.end(), options.begin(), options.end());
    const Finished done = run(args, dir.path.string(), /*errors_only=*/true);
    INFO(done.log);
    CHECK(done.code == 2);
    CHECK(done.log.find(named) != std::string::npos);
  }
  CHECK_FALSE(std::filesystem::exists(dir.file("out.ply")));
}

TEST_CASE("dfnf-infer: a cloud too small to filter is an error on stderr that names the file", "[infer][errors]") {
  dfnf::test::TempDir dir;
  std::ofstream few(dir.file("few.xyz"));
  for (int i = 0; i < 19; ++i) few << 0.1 * i << ' ' << 0.01 * i * i << ' ' << std::sin(i) << '\n';
  few.close();
  const std::string models = std::string(DFNF_SOURCE_DIR) + "/models/default";
  const Finished filtered =
      run({DFNF_INFER_BINARY, "-m", models, "-i", dir.file("few.xyz"), "-o", dir.file("out.ply")}, dir.path.string(),
          /*errors_only=*/true);
  INFO(filtered.log);
  CHECK(filtered.code == 1);
  CHECK(filtered.log.find(dir.file("few.xyz")) != std::string::npos);
  CHECK(filtered.log.find("at least 21") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir.file("out.ply")));
  // Normals alone need fewer, and the orientation's tree joins them all.
  const Finished normals = run({DFNF_INFER_BINARY, "-m", models, "-i", dir.file("few.xyz"), "-o", dir.file("out.ply"),
                                "--normals-only"}, dir.path.string());
  INFO(normals.log);
  CHECK(normals.code == 0);
  CHECK(dfnf::read_point_cloud(dir.file("out.ply")).size() == 19);
}

TEST_CASE("dfnf-infer: a bad --config file exits 1 and names the file, whatever is wrong with it", "[infer][errors]") {
  dfnf::test::TempDir dir;
  dfnf::test::write_text(dir.file("w.xyz"), "0 0 0\n1 0 0\n0 1 0\n");
  std::filesystem::create_directory(dir.path / "folder.yaml");
  dfnf::test::write_text(dir.file("typo.yaml"), "inference:\n  iteratoins: 2\n");
  dfnf::test::write_text(dir.file("twice.yaml"), "inference:\n  iterations: 2\n  iterations: 3\n");
  const std::vector<std::pair<std::string, std::string>> cases{{dir.file("folder.yaml"), "is a folder"},
                                                               {dir.file("missing.yaml"), "no such file"},
                                                               {dir.file("typo.yaml"), "iteratoins"},
                                                               {dir.file("twice.yaml"), "iterations"}};
  for (const auto& [config, reason] : cases) {
    const Finished done = run({DFNF_INFER_BINARY, "-m", dir.file("no-models"), "-i", dir.file("w.xyz"), "-o",
                               dir.file("out.ply"), "--config", config}, dir.path.string());
    CHECK(done.code == 1);
    CHECK(done.log.find(config) != std::string::npos);
    CHECK(done.log.find(reason) != std::string::npos);
  }
  CHECK_FALSE(std::filesystem::exists(dir.file("out.ply")));
}

TEST_CASE("dfnf-infer: a wrong output extension fails before any work", "[infer][errors]") {
  dfnf::test::TempDir dir;
  dfnf::test::write_text(dir.file("w.xyz"), "0 0 0\n1 0 0\n0 1 0\n");
  for (const char* name : {"x.off", "x.obj", "x.txt", "x"}) {
    const Finished done = run({DFNF_INFER_BINARY, "-m", dir.file("no-models"), "-i", dir.file("w.xyz"), "-o",
                               dir.file(name)}, dir.path.string());
    CHECK(done.code == 1);
    CHECK(done.log.find(".ply, .pcd or .xyz") != std::string::npos);
  }
}

TEST_CASE("dfnf-infer: an exact plane keeps its points and gets the plane's normal", "[infer]") {
  dfnf::test::TempDir dir;
  std::ofstream plane(dir.file("plane.xyz"));
  plane.precision(17);
  for (int a = 0; a < 50; ++a)
    for (int b = 0; b < 50; ++b) plane << 0.02 * a << ' ' << 0.02 * b << ' ' << 0.01 * a - 0.03 * b << '\n';
  plane.close();
  const Finished done = run({DFNF_INFER_BINARY, "-m", std::string(DFNF_SOURCE_DIR) + "/models/default", "-i",
                             dir.file("plane.xyz"), "-o", dir.file("out.ply"), "-k", "2"}, dir.path.string());
  INFO(done.log);
  REQUIRE(done.code == 0);
  CHECK(done.log.find("one plane") != std::string::npos);
  const dfnf::PointCloud in = dfnf::read_point_cloud(dir.file("plane.xyz"));
  const dfnf::PointCloud out = dfnf::read_point_cloud(dir.file("out.ply"));
  REQUIRE(out.size() == in.size());
  const dfnf::Vec3 normal = dfnf::Vec3(-0.5, 1.5, 1).normalized();  // z = 0.5 x − 1.5 y
  for (size_t i = 0; i < in.size(); ++i) {
    CHECK((out.points[i] - in.points[i]).norm() < 1e-12);
    CHECK(std::abs(out.normals[i].dot(normal)) > 1 - 1e-9);
  }
}

TEST_CASE("dfnf-infer keeps the input's colour and intensity and writes quality and a uchar label", "[infer]") {
  dfnf::test::TempDir dir;
  // A scanner-like PLY: a noisy cube with uchar colours and a ushort intensity per point.
  dfnf::PointCloud scan;
  std::vector<double> red, green, blue, intensity;
  for (int a = 0; a < 20; ++a)
    for (int b = 0; b < 20; ++b)
      for (int face = 0; face < 6; ++face) {
        const double u = (a + 0.5) / 20 - 0.5, v = (b + 0.5) / 20 - 0.5, side = face % 2 ? 0.5 : -0.5;
        const dfnf::Vec3 p = face < 2 ? dfnf::Vec3(side, u, v) : face < 4 ? dfnf::Vec3(u, side, v) : dfnf::Vec3(u, v, side);
        scan.points.push_back(p + 0.002 * dfnf::Vec3(std::sin(7.0 * a + b), std::cos(3.0 * b + face), std::sin(a * b + 1.0)));
        red.push_back(40 * face);
        green.push_back(a * 12);
        blue.push_back(b * 12);
        intensity.push_back(1000 * face + 37 * a + b);
      }
  scan.set_scalar("red", red, dfnf::ScalarType::UInt8);
  scan.set_scalar("green", green, dfnf::ScalarType::UInt8);
  scan.set_scalar("blue", blue, dfnf::ScalarType::UInt8);
  scan.set_scalar("intensity", intensity, dfnf::ScalarType::UInt16);
  dfnf::write_point_cloud(dir.file("scan.ply"), scan);
  const Finished done = run({DFNF_INFER_BINARY, "-m", std::string(DFNF_SOURCE_DIR) + "/models/default", "-i",
                             dir.file("scan.ply"), "-o", dir.file("out.ply"), "-k", "1", "--precision", "float"},
                            dir.path.string());
  INFO(done.log);
  REQUIRE(done.code == 0);
  const dfnf::PointCloud out = dfnf::read_point_cloud(dir.file("out.ply"));
  REQUIRE(out.size() == scan.size());
  std::vector<std::string> names;
  for (const auto& field : out.scalars) names.push_back(field.name);
  CHECK(names == std::vector<std::string>{"red", "green", "blue", "intensity", "quality", "label"});
  for (const char* name : {"red", "green", "blue", "intensity"}) {
    CHECK(out.find_scalar(name)->type == scan.find_scalar(name)->type);
    CHECK(out.find_scalar(name)->values == scan.find_scalar(name)->values);  // in input order, unchanged
  }
  CHECK(out.find_scalar("label")->type == dfnf::ScalarType::UInt8);
  CHECK(out.find_scalar("quality")->type == dfnf::ScalarType::Float32);
  size_t features = 0;
  for (double v : out.find_scalar("label")->values) features += v == 1;
  CHECK(features > 0);  // a cube has edges: the classifier marks some points
  CHECK(features < out.size() / 2);
  const std::string bytes = read_all(dir.file("out.ply"));
  CHECK(bytes.find("property float x\n") != std::string::npos);  // --precision float
}

TEST_CASE("dfnf-infer reads PTS, CSV and PCD as other tools write them, and orients its normals", "[infer]") {
  dfnf::test::TempDir dir;
  // One noisy cube, 20 × 20 points a face, written three ways with colour.
  std::vector<dfnf::Vec3> points;
  for (int a = 0; a < 20; ++a)
    for (int b = 0; b < 20; ++b)
      for (int face = 0; face < 6; ++face) {
        const double u = (a + 0.5) / 20 - 0.5, v = (b + 0.5) / 20 - 0.5, side = face % 2 ? 0.5 : -0.5;
        const dfnf::Vec3 p = face < 2 ? dfnf::Vec3(side, u, v) : face < 4 ? dfnf::Vec3(u, side, v) : dfnf::Vec3(u, v, side);
        points.push_back(p + 0.002 * dfnf::Vec3(std::sin(7.0 * a + b), std::cos(3.0 * b + face), std::sin(a * b + 1.0)));
      }
  {
    std::ofstream pts(dir.file("scan.pts")), csv(dir.file("scan.csv")), pcd(dir.file("scan.pcd"));
    pts << points.size() << "\n";  // Leica: a count line, then x y z intensity r g b
    csv << "//X,Y,Z,R,G,B\n";     // CloudCompare's CSV header
    pcd << "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z intensity\nSIZE 4 4 4 4\n"
        << "TYPE F F F F\nCOUNT 1 1 1 1\nWIDTH " << points.size() << "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS "
        << points.size() << "\nDATA ascii\n";
    for (size_t i = 0; i < points.size(); ++i) {
      const dfnf::Vec3& p = points[i];
      pts << p.x() << ' ' << p.y() << ' ' << p.z() << ' ' << int(i % 2048) - 1024 << " 200 " << i % 256 << " 7\n";
      csv << p.x() << ',' << p.y() << ',' << p.z() << ",200," << i % 256 << ",7\n";
      pcd << p.x() << ' ' << p.y() << ' ' << p.z() << ' ' << 0.5 * (i % 100) << '\n';
    }
  }
  for (const char* name : {"scan.pts", "scan.csv", "scan.pcd"}) {
    INFO(name);
    const Finished done = run({DFNF_INFER_BINARY, "-m", std::string(DFNF_SOURCE_DIR) + "/models/default", "-i",
                               dir.file(name), "-o", dir.file("out.ply"), "--normals-only"},
                              dir.path.string());
    INFO(done.log);
    REQUIRE(done.code == 0);
    const dfnf::PointCloud out = dfnf::read_point_cloud(dir.file("out.ply"));
    REQUIRE(out.size() == points.size());
    if (std::string(name) != "scan.pcd") {
      REQUIRE(out.find_scalar("green"));
      CHECK(out.find_scalar("green")->type == dfnf::ScalarType::UInt8);
      CHECK(out.find_scalar("green")->values[300] == 300 % 256);
    } else {
      REQUIRE(out.find_scalar("intensity"));
      CHECK(out.find_scalar("intensity")->values[33] == 16.5);
    }
    // Oriented by default: on a cube about the origin, every normal points out, or every one in.
    size_t outward = 0;
    for (size_t i = 0; i < out.size(); ++i) outward += out.normals[i].dot(out.points[i]) > 0;
    CHECK(std::max(outward, out.size() - outward) >= out.size() - out.size() / 100);
  }
}

TEST_CASE("dfnf-infer in tiles, on one process and on two ranks, writes the untiled cloud", "[infer][tiles][slow]") {
  // 6,000 noisy points of a CAD mesh with a colour, 1 % of them thrown off, in tiles of at most
  // 2,000 (three or more); every run flags outliers (--outliers).
  dfnf::test::TempDir dir;
  const dfnf::TriangleMesh mesh = dfnf::read_mesh(dfnf::test::real_mesh_path("fandisk"));
  dfnf::PointCloud noisy;
  noisy.points = dfnf::add_gaussian_noise(dfnf::sample_mesh_by_area(mesh, {6000, 5}).points, 0.02, 6);
  dfnf::add_outliers(noisy.points, 0.01, 0.3, 9);
  std::vector<double> red;
  for (size_t i = 0; i < noisy.size(); ++i) red.push_back(static_cast<double>(i % 256));
  noisy.set_scalar("red", red, dfnf::ScalarType::UInt8);
  dfnf::write_point_cloud(dir.file("in.ply"), noisy);
  const std::string models = std::string(DFNF_SOURCE_DIR) + "/models/default";
  const auto infer = [&](const std::string& out, const std::vector<std::string>& extra) {
    std::vector<std::string> args{DFNF_INFER_BINARY, "-m", models, "-i", dir.file("in.ply"), "-o", dir.file(out), "-k", "2",
                                  "-j", "1", "--outliers"};
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  };
  const Finished whole = run(infer("whole.ply", {"--save-iterations"}), dir.path.string());
  REQUIRE(whole.code == 0);
  const Finished tiled = run(infer("tiled.ply", {"--tile-points", "2000"}), dir.path.string());
  INFO(tiled.log);
  REQUIRE(tiled.code == 0);
  CHECK(tiled.log.find("tiles of at most 2000 points") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir.file("tiled.ply.tiles")));
  // Two ranks through the script, as a user starts them.
  const std::string build = std::filesystem::path(DFNF_INFER_BINARY).parent_path().parent_path().string();
  setenv("DFNF_BUILD_DIR", build.c_str(), 1);
  setenv("MASTER_PORT", "29517", 1);
  std::vector<std::string> ranks{"/bin/bash", std::string(DFNF_SOURCE_DIR) + "/scripts/infer_distributed.sh", "2"};
  const std::vector<std::string> rest = infer("ranks.ply", {"--tile-points", "2000", "--save-iterations"});
  ranks.insert(ranks.end(), rest.begin() + 1, rest.end());
  const Finished two = run(ranks, dir.path.string());
  unsetenv("DFNF_BUILD_DIR");
  unsetenv("MASTER_PORT");
  INFO(two.log);
  REQUIRE(two.code == 0);
  CHECK(read_all(dir.file("ranks.ply")) == read_all(dir.file("tiled.ply")));  // the same bytes
  // --save-iterations in tiles: each pass's cloud, as the whole cloud's run writes it (its
  // normals unoriented in both).
  for (const char* pass : {"_iter1.ply", "_iter2.ply"}) {
    INFO(pass);
    const dfnf::PointCloud w = dfnf::read_point_cloud(dir.file(std::string("whole") + pass));
    const dfnf::PointCloud r = dfnf::read_point_cloud(dir.file(std::string("ranks") + pass));
    REQUIRE(w.size() == noisy.size());
    REQUIRE(r.size() == noisy.size());
    double position = 0, normal = 0;
    for (size_t i = 0; i < w.size(); ++i) {
      position = std::max(position, (w.points[i] - r.points[i]).norm());
      normal = std::max(normal, (w.normals[i] - r.normals[i]).norm());
    }
    CHECK(position < 1e-12);
    CHECK(normal < 1e-6);
    CHECK(w.find_scalar("label")->values == r.find_scalar("label")->values);
    CHECK(w.find_scalar("outlier")->values == r.find_scalar("outlier")->values);
  }
  CHECK_FALSE(std::filesystem::exists(dir.file("ranks_iter3.ply")));
  // Against the whole cloud: the same positions, labels and scores, the same normals up to the
  // sign that the orientation's trees choose (tile by tile here), oriented as consistently: as
  // many pairs of 10 nearest neighbours agree in sign, within a point in a hundred.
  const dfnf::PointCloud a = dfnf::read_point_cloud(dir.file("whole.ply")), b = dfnf::read_point_cloud(dir.file("tiled.ply"));
  REQUIRE(a.size() == noisy.size());
  REQUIRE(b.size() == noisy.size());
  double worst_position = 0, worst_normal = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    worst_position = std::max(worst_position, (a.points[i] - b.points[i]).norm());
    worst_normal = std::max(worst_normal, std::min((a.normals[i] - b.normals[i]).norm(), (a.normals[i] + b.normals[i]).norm()));
  }
  CHECK(worst_position < 1e-12);
  CHECK(worst_normal < 1e-6);
  const auto agreeing = [](const dfnf::PointCloud& cloud) {
    const dfnf::KdTree tree(cloud.points);
    std::vector<dfnf::Neighbor> near;
    size_t pairs = 0, agree = 0;
    for (size_t i = 0; i < cloud.size(); ++i) {
      tree.knn_search(cloud.points[i], 11, near);
      for (const dfnf::Neighbor& nb : near)
        if (nb.first != i) {
          ++pairs;
          agree += cloud.normals[i].dot(cloud.normals[nb.first]) > 0;
        }
    }
    return static_cast<double>(agree) / static_cast<double>(pairs);
  };
  CHECK(agreeing(b) > agreeing(a) - 0.01);
  CHECK(a.find_scalar("label")->values == b.find_scalar("label")->values);
  CHECK(a.find_scalar("quality")->values == b.find_scalar("quality")->values);
  CHECK(b.find_scalar("red")->values == red);
  const std::vector<double>& flags = b.find_scalar("outlier")->values;
  CHECK(a.find_scalar("outlier")->values == flags);
  CHECK(std::count(flags.begin(), flags.end(), 1.0) > 20);  // most of the 60 thrown off
}

TEST_CASE("dfnf-infer --outliers in tiles flags and places the outliers as the whole cloud does", "[infer][tiles][slow]") {
  // 6,000 noisy points of a CAD mesh, 2 % of them thrown 5 % of the diagonal off, in tiles of at
  // most 2,000; the normals unoriented, so that both runs report the same ones.
  dfnf::test::TempDir dir;
  const dfnf::TriangleMesh mesh = dfnf::read_mesh(dfnf::test::real_mesh_path("fandisk"));
  dfnf::PointCloud noisy;
  noisy.points = dfnf::add_gaussian_noise(dfnf::sample_mesh_by_area(mesh, {6000, 5}).points, 0.02, 6);
  const std::vector<uint8_t> thrown = dfnf::add_outliers(noisy.points, 0.02, 0.3, 8);
  dfnf::write_point_cloud(dir.file("in.ply"), noisy);
  const std::string models = std::string(DFNF_SOURCE_DIR) + "/models/default";
  const auto infer = [&](const std::string& out, const std::vector<std::string>& extra) {
    std::vector<std::string> args{DFNF_INFER_BINARY, "-m", models, "-i", dir.file("in.ply"), "-o", dir.file(out),
                                  "-k", "2", "-j", "1", "--outliers", "--orient", "none"};
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  };
  const Finished whole = run(infer("whole.ply", {}), dir.path.string());
  INFO(whole.log);
  REQUIRE(whole.code == 0);
  const Finished tiled = run(infer("tiled.ply", {"--tile-points", "2000"}), dir.path.string());
  INFO(tiled.log);
  REQUIRE(tiled.code == 0);
  CHECK(tiled.log.find("points flagged") != std::string::npos);
  const dfnf::PointCloud a = dfnf::read_point_cloud(dir.file("whole.ply")), b = dfnf::read_point_cloud(dir.file("tiled.ply"));
  REQUIRE(a.size() == noisy.size());
  REQUIRE(b.size() == noisy.size());
  const std::vector<double>& flags = b.find_scalar("outlier")->values;
  CHECK(a.find_scalar("outlier")->values == flags);
  size_t caught = 0;
  for (size_t i = 0; i < flags.size(); ++i) caught += thrown[i] && flags[i] == 1;
  INFO(caught << " of the 120 thrown points flagged");
  CHECK(caught > 60);
  double worst_position = 0, worst_normal = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    worst_position = std::max(worst_position, (a.points[i] - b.points[i]).norm());
    worst_normal = std::max(worst_normal, (a.normals[i] - b.normals[i]).norm());
  }
  CHECK(worst_position < 1e-12);
  CHECK(worst_normal < 1e-6);
  CHECK(a.find_scalar("label")->values == b.find_scalar("label")->values);
}
