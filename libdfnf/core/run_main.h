#pragma once
/// \file
/// What every dfnf binary does around its work: one exit-code policy, every exception turned
/// into one clear line, Ctrl-C leaving no temporary file, and the version.
#include <functional>
#include <string>

namespace dfnf {

constexpr int kExitOk = 0;            ///< the run did what was asked
constexpr int kExitError = 1;         ///< bad input, an output that cannot be written, any runtime error
constexpr int kExitUsage = 2;         ///< a command-line error (unknown option, missing or bad value)
constexpr int kExitInterrupted = 130; ///< stopped by SIGINT or SIGTERM

/// The project version (CMake's project(VERSION)).
const char* version();

/// The --help footer every binary shows: the exit codes above.
std::string exit_codes_help();

/// Runs `body` and returns its exit code. Any exception becomes one error line and
/// kExitError: dfnf::Error as is, std::bad_alloc as "not enough memory for `task`", anything
/// else (c10::Error, std::exception, ...) by the first line of its message.
int run_main(const std::string& task, const std::function<int()>& body);

/// Installs SIGINT and SIGTERM handlers that remove the temporary files of writes in progress
/// and exit with kExitInterrupted at once. (dfnf-train has its own handler, which saves a
/// checkpoint first.)
void exit_on_interrupt();

}  // namespace dfnf
