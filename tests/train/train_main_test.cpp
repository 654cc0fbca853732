// dfnf-train as a process (train/train_main.cpp): arguments that would be ignored or would train
// nothing are errors before any work.
#include <torch/torch.h>  // before Catch: glog's CHECK must not replace Catch's

#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <fstream>
#include <iterator>

#include "fixtures.h"

namespace {

struct Finished {
  int code = -1;
  std::string log;  ///< stdout and stderr
};

// Runs dfnf-train with `args` (no shell metacharacters in them), in `folder`.
Finished train(const std::string& args, const dfnf::test::TempDir& folder) {
  const std::string log = folder.file("log.txt");
  const int status = std::system((std::string(DFNF_TRAIN_BINARY) + " " + args + " > " + log + " 2>&1").c_str());
  Finished done;
  done.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(log);
  done.log.assign(std::istreambuf_iterator<char>(in), {});
  return done;
}

}  // namespace

TEST_CASE("dfnf-train: a misspelt --models name, and zero or negative counts, are errors", "[train][errors]") {
  dfnf::test::TempDir dir;
  const std::string config = dir.file("c.yaml");
  dfnf::test::write_text(config, "models: [classifier, feature]\ndata: {manifest: " + dir.file("none.tsv") +
                                     "}\nrun: {output: " + dir.file("run") + "}\n");
  const Finished typo = train("-c " + config + " --models classifer", dir);
  CHECK(typo.code == 1);
  CHECK_THAT(typo.log, Catch::Matchers::Contains("'classifer'") && Catch::Matchers::Contains("classifier, feature"));
  for (const char* bad : {"--epochs 0", "--epochs -1", "--max-steps -5", "-j -1"}) {
    INFO(bad);
    const Finished done = train("-c " + config + " " + bad, dir);
    CHECK(done.code == 2);
  }
  CHECK_FALSE(std::filesystem::exists(dir.file("run")));
}
