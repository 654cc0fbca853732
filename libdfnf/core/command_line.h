#pragma once
/// \file
/// The command-line policy of every dfnf binary, on CLI11. Header only, so that the library
/// itself does not depend on CLI11: only the binaries, which link it, include this.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/run_main.h"

namespace dfnf {

/// A number check for an option: `ok(value)` or the message "must be WHAT, not 'INPUT'".
/// CLI11's own NonNegativeNumber/PositiveNumber print their range with a 309-digit bound.
inline CLI::Validator number_check(const std::string& what, bool (*ok)(double)) {
  return CLI::Validator(
      [what, ok](std::string& input) -> std::string {
        char* end = nullptr;
        const double value = std::strtod(input.c_str(), &end);
        if (input.empty() || end != input.c_str() + input.size()) return "'" + input + "' is not a number";
        return ok(value) ? std::string() : "must be " + what + ", not " + input;
      },
      what == "positive" ? "POSITIVE" : "NONNEGATIVE");
}
/// 0 or more (NaN fails).
inline CLI::Validator non_negative() {
  return number_check("0 or more", [](double v) { return v >= 0 && std::isfinite(v); });
}
/// More than 0 (NaN fails).
inline CLI::Validator positive() {
  return number_check("positive", [](double v) { return v > 0 && std::isfinite(v); });
}

/// Adds --version and the exit-code footer to `app`, then parses. Returns -1 when the run
/// should go on; else the exit code: 0 after --help or --version, kExitUsage (2) after a
/// command-line error, which CLI11 has printed.
inline int parse_command_line(CLI::App& app, int argc, char** argv) {
  app.set_version_flag("--version", std::filesystem::path(argv[0]).filename().string() + " " + version());
  app.footer(exit_codes_help());
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kExitOk : kExitUsage;
  }
  return -1;
}

}  // namespace dfnf
