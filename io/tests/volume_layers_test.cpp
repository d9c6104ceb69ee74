// Layer sources (read_volume_layers.h): swept in slabs as the streaming sweep reads them, every
// format and sample type gives exactly the samples the test writers stored (and read_volume
// reads); skipping forward works; bad files fail at open (uncompressed: before any sample is
// read) or in read_layers (compressed), with read_volume's messages.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <limits>
#include <random>
#include <stdexcept>

#include "io_test_util.h"
#include "tptd/io/read_volume.h"
#include "tptd/io/read_volume_layers.h"

namespace tptd::io::test {
namespace {

// nz = 7: slabs of h = 1, 2, 3 and nz - 1 = 6 layers end differently (clipped or not).
constexpr std::array<std::size_t, 3> kDims{3, 4, 7};

std::size_t plane_of(const LayerSource& s) {
  return s.grid().dims[0] * s.grid().dims[1];
}

// The volume as the sweep reads it: calls (0, h+1), (h, h+1), (2h, h+1), ..., the last one
// clipped to the volume. Each call's first layer is the previous call's last one, asked again;
// it must come back equal.
std::vector<double> sweep(LayerSource& source, std::size_t h) {
  const std::size_t nz = source.grid().dims[2], plane = plane_of(source);
  std::vector<double> all(nz * plane);
  std::vector<double> slab;
  for (std::size_t k0 = 0;; k0 += h) {
    const std::size_t count = std::min(h + 1, nz - k0);
    slab.assign(count * plane, -12345.0);
    source.read_layers(k0, count, slab.data());
    if (k0 > 0) {
      for (std::size_t s = 0; s < plane; ++s)
        EXPECT_EQ(slab[s], all[k0 * plane + s]) << "layer " << k0 << " asked again differs";
    }
    std::copy(slab.begin(), slab.end(), all.begin() + static_cast<std::ptrdiff_t>(k0 * plane));
    if (k0 + count == nz) break;
  }
  return all;
}

// Every slab height on a fresh source each: the samples equal `expected` (the values the test
// writer stored) and read_volume's, the grid equals read_volume's. read_volume keeps the samples
// as `kept` (the file's type, or float64 where the reader makes doubles), in exactly
// nx * ny * nz * sizeof(kept) bytes, and the source's memory estimate says so.
void expect_sweeps_equal(const std::function<std::unique_ptr<LayerSource>()>& open,
                         const Volume& expected, const Volume& whole, SampleType kept) {
  EXPECT_EQ(whole.values.type(), kept);
  EXPECT_EQ(whole.values.bytes(),
            whole.dims[0] * whole.dims[1] * whole.dims[2] * sample_type_size(kept));
  ASSERT_EQ(expected.values.to_doubles(), whole.values.to_doubles());
  for (std::size_t h : {std::size_t{1}, std::size_t{2}, std::size_t{3}, kDims[2] - 1}) {
    SCOPED_TRACE("h = " + std::to_string(h));
    const auto source = open();
    EXPECT_EQ(source->grid().dims, whole.dims);
    EXPECT_EQ(source->grid().spacing, whole.spacing);
    EXPECT_EQ(source->grid().origin, whole.origin);
    EXPECT_EQ(source->stored_sample_bytes(), sample_type_size(kept));
    const std::vector<double> got = sweep(*source, h);
    ASSERT_EQ(got.size(), expected.values.size());
    for (std::size_t i = 0; i < got.size(); ++i)
      ASSERT_EQ(got[i], expected.values[i]) << "sample " << i;
  }
}

void expect_file_sweeps_equal(const std::string& path, const Volume& expected, SampleType kept) {
  expect_sweeps_equal([&] { return open_volume_layers(path); }, expected, read_volume(path), kept);
}

TEST(VolumeLayers, RawEveryTypeBothByteOrdersSweepsExactly) {
  TempDir dir;
  for (SampleType t : kAllTypes)
    for (bool big : {false, true}) {
      SCOPED_TRACE(type_label(t) + (big ? " big" : " little"));
      const Volume v = sample_volume(t, kDims);
      const std::string path = dir.file("v.raw");
      write_bytes(path, std::string(17, 'h') + encode_samples(v, t, big));
      const RawOptions o = raw_options(v, t, big, 17);
      expect_sweeps_equal([&] { return open_raw_layers(path, o); }, v, read_raw(path, o), t);
    }
}

TEST(VolumeLayers, NiftiEveryTypeBothByteOrdersPlainAndGzipSweepsExactly) {
  TempDir dir;
  for (SampleType t : kAllTypes)
    for (bool big : {false, true})
      for (bool gz : {false, true}) {
        SCOPED_TRACE(type_label(t) + (big ? " big" : " little") + (gz ? " gz" : ""));
        const Volume v = sample_volume(t, kDims);
        NiftiOptions o;
        o.type = t;
        o.big_endian = big;
        o.gzip = gz;
        o.vox_offset = 400;  // an extension between header and data
        const std::string path = dir.file(gz ? "v.nii.gz" : "v.nii");
        write_bytes(path, make_nifti(v, o));
        expect_file_sweeps_equal(path, v, t);
      }
}

TEST(VolumeLayers, NiftiScalingAppliedPerLayer) {
  TempDir dir;
  for (bool gz : {false, true}) {
    Volume v = sample_volume(SampleType::int16, kDims);
    for (double& x : v.values) x = 0.5 * x - 3;
    NiftiOptions o;
    o.type = SampleType::int16;
    o.slope = 0.5f;
    o.inter = -3.0f;
    o.gzip = gz;
    write_bytes(dir.file("s.nii"), make_nifti(v, o));
    expect_file_sweeps_equal(dir.file("s.nii"), v, SampleType::float64);  // scaled: doubles
  }
}

TEST(VolumeLayers, NrrdEveryTypeAndEncodingAttachedSweepsExactly) {
  TempDir dir;
  for (SampleType t : kAllTypes)
    for (const char* enc : {"raw", "gzip", "ascii"})
      for (bool big : {false, true}) {
        SCOPED_TRACE(type_label(t) + " " + enc + (big ? " big" : " little"));
        const Volume v = sample_volume(t, kDims);
        NrrdOptions o;
        o.type = t;
        o.encoding = enc;
        o.big_endian = big;
        write_bytes(dir.file("v.nrrd"), make_nrrd(v, o));
        const bool text = std::string(enc) == "ascii";  // ascii: doubles
        expect_file_sweeps_equal(dir.file("v.nrrd"), v, text ? SampleType::float64 : t);
      }
}

TEST(VolumeLayers, NrrdDetachedDataFileWithSkipsSweepsExactly) {
  TempDir dir;
  for (const char* enc : {"raw", "gzip", "ascii"}) {
    SCOPED_TRACE(enc);
    const Volume v = sample_volume(SampleType::uint16, kDims);
    NrrdOptions o;
    o.type = SampleType::uint16;
    o.encoding = enc;
    o.data_file = std::string("v.") + enc;
    write_bytes(dir.file("v.nhdr"), make_nrrd(v, o) + "line skip: 2\n");
    write_bytes(dir.file(o.data_file), "junk\nmore junk\n" + nrrd_data(v, o));
    const bool text = std::string(enc) == "ascii";  // ascii: doubles
    expect_file_sweeps_equal(dir.file("v.nhdr"), v,
                             text ? SampleType::float64 : SampleType::uint16);
  }
  const Volume v = sample_volume(SampleType::float64, kDims);
  NrrdOptions o;
  o.type = SampleType::float64;
  o.data_file = "end.raw";
  write_bytes(dir.file("end.nhdr"), make_nrrd(v, o) + "byte skip: -1\n");
  write_bytes(dir.file("end.raw"), "leading bytes" + nrrd_data(v, o));
  expect_file_sweeps_equal(dir.file("end.nhdr"), v, SampleType::float64);
  o.encoding = "gzip";
  o.data_file = "skip.gz";
  write_bytes(dir.file("skip.nhdr"), make_nrrd(v, o) + "byte skip: 5\n");
  write_bytes(dir.file("skip.gz"), gzip_compress("12345" + encode_samples(v, o.type, false)));
  expect_file_sweeps_equal(dir.file("skip.nhdr"), v, SampleType::float64);
}

TEST(VolumeLayers, MetaImageEveryTypeAttachedAndDetachedSweepsExactly) {
  TempDir dir;
  for (SampleType t : kAllTypes)
    for (bool big : {false, true})
      for (bool compressed : {false, true}) {
        SCOPED_TRACE(type_label(t) + (big ? " big" : " little") + (compressed ? " zlib" : ""));
        const Volume v = sample_volume(t, kDims);
        MetaOptions o;
        o.type = t;
        o.big_endian = big;
        o.compressed = compressed;
        write_bytes(dir.file("v.mha"), make_metaimage_header(v, o) + metaimage_data(v, o));
        expect_file_sweeps_equal(dir.file("v.mha"), v, t);
        o.data_file = "v.data";
        write_bytes(dir.file("v.mhd"), make_metaimage_header(v, o));
        write_bytes(dir.file("v.data"), metaimage_data(v, o));
        expect_file_sweeps_equal(dir.file("v.mhd"), v, t);
      }
  const Volume v = sample_volume(SampleType::float64, kDims);
  MetaOptions o;
  o.type = SampleType::float64;
  std::string h = make_metaimage_header(v, o);
  h.replace(h.find("BinaryData = True"), 17, "BinaryData = False");
  write_bytes(dir.file("a.mha"), h + ascii_samples(v));
  expect_file_sweeps_equal(dir.file("a.mha"), v, SampleType::float64);
}

TEST(VolumeLayers, VtiEveryTypeSweepsExactly) {
  TempDir dir;
  for (SampleType t : kAllTypes)
    for (const char* format : {"ascii", "binary", "appended-raw", "appended-base64"}) {
      SCOPED_TRACE(type_label(t) + " " + format);
      const Volume v = sample_volume(t, kDims);
      VtiOptions o;
      o.type = t;
      o.format = format;
      o.zlib = std::string(format) == "binary";
      write_bytes(dir.file("v.vti"), make_vti(v, o));
      const bool text = std::string(format) == "ascii";  // ascii: doubles
      expect_file_sweeps_equal(dir.file("v.vti"), v, text ? SampleType::float64 : t);
    }
}

// The files of every kind of source (seek, inflate, whole), float32 samples of `v`.
std::vector<std::string> every_kind_of_file(const TempDir& dir, const Volume& v) {
  NiftiOptions gz;
  gz.gzip = true;
  NrrdOptions ascii;
  ascii.encoding = "ascii";
  MetaOptions zlib;
  zlib.compressed = true;
  write_bytes(dir.file("k.nii"), make_nifti(v, NiftiOptions{}));
  write_bytes(dir.file("k.nii.gz"), make_nifti(v, gz));
  write_bytes(dir.file("k.nrrd"), make_nrrd(v, ascii));
  write_bytes(dir.file("k.mha"), make_metaimage_header(v, zlib) + metaimage_data(v, zlib));
  write_bytes(dir.file("k.vti"), make_vti(v, VtiOptions{}));
  return {dir.file("k.nii"), dir.file("k.nii.gz"), dir.file("k.nrrd"), dir.file("k.mha"),
          dir.file("k.vti")};
}

TEST(VolumeLayers, StartingLaterAndSkippingForwardGiveTheRightLayers) {
  TempDir dir;
  const Volume v = sample_volume(SampleType::float32, kDims);
  const std::size_t plane = kDims[0] * kDims[1];
  auto expect_layers = [&](LayerSource& s, std::size_t k0, std::size_t count) {
    std::vector<double> out(count * plane);
    s.read_layers(k0, count, out.data());
    for (std::size_t i = 0; i < out.size(); ++i)
      ASSERT_EQ(out[i], v.values[k0 * plane + i]) << "layers from " << k0 << ", sample " << i;
  };
  for (const std::string& path : every_kind_of_file(dir, v)) {
    SCOPED_TRACE(path);
    const auto s = open_volume_layers(path);
    expect_layers(*s, 2, 2);  // a first call past layer 0
    expect_layers(*s, 3, 1);  // the last layer served, alone
    expect_layers(*s, 5, 2);  // skipping layer 4, up to the end
    expect_layers(*s, 0, 3);  // back to the start (outside the contract; a stream starts over)
  }
}

void expect_open_error(const std::string& path, const std::string& needle) {
  expect_input_error([&] { open_volume_layers(path); }, path, needle);
}

TEST(VolumeLayers, TruncatedUncompressedDataFailsAtOpen) {
  TempDir dir;
  const Volume v = sample_volume(SampleType::float32, kDims);
  auto chop = [](const std::string& s) { return s.substr(0, s.size() - 1); };
  write_bytes(dir.file("t.nii"), chop(make_nifti(v, NiftiOptions{})));
  expect_open_error(dir.file("t.nii"), "truncated data");
  write_bytes(dir.file("t.nrrd"), chop(make_nrrd(v, NrrdOptions{})));
  expect_open_error(dir.file("t.nrrd"), "truncated data");
  NrrdOptions detached;
  detached.data_file = "t.raw";
  write_bytes(dir.file("t.nhdr"), make_nrrd(v, detached));
  write_bytes(dir.file("t.raw"), chop(nrrd_data(v, detached)));
  expect_open_error(dir.file("t.nhdr"), "data file '" + dir.file("t.raw") + "': truncated data");
  write_bytes(dir.file("t.mha"),
              chop(make_metaimage_header(v, MetaOptions{}) + metaimage_data(v, MetaOptions{})));
  expect_open_error(dir.file("t.mha"), "truncated data");
  MetaOptions mhd;
  mhd.data_file = "m.raw";
  write_bytes(dir.file("t.mhd"), make_metaimage_header(v, mhd));
  write_bytes(dir.file("m.raw"), chop(metaimage_data(v, mhd)));
  expect_open_error(dir.file("t.mhd"), "truncated data");
  write_bytes(dir.file("t.raw"), chop(encode_samples(v, SampleType::float32, false)));
  expect_input_error(
      [&] { open_raw_layers(dir.file("t.raw"), raw_options(v, SampleType::float32, false, 0)); },
      dir.file("t.raw"), "truncated data");
}

// Opens `path` (which must succeed) and sweeps it in slabs of 2; expects an InputError with
// `needle` from read_layers, not before layer `first_bad_layer`'s slab.
void expect_read_error(const std::string& path, std::size_t first_bad_layer,
                       const std::string& needle) {
  std::unique_ptr<LayerSource> s;
  ASSERT_NO_THROW(s = open_volume_layers(path)) << path;
  const std::size_t nz = s->grid().dims[2];
  std::vector<double> out(3 * plane_of(*s));
  for (std::size_t k0 = 0; k0 + 1 < nz; k0 += 2) {
    const std::size_t count = std::min<std::size_t>(3, nz - k0);
    if (k0 + count <= first_bad_layer) {
      ASSERT_NO_THROW(s->read_layers(k0, count, out.data())) << "layers from " << k0;
      continue;
    }
    expect_input_error([&] { s->read_layers(k0, count, out.data()); }, path, needle);
    return;
  }
  ADD_FAILURE() << "the sweep of " << path << " ended without an error";
}

// Opens `path` (which must succeed) and sweeps it in slabs of 2 until read_layers throws an
// InputError with `needle`.
void expect_some_read_error(const std::string& path, const std::string& needle) {
  std::unique_ptr<LayerSource> s;
  ASSERT_NO_THROW(s = open_volume_layers(path)) << path;
  const std::size_t nz = s->grid().dims[2];
  std::vector<double> out(3 * plane_of(*s));
  expect_input_error(
      [&] {
        for (std::size_t k0 = 0; k0 + 1 < nz; k0 += 2)
          s->read_layers(k0, std::min<std::size_t>(3, nz - k0), out.data());
      },
      path, needle);
}

TEST(VolumeLayers, TruncatedCompressedDataFailsInReadLayers) {
  TempDir dir;
  const Volume v = sample_volume(SampleType::float64, {3, 4, 40});
  const std::size_t layer_bytes = 3 * 4 * 8;
  const std::string nii = make_nifti(v, NiftiOptions{SampleType::float64});
  // the compressed stream of the header and the first 20 layers only
  write_bytes(dir.file("t.nii.gz"), gzip_compress(nii.substr(0, 352 + 20 * layer_bytes)));
  expect_read_error(dir.file("t.nii.gz"), 20,
                    "truncated data: expected " + std::to_string(40 * layer_bytes) +
                        " bytes of samples, got " + std::to_string(20 * layer_bytes));
  const std::string whole = gzip_compress(nii);
  write_bytes(dir.file("h.nii.gz"), whole.substr(0, whole.size() / 2));
  expect_some_read_error(dir.file("h.nii.gz"), "truncated");
  NrrdOptions nz;
  nz.type = SampleType::float64;
  nz.encoding = "gzip";
  const std::string nrrd = make_nrrd(v, nz);
  write_bytes(dir.file("t.nrrd"), nrrd.substr(0, nrrd.size() * 2 / 3));
  expect_some_read_error(dir.file("t.nrrd"), "truncated data");
  MetaOptions m;
  m.type = SampleType::float64;
  m.compressed = true;
  std::string header = make_metaimage_header(v, m);
  const auto size_line = header.find("CompressedDataSize");
  header.erase(size_line, header.find('\n', size_line) + 1 - size_line);
  write_bytes(dir.file("t.mha"),
              header + zlib_compress(encode_samples(v, SampleType::float64, false).substr(0, 999)));
  expect_read_error(dir.file("t.mha"), 10, "truncated data");
}

TEST(VolumeLayers, NanAndInfSamplesNamedByTheirIndexInTheVolume) {
  TempDir dir;
  Volume v = sample_volume(SampleType::float32, kDims);
  const std::size_t plane = kDims[0] * kDims[1];
  const std::size_t bad = 4 * plane + 5;  // in layer 4
  v.values.doubles()[bad] = std::numeric_limits<double>::quiet_NaN();
  const std::string nan = "sample " + std::to_string(bad) + " is NaN";
  const auto files = every_kind_of_file(dir, v);
  for (const std::string& path : files) {
    SCOPED_TRACE(path);
    if (path.ends_with(".vti") || path.ends_with(".nrrd")) {  // read whole: fails at open
      expect_open_error(path, nan);
      continue;
    }
    expect_read_error(path, 4, nan);
    const auto s = open_volume_layers(path);  // a first call starting at the bad layer
    std::vector<double> out(plane);
    expect_input_error([&] { s->read_layers(4, 1, out.data()); }, path, nan);
  }
  v.values.doubles()[bad] = std::numeric_limits<double>::infinity();
  write_bytes(dir.file("inf.raw"), encode_samples(v, SampleType::float32, true));
  const RawOptions o = raw_options(v, SampleType::float32, true, 0);
  const auto s = open_raw_layers(dir.file("inf.raw"), o);
  std::vector<double> out(3 * plane);
  s->read_layers(2, 2, out.data());
  expect_input_error([&] { s->read_layers(3, 3, out.data()); }, dir.file("inf.raw"),
                     "sample " + std::to_string(bad) + " is infinite");
  // NIfTI scaling that overflows, also named globally
  Volume big = sample_volume(SampleType::float64, kDims);
  for (double& x : big.values) x = 1;
  big.values.doubles()[bad] = 1e300;
  write_bytes(dir.file("scaled.nii"), [&] {
    NiftiOptions plain{SampleType::float64};
    std::string f = make_nifti(big, plain);
    std::string slope;
    put(slope, 3e38f);
    f.replace(112, 4, slope);
    return f;
  }());
  expect_read_error(dir.file("scaled.nii"), 4,
                    "sample " + std::to_string(bad) + " is infinite after scl_slope");
}

TEST(VolumeLayers, HeadersClaimingEnormousVolumesFailAtOpen) {
  TempDir dir;
  const std::string tail = "encoding: raw\nendian: little\n\nxxxx";
  write_bytes(dir.file("cap.nrrd"),
              "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 100000 100000 100000\n" + tail);
  expect_open_error(dir.file("cap.nrrd"), "exceed the limit of 2^34 samples");
  write_bytes(dir.file("big.nrrd"),
              "NRRD0004\ntype: double\ndimension: 3\nsizes: 2048 2048 2048\n" + tail);
  expect_open_error(dir.file("big.nrrd"), "truncated data");
  write_bytes(dir.file("big.mha"),
              "NDims = 3\nDimSize = 2048 2048 2048\nElementType = MET_FLOAT\n"
              "ElementDataFile = LOCAL\nxxxx");
  expect_open_error(dir.file("big.mha"), "truncated data");
  std::string nii = make_nifti(sample_volume(SampleType::uint8), NiftiOptions{SampleType::uint8});
  for (int a = 0; a < 3; ++a) {
    std::string d;
    put(d, std::int16_t{2000});
    nii.replace(42 + 2 * a, 2, d);
  }
  write_bytes(dir.file("big.nii"), nii);
  expect_open_error(dir.file("big.nii"), "truncated data");
  // compressed: more samples than deflate could make of the stream
  write_bytes(dir.file("big.nii.gz"), gzip_compress(nii));
  expect_open_error(dir.file("big.nii.gz"), "truncated data");
  write_bytes(dir.file("big.raw"), "xxxx");
  RawOptions r;
  r.dims = {100000, 100000, 1000};
  expect_input_error([&] { open_raw_layers(dir.file("big.raw"), r); }, dir.file("big.raw"),
                     "exceed the limit");
  r.dims = {2048, 2048, 2048};
  expect_input_error([&] { open_raw_layers(dir.file("big.raw"), r); }, dir.file("big.raw"),
                     "truncated data");
}

TEST(VolumeLayers, HeaderChecksOfTheReadersApplyAtOpen) {
  TempDir dir;
  write_bytes(dir.file("s.nrrd"),
              "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: "
              "raw\nspacings: 1 0 1\n\n" +
                  std::string(8, '\0'));
  expect_open_error(dir.file("s.nrrd"), "spacing along axis 1 must be finite and > 0");
  write_bytes(dir.file("b.nrrd"),
              "NRRD0004\ntype: float\ndimension: 3\nsizes: 2 2 2\nencoding: bzip2\n\nxx");
  expect_open_error(dir.file("b.nrrd"), "unsupported NRRD encoding 'bzip2'");
  std::string nii = make_nifti(sample_volume(SampleType::uint8), NiftiOptions{SampleType::uint8});
  nii.replace(344, 4, "abcd");
  write_bytes(dir.file("m.nii"), nii);
  expect_open_error(dir.file("m.nii"), "bad NIfTI magic 'abcd'");
  MetaOptions m;
  m.data_file = "gone.raw";
  write_bytes(dir.file("v.mhd"), make_metaimage_header(sample_volume(SampleType::uint8), m));
  expect_open_error(dir.file("v.mhd"), "data file '" + dir.file("gone.raw") + "': cannot open");
  write_bytes(dir.file("v.dcm"), "x");
  expect_open_error(dir.file("v.dcm"), "unknown volume format");
  expect_open_error(dir.file("none.nii.gz"), "cannot open: No such file or directory");
}

// Every prefix and many garbled copies of files of every format (int16 samples, so that no sample
// value can fail): swept in slabs, a layer source gives exactly read_volume's samples, or the
// InputError read_volume throws, word for word (from open or from read_layers).
TEST(VolumeLayers, DamagedFilesGiveReadVolumesSamplesOrItsError) {
  TempDir dir;
  const Volume v = sample_volume(SampleType::int16, {3, 3, 5});
  const SampleType t = SampleType::int16;
  std::vector<std::pair<std::string, std::string>> files;
  files.push_back({"d.nii", make_nifti(v, NiftiOptions{t})});
  files.push_back({"d.nii.gz", make_nifti(v, NiftiOptions{t, false, true})});
  for (const char* enc : {"raw", "gzip", "ascii"}) {
    NrrdOptions o;
    o.type = t;
    o.encoding = enc;
    files.push_back({"d.nrrd", make_nrrd(v, o)});
  }
  for (bool c : {false, true}) {
    MetaOptions o;
    o.type = t;
    o.compressed = c;
    files.push_back({"d.mha", make_metaimage_header(v, o) + metaimage_data(v, o)});
  }
  VtiOptions vti;
  vti.type = t;
  files.push_back({"d.vti", make_vti(v, vti)});
  std::mt19937 rng(99);
  std::size_t attempts = 0, errors = 0;
  auto attempt = [&](const std::string& name, const std::string& bytes) {
    const std::string path = dir.file(name);
    write_bytes(path, bytes);
    ++attempts;
    Volume whole;
    std::string whole_error, layers_error;
    try {
      whole = read_volume(path);
    } catch (const InputError& e) {
      whole_error = e.what();
      ++errors;
    }
    try {
      const auto s = open_volume_layers(path);
      const std::vector<double> got = sweep(*s, 2);
      EXPECT_EQ(s->grid().dims, whole.dims) << path;
      EXPECT_EQ(got, whole.values.to_doubles()) << path;
    } catch (const InputError& e) {
      layers_error = e.what();
    }
    EXPECT_EQ(layers_error, whole_error) << "file " << name << ", " << bytes.size() << " bytes";
  };
  for (const auto& [name, bytes] : files) {
    for (std::size_t len = 0; len < bytes.size(); len += 1 + len / 64)
      attempt(name, bytes.substr(0, len));
    for (int trial = 0; trial < 150; ++trial) attempt(name, garbled(bytes, rng));
  }
  EXPECT_GT(errors, attempts / 4);
  EXPECT_LT(errors, attempts);
}

TEST(VolumeLayers, LayersPastTheEndAreOutOfRange) {
  TempDir dir;
  const Volume v = sample_volume(SampleType::float32, kDims);
  std::vector<double> out((kDims[2] + 1) * kDims[0] * kDims[1]);
  for (const std::string& path : every_kind_of_file(dir, v)) {
    SCOPED_TRACE(path);
    const auto s = open_volume_layers(path);
    EXPECT_THROW(s->read_layers(5, 3, out.data()), std::out_of_range);
    EXPECT_THROW(s->read_layers(0, kDims[2] + 1, out.data()), std::out_of_range);
    EXPECT_THROW(s->read_layers(kDims[2], 1, out.data()), std::out_of_range);
    EXPECT_THROW(s->read_layers(1, std::numeric_limits<std::size_t>::max(), out.data()),
                 std::out_of_range);
    EXPECT_NO_THROW(s->read_layers(5, 2, out.data()));  // still usable, up to the last layer
  }
}

}  // namespace
}  // namespace tptd::io::test
