#pragma once
// Volumes read z layer by z layer (tptd::LayerSource, core's layer_source.h), so that a volume
// larger than memory can be swept in slabs. The same files, checks and values as read_volume.h:
// every header check is made when the source is opened, and so is "the file holds fewer bytes
// than the header's samples" (for uncompressed data), before anything sample-sized is allocated;
// read_layers gives exactly the doubles read_volume would (NaN/Inf samples are an InputError
// naming the sample's index in the whole volume, "sample 1234 is NaN").
//
// How each file is read:
// - by seeking to the layer (memory: the native samples of one read_layers call): raw files,
//   NIfTI .nii, NRRD raw encoding (attached or in a detached data file, .nhdr), MetaImage raw
//   (.mha, or .mhd with its data file);
// - by inflating in order (memory: one call's native samples, one cached layer and zlib's
//   buffers): NIfTI .nii.gz, NRRD gzip encoding, MetaImage CompressedData. Skipped layers are
//   inflated and discarded; asking again for the last layer served is free; asking for an
//   earlier one starts the stream over;
// - whole, by the format's reader, then served from memory (the whole volume as read_volume keeps
// it): VTK
//   ImageData (.vti: XML, base64, appended and compressed blocks), NRRD ascii encoding and
//   MetaImage ascii data (BinaryData = False).
// Errors are InputError("<path>: <problem>") as read_volume's; a short or corrupt compressed
// stream is found only when read_layers gets there.
#include <memory>
#include <string>

#include "tptd/io/errors.h"
#include "tptd/io/read_volume.h"
#include "tptd/layer_source.h"

namespace tptd::io {

// By extension exactly as read_volume: .nii .nii.gz .nrrd .nhdr .mha .mhd .vti.
// @param[in] path  the file; a header (.nhdr, .mhd) may name a data file beside it
// @return  the source: grid() with the file's dims, spacing and origin; stored_sample_bytes() the
//          bytes per sample read_volume keeps (the file's type; 8 after NIfTI scaling and for
//          ascii or 64-bit integer data)
// @throws InputError  for an unknown extension, anything read_volume refuses in the header, a
//                     missing data file or data shorter than the samples (uncompressed)
std::unique_ptr<LayerSource> open_volume_layers(const std::string& path);

// A headerless file as read_raw reads it (the file size must be exactly header_bytes + samples *
// sample size), read by seeking.
// @param[in] path     a regular file
// @param[in] options  the layout the file has no header for
// @return  the source, with options' dims, spacing and origin
// @throws InputError  as read_raw does before reading samples
std::unique_ptr<LayerSource> open_raw_layers(const std::string& path, const RawOptions& options);

}  // namespace tptd::io
