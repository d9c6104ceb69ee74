#pragma once
// tptd fuzz --volumes (cli/fuzz_volumes_command.cpp), reached from tptd fuzz.
#include <string>
#include <vector>

namespace tptd::cli {

int run_fuzz_volumes(const std::vector<std::string>& args);

}  // namespace tptd::cli
