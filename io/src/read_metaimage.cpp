// MetaImage (.mha with the data after the header, .mhd with a detached data file).
#include <cmath>
#include <map>

#include "volume_layout.h"

namespace tptd::io {

using detail::fail;
using detail::quote;

namespace {

bool parse_bool(const std::string& v, bool& out) {
  const std::string l = detail::lower(v);
  if (l == "true" || l == "1" || l == "yes")
    out = true;
  else if (l == "false" || l == "0" || l == "no")
    out = false;
  else
    return false;
  return true;
}

}  // namespace

namespace detail {

VolumeLayout metaimage_layout(const std::string& path) {
  VolumeLayout layout;
  layout.path = path;
  const auto file = std::make_shared<const InputFile>(path);
  std::map<std::string, std::string> fields;
  std::size_t data_start = std::string::npos;
  int line_number = 0;
  std::string data_file;
  LineReader lines(*file, 0);
  std::string_view line;
  while (lines.next(line)) {
    ++line_number;
    line = detail::trim(line);
    if (line.empty()) continue;
    const auto eq = line.find('=');
    if (eq == std::string_view::npos)
      fail(path,
           "malformed MetaImage header line " + std::to_string(line_number) + ": " + quote(line));
    const std::string key = detail::lower(detail::trim(line.substr(0, eq)));
    const std::string value(detail::trim(line.substr(eq + 1)));
    if (key.empty())
      fail(path,
           "malformed MetaImage header line " + std::to_string(line_number) + ": " + quote(line));
    fields[key] = value;
    if (key == "elementdatafile") {
      data_file = value;
      data_start = lines.offset();
      break;
    }
    if (line_number > 1000)
      fail(path, "not a MetaImage header (no ElementDataFile in the first 1000 lines)");
  }
  if (data_start == std::string::npos)
    fail(path, "MetaImage header has no 'ElementDataFile' field");
  auto field = [&](const char* key) -> const std::string* {
    const auto it = fields.find(key);
    return it == fields.end() ? nullptr : &it->second;
  };
  auto required = [&](const char* key, const char* name) -> const std::string& {
    const std::string* v = field(key);
    if (!v) fail(path, std::string("MetaImage header has no '") + name + "' field");
    return *v;
  };

  if (const std::string* ot = field("objecttype"); ot && detail::lower(*ot) != "image")
    fail(path, "MetaImage ObjectType " + quote(*ot) + " is not supported (only Image)");
  std::size_t ndims;
  if (!detail::parse_size(required("ndims", "NDims"), ndims) || ndims < 1 || ndims > 16)
    fail(path, "bad MetaImage NDims " + quote(required("ndims", "NDims")));
  const auto size_tokens = detail::split_ws(required("dimsize", "DimSize"));
  if (size_tokens.size() != ndims)
    fail(path, "MetaImage DimSize has " + std::to_string(size_tokens.size()) +
                   " entries, NDims is " + std::to_string(ndims));
  std::vector<std::size_t> sizes;
  for (auto t : size_tokens) {
    sizes.push_back(detail::parse_size_field(t, path, "MetaImage DimSize entry"));
  }
  const auto dims = detail::to_3d_dims(sizes, path, "DimSize");

  if (const std::string* ch = field("elementnumberofchannels")) {
    std::size_t c;
    if (!detail::parse_size(*ch, c) || c != 1)
      fail(path, "MetaImage ElementNumberOfChannels " + quote(*ch) + " is not supported (only 1)");
  }
  static const std::pair<const char*, SampleType> kTypes[] = {
      {"met_char", SampleType::int8},     {"met_uchar", SampleType::uint8},
      {"met_short", SampleType::int16},   {"met_ushort", SampleType::uint16},
      {"met_int", SampleType::int32},     {"met_uint", SampleType::uint32},
      {"met_float", SampleType::float32}, {"met_double", SampleType::float64}};
  const std::string type_name = detail::lower(required("elementtype", "ElementType"));
  SampleType type{};
  bool known = false;
  for (const auto& [name, t] : kTypes)
    if (type_name == name) {
      type = t;
      known = true;
    }
  if (!known) fail(path, "unsupported MetaImage ElementType " + quote(type_name));

  auto read_vector = [&](const char* key, const char* name, std::array<double, 3>& out) -> bool {
    const std::string* v = field(key);
    if (!v) return false;
    const auto tokens = detail::split_ws(*v);
    if (tokens.size() != ndims)
      fail(path, std::string("MetaImage ") + name + " has " + std::to_string(tokens.size()) +
                     " entries, NDims is " + std::to_string(ndims));
    for (std::size_t a = 0; a < tokens.size() && a < 3; ++a)
      if (!detail::parse_double(tokens[a], out[a]))
        fail(path, std::string("bad MetaImage ") + name + " entry " + quote(tokens[a]));
    return true;
  };
  std::array<double, 3> spacing{1, 1, 1}, origin{0, 0, 0};
  if (!read_vector("elementspacing", "ElementSpacing", spacing))
    read_vector("elementsize", "ElementSize", spacing);
  if (!read_vector("offset", "Offset", origin))
    if (!read_vector("origin", "Origin", origin)) read_vector("position", "Position", origin);

  bool big_endian = false;
  if (const std::string* b = field("binarydatabyteordermsb");
      b || (b = field("elementbyteordermsb")))
    if (!parse_bool(*b, big_endian))
      fail(path, "bad MetaImage BinaryDataByteOrderMSB " + quote(*b));
  bool binary = true;
  if (const std::string* b = field("binarydata"))
    if (!parse_bool(*b, binary)) fail(path, "bad MetaImage BinaryData " + quote(*b));
  bool compressed = false;
  if (const std::string* c = field("compresseddata"))
    if (!parse_bool(*c, compressed)) fail(path, "bad MetaImage CompressedData " + quote(*c));
  std::size_t compressed_size = 0;
  bool have_compressed_size = false;
  if (const std::string* c = field("compresseddatasize")) {
    if (!detail::parse_size(*c, compressed_size))
      fail(path, "bad MetaImage CompressedDataSize " + quote(*c));
    have_compressed_size = true;
  }
  long long header_size = 0;
  if (const std::string* h = field("headersize"))
    if (!detail::parse_long(*h, header_size) || header_size < -1)
      fail(path, "bad MetaImage HeaderSize " + quote(*h));

  const std::size_t n = detail::checked_sample_count(dims, path);
  const std::size_t bytes = detail::checked_bytes(n, sample_type_size(type), path);

  std::string data_path = path;
  layout.data = file;
  std::size_t offset = data_start;
  if (detail::lower(data_file) == "local") {
    if (header_size > 0) fail(path, "MetaImage HeaderSize with LOCAL data is not supported");
  } else {
    if (data_file.empty() || detail::lower(data_file) == "list" ||
        data_file.find('%') != std::string::npos)
      fail(path, "MetaImage ElementDataFile " + quote(data_file) +
                     " is not supported (only LOCAL or one file)");
    const std::string detached = detail::join_path(detail::directory_of(path), data_file);
    data_path = detail::data_file_label(path, detached);
    layout.data = std::make_shared<const InputFile>(detached, data_path);
    const std::size_t data_size = layout.data->size();
    if (header_size == -1) {
      if (compressed) fail(path, "MetaImage HeaderSize -1 with CompressedData is not supported");
      if (bytes > data_size)
        fail(data_path, "truncated data: " + std::to_string(bytes) + " bytes of samples needed, " +
                            std::to_string(data_size) + " present");
      offset = data_size - bytes;
    } else {
      if (static_cast<std::size_t>(header_size) > data_size)
        fail(data_path, "truncated data: HeaderSize is past the end of the file");
      offset = static_cast<std::size_t>(header_size);
    }
  }
  std::size_t available = layout.data->size() - offset;
  if (!binary) {
    if (compressed) fail(path, "MetaImage ASCII data cannot be compressed");
    layout.encoding = SampleEncoding::ascii;
  } else if (compressed) {
    if (have_compressed_size) {
      if (compressed_size > available)
        fail(data_path, "truncated data: CompressedDataSize is " + std::to_string(compressed_size) +
                            " but only " + std::to_string(available) + " bytes follow");
      available = compressed_size;
    }
    layout.encoding = SampleEncoding::compressed;
  }
  layout.dims = dims;
  layout.spacing = spacing;
  layout.origin = origin;
  layout.type = type;
  layout.big_endian = big_endian;
  layout.data_label = data_path;
  layout.data_offset = offset;
  layout.data_size = available;
  finish_layout(layout);
  return layout;
}

}  // namespace detail

Volume read_metaimage(const std::string& path) {
  return detail::read_layout(detail::metaimage_layout(path));
}

}  // namespace tptd::io
