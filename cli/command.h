#pragma once
// The `tptd` program's subcommands. Each subcommand lives in its own *_command.cpp and registers
// itself with a static TPTD_COMMAND(...) so that main.cpp never changes when one is added.
#include <string>
#include <string_view>
#include <vector>

namespace tptd::cli {

// args: the arguments after the subcommand name. Returns the exit status
// (0 success, 1 a check failed, 2 bad input or arguments).
using CommandFn = int (*)(const std::vector<std::string>& args);

struct Command {
  std::string_view name;
  std::string_view summary;  // one line for `tptd --help`
  CommandFn run;
};

const std::vector<Command>& commands();
void register_command(const Command& command);

struct CommandRegistrar {
  explicit CommandRegistrar(const Command& command) { register_command(command); }
};

#define TPTD_COMMAND_CONCAT2(a, b) a##b
#define TPTD_COMMAND_CONCAT(a, b) TPTD_COMMAND_CONCAT2(a, b)
#define TPTD_COMMAND(name, summary, fn)                                                  \
  static const ::tptd::cli::CommandRegistrar TPTD_COMMAND_CONCAT(registrar_, __LINE__) { \
    { name, summary, fn }                                                                \
  }

}  // namespace tptd::cli
