#include <torch/torch.h>  // before Catch: glog's CHECK must not replace Catch's

#include <netinet/in.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>

#include "fixtures.h"

extern char** environ;

namespace {

// A port that was free a moment ago (bind to 0, read it back).
int free_port() {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr);
  socklen_t len = sizeof addr;
  getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len);
  const int port = ntohs(addr.sin_port);
  close(fd);
  return port;
}

pid_t start_rank(const std::vector<std::string>& args, int rank, int world, int port) {
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e) env.emplace_back(*e);
  env.push_back("MASTER_ADDR=127.0.0.1");
  env.push_back("MASTER_PORT=" + std::to_string(port));
  env.push_back("RANK=" + std::to_string(rank));
  env.push_back("WORLD_SIZE=" + std::to_string(world));
  std::vector<char*> argv, envp;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  for (const auto& e : env) envp.push_back(const_cast<char*>(e.c_str()));
  envp.push_back(nullptr);
  pid_t pid = 0;
  REQUIRE(posix_spawn(&pid, args[0].c_str(), nullptr, nullptr, argv.data(), envp.data()) == 0);
  return pid;
}

int wait_for(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST_CASE("two ranks on 127.0.0.1 hold identical parameters, equal to one process with the global batch",
          "[train][distributed][slow]") {
  dfnf::test::TempDir dir;
  const std::string manifest = dfnf::test::build_tiny_dataset(dir.file("ds"), 2000);
  const std::string helper = DFNF_DISTRIBUTED_HELPER;
  const std::string steps = "5";
  const int port = free_port();
  const pid_t r0 = start_rank({helper, manifest, dir.file("run2"), steps, dir.file("rank0.pt")}, 0, 2, port);
  const pid_t r1 = start_rank({helper, manifest, dir.file("run2"), steps, dir.file("rank1.pt")}, 1, 2, port);
  CHECK(wait_for(r0) == 0);
  CHECK(wait_for(r1) == 0);
  const pid_t single = start_rank({helper, manifest, dir.file("run1"), steps, dir.file("single.pt")}, 0, 1, port);
  CHECK(wait_for(single) == 0);
  torch::Tensor p0, p1, p;
  torch::load(p0, dir.file("rank0.pt"));
  torch::load(p1, dir.file("rank1.pt"));
  torch::load(p, dir.file("single.pt"));
  CHECK(torch::equal(p0, p1));
  // Same global batch of 32: the ranks average two halves' gradients. LeNet has no BatchNorm,
  // so only the summation order differs.
  CHECK(torch::allclose(p0, p, /*rtol=*/1e-4, /*atol=*/1e-5));
  CHECK(std::filesystem::exists(dir.file("run2/checkpoint.pt")));  // rank 0 writes, rank 1 does not
}
