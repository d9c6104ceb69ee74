#pragma once
// Small, strict argument parsing shared by the subcommands.
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "tptd/text/number.h"

namespace tptd::cli {

// Bad arguments: the message is printed as "tptd <cmd>: <message>" and the exit status is 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A finite double, the whole string consumed; throws UsageError naming `what` otherwise.
double parse_finite_double(std::string_view text, std::string_view what);

// A non-negative integer written as a number ("20000", "2e4"); throws UsageError naming `what`.
long parse_count(std::string_view text, std::string_view what);

// The value after option args[i] (advancing i to it); UsageError "<what> needs a value" when
// args[i] is the last argument.
const std::string& option_value(const std::vector<std::string>& args, std::size_t& i,
                                std::string_view what);

// True when `arg` is "-h" or "--help".
bool is_help(std::string_view arg);

// Whether `path` ends in `ext` (".pvtu"), ASCII case-insensitively.
bool has_extension(std::string_view path, std::string_view ext);

// "a,b,,c" -> {"a", "b", "", "c"}; "" -> {""}.
std::vector<std::string> split_commas_list(const std::string& text);

using text::format_double;

}  // namespace tptd::cli
