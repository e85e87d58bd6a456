#pragma once
// The registry of `capkit` subcommands. A subcommand file defines its entry point and registers it:
//
//   static const bool registered = capkit::cli::register_command(
//       {"solve", "solve FILE.json [--out RESULT.json]", "solve one capkit-case/1 problem", &run});
//
// An entry point receives the arguments after the subcommand name and returns the exit code; it
// throws capkit::cli::UsageError for bad command lines (printed with the usage, exit code 2).

#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace capkit::cli {

struct Command {
  std::string name;
  std::string usage;    ///< e.g. "solve FILE.json [--out RESULT.json]"
  std::string summary;  ///< one line for `capkit --help`
  std::function<int(const std::vector<std::string>&)> run;
};

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

bool register_command(Command command);
const std::map<std::string, Command>& commands();

/// Runs `capkit <args...>`: dispatches to the subcommand, reports errors, returns the exit code.
int run_main(const std::vector<std::string>& args);

}  // namespace capkit::cli
