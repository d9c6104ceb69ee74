#include "vtk_xml.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

#include "io_internal.h"

namespace tptd::io::detail {

namespace {

// Element types: the SampleType for up to 32 bits, or 64-bit integers handled here.
struct VtkType {
  bool ok = false;
  SampleType sample{};
  int int64 = 0;  // 1 = Int64, 2 = UInt64
  std::size_t size = 0;
};

VtkType vtk_type(const std::string& t) {
  static const std::pair<const char*, SampleType> kTypes[] = {
      {"Int8", SampleType::int8},       {"UInt8", SampleType::uint8},
      {"Int16", SampleType::int16},     {"UInt16", SampleType::uint16},
      {"Int32", SampleType::int32},     {"UInt32", SampleType::uint32},
      {"Float32", SampleType::float32}, {"Float64", SampleType::float64},
      {"Char", SampleType::int8},       {"UChar", SampleType::uint8}};
  VtkType out;
  for (const auto& [name, type] : kTypes)
    if (t == name) {
      out.ok = true;
      out.sample = type;
      out.size = sample_type_size(type);
    }
  if (t == "Int64" || t == "UInt64") {
    out.ok = true;
    out.int64 = t == "Int64" ? 1 : 2;
    out.size = 8;
  }
  return out;
}

}  // namespace

std::size_t vtk_type_size(const std::string& type) {
  return vtk_type(type).size;
}

namespace {

struct Block {
  const std::string& path;
  std::string_view bytes;
  std::size_t header_size;  // 4 or 8
  bool big_endian;
  bool zlib;

  std::size_t word(std::size_t index) const {
    const std::size_t at = index * header_size;
    if (at + header_size > bytes.size() || at / header_size != index)
      fail(path, "truncated VTK data block header");
    unsigned char b[8] = {};
    std::memcpy(b, bytes.data() + at, header_size);
    const bool swap = big_endian != (std::endian::native == std::endian::big);
    if (swap) std::reverse(b, b + header_size);
    if (header_size == 4) {
      std::uint32_t v;
      std::memcpy(&v, b, 4);
      return v;
    }
    std::uint64_t v;
    std::memcpy(&v, b, 8);
    return static_cast<std::size_t>(v);
  }

