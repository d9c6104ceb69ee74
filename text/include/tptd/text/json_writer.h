#pragma once
// The one JSON writer of tptd (the CLI's --json outputs, the generated tables, reports): keys in
// the order written, numbers in shortest round-trip form (text/number.h), no whitespace unless
// asked for (Spacing::spaced: ", " between elements and ": " after keys, as the volume
// commands' --stats json). Deterministic by construction.
//
// Start here for tptd_text (namespace tptd::text), the text output every library and the CLI
// share: JsonWriter and json_string here, format_double and format_double_fixed (number.h),
// csv_field (csv.h), and parse_json (json_reader.h) to read our own outputs back. tptd_text
// depends on nothing else of ours.
#include <string>
#include <string_view>
#include <vector>

namespace tptd::text {

// Usage: JsonWriter w; w.begin_object().key("n").value(3).end_object(); w.str() is {"n":3}.
// Every call appends to str() and returns *this. Well-formedness is the caller's job and is not
// checked: inside an object, key() before each value; every begin_ matched by its end_ (an end_
// with nothing open is undefined behaviour).
class JsonWriter {
 public:
  enum class Spacing { compact, spaced };
  explicit JsonWriter(Spacing spacing = Spacing::compact) : spaced_(spacing == Spacing::spaced) {}
  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  JsonWriter& key(std::string_view k);  // k written as json_string(k)
  JsonWriter& value(double v);          // +-infinity as the strings "inf" / "-inf", NaN as null
  JsonWriter& value(long long v);
  JsonWriter& value(int v) { return value(static_cast<long long>(v)); }
  JsonWriter& value(bool v);
  JsonWriter& value(std::string_view v);
  JsonWriter& value(const char* v) { return value(std::string_view(v)); }
  JsonWriter& null();
  const std::string& str() const { return out_; }  // the text so far

 private:
  void separate();
  void write_string(std::string_view v);
  std::string out_;
  std::vector<bool> first_;  // per open container: no element written yet
  bool after_key_ = false;
  bool spaced_;
};

// `s` as a JSON string literal, quotes included: ", \\, \n, \t and the other control characters
// escaped.
// @param[in] s  bytes, written as they are apart from the escapes (UTF-8 passes through)
std::string json_string(std::string_view s);

}  // namespace tptd::text
