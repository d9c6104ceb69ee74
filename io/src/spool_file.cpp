#include "spool_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>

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

void SpoolFile::copy_into(AtomicFile& file) {
  flush();
  file.append_file(fd_, size_);
}

}  // namespace tptd::io::detail
