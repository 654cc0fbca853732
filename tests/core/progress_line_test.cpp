// core/progress_line.h: what a terminal and a log file get.
#include "core/progress_line.h"

#include <catch2/catch.hpp>
#include <cstdio>
#include <string>

using dfnf::ProgressLine;
using Catch::Matchers::Contains;

namespace {
std::string contents(std::FILE* f) {
  std::fflush(f);
  std::rewind(f);
  std::string text;
  for (int c; (c = std::fgetc(f)) != EOF;) text.push_back(static_cast<char>(c));
  return text;
}
}  // namespace

TEST_CASE("progress goes to a log as plain lines, at most one per interval", "[core]") {
  std::FILE* log = std::tmpfile();
  REQUIRE(log);
  {
    ProgressLine line("dfnf-infer", 3600.0, log, /*terminal=*/0);
    line.update(0.0, "loading the models", -1);
    line.update(0.5, "pass 1/2: normals", 10);  // within the interval: not printed
    line.finish("done in 3.0 s");
  }
  const std::string text = contents(log);
  std::fclose(log);
  CHECK(text == ProgressLine::format("dfnf-infer", 0.0, "loading the models", -1) + "\ndfnf-infer done in 3.0 s\n");
  CHECK(text.find('\r') == std::string::npos);
  CHECK_THAT(ProgressLine::format("x", 0.5, "pass 1/2: normals", 80), Contains(" 50 %") && Contains("ETA 1m20s"));
  CHECK_THAT(ProgressLine::format("x", 2.0, "", -1), Contains("100 %") && Contains("ETA ?"));
}

TEST_CASE("on a terminal the line is redrawn in place and wiped before a log message", "[core]") {
  std::FILE* tty = std::tmpfile();
  REQUIRE(tty);
  ProgressLine line("dfnf-infer", 5.0, tty, /*terminal=*/1);
  line.update(0.25, "pass 1/3: classify", 30);
  line.clear();
  std::fputs("[info] pass 1/3 ...\n", tty);
  line.update(0.5, "pass 2/3: normals", 20);  // drawn again at once after clear()
  const std::string text = contents(tty);
  std::fclose(tty);
  CHECK(text.rfind("\r\033[K", 0) == 0);
  CHECK_THAT(text, Contains("\r\033[K[info] pass 1/3 ...\n\r\033[K"));
  CHECK_THAT(text, Contains("pass 2/3: normals"));
  CHECK(text.find('\n') == text.find("...\n") + 3);  // the bar itself never ends a line
}
