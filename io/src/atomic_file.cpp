#include "tptd/io/atomic_file.h"
#include "io_internal.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>

namespace tptd::io {

namespace {

std::atomic<unsigned> g_counter{0};

std::string error_text(int err) {
  return std::strerror(err);
}

std::string directory_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

}  // namespace

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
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

void AtomicFile::write_through(const char* data, std::size_t size) {
  std::size_t done = 0;
  while (done < size) {
    errno = 0;
    const ssize_t w = ::write(fd_, data + done, size - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) fail("write failed");
    done += static_cast<std::size_t>(w);
  }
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
      const ssize_t n = ::copy_file_range(fd, &in, fd_, nullptr, chunk, 0);
      if (n > 0) continue;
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
  errno = 0;
  if (::fsync(fd_) != 0 && errno != EINVAL && errno != EROFS) fail("fsync failed");
  errno = 0;
  const int rc = ::close(fd_);
  fd_ = -1;
  if (rc != 0) fail("close failed");
  errno = 0;
  if (::rename(temp_path_.c_str(), path_.c_str()) != 0)
    fail("cannot rename the temporary file into place");
  committed_ = true;
}

void write_file_atomically(const std::string& path, std::string_view contents) {
  AtomicFile file(path);
  file.write(contents);
  file.commit();
}

void check_output_writable(const std::string& path) {
  AtomicFile probe(path);
}

}  // namespace tptd::io
