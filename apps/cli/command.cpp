#include "cli/command.hpp"

#include <exception>
#include <iostream>

namespace capkit::cli {
namespace {
std::map<std::string, Command>& registry() {
  static std::map<std::string, Command> r;
  return r;
}

void print_help(std::ostream& os) {
  os << "capkit — task-space capacity of human and robot arms\n\nusage: capkit COMMAND [ARGS]\n\n"
        "commands:\n";
  for (const auto& [name, c] : registry()) os << "  " << c.usage << "\n      " << c.summary << "\n";
}
}  // namespace

bool register_command(Command command) {
  auto name = command.name;
  registry()[name] = std::move(command);
  return true;
}

const std::map<std::string, Command>& commands() { return registry(); }

int run_main(const std::vector<std::string>& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    print_help(args.empty() ? std::cerr : std::cout);
    return args.empty() ? 2 : 0;
  }
  auto it = registry().find(args[0]);
  if (it == registry().end()) {
    std::cerr << "capkit: unknown command '" << args[0] << "'\n\n";
    print_help(std::cerr);
    return 2;
  }
  try {
    return it->second.run(std::vector<std::string>(args.begin() + 1, args.end()));
  } catch (const UsageError& e) {
    std::cerr << "capkit " << it->first << ": " << e.what() << "\nusage: capkit " << it->second.usage
              << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "capkit " << it->first << ": error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace capkit::cli
