#pragma once
// Internal: the file a streamed mesh file is assembled in without copying its sections
// (write_mesh_stream.cpp). It is an unnamed temporary file (O_TMPFILE) in the destination's
// directory, so that a killed run leaves nothing; each growing section has a region of it, far
// enough apart (holes: no space used) and moved apart with FALLOC_FL_INSERT_RANGE when one fills
// up. At commit the texts are written into the holes before the regions, the rest of each hole
// is removed with FALLOC_FL_COLLAPSE_RANGE (both move extents, not data: ext4, XFS), and the file
// gets the destination's name (linkat, then rename over it).
//
// The offsets and lengths given to insert and collapse are multiples of kAlign
// (mesh_layouts.h). open() returns null where that cannot work: no O_TMPFILE, no insert or
// collapse at kAlign granularity (tmpfs, Btrfs, NFS, ...), or a finite RLIMIT_FSIZE (the file is
// sparse and larger than its content while it is written).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace tptd::io::detail {

class SpoolFile;

class RegionFile {
 public:
  // @param[in] destination  the file to be made (its directory holds this one; OutputError
  //                         messages name it)
  // @param[in] regions      how many regions
  // @param[in] room         the first room of each region (a multiple of kAlign; a region
  //                         grows by what it has, up to 64 GiB at a time)
  static std::unique_ptr<RegionFile> open(const std::string& destination, std::size_t regions,
                                          std::uint64_t room = std::uint64_t{1} << 30);
  ~RegionFile();
  RegionFile(const RegionFile&) = delete;
  RegionFile& operator=(const RegionFile&) = delete;

  // Buffered; the region grows as needed (throws OutputError).
  void append(std::size_t region, const std::string& bytes);
  std::uint64_t size(std::size_t region) const { return regions_[region].size; }
  std::uint64_t start(std::size_t region) const { return regions_[region].start; }
  // The buffered appends written.
  void flush();
  // Calls `sink` with the region's bytes in order, in chunks.
  template <typename Sink>
  void read(std::size_t region, Sink&& sink);

  // ---- commit ----
  void write_at(std::uint64_t offset, const char* data, std::size_t size);
  void copy_in(SpoolFile& spool, std::uint64_t offset);
  // Makes start(region) - from >= bytes (inserts a hole before the region if needed).
  void reserve_before(std::size_t region, std::uint64_t from, std::uint64_t bytes);
  // Removes [to, start(region)): the region then starts at `to` (a multiple of kAlign).
  void close_up_to(std::size_t region, std::uint64_t to);
  // Cuts the file at `size`, syncs it (unless not `fsync`) and gives it the destination's name
  // atomically.
  void publish(std::uint64_t size, bool fsync = true);

 private:
  struct Region {
    std::uint64_t start = 0, size = 0;  // size: bytes written plus buffered
    std::string buffer;
  };
  RegionFile(const std::string& destination, int fd, std::size_t regions, std::uint64_t room);
  void flush(std::size_t region);
  void grow(std::size_t region, std::uint64_t needed);
  void insert_hole(std::size_t first_moved, std::uint64_t offset, std::uint64_t bytes);
  void read_chunk(std::uint64_t offset, char* data, std::size_t size);
  [[noreturn]] void fail(const std::string& what) const;
  std::string destination_;
  int fd_ = -1;
  std::vector<Region> regions_;
  std::uint64_t room_;             // the first room of a region
  std::uint64_t end_ = 0;          // the file's size
  std::uint64_t unsubmitted_ = 0;  // bytes written since write-back was last started
  static constexpr std::uint64_t kWritebackBytes = std::uint64_t{32} << 20;
};

template <typename Sink>
void RegionFile::read(std::size_t region, Sink&& sink) {
  flush(region);
  std::string chunk(1 << 20, '\0');
  const Region& r = regions_[region];
  for (std::uint64_t done = 0; done < r.size;) {
    const auto n = static_cast<std::size_t>(std::min<std::uint64_t>(chunk.size(), r.size - done));
    read_chunk(r.start + done, chunk.data(), n);
    sink(chunk.data(), n);
    done += n;
  }
}

}  // namespace tptd::io::detail
