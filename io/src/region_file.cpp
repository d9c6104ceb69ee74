#include "region_file.h"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>

#include "fsync_file.h"
#include "mesh_layouts.h"
#include "spool_file.h"
#include "tptd/io/atomic_file.h"
#include "tptd/io/errors.h"

namespace tptd::io::detail {

namespace {

std::atomic<unsigned> g_link_counter{0};
constexpr std::size_t kBuffer = 1 << 20;
// The most a region grows by at once (it doubles up to that).
constexpr std::uint64_t kMaxGrowth = std::uint64_t{64} << 30;

std::string directory_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

std::uint64_t round_up(std::uint64_t n) {
  return (n + kAlign - 1) / kAlign * kAlign;
}

std::uint64_t file_size(int fd) {
  struct stat st;
  return ::fstat(fd, &st) == 0 ? static_cast<std::uint64_t>(st.st_size) : ~std::uint64_t{0};
}

// Whether the file system of the empty file `fd` inserts and collapses kAlign-byte ranges.
bool moves_ranges(int fd) {
  const char byte = 0;
  const bool ok = ::pwrite(fd, &byte, 1, 2 * kAlign) == 1 &&
                  ::fallocate(fd, FALLOC_FL_INSERT_RANGE, kAlign, kAlign) == 0 &&
                  file_size(fd) == 3 * kAlign + 1 &&
                  ::fallocate(fd, FALLOC_FL_COLLAPSE_RANGE, kAlign, kAlign) == 0 &&
                  file_size(fd) == 2 * kAlign + 1;
  return ::ftruncate(fd, 0) == 0 && ok;
}

}  // namespace

std::unique_ptr<RegionFile> RegionFile::open(const std::string& destination, std::size_t regions,
                                             std::uint64_t room) {
  rlimit limit;
  if (::getrlimit(RLIMIT_FSIZE, &limit) != 0 || limit.rlim_cur != RLIM_INFINITY) return nullptr;
  const int fd = ::open(directory_of(destination).c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0666);
  if (fd < 0) return nullptr;
  if (!moves_ranges(fd)) {
    ::close(fd);
    return nullptr;
  }
  return std::unique_ptr<RegionFile>(new RegionFile(destination, fd, regions, round_up(room)));
}

RegionFile::RegionFile(const std::string& destination, int fd, std::size_t regions,
                       std::uint64_t room)
    : destination_(destination), fd_(fd), regions_(regions), room_(std::max(room, kAlign)) {
  for (std::size_t r = 0; r < regions; ++r) regions_[r].start = (r + 1) * room_;
}

RegionFile::~RegionFile() {
  if (fd_ >= 0) ::close(fd_);  // unnamed: its space is freed
}

void RegionFile::fail(const std::string& what) const {
  const int err = errno;
  throw OutputError(destination_ + ": " + what +
                    (err ? ": " + std::string(std::strerror(err)) : ""));
}

void RegionFile::append(std::size_t region, const std::string& bytes) {
  Region& r = regions_[region];
  if (r.buffer.size() + bytes.size() > kBuffer) flush(region);
  r.buffer += bytes;
  r.size += bytes.size();
  if (r.buffer.size() >= kBuffer) flush(region);
}

void RegionFile::flush() {
  for (std::size_t r = 0; r < regions_.size(); ++r) flush(r);
}

void RegionFile::flush(std::size_t region) {
  Region& r = regions_[region];
  if (r.buffer.empty()) return;
  if (region + 1 < regions_.size() && r.start + r.size > regions_[region + 1].start)
    grow(region, r.size);
  write_at(r.start + r.size - r.buffer.size(), r.buffer.data(), r.buffer.size());
  r.buffer.clear();
}

void RegionFile::grow(std::size_t region, std::uint64_t needed) {
  const std::uint64_t room = regions_[region + 1].start - regions_[region].start;
  const std::uint64_t by =
      round_up(std::max(needed - room, std::min(std::max(room, room_), kMaxGrowth)));
  insert_hole(region + 1, regions_[region + 1].start, by);
}

void RegionFile::insert_hole(std::size_t first_moved, std::uint64_t offset, std::uint64_t bytes) {
  // Nothing written from `offset` on: the regions after it just start later.
  if (offset < end_) {
    errno = 0;
    if (::fallocate(fd_, FALLOC_FL_INSERT_RANGE, static_cast<off_t>(offset),
                    static_cast<off_t>(bytes)) != 0)
      fail("write failed (inserting a range)");
    end_ += bytes;
  }
  for (std::size_t r = first_moved; r < regions_.size(); ++r) regions_[r].start += bytes;
}

void RegionFile::write_at(std::uint64_t offset, const char* data, std::size_t size) {
  for (std::size_t done = 0; done < size;) {
    errno = 0;
    const ssize_t w = ::pwrite(fd_, data + done, size - done, static_cast<off_t>(offset + done));
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) fail("write failed");
    done += static_cast<std::size_t>(w);
  }
  end_ = std::max(end_, offset + size);
  // Write-back started as the regions fill (a hint), so the disk works during the sweep and the
  // fsync at publish() waits for less.
  unsubmitted_ += size;
  if (unsubmitted_ >= kWritebackBytes) {
    ::sync_file_range(fd_, 0, 0, SYNC_FILE_RANGE_WRITE);
    unsubmitted_ = 0;
  }
}

