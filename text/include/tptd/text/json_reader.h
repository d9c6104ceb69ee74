#pragma once
// A small JSON reader: the counterpart of JsonWriter for reading our own outputs back (tptd prove
// --merge, tptd fuzz --merge). Objects keep their keys in the order written; numbers keep their
// text, so integers read back exactly (as_int) and doubles read back to the value written
// (as_double, shortest round-trip text). Strict: any malformed input throws JsonError.
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace tptd::text {

class JsonError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class JsonValue {
 public:
  enum class Type { null, boolean, number, string, array, object };
  Type type() const { return type_; }
  bool is_null() const { return type_ == Type::null; }

  // Each throws JsonError when the value is not of that type.
  bool as_bool() const;
  // A number, or the strings "inf" / "-inf" (JsonWriter's infinities); null reads as NaN.
  double as_double() const;
  long long as_int() const;  // an integer number (no fraction, no exponent) in range
  const std::string& as_string() const;
  const std::vector<JsonValue>& items() const;   // an array's elements
  const std::vector<std::string>& keys() const;  // an object's keys, in order
  const std::vector<JsonValue>& values() const;  // an object's values, parallel to keys()
  // An object's member: nullptr / JsonError when there is none (the first one of that key).
  const JsonValue* find(std::string_view key) const;
  const JsonValue& at(std::string_view key) const;

 private:
  friend class JsonParser;
  Type type_ = Type::null;
  bool bool_ = false;
  std::string text_;  // string: the decoded bytes; number: its text
  std::vector<JsonValue> items_;
  std::vector<std::string> keys_;
};

// @param[in] text  one JSON value, whitespace around it allowed (nesting at most 256 deep)
// @return  the value; throws JsonError ("offset N: what") on malformed input
JsonValue parse_json(std::string_view text);

}  // namespace tptd::text
