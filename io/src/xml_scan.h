#pragma once
// A minimal scanner for VTK's XML files: element tags with their attributes, in order. Comments,
// <?...?> and <!...> are skipped; no entity decoding. Not a general XML parser.
#include <map>
#include <optional>
#include <string>

namespace tptd::io::detail {

struct Tag {
  std::string name;
  bool closing = false, self_closing = false;
  std::map<std::string, std::string> attrs;
  std::size_t end = 0;  // index just past '>'
  const std::string* attr(const char* key) const {
    const auto it = attrs.find(key);
    return it == attrs.end() ? nullptr : &it->second;
  }
};

bool is_space(char c);
// The next element tag at or after pos; nullopt at the end. InputError on malformed markup.
std::optional<Tag> next_tag(const std::string& text, std::size_t pos, const std::string& path);

}  // namespace tptd::io::detail