void RegionFile::copy_in(SpoolFile& spool, std::uint64_t offset) {
  spool.copy_to(fd_, offset);
  end_ = std::max(end_, offset + spool.size());
}

void RegionFile::read_chunk(std::uint64_t offset, char* data, std::size_t size) {
  for (std::size_t done = 0; done < size;) {
    errno = 0;
    const ssize_t r = ::pread(fd_, data + done, size - done, static_cast<off_t>(offset + done));
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) fail("read of a temporary file failed");
    done += static_cast<std::size_t>(r);
  }
}

void RegionFile::reserve_before(std::size_t region, std::uint64_t from, std::uint64_t bytes) {
  const std::uint64_t start = regions_[region].start;
  if (from > start) throw OutputError(destination_ + ": internal: a gap starts inside a region");
  if (start - from >= bytes) return;
  insert_hole(region, start, round_up(bytes - (start - from)));
}

void RegionFile::close_up_to(std::size_t region, std::uint64_t to) {
  const std::uint64_t start = regions_[region].start;
  if (to > start || to % kAlign != 0)
    throw OutputError(destination_ + ": internal: a region cannot start at " + std::to_string(to));
  const std::uint64_t bytes = start - to;
  if (bytes == 0) return;
  errno = 0;
  if (::fallocate(fd_, FALLOC_FL_COLLAPSE_RANGE, static_cast<off_t>(to),
                  static_cast<off_t>(bytes)) != 0)
    fail("write failed (collapsing a range)");
  end_ -= bytes;
  for (std::size_t r = region; r < regions_.size(); ++r) regions_[r].start -= bytes;
}

void RegionFile::publish(std::uint64_t size, bool fsync) {
  errno = 0;
  if (::ftruncate(fd_, static_cast<off_t>(size)) != 0) fail("write failed (truncating)");
  if (fsync && !fsync_file(fd_)) fail("fsync failed");
  struct stat st;
  if (::stat(destination_.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
    throw OutputError(destination_ + ": is a directory");
  // A name in the directory for the file, then the destination's (atomic over an old file).
  const std::string temp =
      destination_ + ".tmp-" + std::to_string(::getpid()) + "-l" + std::to_string(g_link_counter++);
  const std::string fd_path = "/proc/self/fd/" + std::to_string(fd_);
  errno = 0;
  const bool linked =
      ::linkat(fd_, "", AT_FDCWD, temp.c_str(), AT_EMPTY_PATH) == 0 ||
      ::linkat(AT_FDCWD, fd_path.c_str(), AT_FDCWD, temp.c_str(), AT_SYMLINK_FOLLOW) == 0;
  if (!linked) {
    // No way to name it (no /proc, no privilege): a copy, atomically as any file.
    AtomicFile copy(destination_, 1, fsync);
    copy.append_file(fd_, size);
    copy.commit();
  } else if (::rename(temp.c_str(), destination_.c_str()) != 0) {
    const int err = errno;
    ::unlink(temp.c_str());
    errno = err;
    fail("cannot rename the temporary file into place");
  }
  ::close(fd_);
  fd_ = -1;
}

}  // namespace tptd::io::detail
