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

/// A number check for an option: `ok(value)` or the message "must be WHAT, not 'INPUT'";
/// `type` names the option's value in --help. CLI11's own NonNegativeNumber/PositiveNumber
/// print their range with a 309-digit bound.
inline CLI::Validator number_check(const std::string& what, bool (*ok)(double), const std::string& type) {
  return CLI::Validator(
      [what, ok](std::string& input) -> std::string {
        char* end = nullptr;
        const double value = std::strtod(input.c_str(), &end);
        if (input.empty() || end != input.c_str() + input.size()) return "'" + input + "' is not a number";
        return ok(value) ? std::string() : "must be " + what + ", not " + input;
      },
      type);
}
/// 0 or more and finite (NaN and infinity fail).
inline CLI::Validator non_negative() {
  return number_check("a finite number, 0 or more", [](double v) { return v >= 0 && std::isfinite(v); }, "NONNEGATIVE");
}
/// More than 0 and finite (NaN and infinity fail).
inline CLI::Validator positive() {
  return number_check("a finite number above 0", [](double v) { return v > 0 && std::isfinite(v); }, "POSITIVE");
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
