#pragma once
/// The `capkit` subcommands. Every one is listed, with its summary, in the table of commands.cpp;
/// run_main dispatches to it. A command declares its options once (<name>_options, on a
/// CommandLine): its usage line and `--help` come from there, and its entry point parses with the
/// same declaration. An entry point receives the arguments after the subcommand name and returns
/// the exit code; it throws UsageError for a bad command line (printed with the usage, exit code 2)
/// and capkit's exceptions for bad files (exit code 1).

#include <stdexcept>
#include <string>
#include <vector>

#include "cli/command_line.hpp"

namespace capkit::cli {

struct Command {
  const char* name;
  const char* summary;  ///< one line for `capkit --help`
  int (*run)(const std::vector<std::string>& args);
  void (*options)(CommandLine& line);  ///< declares the options (for the usage line and --help)
};

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Runs `capkit <args...>`: dispatches to the subcommand, reports errors, returns the exit code.
/// `capkit COMMAND --help` (or -h anywhere after the command) prints the command's usage, summary
/// and options (command_help) and returns 0.
int run_main(const std::vector<std::string>& args);

/// The names of every command, in the table's order.
[[nodiscard]] std::vector<std::string> command_names();

/// The options of a command, one per line with units and defaults (CommandLine::help), or nullptr
/// for an unknown command.
[[nodiscard]] const char* command_help(const std::string& command);

/// The entry points and their options, one file each (<name>_command.cpp).
int analyse(const std::vector<std::string>& args);
void analyse_options(CommandLine& line);
int solve(const std::vector<std::string>& args);
void solve_options(CommandLine& line);
int cases(const std::vector<std::string>& args);
void cases_options(CommandLine& line);
int sweep(const std::vector<std::string>& args);
void sweep_options(CommandLine& line);
int sweep_merge(const std::vector<std::string>& args);
void sweep_merge_options(CommandLine& line);
int muscle_analysis(const std::vector<std::string>& args);
void muscle_analysis_options(CommandLine& line);
int inverse_dynamics(const std::vector<std::string>& args);
void inverse_dynamics_options(CommandLine& line);
int static_optimization(const std::vector<std::string>& args);
void static_optimization_options(CommandLine& line);
int strongest_posture(const std::vector<std::string>& args);
void strongest_posture_options(CommandLine& line);
int strength_curves(const std::vector<std::string>& args);
void strength_curves_options(CommandLine& line);
int validate(const std::vector<std::string>& args);
void validate_options(CommandLine& line);
int plot(const std::vector<std::string>& args);
void plot_options(CommandLine& line);
int view(const std::vector<std::string>& args);
void view_options(CommandLine& line);
#ifdef CAPKIT_WITH_ROBOTS
int compare(const std::vector<std::string>& args);
void compare_options(CommandLine& line);
#endif

}  // namespace capkit::cli
