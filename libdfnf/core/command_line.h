#pragma once
/// \file
/// The command-line policy of every dfnf binary, on CLI11. Header only, so that the library
/// itself does not depend on CLI11: only the binaries, which link it, include this.
#include <CLI/CLI.hpp>

#include <filesystem>

#include "core/run_main.h"

namespace dfnf {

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
