#include "tptd/io/atomic_file.h"
#include "fsync_file.h"
#include "io_internal.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <functional>
#include <thread>
#include <vector>

namespace tptd::io {

namespace {

std::atomic<unsigned> g_counter{0};
std::atomic<std::uint64_t> g_fsync_calls{0};

std::string error_text(int err) {
  return std::strerror(err);
}

// Writes of at least this many bytes are split into kPiece pieces written by the file's threads.
constexpr std::size_t kParallelBytes = std::size_t{16} << 20;
constexpr std::size_t kPiece = std::size_t{8} << 20;
// A run of blocks (write_all) of at least this many bytes is written on the file's threads.
constexpr std::size_t kParallelBlocksBytes = std::size_t{4} << 20;
// Write-back of the file's pages is started once this many bytes have been written since the
// last start, so the disk works while later bytes are still being written and commit()'s fsync
// waits only for the tail.
constexpr std::uint64_t kWritebackBytes = std::uint64_t{32} << 20;

// Bytes [0, size) of data at `offset` of fd; false with errno set on failure.
bool pwrite_all(int fd, const char* data, std::size_t size, std::uint64_t offset) {
  std::size_t done = 0;
  while (done < size) {
    errno = 0;
    const ssize_t w = ::pwrite(fd, data + done, size - done, static_cast<off_t>(offset + done));
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) {
      if (w == 0) errno = ENOSPC;
      return false;
    }
    done += static_cast<std::size_t>(w);
  }
  return true;
}

// A hint only (no error is reported: fsync at commit reports any).
void start_writeback(int fd, std::uint64_t offset, std::uint64_t size) {
  ::sync_file_range(fd, static_cast<off64_t>(offset), static_cast<off64_t>(size),
                    SYNC_FILE_RANGE_WRITE);
}

std::string directory_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

}  // namespace

AtomicFile::AtomicFile(std::string path, unsigned threads, bool fsync)
    : path_(std::move(path)), threads_(std::max(1u, threads)), fsync_(fsync) {
  if (path_.empty()) throw OutputError(": empty output path");
  if (path_.back() == '/') throw OutputError(path_ + ": is a directory");
  struct stat st;
  if (::stat(path_.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
    throw OutputError(path_ + ": is a directory");
  for (int attempt = 0; attempt < 100; ++attempt) {
    temp_path_ = path_ + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(g_counter++);
    fd_ = ::open(temp_path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd_ >= 0) break;
    if (errno != EEXIST) {
      const int err = errno;
      temp_path_.clear();
      throw OutputError(path_ + ": cannot create a file in directory '" + directory_of(path_) +
                        "': " + error_text(err));
    }
  }
  if (fd_ < 0) {
    temp_path_.clear();
    throw OutputError(path_ + ": cannot create a temporary file");
  }
  buffer_.reserve(1 << 20);
}

AtomicFile::~AtomicFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_ && !temp_path_.empty()) ::unlink(temp_path_.c_str());
}

void AtomicFile::fail(const std::string& what) {
  const int err = errno;
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (!temp_path_.empty()) ::unlink(temp_path_.c_str());
  temp_path_.clear();
  throw OutputError(path_ + ": " + what + (err ? ": " + error_text(err) : std::string()));
}

