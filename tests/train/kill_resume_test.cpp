#include <torch/torch.h>  // before Catch: glog's CHECK must not replace Catch's

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "fixtures.h"
#include "infer/model_set.h"

extern char** environ;

namespace {

pid_t spawn(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  REQUIRE(posix_spawn(&pid, args[0].c_str(), nullptr, nullptr, argv.data(), environ) == 0);
  return pid;
}

int wait_for(pid_t pid, int* signal = nullptr) {
  int status = 0;
  waitpid(pid, &status, 0);
  if (signal) *signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

size_t rows(const std::string& csv) {
  std::ifstream in(csv);
  size_t n = 0;
  for (std::string line; std::getline(in, line);) n += !line.empty();
  return n ? n - 1 : 0;  // without the header
}

}  // namespace

TEST_CASE("kill -9 during training, then --resume: training continues from the last checkpoint", "[train][faults][slow]") {
  dfnf::test::TempDir dir;
  const std::string manifest = dfnf::test::build_tiny_dataset(dir.file("ds"), 2000);
  std::ifstream tiny(std::string(DFNF_SOURCE_DIR) + "/configs/tiny.yaml");
  std::string config((std::istreambuf_iterator<char>(tiny)), {});
  config.replace(config.find("build/datasets/tiny/manifest.tsv"), 32, manifest);
  dfnf::test::write_text(dir.file("tiny.yaml"), config);
  const std::string metrics = dir.file("run/classifier/metrics.csv"), checkpoint = dir.file("run/classifier/checkpoint.pt");
  const std::vector<std::string> train{DFNF_TRAIN_BINARY, "-c", dir.file("tiny.yaml"), "--models", "classifier",
                                       "-o", dir.file("run"), "-j", "1"};

  std::vector<std::string> first = train;
  first.insert(first.end(), {"--epochs", "100000"});
  const pid_t pid = spawn(first);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(3);
  while (rows(metrics) < 3 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  REQUIRE(rows(metrics) >= 3);
  REQUIRE(kill(pid, SIGKILL) == 0);
  int signal = 0;
  wait_for(pid, &signal);
  CHECK(signal == SIGKILL);

  // What the killed run left loads, and resuming runs the remaining epochs from there.
  const size_t done = rows(metrics);
  CHECK_NOTHROW(dfnf::load_model(checkpoint));
  std::vector<std::string> second = train;
  second.insert(second.end(), {"--epochs", std::to_string(done + 2), "--resume"});
  CHECK(wait_for(spawn(second)) == 0);
  REQUIRE(rows(metrics) == done + 2);
  std::ifstream in(metrics);
  std::string line;
  std::getline(in, line);
  for (size_t epoch = 1; std::getline(in, line); ++epoch) CHECK(line.substr(0, line.find(',')) == std::to_string(epoch));
  CHECK_NOTHROW(dfnf::load_model(dir.file("run/classifier/best.pt")));
}