  // The uncompressed payload (at least `needed` bytes).
  std::string payload(std::size_t needed) const {
    if (!zlib) {
      const std::size_t nbytes = word(0);
      if (nbytes < needed)
        fail(path, "VTK data block has " + std::to_string(nbytes) + " bytes, " +
                       std::to_string(needed) + " needed");
      if (bytes.size() - header_size < needed)
        fail(path, "truncated data: VTK data block needs " + std::to_string(needed) + " bytes, " +
                       std::to_string(bytes.size() - header_size) + " present");
      return std::string(bytes.substr(header_size, needed));
    }
    const std::size_t nblocks = word(0), block_size = word(1), last_size = word(2);
    if (nblocks > bytes.size() / header_size) fail(path, "truncated VTK compression header");
    std::size_t total = 0;
    if (nblocks > 0) {
      if (block_size == 0 || last_size > block_size) fail(path, "bad VTK compression header");
      if (__builtin_mul_overflow(nblocks - 1, block_size, &total) ||
          __builtin_add_overflow(total, last_size ? last_size : block_size, &total))
        fail(path, "VTK compression header sizes overflow");
    }
    if (total < needed)
      fail(path, "VTK compressed data has " + std::to_string(total) + " bytes, " +
                     std::to_string(needed) + " needed");
    std::string out;
    std::size_t at = (3 + nblocks) * header_size;
    for (std::size_t b = 0; b < nblocks && out.size() < needed; ++b) {
      const std::size_t csize = word(3 + b);
      if (at > bytes.size() || csize > bytes.size() - at)
        fail(path,
             "truncated data: VTK compressed block " + std::to_string(b) + " is past the end");
      const std::size_t usize = (b + 1 == nblocks && last_size) ? last_size : block_size;
      out += detail::inflate_exactly(bytes.data() + at, csize, usize, path, "VTK compressed block");
      at += csize;
    }
    out.resize(needed);
    return out;
  }
};

}  // namespace

const VtkArray* VtkXml::find(const std::string& section, const std::string& name) const {
  for (const auto& a : arrays)
    if (a.section == section)
      if (const std::string* n = a.tag.attr("Name"); n && *n == name) return &a;
  return nullptr;
}

std::vector<double> vtk_numbers(const std::string& text, std::size_t count, const std::string& path,
                                const char* what) {
  const auto tokens = split_ws(text);
  if (tokens.size() != count)
    fail(path, std::string("VTK ") + what + " needs " + std::to_string(count) + " numbers, got " +
                   quote(text));
  std::vector<double> out;
  for (auto t : tokens) {
    double v;
    if (!parse_double(t, v)) fail(path, std::string("bad VTK ") + what + " " + quote(text));
    out.push_back(v);
  }
  return out;
}

VtkXml scan_vtk_xml(const std::string& path, const char* expected_type) {
  VtkXml x;
  x.path = path;
  x.file = read_file(path);
  const std::string& file = x.file;
  std::optional<Tag> vtkfile;
  std::vector<std::string> open;  // enclosing element names
  std::size_t pos = 0;
  while (auto tag = next_tag(file, pos, path)) {
    pos = tag->end;
    if (tag->closing) {
      if (!open.empty() && open.back() == tag->name) open.pop_back();
      continue;
    }
    if (!vtkfile) {
      if (tag->name != "VTKFile")
        fail(path, "not a VTK XML file (first element is <" + tag->name + ">)");
      vtkfile = *tag;
      if (!tag->self_closing) open.push_back(tag->name);
      continue;
    }
    if (tag->name == "DataArray") {
      VtkArray a;
      a.tag = *tag;
      a.section = open.empty() ? std::string() : open.back();
      a.begin = a.end = tag->end;
      if (!tag->self_closing) {
        const auto close = file.find("</DataArray", tag->end);
        if (close == std::string::npos) fail(path, "malformed XML: no </DataArray>");
        a.end = close;
        pos = close;
        open.push_back("DataArray");
      }
      x.arrays.push_back(std::move(a));
      continue;
    }
    if (tag->name == "AppendedData") {
      x.appended = *tag;
      const auto underscore = file.find('_', tag->end);
      if (underscore == std::string::npos)
        fail(path, "malformed VTK file: no '_' starting the appended data");
      for (std::size_t i = tag->end; i < underscore; ++i)
        if (!is_space(file[i]))
          fail(path, "malformed VTK file: text before the appended data's '_'");
      x.appended_start = underscore + 1;
      break;
    }
    if (tag->name == "Piece")
      x.pieces.push_back(*tag);
    else if (tag->name == "PointData") {
      if (const std::string* s = tag->attr("Scalars")) x.point_scalars = *s;
    } else if (tag->name == "CellData") {
      if (const std::string* s = tag->attr("Scalars")) x.cell_scalars = *s;
    } else if (!x.dataset && open.size() == 1) {
      x.dataset = *tag;
    }
    if (!tag->self_closing) open.push_back(tag->name);
  }
  if (!vtkfile) fail(path, "not a VTK XML file (no <VTKFile> element)");
  const std::string* t = vtkfile->attr("type");
  x.type = t ? *t : "";
  if (const std::string* v = vtkfile->attr("version")) x.version = *v;
  if (x.type != expected_type)
    fail(path, "VTK file type " + quote(x.type) + " is not supported (only " + expected_type + ")");
  if (const std::string* bo = vtkfile->attr("byte_order")) {
    if (*bo == "BigEndian")
      x.big_endian = true;
    else if (*bo != "LittleEndian")
      fail(path, "bad VTK byte_order " + quote(*bo));
  }
  if (const std::string* ht = vtkfile->attr("header_type")) {
    if (*ht == "UInt64")
      x.header_size = 8;
    else if (*ht != "UInt32")
      fail(path, "unsupported VTK header_type " + quote(*ht));
  }
  if (const std::string* c = vtkfile->attr("compressor")) {
    if (*c == "vtkZLibDataCompressor")
      x.zlib = true;
    else if (!c->empty())
      fail(path, "unsupported VTK compressor " + quote(*c) + " (only vtkZLibDataCompressor)");
  }
  if (!x.dataset || x.dataset->name != expected_type)
    fail(path, std::string("VTK file has no <") + expected_type + "> element");
  return x;
}

Samples decode_vtk_samples(const VtkXml& x, const VtkArray& array, std::size_t count,
                           std::size_t components, const std::string& what) {
  const std::string& path = x.path;
  const std::string& file = x.file;
  const Tag& da = array.tag;
  const std::string* tname = da.attr("type");
  const VtkType type = vtk_type(tname ? *tname : "");
  if (!type.ok)
    fail(path, "unsupported VTK DataArray type " + quote(tname ? *tname : "") + " of " + what);
  std::size_t nc = 1;
  if (const std::string* c = da.attr("NumberOfComponents"); c && !parse_size(*c, nc))
    fail(path, "bad NumberOfComponents of " + what);
  if (nc != components)
    fail(path, "VTK DataArray " + what + " with " + quote(std::to_string(nc)) +
                   " components is not supported (only " + std::to_string(components) + ")");
  const std::string* format = da.attr("format");
  if (!format) fail(path, "VTK DataArray " + what + " has no format");
  if (*format == "ascii")
    return decode_ascii_samples(std::string_view(file).substr(array.begin, array.end - array.begin),
                                count, path);
  const std::size_t needed = checked_bytes(count, type.size, path);
  std::string decoded;
  std::string_view block;
  if (*format == "binary") {
    decoded =
        base64_decode(std::string_view(file).substr(array.begin, array.end - array.begin), path);
    block = decoded;
  } else if (*format == "appended") {
    if (!x.appended)
      fail(path, "VTK DataArray " + what + " is appended but there is no <AppendedData>");
    const std::string* off = da.attr("offset");
    std::size_t offset;
    if (!off || !parse_size(*off, offset))
      fail(path, "VTK appended DataArray " + what + " has a bad offset");
    const std::size_t start = x.appended_start;
    if (offset > file.size() - start)
      fail(path, "truncated data: VTK appended offset is past the end");
    const std::string* enc = x.appended->attr("encoding");
    if (enc && *enc == "raw") {
      // the raw block ends where the closing tag starts (or at the end of the file)
      std::size_t end = file.rfind("</AppendedData>");
      if (end == std::string::npos || end < start + offset) end = file.size();
      block = std::string_view(file).substr(start + offset, end - start - offset);
    } else if (enc && *enc == "base64") {
      decoded = base64_decode(std::string_view(file).substr(start + offset), path);
      block = decoded;
    } else {
      fail(path, "unsupported VTK AppendedData encoding " + quote(enc ? *enc : ""));
    }
  } else {
    fail(path, "unsupported VTK DataArray format " + quote(*format));
  }
  const std::string payload =
      Block{path, block, x.header_size, x.big_endian, x.zlib}.payload(needed);
  if (type.int64 == 0) {
    MemorySource source(payload.data(), payload.size());
    return decode_stored_samples(source, type.sample, x.big_endian, count, path);
  }
  std::vector<double> out(count);
  const bool swap = x.big_endian != (std::endian::native == std::endian::big);
  for (std::size_t i = 0; i < count; ++i) {
    unsigned char b[8];
    std::memcpy(b, payload.data() + 8 * i, 8);
    if (swap) std::reverse(b, b + 8);
    if (type.int64 == 1) {
      std::int64_t v;
      std::memcpy(&v, b, 8);
      if (v > (std::int64_t{1} << 53) || v < -(std::int64_t{1} << 53))
        fail(path, "64-bit value of " + what + " too large");
      out[i] = static_cast<double>(v);
    } else {
      std::uint64_t v;
      std::memcpy(&v, b, 8);
      if (v > (std::uint64_t{1} << 53)) fail(path, "64-bit value of " + what + " too large");
      out[i] = static_cast<double>(v);
    }
  }
  return out;
}

std::vector<double> decode_vtk_array(const VtkXml& x, const VtkArray& array, std::size_t count,
                                     std::size_t components, const std::string& what) {
  return decode_vtk_samples(x, array, count, components, what).to_doubles();
}

}  // namespace tptd::io::detail
