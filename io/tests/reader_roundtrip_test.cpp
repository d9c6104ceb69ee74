// Every reader gives back exactly the volume written by the hand-made test writers: dims, spacing,
// origin and every sample, for every sample type, both byte orders and every encoding.
#include <gtest/gtest.h>

#include "io_test_util.h"
#include "tptd/io/read_volume.h"

namespace tptd::io::test {
namespace {

TEST(SampleTypeNames, ParseAndNameRoundTrip) {
  for (SampleType t : kAllTypes) {
    SampleType parsed = SampleType::uint8;
    ASSERT_TRUE(parse_sample_type(sample_type_name(t), parsed));
    EXPECT_EQ(parsed, t);
  }
  SampleType untouched = SampleType::int16;
  EXPECT_FALSE(parse_sample_type("float16", untouched));
  EXPECT_FALSE(parse_sample_type("", untouched));
  EXPECT_EQ(untouched, SampleType::int16);
}

TEST(ReadRawRoundTrip, EveryTypeBothByteOrdersWithHeaderBytes) {
  TempDir dir;
  for (SampleType t : kAllTypes)
    for (bool big : {false, true})
      for (std::size_t header : {0, 17}) {
        SCOPED_TRACE(type_label(t) + (big ? " big" : " little") + " header " +
                     std::to_string(header));
        const Volume v = sample_volume(t);
        const std::string path = dir.file("v.raw");
        write_bytes(path, std::string(header, 'h') + encode_samples(v, t, big));
        expect_same_volume(v, read_raw(path, raw_options(v, t, big, header)));
      }
}

TEST(ReadNiftiRoundTrip, EveryTypeBothByteOrdersPlainAndGzip) {
  TempDir dir;
  for (SampleType t : kAllTypes)
    for (bool big : {false, true})
      for (bool gz : {false, true}) {
        SCOPED_TRACE(type_label(t) + (big ? " big" : " little") + (gz ? " gz" : ""));
        const Volume v = sample_volume(t);
        NiftiOptions o;
        o.type = t;
        o.big_endian = big;
        o.gzip = gz;
        const std::string path = dir.file(gz ? "v.nii.gz" : "v.nii");
        write_bytes(path, make_nifti(v, o));
        expect_same_volume(v, read_volume(path));
      }
}

TEST(ReadNiftiRoundTrip, QformOriginWhenNoSform) {
  TempDir dir;
  const Volume v = sample_volume(SampleType::int16);
  NiftiOptions o;
  o.type = SampleType::int16;
  o.sform_code = 0;
  o.qform_code = 1;
  write_bytes(dir.file("q.nii"), make_nifti(v, o));
  expect_same_volume(v, read_volume(dir.file("q.nii")));
}

TEST(ReadNiftiRoundTrip, NoTransformMeansOriginZero) {
  TempDir dir;
  Volume v = sample_volume(SampleType::uint8);
  NiftiOptions o;
  o.type = SampleType::uint8;
  o.sform_code = 0;
  o.qform_code = 0;
  write_bytes(dir.file("n.nii"), make_nifti(v, o));
  v.origin = {0, 0, 0};
  expect_same_volume(v, read_volume(dir.file("n.nii")));
}

TEST(ReadNiftiRoundTrip, SclSlopeAndInterApplied) {
  TempDir dir;
  Volume v = sample_volume(SampleType::int16);
  for (double& x : v.values) x = 0.5 * x - 3;  // stored int16 x, value 0.5 x - 3
  NiftiOptions o;
  o.type = SampleType::int16;
  o.slope = 0.5f;
  o.inter = -3.0f;
  write_bytes(dir.file("s.nii"), make_nifti(v, o));
  expect_same_volume(v, read_volume(dir.file("s.nii")));
}

TEST(ReadNiftiRoundTrip, LargerVoxOffsetSkipsExtensions) {
  TempDir dir;
  const Volume v = sample_volume(SampleType::float64);
  NiftiOptions o;
  o.type = SampleType::float64;
  o.vox_offset = 400;
  write_bytes(dir.file("x.nii"), make_nifti(v, o));
  expect_same_volume(v, read_volume(dir.file("x.nii")));
}

TEST(ReadNiftiRoundTrip, MultiMemberGzipAndGzipUnderPlainName) {
  TempDir dir;
  const Volume v = sample_volume(SampleType::float32, {9, 8, 7});
  const std::string plain = make_nifti(v, NiftiOptions{});
  const std::string two = gzip_compress(plain.substr(0, 1000)) + gzip_compress(plain.substr(1000));
  write_bytes(dir.file("two.nii.gz"), two);
  expect_same_volume(v, read_volume(dir.file("two.nii.gz")));
  write_bytes(dir.file("packed.nii"), gzip_compress(plain));
  expect_same_volume(v, read_volume(dir.file("packed.nii")));
}

TEST(ReadNiftiRoundTrip, ZeroVoxOffsetMeans352) {
  TempDir dir;
  const Volume v = sample_volume(SampleType::uint16);
  std::string f = make_nifti(v, NiftiOptions{SampleType::uint16});
  f.replace(108, 4, std::string(4, '\0'));
  write_bytes(dir.file("z.nii"), f);
  expect_same_volume(v, read_volume(dir.file("z.nii")));
}

TEST(ReadNrrdRoundTrip, EveryTypeEncodingAndByteOrderAttached) {
  TempDir dir;
  for (SampleType t : kAllTypes)
    for (const char* enc : {"raw", "gzip", "ascii"})
      for (bool big : {false, true})
        for (bool directions : {false, true}) {
          SCOPED_TRACE(type_label(t) + " " + enc + (big ? " big" : " little") +
                       (directions ? " dirs" : ""));
          const Volume v = sample_volume(t);
          NrrdOptions o;
          o.type = t;
          o.encoding = enc;
          o.big_endian = big;
          o.space_directions = directions;
          write_bytes(dir.file("v.nrrd"), make_nrrd(v, o));
          expect_same_volume(v, read_volume(dir.file("v.nrrd")));
        }
}

TEST(ReadNrrdRoundTrip, DetachedDataFileRawAndGzip) {
  TempDir dir;
  for (const char* enc : {"raw", "gzip", "ascii"}) {
    SCOPED_TRACE(enc);
    const Volume v = sample_volume(SampleType::uint16);
    NrrdOptions o;
    o.type = SampleType::uint16;
    o.encoding = enc;
    o.data_file = std::string("v.") + enc;
    write_bytes(dir.file("v.nhdr"), make_nrrd(v, o));
    write_bytes(dir.file(o.data_file), nrrd_data(v, o));
    expect_same_volume(v, read_volume(dir.file("v.nhdr")));
  }
}

TEST(ReadNrrdRoundTrip, DetachedDataWithByteSkipMinusOneAndLineSkip) {
  TempDir dir;
  const Volume v = sample_volume(SampleType::float32);
  NrrdOptions o;
  o.data_file = "v.raw";
  std::string header = make_nrrd(v, o);
  write_bytes(dir.file("end.nhdr"), header + "byte skip: -1\n");
  write_bytes(dir.file("v.raw"), "some junk\nmore junk\n" + nrrd_data(v, o));
  expect_same_volume(v, read_volume(dir.file("end.nhdr")));
  write_bytes(dir.file("lines.nhdr"), header + "line skip: 2\n");
  expect_same_volume(v, read_volume(dir.file("lines.nhdr")));
}

TEST(ReadNrrdRoundTrip, FourDimensionalWithTrailingOneAndCrLf) {
  TempDir dir;
  const Volume v = sample_volume(SampleType::uint8);
  std::string h =
      "NRRD0005\r\ntype: uint8\r\ndimension: 4\r\nsizes: 3 4 5 1\r\nencoding: raw\r\n"
      "spacings: 0.5 1.25 2 nan\r\nspace origin: (-10.5,3.25,7)\r\n\r\n";
  write_bytes(dir.file("v.nrrd"), h + encode_samples(v, SampleType::uint8, false));
  expect_same_volume(v, read_volume(dir.file("v.nrrd")));
}

TEST(ReadMetaImageRoundTrip, EveryTypeByteOrderAndCompressionAttached) {
  TempDir dir;
  for (SampleType t : kAllTypes)
    for (bool big : {false, true})
      for (bool compressed : {false, true}) {
        SCOPED_TRACE(type_label(t) + (big ? " big" : " little") + (compressed ? " zlib" : ""));
        const Volume v = sample_volume(t);
        MetaOptions o;
        o.type = t;
        o.big_endian = big;
        o.compressed = compressed;
        write_bytes(dir.file("v.mha"), make_metaimage_header(v, o) + metaimage_data(v, o));
        expect_same_volume(v, read_volume(dir.file("v.mha")));
      }
}

TEST(ReadMetaImageRoundTrip, DetachedRawAndCompressedData) {
  TempDir dir;
  for (bool compressed : {false, true}) {
    SCOPED_TRACE(compressed ? "zraw" : "raw");
    const Volume v = sample_volume(SampleType::int16);
    MetaOptions o;
    o.type = SampleType::int16;
    o.compressed = compressed;
    o.data_file = compressed ? "v.zraw" : "v.raw";
    write_bytes(dir.file("v.mhd"), make_metaimage_header(v, o));
    write_bytes(dir.file(o.data_file), metaimage_data(v, o));
    expect_same_volume(v, read_volume(dir.file("v.mhd")));
  }
}

TEST(ReadDetachedData, FileNamesWithSpaces) {
  TempDir dir;
  const Volume v = sample_volume(SampleType::uint8);
  NrrdOptions n;
  n.type = SampleType::uint8;
  n.data_file = "my data.raw";
  write_bytes(dir.file("v.nhdr"), make_nrrd(v, n));
  write_bytes(dir.file("my data.raw"), nrrd_data(v, n));
  expect_same_volume(v, read_volume(dir.file("v.nhdr")));
  MetaOptions m;
  m.type = SampleType::uint8;
  m.data_file = "my data.raw";
  write_bytes(dir.file("v.mhd"), make_metaimage_header(v, m));
  expect_same_volume(v, read_volume(dir.file("v.mhd")));
}

TEST(ReadMetaImageRoundTrip, DetachedWithHeaderSize) {
  TempDir dir;
  const Volume v = sample_volume(SampleType::float64);
  MetaOptions o;
  o.type = SampleType::float64;
  o.data_file = "v.raw";
  const std::string h = make_metaimage_header(v, o);
  write_bytes(dir.file("v.raw"), std::string(10, 'x') + metaimage_data(v, o));
  write_bytes(dir.file("a.mhd"), "HeaderSize = 10\n" + h);
  expect_same_volume(v, read_volume(dir.file("a.mhd")));
  write_bytes(dir.file("b.mhd"), "HeaderSize = -1\n" + h);
  expect_same_volume(v, read_volume(dir.file("b.mhd")));
}

TEST(ReadMetaImageRoundTrip, AsciiDataWithBinaryDataFalse) {
  TempDir dir;
  const Volume v = sample_volume(SampleType::float64);
  MetaOptions o;
  o.type = SampleType::float64;
  std::string h = make_metaimage_header(v, o);
  h.replace(h.find("BinaryData = True"), 17, "BinaryData = False");
  write_bytes(dir.file("a.mha"), h + ascii_samples(v));
  expect_same_volume(v, read_volume(dir.file("a.mha")));
}

TEST(ReadVtiRoundTrip, EveryTypeInEveryFormat) {
  TempDir dir;
  for (SampleType t : kAllTypes)
    for (const char* format : {"ascii", "binary", "appended-raw", "appended-base64"}) {
      SCOPED_TRACE(type_label(t) + " " + format);
      const Volume v = sample_volume(t);
      VtiOptions o;
      o.type = t;
      o.format = format;
      write_bytes(dir.file("v.vti"), make_vti(v, o));
      expect_same_volume(v, read_volume(dir.file("v.vti")));
    }
}

TEST(ReadVtiRoundTrip, HeaderTypesCompressionAndByteOrders) {
  TempDir dir;
  for (const char* format : {"binary", "appended-raw", "appended-base64"})
    for (bool u64 : {false, true})
      for (bool zlib : {false, true})
        for (bool big : {false, true}) {
          SCOPED_TRACE(std::string(format) + (u64 ? " UInt64" : " UInt32") + (zlib ? " zlib" : "") +
                       (big ? " big" : " little"));
          const Volume v = sample_volume(SampleType::float64, {5, 6, 7});
          VtiOptions o;
          o.type = SampleType::float64;
          o.format = format;
          o.uint64_header = u64;
          o.zlib = zlib;
          o.big_endian = big;
          write_bytes(dir.file("v.vti"), make_vti(v, o));
          expect_same_volume(v, read_volume(dir.file("v.vti")));
        }
}

TEST(ReadVtiRoundTrip, NonZeroExtentStartShiftsOrigin) {
  TempDir dir;
  const Volume v = sample_volume(SampleType::float32);
  VtiOptions o;
  o.extent_start = {2, -3, 5};
  write_bytes(dir.file("v.vti"), make_vti(v, o));
  expect_same_volume(v, read_volume(dir.file("v.vti")));
}

TEST(ReadVolumeDispatch, ExtensionsAreCaseInsensitive) {
  TempDir dir;
  const Volume v = sample_volume(SampleType::uint8);
  NiftiOptions o;
  o.type = SampleType::uint8;
  o.gzip = true;
  write_bytes(dir.file("V.NII.GZ"), make_nifti(v, o));
  expect_same_volume(v, read_volume(dir.file("V.NII.GZ")));
}

TEST(ReadVolumeDispatch, SingleSampleAndFlatVolumes) {
  TempDir dir;
  for (std::array<std::size_t, 3> dims :
       {std::array<std::size_t, 3>{1, 1, 1}, {7, 1, 1}, {2, 3, 1}}) {
    const Volume v = sample_volume(SampleType::float32, dims);
    write_bytes(dir.file("v.nrrd"), make_nrrd(v, NrrdOptions{}));
    expect_same_volume(v, read_volume(dir.file("v.nrrd")));
  }
}

}  // namespace
}  // namespace tptd::io::test

#include "tptd/io/write_volume.h"

namespace tptd::io::test {
namespace {

TEST(WriteVolumeRoundTrip, VtiAndNrrdReadBackExactly) {
  TempDir dir;
  Volume v = sample_volume(SampleType::float64, {4, 3, 2});
  v.spacing = {0.1, 1.0 / 3, 7};
  v.origin = {-1e-300, 2.5e10, -0.0};
  for (const char* name : {"w.vti", "w.nrrd"}) {
    SCOPED_TRACE(name);
    write_volume(dir.file(name), v);
    expect_same_volume(v, read_volume(dir.file(name)));
  }
  EXPECT_THROW(write_volume(dir.file("w.nii"), v), OutputError);
  v.values.pop_back();
  EXPECT_THROW(write_volume(dir.file("x.vti"), v), OutputError);
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"w.nrrd", "w.vti"}));
}

}  // namespace
}  // namespace tptd::io::test
