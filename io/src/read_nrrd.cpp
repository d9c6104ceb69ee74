// NRRD (.nrrd with attached data, .nhdr with a detached data file or attached data).
// Encodings raw, gzip and ascii; one data file (no LIST or format-string file lists).
#include <cmath>
#include <map>
#include <memory>

#include "volume_layout.h"

namespace tptd::io {

using detail::fail;
using detail::quote;

namespace {

bool nrrd_type(const std::string& t, SampleType& out) {
  static const std::pair<const char*, SampleType> kTypes[] = {
      {"signed char", SampleType::int8},
      {"int8", SampleType::int8},
      {"int8_t", SampleType::int8},
      {"uchar", SampleType::uint8},
      {"unsigned char", SampleType::uint8},
      {"uint8", SampleType::uint8},
      {"uint8_t", SampleType::uint8},
      {"short", SampleType::int16},
      {"short int", SampleType::int16},
      {"signed short", SampleType::int16},
      {"signed short int", SampleType::int16},
      {"int16", SampleType::int16},
      {"int16_t", SampleType::int16},
      {"ushort", SampleType::uint16},
      {"unsigned short", SampleType::uint16},
      {"unsigned short int", SampleType::uint16},
      {"uint16", SampleType::uint16},
      {"uint16_t", SampleType::uint16},
      {"int", SampleType::int32},
      {"signed int", SampleType::int32},
      {"int32", SampleType::int32},
      {"int32_t", SampleType::int32},
      {"uint", SampleType::uint32},
      {"unsigned int", SampleType::uint32},
      {"uint32", SampleType::uint32},
      {"uint32_t", SampleType::uint32},
      {"float", SampleType::float32},
      {"double", SampleType::float64}};
  for (const auto& [name, type] : kTypes)
    if (t == name) {
      out = type;
      return true;
    }
  return false;
}

// "(a,b,c)" -> numbers; "none" -> empty with ok.
bool parse_vector(std::string_view s, std::vector<double>& out) {
  out.clear();
  s = detail::trim(s);
  if (s.size() < 2 || s.front() != '(' || s.back() != ')') return false;
  s = s.substr(1, s.size() - 2);
  std::size_t start = 0;
  while (true) {
    const auto comma = s.find(',', start);
    const auto token =
        detail::trim(s.substr(start, comma == std::string_view::npos ? s.npos : comma - start));
    double v;
    if (!detail::parse_double(token, v)) return false;
    out.push_back(v);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return true;
}

// Splits "(a,b,c) none (d,e,f)" into tokens; vectors may contain spaces.
std::vector<std::string> split_vectors(std::string_view s) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
    if (i >= s.size()) break;
    std::size_t j = i;
    if (s[i] == '(') {
      j = s.find(')', i);
      j = j == std::string_view::npos ? s.size() : j + 1;
    } else {
      while (j < s.size() && s[j] != ' ' && s[j] != '\t') ++j;
    }
    out.emplace_back(s.substr(i, j - i));
    i = j;
  }
  return out;
}

}  // namespace

