#include "spool_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>

#include "io_internal.h"
#include "tptd/io/atomic_file.h"
#include "tptd/io/errors.h"

namespace tptd::io::detail {

namespace {

std::atomic<unsigned> g_spool_counter{0};
constexpr std::size_t kChunk = 1 << 20;

}  // namespace

SpoolFile::SpoolFile(const std::string& destination) : destination_(destination) {
  for (int attempt = 0; attempt < 100 && fd_ < 0; ++attempt) {
    const std::string name = destination_ + ".tmp-" + std::to_string(::getpid()) + "-s" +
                             std::to_string(g_spool_counter++);
    fd_ = ::open(name.c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
    if (fd_ >= 0) {
      ::unlink(name.c_str());
      break;
    }
    if (errno != EEXIST) fail("cannot create a temporary file");
  }
  if (fd_ < 0) fail("cannot create a temporary file");
  buffer_.reserve(kChunk);
}

SpoolFile::~SpoolFile() {
  close();
}

void SpoolFile::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  std::string().swap(buffer_);
}

void SpoolFile::fail(const std::string& what) const {
  const int err = errno;
  throw OutputError(destination_ + ": " + what +
                    (err ? ": " + std::string(std::strerror(err)) : ""));
}

void SpoolFile::write_through(const char* data, std::size_t size) {
  if (fd_ < 0) {
    errno = 0;
    fail("temporary file used after close");
  }
  std::size_t done = 0;
  while (done < size) {
    errno = 0;
    const ssize_t w = ::write(fd_, data + done, size - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) fail("write to a temporary file failed");
    done += static_cast<std::size_t>(w);
  }
}

void SpoolFile::flush() {
  write_through(buffer_.data(), buffer_.size());
  buffer_.clear();
}

void SpoolFile::append(const std::string& bytes) {
  if (buffer_.size() + bytes.size() > kChunk) flush();
  if (bytes.size() > kChunk)
    write_through(bytes.data(), bytes.size());
  else
    buffer_ += bytes;
  size_ += bytes.size();
}

void SpoolFile::copy_to(int fd, std::uint64_t offset) {
  flush();
  loff_t in = 0, out = static_cast<loff_t>(offset);
  bool kernel_copy = true;
  std::string buffer;
  while (static_cast<std::uint64_t>(in) < size_) {
    const std::size_t chunk =
        static_cast<std::size_t>(std::min<std::uint64_t>(size_ - in, std::uint64_t{1} << 30));
    errno = 0;
    if (kernel_copy) {
      const ssize_t n = ::copy_file_range(fd_, &in, fd, &out, chunk, 0);
      if (n > 0 || (n < 0 && errno == EINTR)) continue;
      if (n < 0 && detail::copy_file_range_unsupported(errno)) {
        kernel_copy = false;  // not between these files: copy through a buffer
        continue;
      }
      if (n == 0) errno = 0;
      fail("write failed");
    }
    buffer.resize(std::min<std::size_t>(chunk, kChunk));
    const ssize_t r = ::pread(fd_, buffer.data(), buffer.size(), in);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) fail("read of a temporary file failed");
    for (ssize_t done = 0; done < r;) {
      errno = 0;
      const ssize_t w =
          ::pwrite(fd, buffer.data() + done, static_cast<std::size_t>(r - done), out + done);
      if (w < 0 && errno == EINTR) continue;
      if (w <= 0) fail("write failed");
      done += w;
    }
    in += r;
    out += r;
  }
}

void SpoolFile::copy_into(AtomicFile& file) {
  flush();
  file.append_file(fd_, size_);
}

}  // namespace tptd::io::detail
