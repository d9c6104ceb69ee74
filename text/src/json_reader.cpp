#include "tptd/text/json_reader.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace tptd::text {

namespace {

const char* type_name(JsonValue::Type t) {
  switch (t) {
    case JsonValue::Type::null:
      return "null";
    case JsonValue::Type::boolean:
      return "a boolean";
    case JsonValue::Type::number:
      return "a number";
    case JsonValue::Type::string:
      return "a string";
    case JsonValue::Type::array:
      return "an array";
    case JsonValue::Type::object:
      return "an object";
  }
  return "?";
}

[[noreturn]] void wrong_type(JsonValue::Type got, const char* wanted) {
  throw JsonError(std::string("expected ") + wanted + ", got " + type_name(got));
}

void append_utf8(std::string& out, unsigned cp) {
  if (cp < 0x80) {
    out += char(cp);
  } else if (cp < 0x800) {
    out += char(0xc0 | (cp >> 6));
    out += char(0x80 | (cp & 0x3f));
  } else if (cp < 0x10000) {
    out += char(0xe0 | (cp >> 12));
    out += char(0x80 | ((cp >> 6) & 0x3f));
    out += char(0x80 | (cp & 0x3f));
  } else {
    out += char(0xf0 | (cp >> 18));
    out += char(0x80 | ((cp >> 12) & 0x3f));
    out += char(0x80 | ((cp >> 6) & 0x3f));
    out += char(0x80 | (cp & 0x3f));
  }
}

}  // namespace

class JsonParser {
 public:
  explicit JsonParser(std::string_view s) : s_(s) {}

  JsonValue document() {
    JsonValue v = value(0);
    skip_space();
    if (p_ != s_.size()) fail("text after the JSON value");
    return v;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw JsonError("offset " + std::to_string(p_) + ": " + what);
  }
  void skip_space() {
    while (p_ < s_.size() && (s_[p_] == ' ' || s_[p_] == '\n' || s_[p_] == '\r' || s_[p_] == '\t'))
      ++p_;
  }
  char peek() {
    skip_space();
    if (p_ >= s_.size()) fail("unexpected end of input");
    return s_[p_];
  }
  void expect(char c) {
    if (peek() != c) fail(std::string("expected '") + c + "'");
    ++p_;
  }
  void literal(std::string_view word) {
    if (s_.substr(p_, word.size()) != word) fail("invalid literal");
    p_ += word.size();
  }

  JsonValue value(int depth) {
    if (depth > 256) fail("nesting deeper than 256");
    JsonValue v;
    const char c = peek();
    if (c == '{') {
      v.type_ = JsonValue::Type::object;
      ++p_;
      if (peek() == '}') {
        ++p_;
        return v;
      }
      for (;;) {
        if (peek() != '"') fail("expected a key");
        v.keys_.push_back(string_body());
        expect(':');
        v.items_.push_back(value(depth + 1));
        if (peek() == ',') {
          ++p_;
          continue;
        }
        expect('}');
        return v;
      }
    }
    if (c == '[') {
      v.type_ = JsonValue::Type::array;
      ++p_;
      if (peek() == ']') {
        ++p_;
        return v;
      }
      for (;;) {
        v.items_.push_back(value(depth + 1));
        if (peek() == ',') {
          ++p_;
          continue;
        }
        expect(']');
        return v;
      }
    }
    if (c == '"') {
      v.type_ = JsonValue::Type::string;
      v.text_ = string_body();
      return v;
    }
    if (c == 't' || c == 'f') {
      v.type_ = JsonValue::Type::boolean;
      v.bool_ = c == 't';
      literal(c == 't' ? "true" : "false");
      return v;
    }
    if (c == 'n') {
      literal("null");
      return v;
    }
    v.type_ = JsonValue::Type::number;
    v.text_ = number();
    return v;
  }

  std::string number() {
    const size_t start = p_;
    auto digits = [&] {
      const size_t d = p_;
      while (p_ < s_.size() && s_[p_] >= '0' && s_[p_] <= '9') ++p_;
      if (p_ == d) fail("invalid number");
    };
    if (p_ < s_.size() && s_[p_] == '-') ++p_;
    if (p_ < s_.size() && s_[p_] == '0')
      ++p_;
    else
      digits();
    if (p_ < s_.size() && s_[p_] == '.') {
      ++p_;
      digits();
    }
    if (p_ < s_.size() && (s_[p_] == 'e' || s_[p_] == 'E')) {
      ++p_;
      if (p_ < s_.size() && (s_[p_] == '+' || s_[p_] == '-')) ++p_;
      digits();
    }
    return std::string(s_.substr(start, p_ - start));
  }