namespace detail {

VolumeLayout nrrd_layout(const std::string& path) {
  VolumeLayout layout;
  layout.path = path;
  const auto file = std::make_shared<const InputFile>(path);
  char magic[8];
  if (file->read_at(0, magic, 8) != 8 || std::string_view(magic, 7) != "NRRD000" ||
      magic[7] < '1' || magic[7] > '9')
    fail(path, "not a NRRD file (no 'NRRD000x' magic)");
  LineReader lines(*file, 0);
  if (!lines.skip_line()) fail(path, "malformed NRRD header (no line after the magic)");
  std::string_view line;

  // Header lines up to the first empty line (or the end of the file).
  std::map<std::string, std::string> fields;
  bool attached_data = false;
  std::size_t data_start = file->size();
  int line_number = 1;
  while (lines.next(line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty()) {
      attached_data = true;
      data_start = lines.offset();
      break;
    }
    if (line[0] == '#') continue;
    if (line.find(":=") != std::string_view::npos) continue;  // key/value pair, ignored
    const auto colon = line.find(": ");
    if (colon == std::string_view::npos)
      fail(path, "malformed NRRD header line " + std::to_string(line_number) + ": " + quote(line));
    const std::string key = detail::lower(detail::trim(line.substr(0, colon)));
    const std::string value(detail::trim(line.substr(colon + 2)));
    if (fields.count(key)) fail(path, "NRRD field '" + key + "' appears twice");
    fields[key] = value;
  }
  auto field = [&](const char* key) -> const std::string* {
    const auto it = fields.find(key);
    return it == fields.end() ? nullptr : &it->second;
  };
  auto required = [&](const char* key) -> const std::string& {
    const std::string* v = field(key);
    if (!v) fail(path, std::string("NRRD header has no '") + key + "' field");
    return *v;
  };

  SampleType type;
  const std::string type_name = detail::lower(required("type"));
  if (!nrrd_type(type_name, type)) fail(path, "unsupported NRRD type " + quote(type_name));

  std::size_t dimension;
  if (!detail::parse_size(required("dimension"), dimension) || dimension < 1 || dimension > 16)
    fail(path, "bad NRRD dimension " + quote(required("dimension")));

  const auto size_tokens = detail::split_ws(required("sizes"));
  if (size_tokens.size() != dimension)
    fail(path, "NRRD 'sizes' has " + std::to_string(size_tokens.size()) +
                   " entries, dimension is " + std::to_string(dimension));
  std::vector<std::size_t> sizes;
  for (auto t : size_tokens) {
    sizes.push_back(detail::parse_size_field(t, path, "NRRD size"));
  }
  const auto dims = detail::to_3d_dims(sizes, path, "sizes");

  const std::string encoding = detail::lower(required("encoding"));
  enum class Enc { raw, gzip, ascii } enc;
  if (encoding == "raw")
    enc = Enc::raw;
  else if (encoding == "gzip" || encoding == "gz")
    enc = Enc::gzip;
  else if (encoding == "ascii" || encoding == "text" || encoding == "txt")
    enc = Enc::ascii;
  else
    fail(path, "unsupported NRRD encoding " + quote(encoding) + " (supported: raw, gzip, ascii)");

  bool big_endian = false;
  if (const std::string* e = field("endian")) {
    const std::string v = detail::lower(*e);
    if (v == "big")
      big_endian = true;
    else if (v != "little")
      fail(path, "bad NRRD endian " + quote(*e));
  } else if (sample_type_size(type) > 1 && enc != Enc::ascii) {
    fail(path, "NRRD header has no 'endian' field");
  }

  std::array<double, 3> spacing{1, 1, 1}, origin{0, 0, 0};
  if (const std::string* sd = field("space directions")) {
    const auto tokens = split_vectors(*sd);
    if (tokens.size() != dimension)
      fail(path, "NRRD 'space directions' has " + std::to_string(tokens.size()) +
                     " entries, dimension is " + std::to_string(dimension));
    std::size_t spatial = 0;
    for (std::size_t a = 0; a < dimension; ++a) {
      if (detail::lower(tokens[a]) == "none") continue;
      std::vector<double> v;
      if (!parse_vector(tokens[a], v)) fail(path, "bad NRRD space direction " + quote(tokens[a]));
      double norm2 = 0;
      for (double c : v) norm2 += c * c;
      if (a < 3)
        spacing[a] = std::sqrt(norm2);
      else
        fail(path, "NRRD axis " + std::to_string(a) +
                       " has a space direction; only 3 spatial axes are supported");
      ++spatial;
    }
    (void)spatial;
  } else if (const std::string* sp = field("spacings")) {
    const auto tokens = detail::split_ws(*sp);
    if (tokens.size() != dimension)
      fail(path, "NRRD 'spacings' has " + std::to_string(tokens.size()) +
                     " entries, dimension is " + std::to_string(dimension));
    for (std::size_t a = 0; a < dimension && a < 3; ++a) {
      double v;
      if (!detail::parse_double(tokens[a], v)) fail(path, "bad NRRD spacing " + quote(tokens[a]));
      if (std::isnan(v)) continue;  // "nan": unknown, keep 1
      spacing[a] = v;
    }
  }
  if (const std::string* so = field("space origin")) {
    std::vector<double> v;
    if (!parse_vector(*so, v) || v.size() > 3) fail(path, "bad NRRD space origin " + quote(*so));
    for (std::size_t a = 0; a < v.size(); ++a) origin[a] = v[a];
  }

  // Where the data is.
  const std::string* data_file = field("data file");
  if (!data_file) data_file = field("datafile");
  std::string detached, detached_label;
  const std::string* data_path = &path;
  if (data_file) {
    // "LIST" and "<format> <min> <max> <step> [<dim>]" name several files; a name with spaces is
    // one
    if (*data_file == "LIST" || data_file->rfind("LIST ", 0) == 0 ||
        data_file->find('%') != std::string::npos)
      fail(path, "NRRD multi-file data (" + quote(*data_file) + ") is not supported");
    detached = detail::join_path(detail::directory_of(path), *data_file);
    detached_label = detail::data_file_label(path, detached);
    data_path = &detached_label;
  } else if (!attached_data) {
    fail(path, "NRRD header has no data (no empty line after the header and no 'data file')");
  }
  layout.data = data_file ? std::make_shared<const InputFile>(detached, detached_label) : file;
  layout.data_label = *data_path;
  const InputFile& data = *layout.data;
  std::size_t offset = data_file ? 0 : data_start;

  std::size_t line_skip = 0;
  if (const std::string* ls = field("line skip"); ls || (ls = field("lineskip"))) {
    if (!detail::parse_size(*ls, line_skip)) fail(path, "bad NRRD line skip " + quote(*ls));
  }
  LineReader data_lines(data, offset);
  for (std::size_t l = 0; l < line_skip; ++l)
    if (!data_lines.skip_line())
      fail(*data_path, "truncated data: fewer lines than NRRD 'line skip'");
  offset = data_lines.offset();
  long long byte_skip = 0;
  if (const std::string* bs = field("byte skip"); bs || (bs = field("byteskip"))) {
    if (!detail::parse_long(*bs, byte_skip) || byte_skip < -1)
      fail(path, "bad NRRD byte skip " + quote(*bs));
  }

  layout.dims = dims;
  layout.spacing = spacing;
  layout.origin = origin;
  layout.type = type;
  layout.big_endian = big_endian;
  const auto skip = static_cast<std::size_t>(byte_skip);
  if (enc == Enc::gzip) {
    if (byte_skip < 0) fail(path, "NRRD byte skip -1 needs raw encoding");
    layout.encoding = SampleEncoding::compressed;
    layout.inflated_skip = skip;
    layout.inflated_skip_problem = "truncated data: byte skip past the end";
  } else if (enc == Enc::raw && byte_skip == -1) {
    const std::size_t n = detail::checked_sample_count(dims, path);
    const std::size_t bytes = detail::checked_bytes(n, sample_type_size(type), path);
    if (bytes > data.size() - offset)
      fail(*data_path, "truncated data: " + std::to_string(bytes) + " bytes of samples needed, " +
                           std::to_string(data.size() - offset) + " present");
    offset = data.size() - bytes;
  } else {
    if (byte_skip < 0) fail(path, "NRRD byte skip -1 needs raw encoding");
    if (skip > data.size() - offset) fail(*data_path, "truncated data: byte skip past the end");
    offset += skip;
    layout.encoding = enc == Enc::raw ? SampleEncoding::raw : SampleEncoding::ascii;
  }
  layout.data_offset = offset;
  layout.data_size = data.size() - offset;
  finish_layout(layout);
  return layout;
}

}  // namespace detail

Volume read_nrrd(const std::string& path) {
  return detail::read_layout(detail::nrrd_layout(path));
}

}  // namespace tptd::io
