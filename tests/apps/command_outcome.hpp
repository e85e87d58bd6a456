#pragma once
// Runs `capkit ARGS` in the test's own process (cli::run_main, as the executable's main does) and
// captures what it printed, for the command-line tests.

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "cli/command.hpp"

namespace capkit::testing {

/// What a command run returned: its exit code and what it wrote to stdout and stderr.
struct Outcome {
  int code;
  std::string out, err;
};

/// Runs `capkit ARGS`, capturing stdout and stderr.
inline Outcome run_capkit(const std::vector<std::string>& args) {
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  const int code = cli::run_main(args);
  std::string out = ::testing::internal::GetCapturedStdout();
  return {code, std::move(out), ::testing::internal::GetCapturedStderr()};
}

/// Runs `capkit COMMAND ARGS`.
inline Outcome run_command(const std::string& command, std::vector<std::string> args) {
  args.insert(args.begin(), command);
  return run_capkit(args);
}

}  // namespace capkit::testing
