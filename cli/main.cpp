// tptd: topology preserving tetrahedral decomposition of trilinear cells and volumes.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "args.h"
#include "command.h"

namespace tptd::cli {

std::vector<Command>& command_list() {
  static std::vector<Command> list;
  return list;
}
const std::vector<Command>& commands() {
  return command_list();
}
void register_command(const Command& command) {
  command_list().push_back(command);
}

}  // namespace tptd::cli

namespace {

void print_help() {
  std::printf(
      "tptd - topology preserving tetrahedral decomposition of trilinear cells\n\n"
      "usage: tptd <command> [arguments]   (tptd <command> --help for details)\n\ncommands:\n");
  auto list = tptd::cli::commands();
  std::sort(list.begin(), list.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  for (const auto& c : list) {
    std::printf("  %-12.*s %.*s\n", int(c.name.size()), c.name.data(), int(c.summary.size()),
                c.summary.data());
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || tptd::cli::is_help(argv[1])) {
    print_help();
    return argc < 2 ? 2 : 0;
  }
  const std::string name = argv[1];
  for (const auto& c : tptd::cli::commands()) {
    if (c.name != name) continue;
    std::vector<std::string> args(argv + 2, argv + argc);
    try {
      return c.run(args);
    } catch (const tptd::cli::UsageError& e) {
      std::fprintf(stderr, "tptd %s: %s\n", name.c_str(), e.what());
      return 2;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "tptd %s: error: %s\n", name.c_str(), e.what());
      return 2;
    }
  }
  std::fprintf(stderr, "tptd: unknown command '%s' (tptd --help lists them)\n", name.c_str());
  return 2;
}
