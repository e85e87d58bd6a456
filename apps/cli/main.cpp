#include "cli/command.hpp"

int main(int argc, char** argv) {
  return capkit::cli::run_main(std::vector<std::string>(argv + 1, argv + argc));
}
