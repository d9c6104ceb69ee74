#include "xml_scan.h"

#include "io_internal.h"

namespace tptd::io::detail {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}

std::optional<Tag> next_tag(const std::string& text, std::size_t pos, const std::string& path) {
  while (true) {
    const auto lt = text.find('<', pos);
    if (lt == std::string::npos) return std::nullopt;
    if (text.compare(lt, 4, "<!--") == 0) {
      const auto e = text.find("-->", lt + 4);
      if (e == std::string::npos) fail(path, "malformed XML: unterminated comment");
      pos = e + 3;
      continue;
    }
    if (text.compare(lt, 2, "<?") == 0 || text.compare(lt, 2, "<!") == 0) {
      const auto e = text.find('>', lt);
      if (e == std::string::npos) fail(path, "malformed XML: unterminated declaration");
      pos = e + 1;
      continue;
    }
    Tag tag;
    std::size_t i = lt + 1;
    if (i < text.size() && text[i] == '/') {
      tag.closing = true;
      ++i;
    }
    const std::size_t name_start = i;
    while (i < text.size() && !is_space(text[i]) && text[i] != '>' && text[i] != '/') ++i;
    tag.name = text.substr(name_start, i - name_start);
    if (tag.name.empty()) fail(path, "malformed XML: empty tag name");
    while (true) {
      while (i < text.size() && is_space(text[i])) ++i;
      if (i >= text.size()) fail(path, "malformed XML: unterminated tag <" + tag.name);
      if (text[i] == '>') {
        tag.end = i + 1;
        return tag;
      }
      if (text[i] == '/') {
        if (i + 1 >= text.size() || text[i + 1] != '>')
          fail(path, "malformed XML in tag <" + tag.name);
        tag.self_closing = true;
        tag.end = i + 2;
        return tag;
      }
      const std::size_t key_start = i;
      while (i < text.size() && !is_space(text[i]) && text[i] != '=' && text[i] != '>' &&
             text[i] != '/')
        ++i;
      const std::string key = text.substr(key_start, i - key_start);
      while (i < text.size() && is_space(text[i])) ++i;
      if (key.empty() || i >= text.size() || text[i] != '=')
        fail(path, "malformed XML attribute in tag <" + tag.name);
      ++i;
      while (i < text.size() && is_space(text[i])) ++i;
      if (i >= text.size() || (text[i] != '"' && text[i] != '\''))
        fail(path, "malformed XML attribute " + quote(key) + " in tag <" + tag.name);
      const char q = text[i++];
      const auto close = text.find(q, i);
      if (close == std::string::npos)
        fail(path, "malformed XML: unterminated attribute " + quote(key));
      tag.attrs[key] = text.substr(i, close - i);
      i = close + 1;
    }
  }
}

}  // namespace tptd::io::detail