  unsigned hex4() {
    if (p_ + 4 > s_.size()) fail("short \\u escape");
    unsigned cp = 0;
    for (int k = 0; k < 4; ++k) {
      const char h = s_[p_++];
      cp <<= 4;
      if (h >= '0' && h <= '9')
        cp |= unsigned(h - '0');
      else if (h >= 'a' && h <= 'f')
        cp |= unsigned(h - 'a' + 10);
      else if (h >= 'A' && h <= 'F')
        cp |= unsigned(h - 'A' + 10);
      else
        fail("invalid \\u escape");
    }
    return cp;
  }

  // At the opening quote; returns the decoded bytes.
  std::string string_body() {
    ++p_;
    std::string out;
    for (;;) {
      if (p_ >= s_.size()) fail("unterminated string");
      const char c = s_[p_++];
      if (c == '"') return out;
      if (static_cast<unsigned char>(c) < 0x20) fail("control character in a string");
      if (c != '\\') {
        out += c;
        continue;
      }
      if (p_ >= s_.size()) fail("unterminated string");
      const char e = s_[p_++];
      switch (e) {
        case '"':
        case '\\':
        case '/':
          out += e;
          break;
        case 'b':
          out += '\b';
          break;
        case 'f':
          out += '\f';
          break;
        case 'n':
          out += '\n';
          break;
        case 'r':
          out += '\r';
          break;
        case 't':
          out += '\t';
          break;
        case 'u': {
          unsigned cp = hex4();
          if (cp >= 0xd800 && cp < 0xdc00) {
            if (s_.substr(p_, 2) != "\\u") fail("unpaired surrogate");
            p_ += 2;
            const unsigned lo = hex4();
            if (lo < 0xdc00 || lo >= 0xe000) fail("unpaired surrogate");
            cp = 0x10000 + ((cp - 0xd800) << 10) + (lo - 0xdc00);
          } else if (cp >= 0xdc00 && cp < 0xe000) {
            fail("unpaired surrogate");
          }
          append_utf8(out, cp);
          break;
        }
        default:
          fail("invalid escape");
      }
    }
  }

  std::string_view s_;
  size_t p_ = 0;
};

bool JsonValue::as_bool() const {
  if (type_ != Type::boolean) wrong_type(type_, "a boolean");
  return bool_;
}

double JsonValue::as_double() const {
  if (type_ == Type::null) return std::numeric_limits<double>::quiet_NaN();
  if (type_ == Type::string && (text_ == "inf" || text_ == "-inf"))
    return text_[0] == '-' ? -HUGE_VAL : HUGE_VAL;
  if (type_ != Type::number) wrong_type(type_, "a number");
  return std::strtod(text_.c_str(), nullptr);
}

long long JsonValue::as_int() const {
  if (type_ != Type::number) wrong_type(type_, "an integer");
  if (text_.find_first_of(".eE") != std::string::npos)
    throw JsonError("expected an integer, got " + text_);
  errno = 0;
  const long long v = std::strtoll(text_.c_str(), nullptr, 10);
  if (errno == ERANGE) throw JsonError("integer out of range: " + text_);
  return v;
}

const std::string& JsonValue::as_string() const {
  if (type_ != Type::string) wrong_type(type_, "a string");
  return text_;
}

const std::vector<JsonValue>& JsonValue::items() const {
  if (type_ != Type::array) wrong_type(type_, "an array");
  return items_;
}

const std::vector<std::string>& JsonValue::keys() const {
  if (type_ != Type::object) wrong_type(type_, "an object");
  return keys_;
}

const std::vector<JsonValue>& JsonValue::values() const {
  if (type_ != Type::object) wrong_type(type_, "an object");
  return items_;
}

const JsonValue* JsonValue::find(std::string_view key) const {
  if (type_ != Type::object) wrong_type(type_, "an object");
  for (size_t i = 0; i < keys_.size(); ++i)
    if (keys_[i] == key) return &items_[i];
  return nullptr;
}

const JsonValue& JsonValue::at(std::string_view key) const {
  const JsonValue* v = find(key);
  if (!v) throw JsonError("missing key \"" + std::string(key) + "\"");
  return *v;
}

JsonValue parse_json(std::string_view text) {
  return JsonParser(text).document();
}

}  // namespace tptd::text
