#include "io_test_util.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace tptd::io::test {

TempDir::TempDir() {
  const char* base = std::getenv("TMPDIR");
  std::string tmpl = std::string(base && *base ? base : "/tmp") + "/tptd-io-test-XXXXXX";
  std::vector<char> buf(tmpl.begin(), tmpl.end());
  buf.push_back('\0');
  if (!::mkdtemp(buf.data())) throw std::runtime_error("mkdtemp failed");
  path_ = buf.data();
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::permissions(path_, std::filesystem::perms::owner_all, ec);
  std::filesystem::remove_all(path_, ec);
}

std::vector<std::string> TempDir::entries() const {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(path_))
    out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

void write_bytes(const std::string& path, const std::string& bytes) {
  // a new file each time: truncating and rewriting makes ext4 flush on close (auto_da_alloc)
  std::error_code ec;
  std::filesystem::remove(path, ec);
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("cannot write " + path);
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool exists(const std::string& path) {
  return std::filesystem::exists(path);
}

static std::string deflate_with(const std::string& data, int window_bits) {
  z_stream z{};
  if (deflateInit2(&z, 6, Z_DEFLATED, window_bits, 8, Z_DEFAULT_STRATEGY) != Z_OK)
    throw std::runtime_error("deflateInit2");
  std::string out(deflateBound(&z, data.size()) + 64, '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
  z.avail_in = static_cast<uInt>(data.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  if (deflate(&z, Z_FINISH) != Z_STREAM_END) throw std::runtime_error("deflate");
  out.resize(z.total_out);
  deflateEnd(&z);
  return out;
}

std::string zlib_compress(const std::string& data) {
  return deflate_with(data, 15);
}
std::string gzip_compress(const std::string& data) {
  return deflate_with(data, 15 + 16);
}

std::string base64_encode(const std::string& data) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < data.size(); i += 3) {
    const unsigned v = (unsigned(static_cast<unsigned char>(data[i])) << 16) |
                       (unsigned(static_cast<unsigned char>(data[i + 1])) << 8) |
                       unsigned(static_cast<unsigned char>(data[i + 2]));
    out += k[v >> 18];
    out += k[(v >> 12) & 63];
    out += k[(v >> 6) & 63];
    out += k[v & 63];
  }
  if (i < data.size()) {
    unsigned v = unsigned(static_cast<unsigned char>(data[i])) << 16;
    if (i + 1 < data.size()) v |= unsigned(static_cast<unsigned char>(data[i + 1])) << 8;
    out += k[v >> 18];
    out += k[(v >> 12) & 63];
    out += i + 1 < data.size() ? k[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string garbled(const std::string& bytes, std::mt19937& rng) {
  std::string g = bytes;
  const int edits = 1 + static_cast<int>(rng() % 4);
  for (int e = 0; e < edits; ++e) {
    const std::size_t at = rng() % g.size();
    switch (rng() % 4) {
      case 0:
        g[at] = static_cast<char>(rng());
        break;
      case 1:
        g[at] = "0123456789 \n-:=()<>\"e."[rng() % 22];
        break;
      case 2:
        g.erase(at, 1 + rng() % 8);
        break;
      default:
        g.insert(g.begin() + static_cast<std::ptrdiff_t>(at), 1 + rng() % 4, "9\n \0"[rng() % 4]);
        break;
    }
    if (g.empty()) g.push_back('x');
  }
  return g;
}

std::string type_label(SampleType t) {
  return std::string(sample_type_name(t));
}

Volume sample_volume(SampleType type, std::array<std::size_t, 3> dims) {
  Volume v;
  v.dims = dims;
  v.spacing = {0.5, 1.25, 2.0};
  v.origin = {-10.5, 3.25, 7.0};
  const std::size_t n = dims[0] * dims[1] * dims[2];
  v.values.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto s = static_cast<long long>(i);
    switch (type) {
      case SampleType::uint8:
        v.values.doubles()[i] = static_cast<double>((s * 37 + 11) % 256);
        break;
      case SampleType::int8:
        v.values.doubles()[i] = static_cast<double>((s * 37) % 256 - 128);
        break;
      case SampleType::int16:
        v.values.doubles()[i] = static_cast<double>((s * 1237) % 65536 - 32768);
        break;
      case SampleType::uint16:
        v.values.doubles()[i] = static_cast<double>((s * 1237 + 5) % 65536);
        break;
      case SampleType::int32:
        v.values.doubles()[i] = static_cast<double>(s * 123457 - (1LL << 30));
        break;
      case SampleType::uint32:
        v.values.doubles()[i] = static_cast<double>((s * 2654435761LL) % (1LL << 32));
        break;
      case SampleType::float32:
        v.values.doubles()[i] = static_cast<double>(static_cast<float>(s * 0.37 - 5.1));
        break;
      case SampleType::float64:
        v.values.doubles()[i] = s * 0.1 - 3.3 + 1e-7 * s * s;
        break;
    }
  }
  return v;
}

std::string encode_samples(const Volume& v, SampleType type, bool big) {
  std::string out;
  for (double x : v.values) {
    switch (type) {
      case SampleType::uint8:
        put(out, static_cast<std::uint8_t>(x), big);
        break;
      case SampleType::int8:
        put(out, static_cast<std::int8_t>(x), big);
        break;
      case SampleType::int16:
        put(out, static_cast<std::int16_t>(x), big);
        break;
      case SampleType::uint16:
        put(out, static_cast<std::uint16_t>(x), big);
        break;
      case SampleType::int32:
        put(out, static_cast<std::int32_t>(x), big);
        break;
      case SampleType::uint32:
        put(out, static_cast<std::uint32_t>(x), big);
        break;
      case SampleType::float32:
        put(out, static_cast<float>(x), big);
        break;
      case SampleType::float64:
        put(out, x, big);
        break;
    }
  }
  return out;
}

std::string ascii_samples(const Volume& v) {
  std::string out;
  char buf[64];
  for (std::size_t i = 0; i < v.values.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.17g", v.values[i]);
    out += buf;
    out += (i % 7 == 6) ? '\n' : ' ';
  }
  return out;
}

static int nifti_code(SampleType t) {
  switch (t) {
    case SampleType::uint8:
      return 2;
    case SampleType::int16:
      return 4;
    case SampleType::int32:
      return 8;
    case SampleType::float32:
      return 16;
    case SampleType::float64:
      return 64;
    case SampleType::int8:
      return 256;
    case SampleType::uint16:
      return 512;
    case SampleType::uint32:
      return 768;
  }
  return 0;
}

std::string make_nifti(const Volume& v, const NiftiOptions& o) {
  std::string h(348, '\0');
  auto at = [&](std::size_t offset, auto value) {
    std::string b;
    put(b, value, o.big_endian);
    h.replace(offset, b.size(), b);
  };
  at(0, std::int32_t{348});
  at(40, std::int16_t{3});
  for (int a = 0; a < 3; ++a) at(42 + 2 * a, static_cast<std::int16_t>(v.dims[a]));
  for (int a = 3; a < 7; ++a) at(42 + 2 * a, std::int16_t{1});
  at(70, static_cast<std::int16_t>(nifti_code(o.type)));
  at(72, static_cast<std::int16_t>(8 * sample_type_size(o.type)));
  at(76, 1.0f);
  for (int a = 0; a < 3; ++a) at(80 + 4 * a, static_cast<float>(v.spacing[a]));
  at(108, static_cast<float>(o.vox_offset));
  at(112, o.slope);
  at(116, o.inter);
  at(252, static_cast<std::int16_t>(o.qform_code));
  at(254, static_cast<std::int16_t>(o.sform_code));
  for (int a = 0; a < 3; ++a) at(268 + 4 * a, static_cast<float>(o.qform_code ? v.origin[a] : 0));
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c)
      at(280 + 16 * r + 4 * c, static_cast<float>(r == c ? v.spacing[r] : 0));
    at(280 + 16 * r + 12, static_cast<float>(o.sform_code ? v.origin[r] : 0));
  }
  h.replace(344, 4, std::string("n+1\0", 4));
  std::string file = h + std::string(static_cast<std::size_t>(o.vox_offset) - 348, '\0');
  // data are stored so that slope*stored + inter == v
  Volume stored = v;
  if (o.slope != 0)
    for (double& x : stored.values) x = (x - o.inter) / o.slope;
  file += encode_samples(stored, o.type, o.big_endian);
  return o.gzip ? gzip_compress(file) : file;
}

static const char* nrrd_type_name(SampleType t) {
  switch (t) {
    case SampleType::uint8:
      return "uchar";
    case SampleType::int8:
      return "signed char";
    case SampleType::int16:
      return "short";
    case SampleType::uint16:
      return "unsigned short";
    case SampleType::int32:
      return "int";
    case SampleType::uint32:
      return "uint";
    case SampleType::float32:
      return "float";
    case SampleType::float64:
      return "double";
  }
  return "";
}

static std::string exact(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::string nrrd_data(const Volume& v, const NrrdOptions& o) {
  if (o.encoding == "ascii") return ascii_samples(v);
  const std::string raw = encode_samples(v, o.type, o.big_endian);
  return o.encoding == "gzip" ? gzip_compress(raw) : raw;
}

std::string make_nrrd(const Volume& v, const NrrdOptions& o) {
  std::string h = "NRRD0004\n# Complete NRRD file format specification at:\n";
  h += std::string("type: ") + nrrd_type_name(o.type) + "\n";
  h += "dimension: 3\n";
  h += "sizes: " + std::to_string(v.dims[0]) + " " + std::to_string(v.dims[1]) + " " +
       std::to_string(v.dims[2]) + "\n";
  h += "encoding: " + o.encoding + "\n";
  if (sample_type_size(o.type) > 1)
    h += std::string("endian: ") + (o.big_endian ? "big" : "little") + "\n";
  if (o.space_directions) {
    h += "space: left-posterior-superior\n";
    h += "space directions: (" + exact(v.spacing[0]) + ",0,0) (0," + exact(v.spacing[1]) +
         ",0) (0,0," + exact(v.spacing[2]) + ")\n";
    h += "kinds: domain domain domain\n";
  } else {
    h += "spacings: " + exact(v.spacing[0]) + " " + exact(v.spacing[1]) + " " +
         exact(v.spacing[2]) + "\n";
  }
  h += "space origin: (" + exact(v.origin[0]) + "," + exact(v.origin[1]) + "," +
       exact(v.origin[2]) + ")\n";
  h += "content:=ignored key value\n";
  if (!o.data_file.empty()) return h + "data file: " + o.data_file + "\n";
  return h + "\n" + nrrd_data(v, o);
}

static const char* met_type(SampleType t) {
  switch (t) {
    case SampleType::uint8:
      return "MET_UCHAR";
    case SampleType::int8:
      return "MET_CHAR";
    case SampleType::int16:
      return "MET_SHORT";
    case SampleType::uint16:
      return "MET_USHORT";
    case SampleType::int32:
      return "MET_INT";
    case SampleType::uint32:
      return "MET_UINT";
    case SampleType::float32:
      return "MET_FLOAT";
    case SampleType::float64:
      return "MET_DOUBLE";
  }
  return "";
}

std::string metaimage_data(const Volume& v, const MetaOptions& o) {
  const std::string raw = encode_samples(v, o.type, o.big_endian);
  return o.compressed ? zlib_compress(raw) : raw;
}

std::string make_metaimage_header(const Volume& v, const MetaOptions& o) {
  std::string h = "ObjectType = Image\nNDims = 3\n";
  h += std::string("BinaryData = True\nBinaryDataByteOrderMSB = ") +
       (o.big_endian ? "True" : "False") + "\n";
  h += std::string("CompressedData = ") + (o.compressed ? "True" : "False") + "\n";
  if (o.compressed)
    h += "CompressedDataSize = " + std::to_string(metaimage_data(v, o).size()) + "\n";
  h += "TransformMatrix = 1 0 0 0 1 0 0 0 1\n";
  h +=
      "Offset = " + exact(v.origin[0]) + " " + exact(v.origin[1]) + " " + exact(v.origin[2]) + "\n";
  h += "CenterOfRotation = 0 0 0\nAnatomicalOrientation = RAI\n";
  h += "ElementSpacing = " + exact(v.spacing[0]) + " " + exact(v.spacing[1]) + " " +
       exact(v.spacing[2]) + "\n";
  h += "DimSize = " + std::to_string(v.dims[0]) + " " + std::to_string(v.dims[1]) + " " +
       std::to_string(v.dims[2]) + "\n";
  h += std::string("ElementType = ") + met_type(o.type) + "\n";
  h += "ElementDataFile = " + o.data_file + "\n";
  return h;
}

static const char* vtk_type_name(SampleType t) {
  switch (t) {
    case SampleType::uint8:
      return "UInt8";
    case SampleType::int8:
      return "Int8";
    case SampleType::int16:
      return "Int16";
    case SampleType::uint16:
      return "UInt16";
    case SampleType::int32:
      return "Int32";
    case SampleType::uint32:
      return "UInt32";
    case SampleType::float32:
      return "Float32";
    case SampleType::float64:
      return "Float64";
  }
  return "";
}

std::string make_vti(const Volume& v, const VtiOptions& o) {
  const bool big = o.big_endian;
  auto header_word = [&](std::string& out, std::uint64_t x) {
    if (o.uint64_header)
      put(out, x, big);
    else
      put(out, static_cast<std::uint32_t>(x), big);
  };
  const std::string raw = encode_samples(v, o.type, big);
  // VTK writes header and data as separately encoded pieces.
  std::string header, data;
  if (o.zlib) {
    // blocks of 64 bytes so that several blocks (and a partial last one) occur
    const std::size_t bs = 64;
    const std::size_t nblocks = (raw.size() + bs - 1) / bs;
    std::vector<std::string> blocks;
    for (std::size_t b = 0; b < nblocks; ++b)
      blocks.push_back(zlib_compress(raw.substr(b * bs, bs)));
    header_word(header, nblocks);
    header_word(header, bs);
    header_word(header, raw.size() % bs);
    for (const auto& b : blocks) header_word(header, b.size());
    for (const auto& b : blocks) data += b;
  } else {
    header_word(header, raw.size());
    data = raw;
  }
  std::string extent;
  for (int a = 0; a < 3; ++a)
    extent += std::to_string(o.extent_start[a]) + " " +
              std::to_string(o.extent_start[a] + static_cast<long>(v.dims[a]) - 1) +
              (a < 2 ? " " : "");
  std::string origin;
  for (int a = 0; a < 3; ++a)
    origin += exact(v.origin[a] - o.extent_start[a] * v.spacing[a]) + (a < 2 ? " " : "");
  std::string f = "<?xml version=\"1.0\"?>\n<!-- a comment <with> brackets -->\n";
  f += std::string("<VTKFile type=\"ImageData\" version=\"1.0\" byte_order=\"") +
       (big ? "BigEndian" : "LittleEndian") + "\" header_type=\"" +
       (o.uint64_header ? "UInt64" : "UInt32") + "\"" +
       (o.zlib ? " compressor=\"vtkZLibDataCompressor\"" : "") + ">\n";
  f += "  <ImageData WholeExtent=\"" + extent + "\" Origin=\"" + origin + "\" Spacing=\"" +
       exact(v.spacing[0]) + " " + exact(v.spacing[1]) + " " + exact(v.spacing[2]) +
       "\" Direction=\"1 0 0 0 1 0 0 0 1\">\n";
  f += "    <Piece Extent=\"" + extent + "\">\n";
  f += "      <PointData Scalars=\"density\">\n";
  // a decoy array before the chosen one
  f += "        <DataArray type=\"Float32\" Name=\"decoy\" format=\"ascii\">1 2 3</DataArray>\n";
  f += std::string("        <DataArray type=\"") + vtk_type_name(o.type) + "\" Name=\"density\" ";
  std::string appended;
  if (o.format == "ascii") {
    f += "format=\"ascii\" RangeMin=\"0\">\n" + ascii_samples(v) + "\n        </DataArray>\n";
  } else if (o.format == "binary") {
    f += "format=\"binary\">\n          " + base64_encode(header) + base64_encode(data) +
         "\n        </DataArray>\n";
  } else {
    // something else first in the appended block, so that offsets matter
    const std::string filler = "0123456789AB";
    f += "format=\"appended\" offset=\"" +
         std::to_string(o.format == "appended-raw" ? filler.size() : 16) + "\"/>\n";
    appended = o.format == "appended-raw"
                   ? filler + header + data
                   : base64_encode(filler) + base64_encode(header) + base64_encode(data);
  }
  f += "      </PointData>\n      <CellData>\n      </CellData>\n    </Piece>\n  </ImageData>\n";
  if (!appended.empty()) {
    f += std::string("  <AppendedData encoding=\"") +
         (o.format == "appended-raw" ? "raw" : "base64") + "\">\n   _" + appended +
         "\n  </AppendedData>\n";
  }
  f += "</VTKFile>\n";
  return f;
}

RawOptions raw_options(const Volume& v, SampleType type, bool big_endian,
                       std::size_t header_bytes) {
  RawOptions o;
  o.dims = v.dims;
  o.type = type;
  o.big_endian = big_endian;
  o.header_bytes = header_bytes;
  o.spacing = v.spacing;
  o.origin = v.origin;
  return o;
}

void expect_input_error(const std::function<void()>& f, const std::string& path,
                        const std::string& needle) {
  try {
    f();
    ADD_FAILURE() << "no InputError for " << path << " (expected '" << needle << "')";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(path + ": ", 0), 0u) << msg;
    EXPECT_NE(msg.find(needle), std::string::npos)
        << "message: " << msg << "\nexpected to contain: " << needle;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

void expect_same_volume(const Volume& expected, const Volume& actual) {
  EXPECT_EQ(expected.dims, actual.dims);
  EXPECT_EQ(expected.spacing, actual.spacing);
  EXPECT_EQ(expected.origin, actual.origin);
  ASSERT_EQ(expected.values.size(), actual.values.size());
  for (std::size_t i = 0; i < expected.values.size(); ++i)
    ASSERT_EQ(expected.values[i], actual.values[i]) << "sample " << i;
}

}  // namespace tptd::io::test
