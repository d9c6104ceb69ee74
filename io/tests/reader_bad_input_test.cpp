// Bad input: every problem is an InputError whose one-line message starts with the file's path
// and names the problem; nothing crashes on truncated or garbled headers.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <random>

#include "io_test_util.h"
#include "tptd/io/read_volume.h"

namespace tptd::io::test {
namespace {

void expect_volume_error(const std::string& path, const std::string& needle) {
  expect_input_error([&] { read_volume(path); }, path, needle);
}

std::string nrrd_header(const std::string& type, const std::string& sizes,
                        const std::string& extra = "") {
  return "NRRD0004\ntype: " + type + "\ndimension: 3\nsizes: " + sizes +
         "\nencoding: raw\nendian: little\n" + extra + "\n";
}

TEST(BadInput, MissingFileForEveryFormat) {
  TempDir dir;
  for (const char* name :
       {"none.nii", "none.nii.gz", "none.nrrd", "none.nhdr", "none.mha", "none.mhd", "none.vti"})
    expect_volume_error(dir.file(name), "cannot open: No such file or directory");
  RawOptions o;
  o.dims = {2, 2, 2};
  expect_input_error([&] { read_raw(dir.file("none.raw"), o); }, dir.file("none.raw"),
                     "cannot open");
}

TEST(BadInput, DirectoryInsteadOfFile) {
  TempDir dir;
  std::filesystem::create_directory(dir.file("d.nii"));
  expect_volume_error(dir.file("d.nii"), "cannot open: is a directory");
  RawOptions o;
  o.dims = {1, 1, 1};
  expect_input_error([&] { read_raw(dir.file("d.nii"), o); }, dir.file("d.nii"),
                     "not a regular file");
}

TEST(BadInput, MissingDetachedDataFile) {
  TempDir dir;
  const Volume v = sample_volume(SampleType::uint8);
  NrrdOptions n;
  n.type = SampleType::uint8;
  n.data_file = "gone.raw";
  write_bytes(dir.file("v.nhdr"), make_nrrd(v, n));
  expect_volume_error(dir.file("v.nhdr"), "data file '" + dir.file("gone.raw") + "': cannot open");
  MetaOptions m;
  m.data_file = "gone.raw";
  write_bytes(dir.file("v.mhd"), make_metaimage_header(v, m));
  expect_volume_error(dir.file("v.mhd"), "data file '" + dir.file("gone.raw") + "': cannot open");
}

TEST(BadInput, UnknownExtension) {
  TempDir dir;
  write_bytes(dir.file("v.dcm"), "x");
  expect_volume_error(dir.file("v.dcm"), "unknown volume format");
}

TEST(BadInput, TruncatedDataInEveryFormat) {
  TempDir dir;
  const Volume v = sample_volume(SampleType::float32);
  auto chop = [](std::string s, std::size_t n) { return s.substr(0, s.size() - n); };
  write_bytes(dir.file("t.nii"), chop(make_nifti(v, NiftiOptions{}), 3));
  expect_volume_error(dir.file("t.nii"), "truncated data");
  NiftiOptions gz;
  gz.gzip = true;
  const std::string nii_gz = make_nifti(v, gz);
  write_bytes(dir.file("t.nii.gz"), nii_gz.substr(0, nii_gz.size() / 2));
  expect_volume_error(dir.file("t.nii.gz"), "truncated");
  write_bytes(dir.file("t.nrrd"), chop(make_nrrd(v, NrrdOptions{}), 1));
  expect_volume_error(dir.file("t.nrrd"), "truncated data");
  NrrdOptions nz;
  nz.encoding = "gzip";
  write_bytes(dir.file("tz.nrrd"), chop(make_nrrd(v, nz), 12));
  expect_volume_error(dir.file("tz.nrrd"), "truncated data");
  NrrdOptions na;
  na.encoding = "ascii";
  write_bytes(dir.file("ta.nrrd"), chop(make_nrrd(v, na), 30));
  expect_volume_error(dir.file("ta.nrrd"), "truncated data");
  write_bytes(dir.file("t.mha"),
              chop(make_metaimage_header(v, MetaOptions{}) + metaimage_data(v, MetaOptions{}), 5));
  expect_volume_error(dir.file("t.mha"), "truncated data");
  for (const char* format : {"binary", "appended-raw", "appended-base64"}) {
    VtiOptions o;
    o.format = format;
    std::string s = make_vti(v, o);
    const auto end =
        s.find(o.format == "binary" ? "\n        </DataArray>" : "\n  </AppendedData>");
    s.erase(end - 8, 8);  // drop 8 base64 characters / raw bytes
    write_bytes(dir.file("t.vti"), s);
    SCOPED_TRACE(format);
    expect_volume_error(dir.file("t.vti"), "truncated");
  }
  RawOptions r;
  r.dims = {3, 4, 5};
  r.type = SampleType::float32;
  write_bytes(dir.file("t.raw"), chop(encode_samples(v, SampleType::float32, false), 1));
  expect_input_error([&] { read_raw(dir.file("t.raw"), r); }, dir.file("t.raw"), "truncated data");
}

TEST(BadInput, TruncatedHeaders) {
  TempDir dir;
  const Volume v = sample_volume(SampleType::uint8);
  write_bytes(dir.file("h.nii"), make_nifti(v, NiftiOptions{}).substr(0, 200));
  expect_volume_error(dir.file("h.nii"), "truncated NIfTI header");
  write_bytes(dir.file("h.nrrd"), "NRRD0004\ntype: float\ndimension: 3\n");
  expect_volume_error(dir.file("h.nrrd"), "no 'sizes' field");
  write_bytes(dir.file("h.mha"), "ObjectType = Image\nNDims = 3\n");
  expect_volume_error(dir.file("h.mha"), "no 'ElementDataFile' field");
  write_bytes(dir.file("h.vti"),
              "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\"><ImageData WholeExtent=\"0 1");
  expect_volume_error(dir.file("h.vti"), "malformed XML");
}

TEST(BadInput, RawFileLargerThanDimsSay) {
  TempDir dir;
  write_bytes(dir.file("big.raw"), std::string(100, 'x'));
  RawOptions r;
  r.dims = {3, 3, 3};
  expect_input_error([&] { read_raw(dir.file("big.raw"), r); }, dir.file("big.raw"),
                     "wrong --dims");
}

TEST(BadInput, SizesThatOverflow) {
  TempDir dir;
  write_bytes(dir.file("o.nrrd"),
              nrrd_header("float", "4294967296 4294967296 4294967296") + "xxxx");
  expect_volume_error(dir.file("o.nrrd"), "overflow");
  write_bytes(dir.file("o2.nrrd"), nrrd_header("float", "99999999999999999999999 2 2") + "xxxx");
  expect_volume_error(dir.file("o2.nrrd"), "NRRD size '99999999999999999999999' overflows size_t");
  write_bytes(dir.file("o.mha"),
              "NDims = 3\nDimSize = 4294967296 4294967296 4294967296\nElementType = "
              "MET_UCHAR\nElementDataFile = LOCAL\nxx");
  expect_volume_error(dir.file("o.mha"), "overflow");
  write_bytes(dir.file("o.raw"), "xx");
  RawOptions r;
  r.dims = {std::size_t{1} << 32, std::size_t{1} << 32, 2};
  expect_input_error([&] { read_raw(dir.file("o.raw"), r); }, dir.file("o.raw"), "overflow");
  // samples fit in size_t but samples * 8 bytes do not
  r.dims = {std::size_t{1} << 31, std::size_t{1} << 31, 2};
  r.type = SampleType::float64;
  expect_input_error([&] { read_raw(dir.file("o.raw"), r); }, dir.file("o.raw"), "");
}

TEST(BadInput, SizesAboveTheSampleCap) {
  TempDir dir;
  write_bytes(dir.file("cap.nrrd"), nrrd_header("uchar", "4096 4096 2049") + "xxxx");
  expect_volume_error(dir.file("cap.nrrd"), "exceed the limit of 2^34 samples");
  write_bytes(
      dir.file("cap.vti"),
      "<VTKFile type=\"ImageData\"><ImageData WholeExtent=\"0 4095 0 4095 0 2048\"><Piece>"
      "<PointData><DataArray type=\"UInt8\" Name=\"a\" format=\"ascii\">1</DataArray></PointData>"
      "</Piece></ImageData></VTKFile>");
  expect_volume_error(dir.file("cap.vti"), "exceed the limit");
}

TEST(BadInput, HugeSizesWithTinyDataAreTruncatedWithoutAllocating) {
  TempDir dir;
  write_bytes(dir.file("h.nrrd"), nrrd_header("double", "2048 2048 2048") + "xxxx");
  expect_volume_error(dir.file("h.nrrd"), "truncated data");
  std::string gz =
      "NRRD0004\ntype: double\ndimension: 3\nsizes: 2048 2048 2048\nencoding: gzip\nendian: "
      "little\n\n";
  write_bytes(dir.file("hz.nrrd"), gz + gzip_compress(std::string(1000, '\0')));
  expect_volume_error(dir.file("hz.nrrd"), "truncated data");
}

TEST(BadInput, ZeroSize) {
  TempDir dir;
  write_bytes(dir.file("z.nrrd"), nrrd_header("float", "3 0 3"));
  expect_volume_error(dir.file("z.nrrd"), "size 0");
}

TEST(BadInput, UnsupportedSampleTypes) {
  TempDir dir;
  const Volume v = sample_volume(SampleType::uint8);
  std::string nii = make_nifti(v, NiftiOptions{});
  nii[70] = 32;  // complex64
  nii[71] = 0;
  write_bytes(dir.file("c.nii"), nii);
  expect_volume_error(dir.file("c.nii"), "unsupported NIfTI datatype 32");
  write_bytes(dir.file("l.nrrd"), nrrd_header("longlong", "2 2 2") + std::string(64, '\0'));
  expect_volume_error(dir.file("l.nrrd"), "unsupported NRRD type 'longlong'");
  write_bytes(dir.file("l.mha"),
              "NDims = 3\nDimSize = 2 2 2\nElementType = MET_LONG_LONG\nElementDataFile = LOCAL\n" +
                  std::string(64, '\0'));
  expect_volume_error(dir.file("l.mha"), "unsupported MetaImage ElementType 'met_long_long'");
  write_bytes(
      dir.file("l.vti"),
      "<VTKFile type=\"ImageData\"><ImageData WholeExtent=\"0 1 0 0 0 0\"><Piece>"
      "<PointData><DataArray type=\"Int64\" Name=\"a\" format=\"ascii\">1 2</DataArray></PointData>"
      "</Piece></ImageData></VTKFile>");
  expect_volume_error(dir.file("l.vti"), "unsupported VTK DataArray type 'Int64'");
  write_bytes(dir.file("rgb.mha"),
              "NDims = 3\nDimSize = 2 2 2\nElementNumberOfChannels = 3\nElementType = "
              "MET_UCHAR\nElementDataFile = LOCAL\n" +
                  std::string(24, '\0'));
  expect_volume_error(dir.file("rgb.mha"), "ElementNumberOfChannels '3' is not supported");
  write_bytes(dir.file("vec.vti"),
              "<VTKFile type=\"ImageData\"><ImageData WholeExtent=\"0 1 0 0 0 0\"><Piece>"
              "<PointData><DataArray type=\"Float32\" Name=\"a\" NumberOfComponents=\"3\" "
              "format=\"ascii\">1 2 3 4 5 6</DataArray></PointData>"
              "</Piece></ImageData></VTKFile>");
  expect_volume_error(dir.file("vec.vti"), "components is not supported");
}

TEST(BadInput, UnsupportedEncodingsAndLayouts) {
  TempDir dir;
  write_bytes(
      dir.file("b.nrrd"),
      "NRRD0004\ntype: float\ndimension: 3\nsizes: 2 2 2\nencoding: bzip2\nendian: little\n\nxx");
  expect_volume_error(dir.file("b.nrrd"), "unsupported NRRD encoding 'bzip2'");
  write_bytes(dir.file("list.nhdr"), nrrd_header("uchar", "2 2 2", "data file: LIST\n"));
  expect_volume_error(dir.file("list.nhdr"), "multi-file data");
  write_bytes(dir.file("fmt.nhdr"),
              nrrd_header("uchar", "2 2 2", "data file: slice%03d.raw 1 2 1\n"));
  expect_volume_error(dir.file("fmt.nhdr"), "multi-file data");
  write_bytes(dir.file("lz4.vti"),
              "<VTKFile type=\"ImageData\" compressor=\"vtkLZ4DataCompressor\"><ImageData "
              "WholeExtent=\"0 0 0 0 0 0\"/></VTKFile>");
  expect_volume_error(dir.file("lz4.vti"), "unsupported VTK compressor 'vtkLZ4DataCompressor'");
  write_bytes(dir.file("ug.vti"), "<VTKFile type=\"UnstructuredGrid\"></VTKFile>");
  expect_volume_error(dir.file("ug.vti"), "only ImageData");
  write_bytes(dir.file("pieces.vti"),
              "<VTKFile type=\"ImageData\"><ImageData WholeExtent=\"0 1 0 0 0 0\"><Piece "
              "Extent=\"0 0 0 0 0 0\">"
              "<PointData><DataArray type=\"UInt8\" Name=\"a\" "
              "format=\"ascii\">1</DataArray></PointData></Piece>"
              "<Piece Extent=\"1 1 0 0 0 0\"><PointData><DataArray type=\"UInt8\" Name=\"a\" "
              "format=\"ascii\">1</DataArray></PointData>"
              "</Piece></ImageData></VTKFile>");
  expect_volume_error(dir.file("pieces.vti"), "2 pieces is not supported");
  write_bytes(dir.file("pair.nii"), [] {
    std::string h = make_nifti(sample_volume(SampleType::uint8), NiftiOptions{SampleType::uint8});
    h.replace(344, 4, std::string("ni1\0", 4));
    return h;
  }());
  expect_volume_error(dir.file("pair.nii"), "two-file NIfTI");
  std::string n2(540, '\0');
  n2[0] = 0x1c;  // 540 little endian
  n2[1] = 0x02;
  write_bytes(dir.file("n2.nii"), n2);
  expect_volume_error(dir.file("n2.nii"), "NIfTI-2 files are not supported");
  write_bytes(dir.file("four.nrrd"),
              "NRRD0004\ntype: uchar\ndimension: 4\nsizes: 2 2 2 3\nencoding: raw\n\n" +
                  std::string(24, '\0'));
  expect_volume_error(dir.file("four.nrrd"), "only 3-D scalar volumes are supported");
  write_bytes(dir.file("asc.mha"),
              "NDims = 3\nDimSize = 1 1 1\nBinaryData = False\nCompressedData = True\nElementType "
              "= MET_UCHAR\nElementDataFile = LOCAL\n1");
  expect_volume_error(dir.file("asc.mha"), "ASCII data cannot be compressed");
}

TEST(BadInput, NanAndInfSamples) {
  TempDir dir;
  Volume v = sample_volume(SampleType::float32);
  v.values.doubles()[7] = std::numeric_limits<double>::quiet_NaN();
  write_bytes(dir.file("nan.nii"), make_nifti(v, NiftiOptions{}));
  expect_volume_error(dir.file("nan.nii"), "sample 7 is NaN");
  v.values.doubles()[7] = 0;
  v.values.doubles()[11] = -std::numeric_limits<double>::infinity();
  NrrdOptions d;
  d.type = SampleType::float64;
  write_bytes(dir.file("inf.nrrd"), make_nrrd(v, d));
  expect_volume_error(dir.file("inf.nrrd"), "sample 11 is infinite");
  d.encoding = "ascii";
  write_bytes(dir.file("inf-ascii.nrrd"), make_nrrd(v, d));
  expect_volume_error(dir.file("inf-ascii.nrrd"), "sample 11 is infinite");
  MetaOptions m;
  m.compressed = true;
  write_bytes(dir.file("inf.mha"), make_metaimage_header(v, m) + metaimage_data(v, m));
  expect_volume_error(dir.file("inf.mha"), "sample 11 is infinite");
  VtiOptions o;
  o.format = "ascii";
  write_bytes(dir.file("inf.vti"), make_vti(v, o));
  expect_volume_error(dir.file("inf.vti"), "sample 11 is infinite");
  RawOptions r;
  r.dims = v.dims;
  r.type = SampleType::float32;
  write_bytes(dir.file("inf.raw"), encode_samples(v, SampleType::float32, false));
  expect_input_error([&] { read_raw(dir.file("inf.raw"), r); }, dir.file("inf.raw"),
                     "sample 11 is infinite");
  // scaling can overflow a finite float64 sample
  Volume big = sample_volume(SampleType::float64);
  for (double& x : big.values) x = 1e300;
  write_bytes(dir.file("scaled.nii"), [&] {
    std::string f = make_nifti(big, NiftiOptions{SampleType::float64});
    std::string slope;
    put(slope, 3e38f);
    f.replace(112, 4, slope);
    return f;
  }());
  expect_volume_error(dir.file("scaled.nii"), "infinite after scl_slope");
}

TEST(BadInput, BadSpacing) {
  TempDir dir;
  write_bytes(dir.file("s.nrrd"),
              nrrd_header("uchar", "2 2 2", "spacings: 1 0 1\n") + std::string(8, '\0'));
  expect_volume_error(dir.file("s.nrrd"), "spacing along axis 1 must be finite and > 0");
  write_bytes(dir.file("s.mha"),
              "NDims = 3\nDimSize = 2 2 2\nElementSpacing = 1 1 -2\nElementType = "
              "MET_UCHAR\nElementDataFile = LOCAL\n" +
                  std::string(8, '\0'));
  expect_volume_error(dir.file("s.mha"), "spacing along axis 2");
  RawOptions r;
  r.dims = {1, 1, 1};
  r.spacing = {1, 1, std::numeric_limits<double>::infinity()};
  write_bytes(dir.file("s.raw"), "x");
  expect_input_error([&] { read_raw(dir.file("s.raw"), r); }, dir.file("s.raw"),
                     "spacing along axis 2");
  std::string nii = make_nifti(sample_volume(SampleType::uint8), NiftiOptions{SampleType::uint8});
  nii.replace(84, 4, std::string(4, '\0'));  // pixdim[2] = 0
  write_bytes(dir.file("s.nii"), nii);
  expect_volume_error(dir.file("s.nii"), "bad NIfTI pixdim[2]");
}

TEST(BadInput, MalformedHeaders) {
  TempDir dir;
  const Volume v = sample_volume(SampleType::uint8);
  write_bytes(dir.file("m.nrrd"), "NRRX0004\n");
  expect_volume_error(dir.file("m.nrrd"), "not a NRRD file");
  write_bytes(dir.file("m2.nrrd"), "NRRD0004\ntype float\n\n");
  expect_volume_error(dir.file("m2.nrrd"), "malformed NRRD header line 2: 'type float'");
  write_bytes(dir.file("m3.nrrd"), nrrd_header("uchar", "2 2") + std::string(8, '\0'));
  expect_volume_error(dir.file("m3.nrrd"), "'sizes' has 2 entries, dimension is 3");
  write_bytes(dir.file("m4.nrrd"),
              nrrd_header("uchar", "2 2 2", "space origin: 1,2,3\n") + std::string(8, '\0'));
  expect_volume_error(dir.file("m4.nrrd"), "bad NRRD space origin");
  write_bytes(dir.file("m.mha"), "NDims = 3\nDimSize 2 2 2\nElementDataFile = LOCAL\n");
  expect_volume_error(dir.file("m.mha"), "malformed MetaImage header line 2");
  write_bytes(dir.file("m2.mha"),
              "NDims = 3\nDimSize = 2 2 x\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n");
  expect_volume_error(dir.file("m2.mha"), "bad MetaImage DimSize entry 'x'");
  std::string nii = make_nifti(v, NiftiOptions{SampleType::uint8});
  nii.replace(344, 4, "abcd");
  write_bytes(dir.file("m.nii"), nii);
  expect_volume_error(dir.file("m.nii"), "bad NIfTI magic 'abcd'");
  write_bytes(dir.file("m2.nii"), std::string(348, '\x07'));
  expect_volume_error(dir.file("m2.nii"), "not a NIfTI-1 file");
  nii = make_nifti(v, NiftiOptions{SampleType::uint8});
  nii[40] = 9;  // dim[0]
  write_bytes(dir.file("m3.nii"), nii);
  expect_volume_error(dir.file("m3.nii"), "bad NIfTI dim[0] = 9");
  write_bytes(dir.file("m.vti"), "<Foo/>");
  expect_volume_error(dir.file("m.vti"), "not a VTK XML file");
  write_bytes(dir.file("m2.vti"),
              "<VTKFile type=\"ImageData\"><ImageData WholeExtent=\"0 1 0\"/></VTKFile>");
  expect_volume_error(dir.file("m2.vti"), "WholeExtent needs 6 numbers");
  write_bytes(
      dir.file("m3.vti"),
      "<VTKFile type=\"ImageData\"><ImageData WholeExtent=\"0 0 0 0 0 0\"><PointData><DataArray "
      "type=\"UInt8\" format=\"binary\">@@@@</DataArray></PointData></ImageData></VTKFile>");
  expect_volume_error(dir.file("m3.vti"), "");
}

TEST(BadInput, CorruptCompressedData) {
  TempDir dir;
  const Volume v = sample_volume(SampleType::float32, {8, 8, 8});
  NrrdOptions o;
  o.encoding = "gzip";
  std::string s = make_nrrd(v, o);
  for (std::size_t i = s.size() - 200; i < s.size() - 100; ++i)
    s[i] = static_cast<char>(s[i] ^ 0x5a);
  write_bytes(dir.file("c.nrrd"), s);
  expect_volume_error(dir.file("c.nrrd"), "");
  MetaOptions m;
  m.compressed = true;
  write_bytes(dir.file("c.mha"),
              make_metaimage_header(v, m) + std::string(metaimage_data(v, m).size(), 'x'));
  expect_volume_error(dir.file("c.mha"), "corrupt compressed data");
}

// Every prefix of every valid file, and many randomly garbled copies: either a volume or an
// InputError, never a crash, a hang or another exception.
TEST(BadInput, FuzzedTruncationsAndGarblingNeverCrash) {
  TempDir dir;
  const Volume v = sample_volume(SampleType::int16, {3, 3, 2});
  std::vector<std::pair<std::string, std::string>> files;
  files.push_back({"f.nii", make_nifti(v, NiftiOptions{SampleType::int16})});
  files.push_back({"f.nii.gz", make_nifti(v, NiftiOptions{SampleType::int16, false, true})});
  for (const char* enc : {"raw", "gzip", "ascii"}) {
    NrrdOptions o;
    o.type = SampleType::int16;
    o.encoding = enc;
    o.space_directions = true;
    files.push_back({"f.nrrd", make_nrrd(v, o)});
  }
  for (bool c : {false, true}) {
    MetaOptions o;
    o.type = SampleType::int16;
    o.compressed = c;
    files.push_back({"f.mha", make_metaimage_header(v, o) + metaimage_data(v, o)});
  }
  for (const char* format : {"ascii", "binary", "appended-raw", "appended-base64"})
    for (bool z : {false, true}) {
      VtiOptions o;
      o.type = SampleType::int16;
      o.format = format;
      o.zlib = z;
      files.push_back({"f.vti", make_vti(v, o)});
    }
  std::mt19937 rng(1234);
  std::size_t reads = 0, errors = 0;
  auto attempt = [&](const std::string& name, const std::string& bytes) {
    const std::string path = dir.file(name);
    write_bytes(path, bytes);
    ++reads;
    try {
      const Volume r = read_volume(path);
      EXPECT_EQ(r.values.size(), r.dims[0] * r.dims[1] * r.dims[2]);
    } catch (const InputError& e) {
      ++errors;
      EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
    }
  };
  for (const auto& [name, bytes] : files) {
    for (std::size_t len = 0; len < bytes.size(); len += 1 + len / 64)
      attempt(name, bytes.substr(0, len));
    const char* env = std::getenv("TPTD_FUZZ_TRIALS");  // more for a long local run
    const int trials = env ? std::atoi(env) : 300;
    for (int trial = 0; trial < trials; ++trial) {
      attempt(name, garbled(bytes, rng));
    }
  }
  EXPECT_GT(errors, reads / 4);
}

}  // namespace
}  // namespace tptd::io::test