void AtomicFile::write_parts(std::size_t n, const std::function<Part(std::size_t)>& part_of) {
  // Part i on thread i % threads: the bytes and their offsets do not depend on the thread count.
  // Each part's write-back starts as soon as it is written.
  const unsigned threads = static_cast<unsigned>(std::min<std::size_t>(threads_, n));
  std::vector<int> errors(threads, 0);
  auto work = [&](unsigned t) {
    for (std::size_t i = t; i < n; i += threads) {
      const Part part = part_of(i);
      if (!pwrite_all(fd_, part.data, part.size, part.offset)) {
        errors[t] = errno;
        return;
      }
      if (fsync_) start_writeback(fd_, part.offset, part.size);
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work, t);
  work(0);
  for (auto& th : pool) th.join();
  for (int e : errors)
    if (e) {
      errno = e;
      fail("write failed");
    }
}

void AtomicFile::advance(std::uint64_t bytes) {
  offset_ += bytes;
  if (fsync_ && offset_ - written_back_ >= kWritebackBytes) {
    start_writeback(fd_, written_back_, offset_ - written_back_);
    written_back_ = offset_;
  }
}

void AtomicFile::write_through(const char* data, std::size_t size) {
  if (threads_ > 1 && size >= kParallelBytes) {
    write_parts((size + kPiece - 1) / kPiece, [&](std::size_t p) {
      const std::size_t at = p * kPiece;
      return Part{data + at, std::min(kPiece, size - at), offset_ + at};
    });
    offset_ += size;
    written_back_ = offset_;  // every part's write-back was started
    return;
  }
  if (!pwrite_all(fd_, data, size, offset_)) fail("write failed");
  advance(size);
}

void AtomicFile::flush() {
  write_through(buffer_.data(), buffer_.size());
  buffer_.clear();
}

void AtomicFile::write(const void* data, std::size_t size) {
  if (fd_ < 0 || committed_) throw OutputError(path_ + ": write after close");
  const char* p = static_cast<const char*>(data);
  if (buffer_.size() + size > (1u << 20)) {
    flush();
    if (size >= (1u << 20)) {  // large writes go straight to the file, without a copy
      write_through(p, size);
      return;
    }
  }
  buffer_.append(p, size);
}

void AtomicFile::write_all(const std::string* blocks, std::size_t n) {
  if (fd_ < 0 || committed_) throw OutputError(path_ + ": write after close");
  std::uint64_t total = 0;
  for (std::size_t i = 0; i < n; ++i) total += blocks[i].size();
  if (threads_ <= 1 || total < kParallelBlocksBytes || n < 2) {
    for (std::size_t i = 0; i < n; ++i) write(blocks[i].data(), blocks[i].size());
    return;
  }
  flush();
  // Block i at offset_ + (the sizes before it).
  std::vector<std::uint64_t> at(n);
  for (std::size_t i = 0, sum = 0; i < n; sum += blocks[i].size(), ++i) at[i] = offset_ + sum;
  write_parts(n, [&](std::size_t i) { return Part{blocks[i].data(), blocks[i].size(), at[i]}; });
  offset_ += total;
  written_back_ = offset_;  // every part's write-back was started
}

void AtomicFile::append_file(int fd, std::uint64_t size) {
  if (fd_ < 0 || committed_) throw OutputError(path_ + ": write after close");
  flush();
  loff_t in = 0;
  bool kernel_copy = true;
  while (static_cast<std::uint64_t>(in) < size) {
    const std::size_t chunk =
        static_cast<std::size_t>(std::min<std::uint64_t>(size - in, std::uint64_t{1} << 30));
    if (kernel_copy) {
      errno = 0;
      loff_t out = static_cast<loff_t>(offset_);
      const ssize_t n = ::copy_file_range(fd, &in, fd_, &out, chunk, 0);
      if (n > 0) {
        offset_ = static_cast<std::uint64_t>(out);
        continue;
      }
      if (n < 0 && errno == EINTR) continue;
      if (n < 0 && detail::copy_file_range_unsupported(errno)) {
        kernel_copy = false;  // not between these files: copy through a buffer
        continue;
      }
      if (n == 0) errno = 0;
      fail("write failed");
    }
    std::string buffer(std::min<std::size_t>(chunk, 1u << 20), '\0');
    errno = 0;
    const ssize_t r = ::pread(fd, buffer.data(), buffer.size(), in);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) fail("read of a temporary file failed");
    write_through(buffer.data(), static_cast<std::size_t>(r));
    in += r;
  }
}

void AtomicFile::commit() {
  if (fd_ < 0 || committed_) throw OutputError(path_ + ": commit after close");
  flush();
  if (fsync_ && !detail::fsync_file(fd_)) fail("fsync failed");
  errno = 0;
  const int rc = ::close(fd_);
  fd_ = -1;
  if (rc != 0) fail("close failed");
  errno = 0;
  if (::rename(temp_path_.c_str(), path_.c_str()) != 0)
    fail("cannot rename the temporary file into place");
  committed_ = true;
}

void write_file_atomically(const std::string& path, std::string_view contents, bool fsync) {
  AtomicFile file(path, 1, fsync);
  file.write(contents);
  file.commit();
}

namespace detail {

bool fsync_file(int fd) {
  ++g_fsync_calls;
  errno = 0;
  return ::fsync(fd) == 0 || errno == EINVAL || errno == EROFS;
}

}  // namespace detail

std::uint64_t fsync_calls() {
  return g_fsync_calls.load();
}

void check_output_writable(const std::string& path) {
  AtomicFile probe(path);
}

}  // namespace tptd::io
